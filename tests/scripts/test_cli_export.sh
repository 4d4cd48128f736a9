#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# `tensorcal-cli export` and `apply --format xyz`, end to end: the C header compiles with
# cc -std=c99 -Wall -Werror and a C program including it reproduces apply's corrected values
# to 1e-9 relative; the CSV and JSON hold the calibration's P and Q exactly; the XYZ file
# parses back to apply's corrected values and invariants' C_T. Args: BIN_DIR TESTS_DIR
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
. "$tests/scripts/lib/checks.sh"
py=/usr/bin/python3
[ -x $py ] || py=python3
cc=${CC:-cc}
command -v "$cc" >/dev/null || { echo "FAIL: no C compiler ($cc)"; exit 1; }

# A calibration with real outcome: the paper scenario with noise, default pipeline.
expect 0 "$bin" simulate --scenario paper --noise 0.1 -o "$work/p.csv"
expect 0 "$bin" calibrate "$work/p.csv" -o "$work/cal.json"
expect 0 "$bin" apply "$work/cal.json" "$work/p.csv" -o "$work/c.csv"

# --- C header ---------------------------------------------------------------------------
expect 0 "$bin" export "$work/cal.json" --format c-header -o "$work/tensorcal_cal.h"
contains "export: wrote $work/tensorcal_cal.h (c-header, 4 sensors)"
h=$work/tensorcal_cal.h
contains "SHA-256 $(sha256sum "$work/p.csv" | cut -d' ' -f1)" "$h"           # source log
contains "SHA-256 $(sha256sum "$work/cal.json" | cut -d' ' -f1)" "$h"         # the file itself
contains "$("$bin" --version | sed 's/tensorcal-cli /TensorCal /')" "$h"       # software version
contains "Outcome: calibrated; C_T RMS" "$h"
contains "Temperature terms:" "$h"
contains "Sensor 1: identity." "$h"   # the paper model's references
contains "static const double tensorcal_P[4][3][3]" "$h"
contains "static const float tensorcal_Q_f[4][3]" "$h"
if ! "$cc" -std=c99 -Wall -Wextra -Werror -pedantic -I"$work" -o "$work/apply_header" \
    "$tests/scripts/export/apply_header.c" -lm >"$work/cc.out" 2>&1; then
  fail "the header does not compile with $cc -std=c99 -Wall -Wextra -Werror -pedantic"
  sed 's/^/  | /' "$work/cc.out" | head -20
else
  expect 0 "$work/apply_header" "$work/p.csv" "$work/c.csv"
  contains "sensors 4 identifiable 1 temperature 0 compared 4320 "   # 360 samples x 4 sensors x 3
  sed 's/^/  /' "$work/out"
fi
# The header on its own, in a translation unit of its own.
printf '#include "tensorcal_cal.h"\nint main(void) { return tensorcal_sensor_count == 4 ? 0 : 1; }\n' >"$work/min.c"
"$cc" -std=c99 -Wall -Werror -I"$work" -o "$work/min" "$work/min.c" >"$work/cc.out" 2>&1 ||
  { fail "a minimal program including the header does not compile"; sed 's/^/  | /' "$work/cc.out" | head; }

# --- CSV and JSON hold P and Q exactly ---------------------------------------------------
expect 0 "$bin" export "$work/cal.json" --format csv -o "$work/s.csv"
expect 0 "$bin" export "$work/cal.json" --format json -o "$work/s.json"
$py - "$work/cal.json" "$work/s.csv" "$work/s.json" >"$work/out" 2>&1 <<'PY' || { fail "CSV/JSON export"; sed 's/^/  | /' "$work/out"; }
import csv, json, sys
cal = json.load(open(sys.argv[1]))
rows = list(csv.DictReader(open(sys.argv[2])))
exp = json.load(open(sys.argv[3]))
assert len(rows) == 4 == len(exp["sensors"]), (len(rows), len(exp["sensors"]))
assert exp["format"] == "tensorcal-correction" and exp["provenance"]["identifiable"] is True
for s, row, e in zip(cal["sensors"], rows, exp["sensors"]):
    assert int(row["sensor"]) == s["id"] == e["id"]
    for r in range(3):
        assert float(row["Q_" + "xyz"[r] + "_nT"]) == s["Q"][r] == e["Q_nT"][r]
        for k in range(3):
            assert float(row["P_" + "xyz"[r] + "xyz"[k]]) == s["P"][r][k] == e["P"][r][k]
            sd = s["P_sd"][r][k]
            cell = row["P_sd_" + "xyz"[r] + "xyz"[k]]
            assert (cell == "" and sd is None) or float(cell) == sd, (cell, sd)
    assert float(row["scale_x"]) == s["scale"][0]
print("ok")
PY

