#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# tensorcal-sim opened late: the port is opened 3 s after the simulator printed its path; the
# first sample line must arrive within 1 s of the open (before the fix it came 3.1 s later,
# as long as the simulator had waited). Args: BIN_DIR TESTS_DIR.
set -euo pipefail
bin="${1:?bin dir}"
work="$(mktemp -d)"
pid=""
cleanup() { [ -n "$pid" ] && kill "$pid" 2>/dev/null; rm -rf "$work"; }
trap cleanup EXIT
fail() { echo "test_sim_late_open: FAIL: $*" >&2; exit 1; }

"$bin/tensorcal-sim" --scenario turntable --rate 20 --speed 1 --count 200 \
    >"$work/out" 2>"$work/err" &
pid=$!
for _ in $(seq 200); do [ -s "$work/out" ] && break; sleep 0.05; done
pty="$(head -1 "$work/out")"
[ -c "$pty" ] || fail "first stdout line is not a pty: '$pty' ($(cat "$work/err"))"
sleep 3
# Open, then time the first complete $TCS line (read -t gives up after 5 s).
line="$(bash -c "exec 3<>'$pty'; stty -F '$pty' raw -echo
    t0=\$(date +%s%N)
    while IFS= read -r -t 5 l <&3; do
        case \"\$l\" in '\$TCS'*) echo \"\$(( (\$(date +%s%N) - t0) / 1000000 )) \$l\"; exit 0;; esac
    done
    echo 'none'")"
read -r ms rest <<<"$line"
[ "$ms" != "none" ] || fail "no sample line within 5 s of the open ($(cat "$work/err"))"
echo "first sample $ms ms after a late open (3 s): $rest"
[ "$ms" -lt 1000 ] || fail "first sample $ms ms after the open (want < 1000 ms)"
