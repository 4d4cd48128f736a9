#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# tensorcal-cli with site terms end to end: --site-gradient and --temperature on simulated
# logs (exit 0, the file's keys, C_T after at the noise floor), exit 2 without attitudes or
# with conflicting options (--non-uniform, --objective ct, --model full),
# exit 3 for a 0.5 degC span, apply and invariants --cal at each row's temperature.
set -u
BIN="$1"
CLI="$BIN/tensorcal-cli"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
# RMS of C_T after, from the calibration file (no jq: the key's object is on one line each).
rms_after() { python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['residuals']['ct_after_nT_m']['rms'])" "$1"; }

"$CLI" simulate --gradient 100 --attitude --noise 0.1 -o "$TMP/site.csv" --truth "$TMP/truth.json" \
    2>/dev/null || fail "simulate site"
grep -q ',qw,qx,qy,qz' "$TMP/site.csv" || fail "no attitude columns in the simulated log"
grep -q '"site_gradient_nT_m"' "$TMP/truth.json" || fail "truth without the site gradient"
"$CLI" calibrate "$TMP/site.csv" -o "$TMP/plain.json" -q >/dev/null || fail "plain calibrate"
"$CLI" calibrate "$TMP/site.csv" -o "$TMP/site.json" -q --site-gradient >"$TMP/out.txt"
rc=$?; [ $rc -eq 0 ] || fail "site gradient: exit $rc"
grep -q '"site_gradient_nT_m"' "$TMP/site.json" || fail "no site_gradient_nT_m"
grep -q '"site_gradient_sd_nT_m"' "$TMP/site.json" || fail "no site_gradient_sd_nT_m"
grep -q '"ct_after_is": "C_T of the measured tensor minus the modelled site gradient"' \
    "$TMP/site.json" || fail "the file does not say what ct_after is"
grep -q 'site gradient G_lab' "$TMP/out.txt" || fail "summary without the site gradient"
# 0.1 nT noise on a 0.2 m baseline: C_T ~2.2 nT/m; today's fit leaves ~80 nT/m.
python3 -c "import sys; a, b = float(sys.argv[1]), float(sys.argv[2]); sys.exit(0 if a < 3 and b > 30 else 1)" \
    "$(rms_after "$TMP/site.json")" "$(rms_after "$TMP/plain.json")" ||
    fail "C_T after: site $(rms_after "$TMP/site.json"), plain $(rms_after "$TMP/plain.json")"

# The site terms run with the robust loss and held-out validation (the defaults), and say why.
grep -q 'robust: huber loss' "$TMP/out.txt" || fail "site fit without the robust loss"
grep -q 'validation: k-fold by attitude cell .*with the site terms' "$TMP/out.txt" ||
    fail "site fit without validation: $(grep validation "$TMP/out.txt")"
grep -q 'at the noise floor' "$TMP/out.txt" || fail "site fit: held-out C_T not at the noise floor"
grep -q 'why: site terms: closed-form linear least squares' "$TMP/out.txt" ||
    fail "site fit: no reason: $(grep why "$TMP/out.txt")"
"$CLI" calibrate "$TMP/site.csv" -o "$TMP/none.json" -q --site-gradient --loss none --folds 0 \
    >"$TMP/none.txt" || fail "site gradient, --loss none --folds 0"
grep -q 'robust:' "$TMP/none.txt" && fail "--loss none still robust"
grep -q 'validation:' "$TMP/none.txt" && fail "--folds 0 still validated"
# An invariant objective would not see the site terms: refused, exit 2, nothing written.
"$CLI" calibrate "$TMP/site.csv" -o "$TMP/ct.json" -q --site-gradient --objective ct \
    2>"$TMP/err.txt" >/dev/null
rc=$?; [ $rc -eq 2 ] || fail "--objective ct with --site-gradient: exit $rc, expected 2"
grep -q 'objective ct would not see them' "$TMP/err.txt" || fail "ct: $(cat "$TMP/err.txt")"
[ ! -f "$TMP/ct.json" ] || fail "ct: file written"

