#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# tensorcal-cli history end to end: two calibrations of one instrument, the second from a log
# whose sensor 3 reads 1 nT less on every axis (b3x..b3z - 1). Then Q3 must change by P3 (1, 1, 1)
# nT (P3 from the simulator's truth) with the largest |z|, and every other parameter only by
# noise (|z| < 4.5 for 21 independent draws of N(0, 1)); limits on the offset change fail for
# sensor 3 alone (B_0 = -M Q changes by exactly -1 nT per axis).
set -u
BIN="$1"
CLI="$BIN/tensorcal-cli"
TMP=$(mktemp -d)
[ -n "${KEEP_TMP:-}" ] || trap 'rm -rf "$TMP"' EXIT; echo "$TMP" >"${KEEP_TMP:-/dev/null}"
fail() { echo "FAIL: $*"; exit 1; }
DB="$TMP/reg.sqlite"

# The simulator's logs name their instrument: GT-7 instead. shift_sensor3: sensor 3's
# readings (the non-empty b3x, b3y, b3z cells) less 1 nT.
shift_sensor3() {
    awk -F, -v OFS=, '
        /^# instrument=/ { print "# instrument=GT-7"; next }
        /^#/ { print; next }
        !header { for (i = 1; i <= NF; ++i) if ($i ~ /^b3[xyz]$/) col[i] = 1; header = 1; print; next }
        { for (i in col) if ($i != "") $i = sprintf("%.6f", $i - 1); print }' "$1" >"$2"
}
name_instrument() { sed 's/^# instrument=.*/# instrument=GT-7/' "$1" >"$2"; }

"$CLI" simulate --scenario paper --noise 0.1 --seed 1 -o "$TMP/a0.csv" \
    --truth "$TMP/truth.json" >/dev/null || fail "simulate a"
"$CLI" simulate --scenario paper --noise 0.1 --seed 2 -o "$TMP/b0.csv" >/dev/null || fail "simulate b"
name_instrument "$TMP/a0.csv" "$TMP/a.csv"
shift_sensor3 "$TMP/b0.csv" "$TMP/b.csv"
for f in a b; do
    [ "$(grep -c '^# instrument=GT-7' "$TMP/$f.csv")" -eq 1 ] || fail "$f.csv: no instrument line"
done
cmp -s <(cut -d, -f1-7 "$TMP/b0.csv" | tail -n +12) <(cut -d, -f1-7 "$TMP/b.csv" | tail -n +12) \
    || fail "awk changed sensors 1 and 2"

# calibrate --register: the default register under XDG_DATA_HOME, the instrument from the log.
XDG_DATA_HOME="$TMP/xdg" "$CLI" calibrate "$TMP/a.csv" -o "$TMP/a.json" -q --register \
    >"$TMP/out.txt" || fail "calibrate --register: exit $?"
grep -q 'registered as calibration 1 of GT-7' "$TMP/out.txt" || fail "calibrate --register: $(cat "$TMP/out.txt")"
[ -s "$TMP/xdg/tensorcal/register.sqlite" ] || fail "no register at the XDG default path"
"$CLI" calibrate "$TMP/b.csv" -o "$TMP/b.json" -q >/dev/null || fail "calibrate b"

"$CLI" history add "$TMP/a.json" --db "$DB" --instrument GT-7 --acquired 2026-01-05T09:00:00Z \
    >"$TMP/out.txt" || fail "add a: exit $?"
grep -q 'as calibration 1 of GT-7' "$TMP/out.txt" || fail "add a: $(cat "$TMP/out.txt")"
"$CLI" history add "$TMP/b.json" --db "$DB" --instrument GT-7 --acquired 2026-02-05T09:00:00Z --operator 'B. Jones' \
    >/dev/null || fail "add b"

# Refusals: the same file again, a file that is not there, a file without an instrument.
"$CLI" history add "$TMP/a.json" --db "$DB" --instrument GT-7 >/dev/null 2>"$TMP/err.txt"
rc=$?; [ $rc -eq 2 ] || fail "duplicate: exit $rc"
grep -q 'already in the register as calibration 1' "$TMP/err.txt" || fail "duplicate: $(cat "$TMP/err.txt")"
"$CLI" history add "$TMP/none.json" --db "$DB" >/dev/null 2>"$TMP/err.txt"
rc=$?; [ $rc -eq 2 ] || fail "missing file: exit $rc"
grep -q 'none.json' "$TMP/err.txt" || fail "missing file: message does not name it"
"$CLI" history add "$TMP/truth.json" --db "$DB" >/dev/null 2>"$TMP/err.txt"
rc=$?; [ $rc -eq 2 ] || fail "no instrument: exit $rc"
grep -q 'names no instrument' "$TMP/err.txt" || fail "no instrument: $(cat "$TMP/err.txt")"

"$CLI" history list --db "$DB" >"$TMP/list.txt" || fail "list"
[ "$(grep -c 'GT-7' "$TMP/list.txt")" -eq 2 ] || fail "list: $(cat "$TMP/list.txt")"
"$CLI" history list --db "$DB" --instrument GT-7 --json >"$TMP/list.json" || fail "list --json"
python3 - "$TMP/list.json" <<'EOF' || fail "list --json content"
import json, sys
rows = json.load(open(sys.argv[1]))
assert [r["id"] for r in rows] == [1, 2], rows
assert rows[1]["operator"] == "B. Jones" and rows[0]["outcome"] == "calibrated", rows
EOF

