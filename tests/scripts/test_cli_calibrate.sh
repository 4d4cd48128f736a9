#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# tensorcal-cli calibrate end to end: exit codes 0 / 2 / 3 and the calibration file's verdict.
set -u
BIN="$1"
CLI="$BIN/tensorcal-cli"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$CLI" simulate --scenario paper -o "$TMP/paper.csv" >/dev/null || fail "simulate paper"
"$CLI" calibrate "$TMP/paper.csv" -o "$TMP/paper.json" >"$TMP/out.txt"
rc=$?; [ $rc -eq 0 ] || fail "paper: exit $rc"
grep -q '"identifiable": true' "$TMP/paper.json" || fail "paper: not marked identifiable"
grep -q '"P_sd"' "$TMP/paper.json" || fail "paper: no P_sd"
grep -q 'C_T after' "$TMP/out.txt" || fail "paper: no summary table"

"$CLI" calibrate "$TMP/paper.csv" -o "$TMP/dalm.json" --pipeline da-lm --objective ct \
    --da-iterations 50 --da-population 20 -q >/dev/null
rc=$?; [ $rc -eq 0 ] || fail "da-lm: exit $rc"

"$CLI" simulate --scenario zonly --noise 0.1 -o "$TMP/z.csv" >/dev/null || fail "simulate zonly"
"$CLI" calibrate "$TMP/z.csv" -o "$TMP/z.json" >/dev/null 2>"$TMP/err.txt"
rc=$?; [ $rc -eq 3 ] || fail "zonly: exit $rc, expected 3"
[ -f "$TMP/z.json" ] || fail "zonly: file not written"
grep -q '"identifiable": false' "$TMP/z.json" || fail "zonly: not marked unidentifiable"
grep -q 'z column of P3' "$TMP/err.txt" || fail "zonly: verdict does not name the z column"

printf '# tensorcal-log=v1\nnot,a,header\n1,2\n' >"$TMP/bad.csv"
"$CLI" calibrate "$TMP/bad.csv" -o "$TMP/bad.json" 2>"$TMP/err.txt" >/dev/null
rc=$?; [ $rc -eq 2 ] || fail "bad log: exit $rc, expected 2"
grep -q 'bad.csv:' "$TMP/err.txt" || fail "bad log: message does not name the file"
[ ! -f "$TMP/bad.json" ] || fail "bad log: file written"

"$CLI" calibrate "$TMP/paper.csv" -o "$TMP/x.json" --pipeline nonsense 2>/dev/null
rc=$?; [ $rc -eq 1 ] || fail "bad option: exit $rc, expected 1"

# --balance: recorded in the file and the summary; what it cannot weigh is refused (exit 2).
"$CLI" calibrate "$TMP/paper.csv" -o "$TMP/bal.json" --balance cells >"$TMP/out.txt"
rc=$?; [ $rc -eq 0 ] || fail "balance cells: exit $rc"
grep -q '"balance": "cells"' "$TMP/bal.json" || fail "balance cells: not in the file"
grep -q 'balance: cells ([0-9]* attitude cells' "$TMP/out.txt" || fail "balance: no summary line"
grep -q '"balance": "none"' "$TMP/paper.json" || fail "balance none: not in the file"
"$CLI" calibrate "$TMP/paper.csv" -o "$TMP/dalm.json" --balance cells --pipeline da-lm \
    --objective ct --da-population 20 --da-iterations 50 >/dev/null 2>"$TMP/err.txt"
rc=$?; [ $rc -eq 0 ] || fail "balance cells with da-lm: exit $rc: $(cat "$TMP/err.txt")"
grep -q '"balance": "cells"' "$TMP/dalm.json" || fail "balance with da-lm: not in the file"
"$CLI" calibrate "$TMP/paper.csv" -o "$TMP/x.json" --balance cells --non-uniform \
    2>"$TMP/err.txt" >/dev/null
rc=$?; [ $rc -eq 2 ] || fail "balance cells with --non-uniform: exit $rc, expected 2"
grep -q "balance 'cells'" "$TMP/err.txt" || fail "balance with --non-uniform: no clear message"
[ ! -f "$TMP/x.json" ] || fail "balance with --non-uniform: file written"
"$CLI" calibrate "$TMP/paper.csv" -o "$TMP/x.json" --balance rows 2>/dev/null
rc=$?; [ $rc -eq 1 ] || fail "balance rows: exit $rc, expected 1"
echo "ok"
