#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# `calibrate --igrf LAT,LON,ALT_M,YYYY-MM-DD`: a scalar calibration of a real
# capture (tests/data/broad, recorded at TU Berlin) takes F from IGRF-14 at that place. What
# the user sees: exit 0, "field": {"source": "igrf", "F_nT": ..., "igrf": {...}}, and P scaled
# by F_igrf / F_ellipsoid against the same fit with no field (|P B + Q| = F is homogeneous in
# P, Q and F, and the fit without a field has det P = 1), so det(P)^(1/3) = F_igrf / F_ell.
# Bad text exits 2 naming --igrf; --igrf with --field is a usage error (exit 1).
set -u
BIN="$1"
TESTS="$2"
CLI="$BIN/tensorcal-cli"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$CLI" import "$TESTS/data/broad/02_undisturbed_slow_rotation_B_every20.csv" -o "$TMP/broad.csv" \
    >"$TMP/import.txt" 2>&1 || { cat "$TMP/import.txt"; fail "import broad"; }

# TU Berlin, Einsteinufer (52.5163 N, 13.3238 E, ~40 m above the ellipsoid), 2020-06-01.
place="52.5163,13.3238,40,2020-06-01"
"$CLI" calibrate "$TMP/broad.csv" --model scalar -o "$TMP/own.json" -q >"$TMP/own.txt" 2>&1 ||
    { cat "$TMP/own.txt"; fail "calibrate without a field"; }
"$CLI" calibrate "$TMP/broad.csv" --model scalar --igrf "$place" -o "$TMP/igrf.json" -q \
    >"$TMP/igrf.txt" 2>&1
rc=$?
[ $rc -eq 0 ] || { cat "$TMP/igrf.txt"; fail "calibrate --igrf: exit $rc, expected 0"; }
grep -q 'source igrf: IGRF-14' "$TMP/igrf.txt" || { cat "$TMP/igrf.txt"; fail "summary: no IGRF"; }
grep -q 'IGRF-14 at 52.5163 deg, 13.3238 deg, 40 m (WGS84) on 2020-06-01: north' "$TMP/igrf.txt" ||
    { cat "$TMP/igrf.txt"; fail "summary: no place"; }
python3 - "$TMP/own.json" "$TMP/igrf.json" <<'EOF' || fail "calibration files"
import json, sys
own, igrf = (json.load(open(p)) for p in sys.argv[1:3])
assert own["field"]["source"] == "ellipsoid", own["field"]
f = igrf["field"]
assert f["source"] == "igrf", f
assert f["igrf"] == {"model": "IGRF-14", "lat_deg": 52.5163, "lon_deg": 13.3238, "alt_m": 40.0,
                     "date": "2020-06-01"}, f["igrf"]
assert igrf["outcome"] == "calibrated", igrf["outcome"]
# IGRF-14 in Berlin, 2020: about 49 900 nT (NOAA's calculator: 49.9 uT); a wrong frame or
# unit would be far off. The exact value is tested in tests/core/geomag/test_igrf.cpp.
assert 49000 < f["F_nT"] < 51000, f["F_nT"]
def det(P):
    return (P[0][0] * (P[1][1] * P[2][2] - P[1][2] * P[2][1])
            - P[0][1] * (P[1][0] * P[2][2] - P[1][2] * P[2][0])
            + P[0][2] * (P[1][0] * P[2][1] - P[1][1] * P[2][0]))
d_own = det(own["sensors"][0]["P"])
d_igrf = det(igrf["sensors"][0]["P"])
ratio = f["F_nT"] / own["field"]["F_nT"]
assert abs(d_own - 1) < 1e-6, d_own
# Within the noise: the P entries' sds are ~1e-4 here; the two fits differ by solver tolerance.
assert abs(d_igrf ** (1 / 3) / ratio - 1) < 1e-6, (d_igrf ** (1 / 3), ratio)
print(f"igrf: F = {f['F_nT']:.1f} nT, F_ell = {own['field']['F_nT']:.1f} nT, "
      f"det(P)^(1/3) = {d_igrf ** (1 / 3):.7f}, F_igrf/F_ell = {ratio:.7f}")
EOF

# Bad text: exit 2, the message names --igrf and what is wrong; nothing written.
check_bad() {
    "$CLI" calibrate "$TMP/broad.csv" --model scalar --igrf "$1" -o "$TMP/bad.json" -q \
        >"$TMP/bad.txt" 2>&1
    rc=$?
    [ $rc -eq 2 ] || { cat "$TMP/bad.txt"; fail "--igrf '$1': exit $rc, expected 2"; }
    grep -q -- "--igrf '$1'.*$2" "$TMP/bad.txt" || { cat "$TMP/bad.txt"; fail "--igrf '$1': message"; }
    [ -e "$TMP/bad.json" ] && fail "--igrf '$1' wrote a calibration file"
    return 0
}
check_bad "95,0,0,2026-01-01" "latitude '95' is not a number in -90..90"
check_bad "52.5,13.3,40,2026-13-01" "does not exist"
check_bad "52.5,13.3,40,26-01-01" "is not YYYY-MM-DD"
check_bad "52.5,13.3,40,2031-01-01" "outside IGRF-14 (1900-01-01 to 2030-01-01"
check_bad "52.5,13.3,2026-01-01" "4 comma-separated fields"
"$CLI" calibrate "$TMP/broad.csv" --model scalar --igrf "$place" --field 50000 -o "$TMP/bad.json" \
    >"$TMP/bad.txt" 2>&1
rc=$?
[ $rc -eq 1 ] && grep -q -- '--igrf' "$TMP/bad.txt" || { cat "$TMP/bad.txt"; fail "--igrf with --field: exit $rc"; }
# The paper model fits no F: --field or --igrf given to it is a usage error, not ignored.
for opt in "--igrf $place" "--field 50000"; do
    # shellcheck disable=SC2086
    "$CLI" calibrate "$TMP/broad.csv" $opt -o "$TMP/bad.json" >"$TMP/bad.txt" 2>&1
    rc=$?
    [ $rc -eq 1 ] && grep -q -- 'paper model fits no total field' "$TMP/bad.txt" ||
        { cat "$TMP/bad.txt"; fail "$opt with the paper model: exit $rc"; }
done
echo "ok: --igrf"
