#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The positioning examples of docs/cli.md as printed: a calibration from the paper scenario,
# then `simulate --scenario table2` (the array still, background then magnet) located with it,
# within 0.1 m of the magnet at (1.25, 1.285, -0.75) m; and a rotating log refused with exit 3
# and its reason. Args: BIN_DIR TESTS_DIR
set -u
B=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

"$B/tensorcal-cli" simulate --scenario paper -o paper.csv --truth truth.json 2>/dev/null || fail "simulate paper"
"$B/tensorcal-cli" calibrate paper.csv -o cal.json -q >/dev/null || fail "calibrate: exit $?"
"$B/tensorcal-cli" simulate --scenario table2 -o target.csv 2>/dev/null || fail "simulate table2"
"$B/tensorcal-cli" locate target.csv --cal cal.json --json >fit.json 2>err.txt
rc=$?
[ "$rc" -eq 0 ] || fail "locate as printed: exit $rc: $(head -3 err.txt)"
python3 - fit.json <<'PY' || fail "located position: $(cat fit.json | head -5)"
import json, math, sys
j = json.load(open(sys.argv[1]))
e = math.dist(j["position_m"], [1.25, 1.285, -0.75])
assert e < 0.1, e
assert j["background_subtracted"] is True
print("located within", round(e, 4), "m")
PY

# A log in which the array turns: refused (exit 3), the reason and the span named.
"$B/tensorcal-cli" simulate --scenario paper --target 1.25,1.285,-0.75,0,0,2 -o turning.csv 2>/dev/null ||
  fail "simulate a turning log"
"$B/tensorcal-cli" locate turning.csv --cal cal.json >out.txt 2>err.txt
rc=$?
[ "$rc" -eq 3 ] || fail "locate on a turning log: exit $rc, want 3"
grep -q "the array moves in the target data" err.txt || fail "no reason given: $(cat err.txt)"
grep -q "between samples [0-9]* and [0-9]*" err.txt || fail "no span named: $(cat err.txt)"

[ $fails -eq 0 ] || { echo "$fails failure(s)"; exit 1; }
echo "ok: positioning examples"
