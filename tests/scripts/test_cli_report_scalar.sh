#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# A real one-sensor capture (tests/data/broad) through import, calibrate --model scalar and
# report, as a lab manager makes it: the calibration file records the F used and its source,
# the CLI prints it, and the PDF is a three-axis magnetometer's report (no tensor sections)
# with | |B| - F | and the same F.
set -u
BIN="$1"
TESTS="$2"
CLI="$BIN/tensorcal-cli"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
"$CLI" import "$TESTS/data/broad/02_undisturbed_slow_rotation_B_every20.csv" -o "$TMP/b.csv" \
    >"$TMP/import.txt" 2>&1 || { cat "$TMP/import.txt"; fail "import"; }
"$CLI" calibrate "$TMP/b.csv" --model scalar -o "$TMP/b.json" >"$TMP/cal.txt" 2>&1 ||
    { rc=$?; cat "$TMP/cal.txt"; fail "calibrate: exit $rc"; }
grep -q '"source": "ellipsoid"' "$TMP/b.json" || fail "calibration file: no field source"
F=$(awk '/"field": \{/ { f = 1 } f && /"F_nT"/ { gsub(/[,"]/, ""); print $2; exit }' "$TMP/b.json")
[ -n "$F" ] || fail "calibration file: no field.F_nT"
grep -q "field F = .* nT (source ellipsoid" "$TMP/cal.txt" || { cat "$TMP/cal.txt"; fail "CLI: F not printed"; }
F1=$(awk -v f="$F" 'BEGIN { printf "%.1f", f }')

if [ ! -x "$BIN/tensorcal-report" ]; then
    # The sanitizer preset builds core and the CLI only: no Qt, so no report program.
    [ "${TENSORCAL_SANITIZED:-0}" = 1 ] || fail "tensorcal-report is not built"
    echo "broad: F = $F1 nT (ellipsoid); tensorcal-report not in this build (sanitizer preset): report checks skipped"
    exit 0
fi
# The report's words are the test: without pdftotext nothing would be checked.
command -v pdftotext >/dev/null || fail "pdftotext is not installed (poppler-utils): the report cannot be checked"

"$CLI" report "$TMP/b.csv" "$TMP/b.json" -o "$TMP/b.pdf" >"$TMP/report.txt" 2>&1 ||
    { rc=$?; cat "$TMP/report.txt"; fail "report: exit $rc"; }
pdftotext -layout "$TMP/b.pdf" "$TMP/b.txt" || fail "pdftotext"
grep -q 'Three-axis magnetometer, one sensor' "$TMP/b.txt" || fail "report: title"
for absent in 'C_T' '1 sensors' 'baseline 0 m' 'Invariant I1' '0.000000 ± 0'; do
    grep -qF -- "$absent" "$TMP/b.txt" && fail "report: says '$absent'"
done
grep -qF "Total field F = $F1 nT, source: the fitted ellipsoid" "$TMP/b.txt" ||
    fail "report: F $F1 nT and its source missing"
grep -qF 'Distribution of | |B| - F |' "$TMP/b.txt" || fail "report: no | |B| - F | distribution"
# The table's cells wrap: three structural zeros of P, three misalignment cells.
[ "$(grep -o '0 (fixed: upper-triangular' "$TMP/b.txt" | wc -l)" -eq 3 ] ||
    fail "report: structural zeros of P not said as fixed"
grep -qF 'not observable from not observable from not observable from' "$TMP/b.txt" ||
    fail "report: misalignment given numbers"
echo "broad: F = $F1 nT (ellipsoid), report without tensor sections"
