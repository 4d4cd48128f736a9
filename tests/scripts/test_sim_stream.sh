#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# tensorcal-sim as a black box: read its pty with stty + cat, check every line's checksum and
# count independently (python3), compare with the counters the simulator reports, and replay
# a hand-written log. Args: BIN_DIR TESTS_DIR.
set -euo pipefail
bin="${1:?bin dir}"
sim="$bin/tensorcal-sim"
work="$(mktemp -d)"
pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; rm -rf "$work"; }
trap cleanup EXIT
fail() { echo "test_sim_stream: FAIL: $*" >&2; exit 1; }

# Starts the simulator with "$@", reads its pty to EOF into $work/$name.txt.
run_sim() {
    local name="$1"; shift
    "$sim" "$@" --stats "$work/$name.json" >"$work/$name.out" 2>"$work/$name.err" &
    local pid=$!
    pids+=("$pid")
    for _ in $(seq 100); do [ -s "$work/$name.out" ] && break; sleep 0.05; done
    local pty
    pty="$(head -1 "$work/$name.out")"
    [ -c "$pty" ] || fail "$name: first stdout line is not a pty: '$pty' ($(cat "$work/$name.err"))"
    # Opening the port starts the stream; raw mode keeps CR LF as sent.
    timeout 60 bash -c "exec 3<>'$pty'; stty -F '$pty' raw -echo; cat <&3 >'$work/$name.txt' 2>/dev/null || true"
    wait "$pid" || fail "$name: tensorcal-sim exited with $? ($(cat "$work/$name.err"))"
}

# Independent check of the stream: $TCS,<seq>,<t>,12 numbers*XX, XOR checksum.
check() {  # name, then python expressions about counts
    python3 - "$work/$1.txt" "$work/$1.json" "$2" <<'PY'
import json, sys
data = open(sys.argv[1], 'rb').read()
stats = json.load(open(sys.argv[2]))
good = bad = other = 0
seqs = []
for line in data.split(b'\r\n'):
    if not line:
        continue
    if not line.startswith(b'$') or b'*' not in line:
        other += 1
        continue
    body, _, cs = line[1:].rpartition(b'*')
    x = 0
    for c in body:
        x ^= c
    if cs.decode() != '%02X' % x:
        bad += 1
        continue
    f = body.split(b',')
    if f[0] == b'TCS':
        assert len(f) == 15, line
        [float(v) for v in f[2:]]
        seqs.append(int(f[1]))
        good += 1
ok = eval(sys.argv[3])
print(f"good={good} bad={bad} other={other} stats={stats['samples_written']}")
sys.exit(0 if ok else 1)
PY
}

run_sim paper --scenario paper --speed 0
check paper "good == 360 and bad == 0 and other == 0 and seqs == list(range(360)) and stats['samples_written'] == 360" ||
    fail "paper: expected 360 intact lines with seq 0..359"

run_sim faults --scenario random --seed 5 --speed 0 --fault checksum --fault-rate 0.1
check faults "bad == stats['bad_checksum'] and bad > 10 and good == stats['samples_written'] and good + bad == 360" ||
    fail "checksum faults: line counts disagree with the simulator's counters"

run_sim garbage --scenario paper --speed 0 --fault garbage --fault-rate 0.2 --count 200
check garbage "good == 200 and other == stats['garbage_bursts'] and other > 10" ||
    fail "garbage: every sample must survive and every burst be a junk line"

# Replay: a hand-written log of 3 rows; the stream carries exactly these numbers.
cat >"$work/run.csv" <<'CSV'
# tensorcal-log v1
# layout=cross
# baseline_m=0.2
t,b1x,b1y,b1z,b2x,b2y,b2z,b3x,b3y,b3z,b4x,b4y,b4z
0.0,1,2,3,4,5,6,7,8,9,10,11,12
0.5,1.5,2,3,4,5,6,7,8,9,10,11,12.25
1.0,-1,-2,-3,-4,-5,-6,-7,-8,-9,-10,-11,-12
CSV
run_sim replay --replay "$work/run.csv" --speed 0
check replay "good == 3 and seqs == [0, 1, 2]" || fail "replay: expected the log's 3 rows"
grep -q '^\$TCS,1,0.5,1.5,2,3,4,5,6,7,8,9,10,11,12.25\*' "$work/replay.txt" ||
    fail "replay: row 2 not streamed verbatim: $(sed -n 2p "$work/replay.txt")"

# A bad replay file is exit 2 with the file named.
rc=0
"$sim" --replay "$work/missing.csv" >/dev/null 2>"$work/missing.err" || rc=$?
[ $rc -eq 2 ] || fail "missing log: exit $rc, want 2 ($(cat "$work/missing.err"))"
grep -q "missing.csv" "$work/missing.err" || fail "missing log: message does not name the file"
echo "test_sim_stream: OK"
