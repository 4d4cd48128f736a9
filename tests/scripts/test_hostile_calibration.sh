#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Hostile inputs around calibration files: what a writer writes reads back, a fit the data
# cannot determine is written (exit 3), bad f_ref and temperature cells are named, the XYZ
# export refuses what the log refuses, locate's noise has the readings' rounding as a floor.
# Args: BIN_DIR TESTS_DIR
set -u
bin=$(cd "$1" && pwd)/tensorcal-cli
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fails=0 checks=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
# run CODE CMD...: output in $work/out, exit code checked.
run() {
  local want=$1; shift
  checks=$((checks + 1))
  "$@" >"$work/out" 2>&1
  local got=$?
  [ "$got" -eq "$want" ] || { fail "exit $got (want $want): $*"; sed 's/^/  | /' "$work/out" | head -5; }
}
contains() {
  [ -s "$work/out" ] || fail "empty output (wanted '$1')"
  grep -qF -- "$1" "$work/out" || { fail "output lacks '$1'"; sed 's/^/  | /' "$work/out" | head -3; }
}
lacks() { ! grep -qF -- "$1" "$work/out" || fail "output has '$1'"; }

# A not-identifiable scalar fit (turns about z only, 20 noisy samples) whose undetermined
# directions run to P entries in the thousands: written, exit 3, and read back by apply.
"$bin" simulate --scenario zonly --samples 20 --noise 50 -o "$work/z.csv" 2>/dev/null || fail "simulate zonly"
run 3 "$bin" calibrate "$work/z.csv" -o "$work/z.json" --model scalar -q
contains "outcome: not_identifiable"
contains "wrote $work/z.json"
lacks "cannot write"
[ -s "$work/z.json" ] || fail "the not-identifiable calibration was not written"
grep -q '"identifiable": false' "$work/z.json" || fail "z.json not marked not identifiable"
run 2 "$bin" apply "$work/z.json" "$work/z.csv" -o "$work/za.csv"
contains "is marked not identifiable"  # the reader took the file
contains "za.csv: not written: row"    # and the readings it makes are what no log may hold

# --field 1e-300: whatever the fit makes of it, the file written reads back (the solver's
# failed stages once wrote "iterations": -1, which the reader refuses).
"$bin" simulate --scenario random -o "$work/r.csv" 2>/dev/null || fail "simulate random"
"$bin" calibrate "$work/r.csv" -o "$work/tiny.json" --model scalar --field 1e-300 -q >"$work/out" 2>&1
if [ -e "$work/tiny.json" ]; then
  run 0 "$bin" apply "$work/tiny.json" "$work/r.csv" -o "$work/tiny.csv"
  contains "wrote 360 corrected samples"
else
  contains "not written"
fi

# One f_ref of -1e9 nT: refused, naming the file and line (row 7 of the data is line 16).
"$bin" simulate --scenario random --f-ref -o "$work/f.csv" 2>/dev/null || fail "simulate --f-ref"
col=$(grep -m1 '^t,' "$work/f.csv" | tr ',' '\n' | grep -nx f_ref | cut -d: -f1)
line=$(grep -n '^[0-9-]' "$work/f.csv" | sed -n 7p | cut -d: -f1)
awk -F, -v c="$col" -v l="$line" 'BEGIN{OFS=","} NR==l{$c="-1e9"} {print}' "$work/f.csv" >"$work/fbad.csv"
run 2 "$bin" calibrate "$work/fbad.csv" -o "$work/x.json" --model scalar -q
contains "fbad.csv:$line: f_ref = -1e+09 nT is not a total field"
# An empty f_ref cell: the column is dropped, and the warning says why and where.
awk -F, -v c="$col" -v l="$line" 'BEGIN{OFS=","} NR==l{$c=""} {print}' "$work/f.csv" >"$work/fhole.csv"
run 0 "$bin" calibrate "$work/fhole.csv" -o "$work/x.json" --model scalar -q
contains "f_ref is empty in 1 of 360 samples (first: line $line)"

# f_ref = 1e-300 nT in every row: whatever the fit makes of it, a file written reads back.
awk -F, -v c="$col" 'BEGIN{OFS=","} /^[0-9-]/{$c="1e-300"} {print}' "$work/f.csv" >"$work/ftiny.csv"
"$bin" calibrate "$work/ftiny.csv" -o "$work/ftiny.json" --model scalar -q >"$work/out" 2>&1
if [ -e "$work/ftiny.json" ]; then
  run 0 "$bin" apply "$work/ftiny.json" "$work/f.csv" -o "$work/ftiny-out.csv"
  contains "wrote 360 corrected samples"
else
  contains "not written"
fi

