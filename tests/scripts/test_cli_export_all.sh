#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# tensorcal-cli export-all: the four hand-over files named <instrument>-<UTC date>-<kind>.<ext>;
# the calibration a byte copy, the corrected log what `apply` writes, the plot an SVG with both
# series, the PDF (when tensorcal-report is built) a PDF.
set -u
BIN="$1"
CLI="$BIN/tensorcal-cli"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$CLI" simulate --scenario paper --noise 0.1 -o "$TMP/s.csv" >/dev/null 2>&1 || fail "simulate"
sed 's/^# instrument=.*/# instrument=GT 7\/a/' "$TMP/s.csv" >"$TMP/a.csv"
"$CLI" calibrate "$TMP/a.csv" -o "$TMP/a.json" -q >/dev/null || fail "calibrate"
day=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["created_utc"][:10])' "$TMP/a.json")
[ -n "$day" ] || fail "no created_utc"
"$CLI" apply "$TMP/a.json" "$TMP/a.csv" -o "$TMP/applied.csv" 2>/dev/null || fail "apply"

report=1
[ -x "$BIN/tensorcal-report" ] || report=0
flags=()
[ $report -eq 1 ] || flags=(--no-report)
"$CLI" export-all "$TMP/a.csv" "$TMP/a.json" -o "$TMP/out" "${flags[@]}" >"$TMP/out.txt" 2>&1 \
    || fail "export-all: exit $?: $(cat "$TMP/out.txt")"
p="$TMP/out/GT-7-a-$day"  # the instrument's space and slash become '-'
cmp -s "$TMP/a.json" "$p-calibration.json" || fail "calibration: not a copy"
# The corrected log: apply's, with its calibration path in the metadata the only difference.
diff <(grep -v '^# calibration=' "$TMP/applied.csv") <(grep -v '^# calibration=' "$p-corrected.csv") \
    >/dev/null || fail "corrected log differs from apply's"
[ "$(grep -c '<polyline' "$p-ct.svg")" -eq 2 ] || fail "plot: not two series"
grep -q 'GT 7/a' "$p-ct.svg" || fail "plot: no title"
if [ $report -eq 1 ]; then
    [ "$(head -c 5 "$p-report.pdf")" = "%PDF-" ] || fail "report: not a PDF"
else
    echo "test_cli_export_all: $BIN/tensorcal-report not built: the PDF is not checked"
    "$CLI" export-all "$TMP/a.csv" "$TMP/a.json" -o "$TMP/out2" >/dev/null 2>"$TMP/err.txt"
    [ $? -ne 0 ] || fail "export-all without tensorcal-report: exit 0"
    grep -q 'tensorcal-report' "$TMP/err.txt" || fail "no message naming tensorcal-report"
fi
[ "$(ls "$TMP/out" | wc -l)" -eq $((3 + report)) ] || fail "files: $(ls "$TMP/out")"

"$CLI" export-all "$TMP/a.csv" "$TMP/none.json" -o "$TMP/out3" >/dev/null 2>"$TMP/err.txt"
rc=$?; [ $rc -eq 2 ] || fail "missing calibration: exit $rc"
grep -q 'none.json' "$TMP/err.txt" || fail "missing calibration: message does not name it"
echo "test_cli_export_all: ok"