# --non-uniform (the invariant constant c) with the site terms: refused, exit 2, the message
# names both options, nothing written; so is a model other than the paper's.
nu_refused() {  # flags (one word each), then the names the message must give
    local flags="$1" named="$2"
    # shellcheck disable=SC2086
    "$CLI" calibrate "$TMP/site.csv" -o "$TMP/nu.json" -q --non-uniform $flags \
        2>"$TMP/err.txt" >/dev/null
    rc=$?; [ $rc -eq 2 ] || fail "--non-uniform $flags: exit $rc, expected 2"
    grep -q -- "--non-uniform conflicts with $named: " "$TMP/err.txt" ||
        fail "--non-uniform $flags: $(cat "$TMP/err.txt")"
    [ ! -f "$TMP/nu.json" ] || fail "--non-uniform $flags: file written"
}
nu_refused "--site-gradient" "--site-gradient"
nu_refused "--temperature offset" "--temperature"
nu_refused "--site-gradient --temperature offset" "--site-gradient and --temperature"
"$CLI" calibrate "$TMP/site.csv" -o "$TMP/full.json" -q --model full --site-gradient \
    2>"$TMP/err.txt" >/dev/null
rc=$?; [ $rc -eq 2 ] || fail "--model full --site-gradient: exit $rc, expected 2"
grep -q -- '--model full conflicts with --site-gradient' "$TMP/err.txt" ||
    fail "--model full: $(cat "$TMP/err.txt")"

"$CLI" simulate --noise 0.1 -o "$TMP/noatt.csv" 2>/dev/null || fail "simulate without attitudes"
"$CLI" calibrate "$TMP/noatt.csv" -o "$TMP/noatt.json" -q --site-gradient 2>"$TMP/err.txt" >/dev/null
rc=$?; [ $rc -eq 2 ] || fail "no attitudes: exit $rc, expected 2"
grep -q 'noatt.csv: the site gradient needs the array.s attitude' "$TMP/err.txt" ||
    fail "no attitudes: $(cat "$TMP/err.txt")"
[ ! -f "$TMP/noatt.json" ] || fail "no attitudes: file written"

"$CLI" simulate --temp-ramp 15,35 --temp-drift 1,3 --noise 0.1 -o "$TMP/warm.csv" 2>/dev/null ||
    fail "simulate warm-up"
"$CLI" calibrate "$TMP/warm.csv" -o "$TMP/warm.json" -q --temperature offset >/dev/null
rc=$?; [ $rc -eq 0 ] || fail "temperature: exit $rc"
grep -q '"temp_ref_C": 25' "$TMP/warm.json" || fail "temp_ref_C is not the ramp's mean"
grep -q '"Q_temp_nT_per_C"' "$TMP/warm.json" || fail "no Q_temp_nT_per_C"
# invariants --cal and apply use the temperature terms: C_T at the noise floor.
"$CLI" invariants "$TMP/warm.csv" --cal "$TMP/warm.json" >"$TMP/inv.txt" || fail "invariants"
grep -q '^C_T' "$TMP/inv.txt" && awk '/^C_T/ { exit !($3 < 3) }' "$TMP/inv.txt" || fail "invariants --cal: $(grep '^C_T' "$TMP/inv.txt")"
"$CLI" apply "$TMP/warm.json" "$TMP/warm.csv" -o "$TMP/corr.csv" 2>/dev/null || fail "apply"
"$CLI" invariants "$TMP/corr.csv" >"$TMP/inv2.txt" || fail "invariants of the corrected log"
grep -q '^C_T' "$TMP/inv2.txt" && awk '/^C_T/ { exit !($3 < 3) }' "$TMP/inv2.txt" || fail "apply: $(grep '^C_T' "$TMP/inv2.txt")"

"$CLI" simulate --temp-ramp 25,25.5 --temp-drift 1,3 --noise 0.1 -o "$TMP/flat.csv" 2>/dev/null
"$CLI" calibrate "$TMP/flat.csv" -o "$TMP/flat.json" -q --temperature offset 2>"$TMP/err.txt" >/dev/null
rc=$?; [ $rc -eq 3 ] || fail "0.5 degC span: exit $rc, expected 3"
grep -q '"temperature_identifiable": false' "$TMP/flat.json" || fail "span: not marked"
grep -q 'span 0.5 degC' "$TMP/err.txt" || fail "span: $(cat "$TMP/err.txt")"
echo "ok"
