#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# tensorcal-cli locate end to end on the simulated Table 2 log (tests/data/positioning).
set -u
BIN="$1"; TESTS="$2"
CLI="$BIN/tensorcal-cli"
DATA="$TESTS/data/positioning"
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# Distance of position_m from the truth (1.25, 1.285, -0.75) in a --json answer.
err() { python3 -c 'import json,sys,math; j=json.load(open(sys.argv[1])); p=j["position_m"]; print(math.dist(p,[1.25,1.285,-0.75]))' "$1"; }
lt() { python3 -c 'import sys; sys.exit(0 if float(sys.argv[1]) < float(sys.argv[2]) else 1)' "$1" "$2"; }

"$CLI" locate "$DATA/table2.csv" --cal "$DATA/table2_truth.json" --json > "$TMP/fit.json" \
    || fail "locate --cal exited $?"
python3 - "$TMP/fit.json" <<'PY' || fail "json keys"
import json, sys
j = json.load(open(sys.argv[1]))
for k in ("position_m", "moment_Am2", "position_sd_m", "method", "warnings"):
    assert k in j, k
assert j["method"] == "fit" and j["background_subtracted"] is True
assert abs(j["moment_Am2"][2] - 2.0) < 0.1, j["moment_Am2"]
assert 0.0 < max(j["position_sd_m"]) < 0.05, j["position_sd_m"]
PY
e=$(err "$TMP/fit.json"); lt "$e" 0.05 || fail "fit error $e m"
echo "fit with calibration: error $e m"

"$CLI" locate "$DATA/table2.csv" --cal "$DATA/table2_truth.json" --method euler --json \
    > "$TMP/euler.json" || fail "euler exited $?"
e=$(err "$TMP/euler.json"); lt "$e" 0.1 || fail "euler error $e m"
echo "closed form: error $e m"

# No background log: drop the background rows. Uncorrected sensor errors then read as gradient.
grep -v ',background$' "$DATA/table2.csv" > "$TMP/target_only.csv"
"$CLI" locate "$TMP/target_only.csv" --json > "$TMP/raw.json" || fail "raw exited $?"
e=$(err "$TMP/raw.json"); lt 0.5 "$e" || fail "uncorrected no-background error only $e m"
grep -q "uncorrected sensor errors" "$TMP/raw.json" || fail "no warning about the missing calibration"
echo "no background, uncorrected: error $e m"

"$CLI" locate "$TMP/target_only.csv" --method euler > /dev/null 2> "$TMP/err.txt"
[ $? -eq 3 ] || fail "euler without background should exit 3"
grep -q "background" "$TMP/err.txt" || fail "euler message should ask for the background"

"$CLI" locate "$DATA/table2.csv" --cal "$DATA/table2_truth.json" --method star > "$TMP/star.txt" \
    || fail "star exited $?"
grep -q "range bracket" "$TMP/star.txt" || fail "star prints no range"

"$CLI" locate "$TMP/missing.csv" > /dev/null 2> "$TMP/err.txt"
[ $? -eq 2 ] || fail "missing file should exit 2"
grep -q "missing.csv" "$TMP/err.txt" || fail "message should name the file"
"$CLI" locate "$DATA/table2.csv" --method bogus > /dev/null 2>&1
[ $? -eq 1 ] || fail "bad method should exit 1"
"$CLI" locate "$DATA/table2.csv" --cal "$DATA/table2.csv" > /dev/null 2> "$TMP/err.txt"
[ $? -eq 2 ] || fail "a log given as calibration should exit 2"
echo "ok"
