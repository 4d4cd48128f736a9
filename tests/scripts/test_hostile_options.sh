#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Hostile option values: nan and inf are refused by every floating-point option (exit 1, the
# option named), usage errors exit 1 and say what is accepted, tensorcal-sim sends nothing a
# log may not hold. Args: BIN_DIR TESTS_DIR
set -u
bin=$(cd "$1" && pwd)/tensorcal-cli
sim=$(cd "$1" && pwd)/tensorcal-sim
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fails=0 checks=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
run() {
  local want=$1; shift
  checks=$((checks + 1))
  (cd "$work" && exec timeout -k 1 20 "$@") >"$work/out" 2>&1
  local got=$?
  [ "$got" -eq "$want" ] || { fail "exit $got (want $want): $*"; sed 's/^/  | /' "$work/out" | head -5; }
}
contains() {
  [ -s "$work/out" ] || fail "empty output (wanted '$1')"
  grep -qF -- "$1" "$work/out" || { fail "output lacks '$1'"; sed 's/^/  | /' "$work/out" | head -3; }
}

"$bin" simulate --scenario random -o "$work/r.csv" 2>/dev/null || fail "simulate"
"$bin" simulate --scenario table2 -o "$work/t2.csv" 2>/dev/null || fail "simulate table2"

# Non-finite values of every kind of floating-point option, in every command.
nonfinite() {  # OPTION VALUE CMD...
  local opt=$1 value=$2; shift 2
  run 1 "$@" "$opt" "$value"
  contains "$opt: '$value' is not a finite number"
}
ranged() {  # OPTION VALUE CMD...: an option with a CLI::Range of its own says so first
  local opt=$1 value=$2; shift 2
  run 1 "$@" "$opt" "$value"
  contains "$opt: Value $value not in range"
}
nonfinite --noise nan "$bin" simulate -o s.csv
ranged --noise inf "$bin" simulate -o s.csv
nonfinite --attitude-error nan "$bin" simulate -o s.csv --attitude
nonfinite --min-temp-span nan "$bin" calibrate r.csv -o c.json
nonfinite --da-p-bound nan "$bin" calibrate r.csv -o c.json
nonfinite --field -inf "$bin" calibrate r.csv -o c.json --model scalar
nonfinite --noise nan "$bin" locate t2.csv
nonfinite --baseline-m nan "$bin" import r.csv -o i.csv
nonfinite --fault-at nan "$sim" --no-wait
nonfinite --reader-timeout nan "$sim" --no-wait
nonfinite --speed inf "$sim" --no-wait
nonfinite --resolution nan "$sim" --no-wait
run 1 "$bin" calibrate r.csv -o c.json --da-q-bound 1e999
contains "--da-q-bound: '1e999' is beyond the range of a number"
run 1 "$bin" simulate -o s.csv --noise 1e999
[ -e "$work/s.csv" ] && fail "a refused simulate wrote its log"
run 0 "$bin" simulate -o s.csv --noise 0.5  # a finite value still passes the validator

# Usage errors exit 1 and name the option and what it takes.
run 1 "$bin" calibrate r.csv -o c.json --model scalar --sensor 0
contains "--sensor: Value 0 not in range 1 to 4"
run 1 "$bin" simulate -o s.csv --temp-ramp nan,35
contains "--temp-ramp takes START,END in degC (each within -273.15..1000"
run 1 "$bin" simulate -o s.csv --temp-ramp 15,1e300
contains "--temp-ramp takes START,END in degC (each within -273.15..1000"
run 1 "$bin" locate t2.csv --noise -1
contains "--noise must be >= 0 nT"
run 1 "$bin" calibrate r.csv -o c.json --attitude bogus
contains "--attitude must be auto, columns, plan or none, got 'bogus'"
run 1 "$bin" calibrate r.csv -o c.json --site-gradient --attitude none
contains "--site-gradient needs the array's attitude, and --attitude none gives none"
run 1 "$sim" --rate 5000 --no-wait
contains "--rate must be in (0, 1000] Hz"
run 1 "$sim" --speed -1 --no-wait
contains "speed must be >= 0"

# An empty step cell with --attitude plan is named by its line, not called "step -1".
"$bin" simulate --scenario turntable --attitude -o "$work/tt.csv" 2>/dev/null || fail "simulate turntable"
python3 - "$work" <<'PY'
import sys
w = sys.argv[1]
lines = open(w + "/tt.csv").read().splitlines()
hdr = next(i for i, l in enumerate(lines) if l.startswith("t,"))
cols = lines[hdr].split(",")
keep = [k for k, c in enumerate(cols) if c not in ("qw", "qx", "qy", "qz")]
out = lines[:hdr + 1]
out[hdr] = ",".join(cols[k] for k in keep)
for n, l in enumerate(lines[hdr + 1:]):
    cells = l.split(",")
    if n == 9:
        cells[cols.index("step")] = ""
    out.append(",".join(cells[k] for k in keep))
open(w + "/step.csv", "w").write("\n".join(out) + "\n")
PY
step_line=$(python3 -c "
lines=open('$work/step.csv').read().splitlines()
print(next(i for i,l in enumerate(lines) if l.startswith('t,')) + 11)")
run 2 "$bin" calibrate step.csv -o c.json --site-gradient --attitude plan -q
contains "step.csv:$step_line: the step cell is empty"

# tensorcal-sim sends nothing a log may not hold.
run 1 "$sim" --resolution 1e-320 --no-wait
contains "resolution must be 0 (full precision) or in [1e-9, 1000] nT"
run 1 "$sim" --target 1,1,1,1e15,0,0 --no-wait
contains "is beyond +-1e9 nT"
run 1 "$sim" --scenario turntable --move 1e300 --no-wait
contains "the turntable stream would be too long"

[ "$checks" -ge 27 ] || fail "only $checks checks ran"
[ "$fails" -eq 0 ] && echo "test_hostile_options: all $checks checks passed"
exit $((fails > 0))