# Temperature terms: rows without a temperature are counted and named (apply, invariants).
"$bin" simulate --temp-ramp 15,35 --temp-drift 1,3 --noise 0.1 -o "$work/w.csv" 2>/dev/null || fail "simulate warm"
run 0 "$bin" calibrate "$work/w.csv" --temperature offset+scale -o "$work/w.json" -q
l1=$(grep -n '^[0-9-]' "$work/w.csv" | sed -n 100p | cut -d: -f1)
l2=$(grep -n '^[0-9-]' "$work/w.csv" | sed -n 200p | cut -d: -f1)
awk -F, -v a="$l1" -v b="$l2" 'BEGIN{OFS=","} NR==a||NR==b{$NF=""} {print}' "$work/w.csv" >"$work/whole.csv"
run 0 "$bin" apply "$work/w.json" "$work/whole.csv" -o "$work/wa.csv"
contains "2 rows of $work/whole.csv without a temperature (first lines $l1, $l2): corrected at temp_ref_C"
run 0 "$bin" invariants "$work/whole.csv" --cal "$work/w.json"
contains "2 rows of $work/whole.csv without a temperature (first lines $l1, $l2)"
run 0 "$bin" apply "$work/w.json" "$work/w.csv" -o "$work/wa.csv"
lacks "without a temperature"
# Absurd coefficients are refused on read: P_temp = identity per degC, |Q_temp| = 5000 nT/degC.
python3 - "$work" <<'PY'
import json, sys
w = sys.argv[1]
j = json.load(open(w + "/w.json"))
j["sensors"][2]["P_temp_per_C"] = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
json.dump(j, open(w + "/wp.json", "w"))
j = json.load(open(w + "/w.json"))
j["sensors"][3]["Q_temp_nT_per_C"] = [3000, 4000, 0]
json.dump(j, open(w + "/wq.json", "w"))
PY
run 2 "$bin" apply "$work/wp.json" "$work/w.csv" -o "$work/wa.csv"
contains "sensors[2].P_temp_per_C has an entry of magnitude 1 per degC, over 0.01 per degC"
run 2 "$bin" apply "$work/wq.json" "$work/w.csv" -o "$work/wa.csv"
contains "sensors[3].Q_temp_nT_per_C has norm 5000 nT/degC, over 1000 nT/degC"

# XYZ refuses what the log refuses: P = 1.25 I on a 9e8 nT reading gives 1.125e9 nT.
"$bin" simulate -o "$work/p.csv" --truth "$work/t.json" 2>/dev/null || fail "simulate truth"
python3 - "$work" <<'PY'
import json, sys
w = sys.argv[1]
j = json.load(open(w + "/t.json"))
j["sensors"][0]["P"] = [[1.25, 0, 0], [0, 1.25, 0], [0, 0, 1.25]]
j["sensors"][0]["Q"] = [0, 0, 0]
json.dump(j, open(w + "/big.json", "w"))
PY
{ echo '# tensorcal-log v1'; echo '# layout=cross'; echo '# baseline_m=0.2'
  echo 't,b1x,b1y,b1z,b2x,b2y,b2z,b3x,b3y,b3z,b4x,b4y,b4z'
  echo '0,9e8,1,1,1,1,1,1,1,1,1,1,1'; } >"$work/big.csv"
run 2 "$bin" apply "$work/big.json" "$work/big.csv" -o "$work/big-out.csv"
contains "row 1 (t = 0 s): b1x = 1.125e+09 nT is beyond +-1e9 nT"
run 2 "$bin" apply "$work/big.json" "$work/big.csv" -o "$work/big-out.xyz" --format xyz
contains "big-out.xyz: not written: row 1 (t = 0 s): b1x = 1.125e+09 nT is beyond +-1e9 nT"
[ -e "$work/big-out.xyz" ] && fail "a refused XYZ was written"

# locate on identical rows (0.01 nT steps) with a 0.01 nT anomaly: the noise is the rounding's,
# 0.01 / sqrt(12) = 0.00288675 nT, not the 1e-12 nT of double rounding.
python3 - "$work" <<'PY'
import sys
w = sys.argv[1]
hdr = "# tensorcal-log v1\n# layout=cross\n# baseline_m=0.2\nt,b1x,b1y,b1z,b2x,b2y,b2z,b3x,b3y,b3z,b4x,b4y,b4z\n"
base = [47450.12, 27395.43, 4793.61, 47450.12, 27395.43, 4793.61,
        47156.02, 27181.33, 4815.64, 47580.71, 27230.66, 4771.45]
def log(vals):
    return hdr + "".join("%g," % (i * 0.1) + ",".join("%.2f" % v for v in vals) + "\n" for i in range(50))
open(w + "/bg.csv", "w").write(log(base))
t = list(base); t[6] += 0.01
open(w + "/tg.csv", "w").write(log(t))
PY
checks=$((checks + 1))
"$bin" locate "$work/tg.csv" --background "$work/bg.csv" --json >"$work/loc.json" || fail "locate exit $?"
python3 - "$work/loc.json" <<'PY' || fail "locate noise floor"
import json, math, sys
j = json.load(open(sys.argv[1]))
q = 0.01 / math.sqrt(12)
assert abs(j["noise_nT"] - q) < 1e-9 * q, j["noise_nT"]
assert min(j["position_sd_m"]) > 0.01, j["position_sd_m"]  # not 1.6e-10 m
PY

[ "$checks" -ge 15 ] || fail "only $checks checks ran"
[ "$fails" -eq 0 ] && echo "test_hostile_calibration: all $checks checks passed"
exit $((fails > 0))