"$CLI" history diff --db "$DB" --instrument GT-7 >"$TMP/diff.txt" || fail "diff: exit $?"
head -4 "$TMP/diff.txt" | grep -q 'Q3\[' || fail "diff table: $(cat "$TMP/diff.txt")"
"$CLI" history diff --db "$DB" --instrument GT-7 --json >"$TMP/diff.json" || fail "diff --json"
python3 - "$TMP/diff.json" "$TMP/truth.json" <<'EOF' || fail "diff --json: not only Q3"
import json, sys
rows = json.load(open(sys.argv[1]))
truth = json.load(open(sys.argv[2]))
P3 = truth["sensors"][2]["P"]
assert len(rows) == 24, len(rows)  # P and Q of sensors 3 and 4 (1 and 2 are the references)
assert sorted(r["name"] for r in rows[:3]) == ["Q3[0]", "Q3[1]", "Q3[2]"], rows[:3]
for r in rows[:3]:
    k = int(r["name"][3])
    expected = sum(P3[k])  # Q3 + P3 (1, 1, 1): the readings are 1 nT lower
    sd = abs(r["change"] / r["z"])
    assert abs(r["change"] - expected) < 5 * sd + 0.01, (r, expected)
    assert abs(r["z"]) > 20, r
for r in rows[3:]:
    assert abs(r["z"]) < 4.5, r
z = [abs(r["z"]) for r in rows]
assert z == sorted(z, reverse=True), z
EOF

"$CLI" history trend --db "$DB" --instrument GT-7 --param 'Q3[0]' --json >"$TMP/trend.json" \
    || fail "trend"
python3 - "$TMP/trend.json" "$TMP/diff.json" <<'EOF' || fail "trend content"
import json, sys
t = json.load(open(sys.argv[1]))
d = {r["name"]: r for r in json.load(open(sys.argv[2]))}
assert [p["acquired_utc"] for p in t["points"]] == ["2026-01-05T09:00:00Z", "2026-02-05T09:00:00Z"]
assert abs(t["points"][1]["value"] - t["points"][0]["value"] - d["Q3[0]"]["change"]) < 1e-9
assert abs(t["slope_per_day"] - d["Q3[0]"]["change"] / 31) < 1e-9, t  # 31 days apart
EOF
"$CLI" history trend --db "$DB" --instrument GT-7 --param 'Q9[0]' >/dev/null 2>"$TMP/err.txt"
rc=$?; [ $rc -eq 2 ] || fail "trend unknown parameter: exit $rc"

# Limits: offset changes above 0.5 nT fail (sensor 3's moved by 1 nT); 2 nT passes.
cat >"$TMP/tight.json" <<'EOF'
{"format": "tensorcal-limits", "version": 1, "change": {"offset_nT": 0.5, "z": 100},
 "absolute": {"scale_ppm": 1e6, "offset_nT": 1e4}}
EOF
"$CLI" history limits --db "$DB" --instrument GT-7 set "$TMP/tight.json" >/dev/null || fail "limits set"
"$CLI" history diff --db "$DB" --instrument GT-7 >"$TMP/diff.txt"
rc=$?; [ $rc -eq 3 ] || fail "diff over limits: exit $rc"
grep -q '^limits: FAIL' "$TMP/diff.txt" || fail "diff: no FAIL line: $(cat "$TMP/diff.txt")"
[ "$(grep -c '  FAIL offset_nT3\[' "$TMP/diff.txt")" -eq 3 ] || fail "diff: not sensor 3's 3 offsets"
[ "$(grep -c '  FAIL' "$TMP/diff.txt")" -eq 3 ] || fail "diff: more than sensor 3 failed"
"$CLI" history list --db "$DB" >"$TMP/list.txt" || fail "list with limits"
[ "$(grep -c ' pass$' "$TMP/list.txt")" -eq 2 ] || fail "list: absolute limits: $(cat "$TMP/list.txt")"
sed 's/"offset_nT": 0.5/"offset_nT": 2/' "$TMP/tight.json" >"$TMP/loose.json"
"$CLI" history limits --db "$DB" --instrument GT-7 set "$TMP/loose.json" >/dev/null || fail "set loose"
"$CLI" history diff --db "$DB" --instrument GT-7 >"$TMP/diff.txt" || fail "diff within limits: exit $?"
grep -q '^limits: pass' "$TMP/diff.txt" || fail "diff: no pass line"
echo '{"change": {"offset": 1}}' >"$TMP/bad.json"
"$CLI" history limits --db "$DB" --instrument GT-7 set "$TMP/bad.json" >/dev/null 2>"$TMP/err.txt"
rc=$?; [ $rc -eq 2 ] || fail "bad limits: exit $rc"
grep -q 'bad.json: unknown key change.offset' "$TMP/err.txt" || fail "bad limits: $(cat "$TMP/err.txt")"

# Not a register: refused, untouched.
echo "some text that is not a database at all, only words" >"$TMP/text.sqlite"
"$CLI" history list --db "$TMP/text.sqlite" >/dev/null 2>"$TMP/err.txt"
rc=$?; [ $rc -eq 2 ] || fail "not a register: exit $rc"
grep -q 'text.sqlite' "$TMP/err.txt" || fail "not a register: message does not name it"
echo "test_cli_history: ok"
