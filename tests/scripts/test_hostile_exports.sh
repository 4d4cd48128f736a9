#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Outputs that carry the whole correction and inputs that mean one thing:
# - a temperature calibration's terms survive every export (C header, CSV, JSON), and a C
#   program applying the header at each row's temperature reproduces `apply`;
# - an export of a file whose outcome is not "calibrated" exits 3 and names the outcome;
# - import refuses field columns in mixed units, and a --unit that contradicts a suffix;
# - an output path that is a link to a file descriptor (/proc/self/fd/1, /dev/stdout) is
#   refused, and a link to a regular file is written through, the link kept.
# Args: BIN_DIR TESTS_DIR
set -u
bin=$1/tensorcal-cli
tests=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
expect() {
  local want=$1; shift
  "$@" >"$work/out" 2>&1
  local got=$?
  [ "$got" -eq "$want" ] || { fail "exit $got (want $want): $*"; sed 's/^/  | /' "$work/out" | head -5; }
}
contains() { grep -qF -- "$1" "${2:-$work/out}" || fail "${2:-output of the last command} lacks '$1'"; }
lacks() { ! grep -qF -- "$1" "${2:-$work/out}" || fail "${2:-output of the last command} has '$1'"; }
py=/usr/bin/python3
[ -x $py ] || py=python3
cc=${CC:-cc}
command -v "$cc" >/dev/null || { echo "FAIL: no C compiler ($cc)"; exit 1; }

# --- Temperature terms in every export ----------------------------------------------------
expect 0 "$bin" simulate --temp-ramp 15,35 --temp-drift 1,3 --noise 0.1 -o "$work/warm.csv"
expect 0 "$bin" calibrate "$work/warm.csv" -o "$work/warm.json" -q --temperature offset+scale
expect 0 "$bin" apply "$work/warm.json" "$work/warm.csv" -o "$work/warm-c.csv"
expect 0 "$bin" export "$work/warm.json" --format c-header -o "$work/tensorcal_cal.h"
h=$work/tensorcal_cal.h
contains "#define TENSORCAL_HAS_TEMPERATURE 1" "$h"
contains "Temperature terms: offset+scale about 25 degC" "$h"
contains "static const double tensorcal_Q_temp[4][3]" "$h"
contains "static const double tensorcal_P_temp[4][3][3]" "$h"
contains "static const int tensorcal_calibrated = 1;" "$h"
if ! "$cc" -std=c99 -Wall -Wextra -Werror -pedantic -I"$work" -o "$work/apply_header" \
    "$tests/scripts/export/apply_header.c" -lm >"$work/cc.out" 2>&1; then
  fail "the temperature header does not compile"; sed 's/^/  | /' "$work/cc.out" | head -20
else
  # Every row of the warm-up has a temperature: all 4 sensors x 3 axes of every row compared.
  rows=$(grep -vc '^#' "$work/warm.csv"); rows=$((rows - 1))
  expect 0 "$work/apply_header" "$work/warm.csv" "$work/warm-c.csv"
  contains "sensors 4 identifiable 1 temperature 1 compared $((rows * 12)) "
  # Without the temperature terms the header would be tens of nT off at the ramp's ends:
  # check that the C program would see it (the terms are not zero).
  sed 's/tensorcal_Q_temp\[s\]\[a\] \* dT/0.0/' "$tests/scripts/export/apply_header.c" >"$work/no_temp.c"
  "$cc" -std=c99 -I"$work" -I"$tests/scripts/export" -o "$work/no_temp" "$work/no_temp.c" -lm 2>/dev/null &&
    { "$work/no_temp" "$work/warm.csv" "$work/warm-c.csv" >/dev/null 2>&1 &&
      fail "dropping Q_temp from the C formula still matched apply: the terms are not exercised"; }
fi
expect 0 "$bin" export "$work/warm.json" --format json -o "$work/warm-e.json"
expect 0 "$bin" export "$work/warm.json" --format csv -o "$work/warm-e.csv"
$py - "$work/warm.json" "$work/warm-e.json" "$work/warm-e.csv" >"$work/out" 2>&1 <<'PY' || { fail "temperature terms in JSON/CSV"; sed 's/^/  | /' "$work/out"; }
import csv, json, sys
cal = json.load(open(sys.argv[1]))
exp = json.load(open(sys.argv[2]))
rows = list(csv.DictReader(open(sys.argv[3])))
assert cal["temperature_model"] == "offset+scale"
assert exp["temperature_terms"]["kind"] == "offset+scale", exp["temperature_terms"]
assert exp["temperature_terms"]["ref_C"] == cal["temp_ref_C"]
assert len(rows) == len(exp["sensors"]) == len(cal["sensors"]) == 4
zero3, zero33 = [0.0] * 3, [[0.0] * 3 for _ in range(3)]
estimated = 0
for s, e, row in zip(cal["sensors"], exp["sensors"], rows):
    # A sensor without temperature terms (a reference) has null in the file, zeros in exports.
    s["Q_temp_nT_per_C"] = s["Q_temp_nT_per_C"] or zero3
    s["P_temp_per_C"] = s["P_temp_per_C"] or zero33
    estimated += s["Q_temp_nT_per_C"] != zero3
    assert e["Q_temp_nT_per_C"] == s["Q_temp_nT_per_C"], (e, s)
    assert e["P_temp_per_C"] == s["P_temp_per_C"]
    assert row["temperature_terms"] == "offset+scale" and float(row["temp_ref_C"]) == cal["temp_ref_C"]
    for r in range(3):
        assert float(row["Q_temp_" + "xyz"[r] + "_nT_per_C"]) == s["Q_temp_nT_per_C"][r]
        for k in range(3):
            assert float(row["P_temp_" + "xyz"[r] + "xyz"[k] + "_per_C"]) == s["P_temp_per_C"][r][k]
    assert row["outcome"] == "calibrated"
