#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Hostile inputs: large cases generated here at run time (never stored), each
# must end with its clear error within 10 s and 1 GB of address space. The time limit is a
# hang guard, not a benchmark: the quadratic parsing it caught took 19-26 s, a correct run
# well under 1 s on an idle machine. Args: BIN_DIR TESTS_DIR
set -u
bin=$1/tensorcal-cli
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
# AddressSanitizer reserves terabytes of address space for its shadow memory and runs a few
# times slower: under the sanitizer preset the memory limit goes and the time limit is 30 s.
vmem=1048576 secs=10
if [ "${TENSORCAL_SANITIZED:-0}" = 1 ]; then vmem=unlimited secs=30; fi
# limited CODE CMD...: CMD under 10 s and 1 GB (virtual), output in $work/out, exit code checked.
limited() {
  local want=$1; shift
  (ulimit -v "$vmem"; exec timeout -k 1 "$secs" "$@") >"$work/out" 2>&1
  local got=$?
  [ "$got" -eq "$want" ] || { fail "exit $got (want $want; 124 = over 10 s): $*"; sed 's/^/  | /' "$work/out" | head -5; }
}
# piped CODE PRODUCER CMD...: PRODUCER's stdout is CMD's /dev/stdin; same limits on CMD.
piped() {
  local want=$1 producer=$2; shift 2
  (ulimit -v "$vmem"; bash -c "$producer" 2>/dev/null | timeout -k 1 "$secs" "$@") >"$work/out" 2>&1
  local got=$?
  [ "$got" -eq "$want" ] || { fail "exit $got (want $want): $producer | $*"; sed 's/^/  | /' "$work/out" | head -5; }
}
contains() { grep -qF -- "$1" "$work/out" || { fail "output of the last command lacks '$1'"; sed 's/^/  | /' "$work/out" | head -3; }; }

header='t,b1x,b1y,b1z,b2x,b2y,b2z,b3x,b3y,b3z,b4x,b4y,b4z'
row='0,47450.1,27395.4,4793.6,47450.1,27395.4,4793.6,47156,27181.3,4815.6,47580.7,27230.6,4771.4'

# Metadata: 80 000 distinct keys (~1 MB) is over the 64 KiB limit; 5 000 (~50 KB) reads.
{ echo '# tensorcal-log v1'; seq -f '# key%g=v' 1 80000; echo "$header"; echo "$row"; } >"$work/keys80k.csv"
limited 2 "$bin" invariants "$work/keys80k.csv"
contains "KiB of metadata before the header row"
{ echo '# tensorcal-log v1'; seq -f '# key%g=v' 1 5000; echo "$header"; echo "$row"; } >"$work/keys5k.csv"
limited 0 "$bin" invariants "$work/keys5k.csv"

# Header columns: 80 000 refused by count, 4 096 (the limit) read, a million cut by the line limit.
extra() { seq -f ',x%g' 1 "$1" | tr -d '\n'; }
{ echo '# tensorcal-log v1'; echo "$header$(extra 79987)"; echo "$row$(seq 1 79987 | sed 's/.*/,0/' | tr -d '\n')"; } >"$work/cols80k.csv"
limited 2 "$bin" invariants "$work/cols80k.csv"
contains "80000 columns in the header; at most 4096 are read"
{ echo '# tensorcal-log v1'; echo "$header$(extra 4083)"; echo "$row$(seq 1 4083 | sed 's/.*/,0/' | tr -d '\n')"; } >"$work/cols4096.csv"
limited 0 "$bin" invariants "$work/cols4096.csv"
{ echo '# tensorcal-log v1'; echo "$header$(extra 1000000)"; echo "$row"; } >"$work/cols1m.csv"
limited 2 "$bin" invariants "$work/cols1m.csv"
contains "cols1m.csv:2: line longer than 1048576 bytes"

# Long lines: a 2 MiB row, a 2 MiB first line.
{ echo '# tensorcal-log v1'; echo "$header"; echo "$row"; head -c 2097152 /dev/zero | tr '\0' 7; echo; } >"$work/longrow.csv"
limited 2 "$bin" calibrate "$work/longrow.csv" -o "$work/x.json"
contains "longrow.csv:4: line longer than 1048576 bytes"
{ head -c 2097152 /dev/zero | tr '\0' '#'; echo; } >"$work/longfirst.csv"
limited 2 "$bin" invariants "$work/longfirst.csv"
contains "longfirst.csv:1: line longer than"

# Devices and streams: /dev/zero is not a log; zeros or random bytes through a pipe stop at once.
limited 2 "$bin" calibrate /dev/zero -o "$work/x.json"
contains "/dev/zero: not a regular file or a pipe"
piped 2 "cat /dev/zero" "$bin" calibrate /dev/stdin -o "$work/x.json"
contains "not a tensorcal log"
piped 2 "head -c 200000000 /dev/urandom" "$bin" invariants /dev/stdin
contains "not a tensorcal log"
piped 2 "echo '# tensorcal-log v1'; yes '# k=v'" "$bin" invariants /dev/stdin
contains "KiB of metadata"
[ -e "$work/x.json" ] && fail "a refused log left an output"

# Sizes: a sparse 3 GiB log and a 200 MB calibration file are refused before any reading.
truncate -s 3G "$work/sparse.csv"
limited 2 "$bin" invariants "$work/sparse.csv"
contains "a log is at most 2 GiB"
"$bin" simulate -o "$work/p.csv" --truth "$work/truth.json" 2>/dev/null || fail "simulate"
truncate -s 200M "$work/huge.json"
limited 2 "$bin" apply "$work/huge.json" "$work/p.csv" -o "$work/y.csv"
contains "a calibration file is at most 16 MiB"
piped 2 "head -c 20000000 /dev/zero | tr '\\0' ' '" "$bin" invariants "$work/p.csv" --cal /dev/stdin
contains "more than 16 MiB"
# 1.9 million warnings (the 346 s, 67 861-page report): refused by count.
python3 - "$work/truth.json" "$work/warn.json" <<'EOF'
import json, sys
d = json.load(open(sys.argv[1]))
d["warnings"] = ["w"] * 1900000
json.dump(d, open(sys.argv[2], "w"))
EOF
limited 2 "$bin" apply "$work/warn.json" "$work/p.csv" -o "$work/y.csv"
contains "1900000 warnings; at most 1000 are read"
[ -e "$work/y.csv" ] && fail "a refused calibration left an output"

# Options whose product or value is absurd: refused up front, no 8.5 GB allocation.
limited 1 "$bin" simulate --dwell 10000 --samples 10000000 -o "$work/s.csv"
contains "rows; at most 5000000"
limited 1 "$bin" simulate --gradient 1e308 -o "$work/s.csv"
contains "each at most 1e6"
limited 2 "$bin" simulate --scenario paper --target 1,1,-1,0,0,1e25 -o "$work/s.csv"
contains "is beyond +-1e9 nT, which no log may hold"
[ -e "$work/s.csv" ] && fail "simulate wrote values the reader refuses"
for f in nan 0 -5 inf 1e300; do
  limited 1 "$bin" calibrate "$work/p.csv" -o "$work/x.json" --model full --field "$f"
done

[ "$fails" -eq 0 ] && echo "test_hostile_inputs: all checks passed"
exit $((fails > 0))
