#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# What a user sees on real captures and two corrupted logs:
# - hand-rotated magnetometers (tests/data/broad, tests/data/ck-explorer): the scalar model
#   calibrates (exit 0, "outcome": "calibrated") and the |B| spread falls (BROAD's vendor-scaled
#   IMU in a disturbed lab: 1033 -> 839 nT RMS; the raw ck-explorer board: 40x);
# - the paper's I1 DA-LM stalls: exit 3, "not_converged" or "made_worse";
# - one 10 000 nT spike in row 10, or a 47 000 nT error: the default pipeline still calibrates,
#   counts one outlier and names its log line.
set -u
BIN="$1"
TESTS="$2"
CLI="$BIN/tensorcal-cli"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
. "$TESTS/scripts/lib/checks.sh"  # le, near, nonempty: fail on an empty extraction

# "|B|-F before  max X  rms Y" -> Y
rms_of() { awk -v key="$2" '$0 ~ key { for (i = 1; i <= NF; ++i) if ($i == "rms") print $(i + 1) }' "$1"; }

# The captures as their producers wrote them, through `tensorcal-cli import` as a user would:
# broad's t_s, mag_x/y/z_uT (unit from the names); ck-explorer's ax..mz, whose unit (gauss)
# and rate are not in the file, so import must refuse until both are given.
"$CLI" import "$TESTS/data/broad/02_undisturbed_slow_rotation_B_every20.csv" -o "$TMP/broad.csv" \
    >"$TMP/import.txt" 2>&1 || { cat "$TMP/import.txt"; fail "import broad"; }
grep -q 'b1x <- mag_x_uT' "$TMP/import.txt" || fail "import broad: mapping not shown"
ck="$TESTS/data/ck-explorer/acc_mag_log_first4000.csv"
"$CLI" import "$ck" -o "$TMP/ck.csv" >"$TMP/import.txt" 2>&1
rc=$?
[ $rc -eq 2 ] && grep -q -- '--unit' "$TMP/import.txt" || fail "import ck without a unit: exit $rc"
[ -e "$TMP/ck.csv" ] && fail "import ck without a unit wrote a file"
"$CLI" import "$ck" --unit G --rate-Hz 100 -o "$TMP/ck.csv" >"$TMP/import.txt" 2>&1 ||
    { cat "$TMP/import.txt"; fail "import ck"; }

for name in broad ck; do
    "$CLI" calibrate "$TMP/$name.csv" --model scalar -o "$TMP/$name.json" -q >"$TMP/$name.txt" 2>&1
    rc=$?
    [ $rc -eq 0 ] || { cat "$TMP/$name.txt"; fail "$name: exit $rc, expected 0"; }
    grep -q '"outcome": "calibrated"' "$TMP/$name.json" || fail "$name: outcome not calibrated"
    grep -q 'NOT identifiable' "$TMP/$name.txt" && fail "$name: says 'NOT identifiable'"
    before=$(rms_of "$TMP/$name.txt" '\\|B\\|-F before')
    after=$(rms_of "$TMP/$name.txt" '\\|B\\|-F after')
    le "$after" "$before" "$name: |B| spread before -> after nT"
    ge "$after" 1e-9 "$name: |B| spread after (nT)"
    grep -q '"validation": {' "$TMP/$name.json" || fail "$name: no validation"
    echo "$name: |B|-F rms $before -> $after nT"
done

"$CLI" simulate --scenario paper -o "$TMP/paper.csv" >/dev/null || fail "simulate paper"
"$CLI" calibrate "$TMP/paper.csv" -o "$TMP/i1.json" --objective i1 --pipeline da-lm -q \
    >/dev/null 2>&1
rc=$?; [ $rc -eq 3 ] || fail "i1 da-lm: exit $rc, expected 3"
grep -Eq '"outcome": "(not_converged|made_worse)"' "$TMP/i1.json" || fail "i1 da-lm: outcome"
"$CLI" calibrate "$TMP/paper.csv" -o "$TMP/default.json" -q >/dev/null 2>&1
rc=$?; [ $rc -eq 0 ] || fail "default: exit $rc"
grep -q '"outcome": "calibrated"' "$TMP/default.json" || fail "default: outcome"

# A corrupted log: one corrupted b3x cell in data row 10 (+10 000 nT), then a 47 000 nT error, in a
# log with 0.1 nT noise.
"$CLI" simulate --scenario paper --noise 0.1 -o "$TMP/noisy.csv" >/dev/null || fail "simulate"
"$CLI" calibrate "$TMP/noisy.csv" -o "$TMP/clean.json" -q >/dev/null 2>&1 || fail "clean"
line=$(awk '/^#/ { next } ++n == 11 { print NR; exit }' "$TMP/noisy.csv")  # header + 10 rows
for delta in 10000 47000; do
    awk -F, -v OFS=, -v L="$line" -v d="$delta" '
        NR == 1 || /^#/ { print; next }
        !h { for (i = 1; i <= NF; ++i) if ($i == "b3x") c = i; h = 1; print; next }
        NR == L { $c = $c + d } { print }' "$TMP/noisy.csv" >"$TMP/spike.csv"
    "$CLI" calibrate "$TMP/spike.csv" -o "$TMP/spike.json" -q >"$TMP/spike.txt" 2>&1
    rc=$?; [ $rc -eq 0 ] || { cat "$TMP/spike.txt"; fail "spike $delta: exit $rc"; }
    grep -q '"outcome": "calibrated"' "$TMP/spike.json" || fail "spike $delta: outcome"
    grep -q '"outliers": 1$' "$TMP/spike.json" || fail "spike $delta: outlier count"
    grep -q "log lines: $line\b" "$TMP/spike.txt" || fail "spike $delta: line $line not named"
    grep -q 'NOT identifiable' "$TMP/spike.txt" && fail "spike $delta: says 'NOT identifiable'"
    # Q3 against the clean fit: the spike no longer moves it (it moved 14.8 nT).
    q_clean=$(grep -A40 '"id": 3' "$TMP/clean.json" | grep -A1 '"Q": \[' | tail -1 | tr -d ' ,')
    q_spike=$(grep -A40 '"id": 3' "$TMP/spike.json" | grep -A1 '"Q": \[' | tail -1 | tr -d ' ,')
    near "$q_clean" "$q_spike" 0.05 "spike $delta: Q3[0] clean -> spike nT"
done
echo "ok"