assert estimated >= 2, estimated  # the estimated sensors carry non-zero terms
print("ok")
PY

# --- An export of a calibration that is not "calibrated" exits 3 and says so --------------
expect 0 "$bin" simulate --scenario random --seed 3 --samples 2000 --noise 0.1 -o "$work/r.csv"
expect 3 "$bin" calibrate "$work/r.csv" -o "$work/nc.json" -q --pipeline lm --objective ct \
  --lm-iterations 1 --loss none
contains '"outcome": "not_converged"' "$work/nc.json"
for fmt in c-header json csv; do
  expect 3 "$bin" export "$work/nc.json" --format $fmt -o "$work/nc-out.$fmt"
  contains "outcome is not_converged"
  contains "not_converged" "$work/nc-out.$fmt"
  lacks "Outcome: calibrated" "$work/nc-out.$fmt"
done
contains "static const int tensorcal_calibrated = 0;" "$work/nc-out.c-header"
contains "Outcome: NOT converged" "$work/nc-out.c-header"

# --- import: one unit for every field column ----------------------------------------------
printf 't,mag_x_uT,mag_y_nT,mag_z_G\n0,20,20000,0.2\n0.1,20,20000,0.2\n' >"$work/mixed.csv"
expect 2 "$bin" import "$work/mixed.csv" -o "$work/mixed-log.csv"
contains "different units ('mag_x_uT' in uT, 'mag_y_nT' in nT)"
printf 't,Bx [nT],By [uT],Bz [nT]\n0,20000,20,200\n' >"$work/mixed2.csv"
expect 2 "$bin" import "$work/mixed2.csv" -o "$work/mixed-log.csv"
contains "'Bx [nT]' in nT, 'By [uT]' in uT"
[ -e "$work/mixed-log.csv" ] && fail "a refused import wrote a log"
printf 't,mag_x_uT,mag_y_uT,mag_z_uT\n0,20,20,0.2\n' >"$work/uT.csv"
expect 2 "$bin" import "$work/uT.csv" --unit nT -o "$work/x.csv"
contains "--unit nT contradicts the column 'mag_x_uT'"
expect 0 "$bin" import "$work/uT.csv" --unit uT -o "$work/x.csv"   # agreeing is fine
contains ",20000,20000,200" "$work/x.csv"
printf 't,mx,my,mz\n0,1,2,3\n' >"$work/dup.csv"
expect 2 "$bin" import "$work/dup.csv" --unit nT --field mx,mx,mx -o "$work/x2.csv"
contains "--field names the column 'mx' more than once"

# --- Output paths that are links ----------------------------------------------------------
expect 0 "$bin" simulate --scenario paper -o "$work/p.csv" --truth "$work/truth.json"
ln -s /proc/self/fd/1 "$work/so"
"$bin" export "$work/truth.json" --format json -o "$work/so" >"$work/f.txt" 2>"$work/out"
rc=$?
[ "$rc" -eq 2 ] || fail "export -o a link to /proc/self/fd/1: exit $rc (want 2)"
contains "is a link to a file descriptor"
[ -L "$work/so" ] || fail "the link to /proc/self/fd/1 was replaced"
"$bin" export "$work/truth.json" --format json -o /dev/stdout >"$work/f.txt" 2>"$work/out"
rc=$?
[ "$rc" -eq 2 ] || fail "export -o /dev/stdout: exit $rc (want 2)"
[ -L /dev/stdout ] || [ ! -e /dev/stdout ] || fail "/dev/stdout is no longer a link"
# A link to a regular file is written through: the link stays, its target gets the output.
mkdir "$work/cals"
echo old >"$work/cals/v1.json"
ln -s cals/v1.json "$work/current.json"
expect 0 "$bin" export "$work/truth.json" --format json -o "$work/current.json"
[ -L "$work/current.json" ] || fail "the link to a regular file was replaced"
contains '"tensorcal-correction"' "$work/cals/v1.json"
ln -s "$work/nowhere/x.json" "$work/dangling"
expect 2 "$bin" export "$work/truth.json" --format json -o "$work/dangling"
contains "symbolic link to a file that cannot be reached"

[ $fails -eq 0 ] || { echo "$fails failure(s)"; exit 1; }
echo "ok: complete exports, one-unit imports, link outputs"