# --- Not a success: written, said so, exit 3 --------------------------------------------
sed 's/"identifiable": true/"identifiable": false/' "$work/cal.json" >"$work/bad.json"
expect 3 "$bin" export "$work/bad.json" --format c-header -o "$work/bad.h"
contains "is marked not identifiable"
contains "static const int tensorcal_identifiable = 0;" "$work/bad.h"
contains "Outcome: NOT identifiable" "$work/bad.h"

# --- Usage and bad input ----------------------------------------------------------------
expect 1 "$bin" export "$work/cal.json" --format pdf -o "$work/x"
contains "unknown --format 'pdf'"
cp "$work/cal.json" "$work/keep.json"
expect 1 "$bin" export "$work/keep.json" -o "$work/keep.json"
cmp -s "$work/cal.json" "$work/keep.json" || fail "export overwrote its own input"
expect 2 "$bin" export "$tests/data/bad/cal_version2.json" -o "$work/x.h"
contains "calibration file version 2 is not supported"
expect 2 "$bin" export "$work/missing.json" -o "$work/x.h"
[ -e "$work/x.h" ] && fail "export wrote output for a bad calibration file"

# --- Geosoft XYZ -------------------------------------------------------------------------
expect 0 "$bin" apply "$work/cal.json" "$work/p.csv" --format xyz -o "$work/c.xyz"
contains "apply: wrote 360 corrected samples (360 with a tensor)"
expect 0 "$bin" invariants "$work/p.csv" --cal "$work/cal.json" --json
cp "$work/out" "$work/inv.json"
$py - "$work/c.xyz" "$work/c.csv" "$work/inv.json" "$work/cal.json" >"$work/out" 2>&1 <<'PY' || { fail "XYZ read back"; sed 's/^/  | /' "$work/out"; }
import json, sys
lines = open(sys.argv[1]).read().splitlines()
comments = [l for l in lines if l.startswith("/")]
data = [l.split() for l in lines if l and not l.startswith("/")]
names = comments[-1][1:].split()   # the last comment line names the columns
want = ["t_s"] + [f"b{i}{a}_nT" for i in range(1, 5) for a in "xyz"] + \
       [f"T{r}{c}_nT_m" for r in "xyz" for c in "xyz"] + ["CT_nT_m"]
assert names == want, names
assert all(len(d) == len(names) for d in data)
text = "\n".join(comments)
cal_sha = __import__("hashlib").sha256(open(sys.argv[4], "rb").read()).hexdigest()
assert "calibration_sha256=" + cal_sha in text, "no calibration SHA-256 in the header"
assert "source_log_sha256=" in text and "calibration_outcome=calibrated" in text
csv_rows = [l.split(",") for l in open(sys.argv[2]).read().splitlines() if l and not l.startswith("#")]
head, csv_rows = csv_rows[0], csv_rows[1:]
assert len(csv_rows) == len(data) == 360, (len(csv_rows), len(data))
inv = json.load(open(sys.argv[3]))["per_sample"]
worst = 0.0
for d, c, ct in zip(data, csv_rows, inv["CT_nT_m"]):
    row = dict(zip(names, d))
    for i in range(1, 5):
        for a in "xyz":
            assert float(row[f"b{i}{a}_nT"]) == float(c[head.index(f"b{i}{a}")])
    assert float(row["t_s"]) == float(c[head.index("t")])
    # Completed by curl and divergence: T_zz = -T_xx - T_yy, T_xz = T_zx.
    T = {k: float(v) for k, v in row.items() if k.startswith("T")}
    assert abs(T["Tzz_nT_m"] + T["Txx_nT_m"] + T["Tyy_nT_m"]) <= 1e-9 * max(1, abs(T["Txx_nT_m"]))
    assert T["Txz_nT_m"] == T["Tzx_nT_m"] and T["Tyz_nT_m"] == T["Tzy_nT_m"]
    ct_norm = sum(v * v for v in T.values()) ** 0.5
    worst = max(worst, abs(float(row["CT_nT_m"]) - ct), abs(ct_norm - ct) / max(ct, 1e-12))
assert worst <= 1e-9, worst
print("ok", len(data), "rows; worst C_T difference", worst)
PY
# Two-pass rows never hold every sensor: the tensor columns are dummies, and a warning says so.
expect 0 "$bin" simulate --scenario random --seed 4 --two-pass --samples 20 -o "$work/r.csv" --truth "$work/rt.json"
nonempty_file "$work/r.csv" "two-pass log"
expect 0 "$bin" apply "$work/rt.json" "$work/r.csv" --format xyz -o "$work/r.xyz"
contains "the tensor and C_T columns are all dummies"
first=$(grep -v '^/' "$work/r.xyz" | head -1)
nonempty "$first" "two-pass XYZ data row"
[[ $first == *' * * *' ]] || fail "two-pass XYZ rows lack dummies: '$first'"
expect 1 "$bin" apply "$work/cal.json" "$work/p.csv" --format pdf -o "$work/x"

[ $fails -eq 0 ] || { echo "$fails failure(s)"; exit 1; }
echo "ok: export and XYZ"
