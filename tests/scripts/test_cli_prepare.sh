#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# calibrate --window, --exclude, --exclude-moving, --skip-bad-rows and a saved session's
# exclusions metadata: the sample count, a spike burst that no longer moves the
# offsets against the simulator's truth, the file's "preparation" record, and exit codes.
set -u
BIN="$1"
CLI="$BIN/tensorcal-cli"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$CLI" simulate --scenario random --samples 2000 --noise 0.1 --seed 5 -o "$TMP/clean.csv" \
    --truth "$TMP/truth.json" >/dev/null || fail "simulate"
# A burst of 3000 nT on b3x for 50 s < t < 60 s (101 rows at 10 Hz).
python3 - "$TMP/clean.csv" "$TMP/spiked.csv" <<'PY' || fail "spike"
import sys
rows = open(sys.argv[1]).read().splitlines()
header = next(i for i, r in enumerate(rows) if not r.startswith('#'))
col = rows[header].split(',').index('b3x')
out, n = [], 0
for i, r in enumerate(rows):
    if i > header and r:
        c = r.split(',')
        if 49.95 < float(c[0]) < 60.05:
            c[col] = repr(float(c[col]) + 3000.0); n += 1
        r = ','.join(c)
    out.append(r)
assert n == 101, n
open(sys.argv[2], 'w').write('\n'.join(out) + '\n')
PY

# Largest |Q - Q_true| of sensors 3 and 4 (nT), the truth relative to sensors 1 and 2 as the
# paper model estimates it: Q_rel = P_ref^-1 (Q_i - Q_ref) (simulation.h relativeTruth).
offset_error() {
    python3 - "$1" "$TMP/truth.json" <<'PY'
import json, sys
cal, truth = (json.load(open(p)) for p in sys.argv[1:3])
def inv(m):
    (a, b, c), (d, e, f), (g, h, i) = m
    det = a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g)
    return [[(e * i - f * h) / det, (c * h - b * i) / det, (b * f - c * e) / det],
            [(f * g - d * i) / det, (a * i - c * g) / det, (c * d - a * f) / det],
            [(d * h - e * g) / det, (b * g - a * h) / det, (a * e - b * d) / det]]
err = 0.0
for s, ref in ((2, 0), (3, 1)):
    t, r = truth['sensors'][s], truth['sensors'][ref]
    pinv = inv(r['P'])
    dq = [t['Q'][k] - r['Q'][k] for k in range(3)]
    rel = [sum(pinv[j][k] * dq[k] for k in range(3)) for j in range(3)]
    err = max(err, max(abs(cal['sensors'][s]['Q'][j] - rel[j]) for j in range(3)))
print(err)
PY
}
ls_() { "$CLI" calibrate "$@" --loss none --folds 0 -q; }

ls_ "$TMP/clean.csv" -o "$TMP/clean.json" >/dev/null || fail "clean: exit $?"
clean=$(offset_error "$TMP/clean.json")
ls_ "$TMP/spiked.csv" -o "$TMP/spiked.json" >/dev/null || fail "spiked: exit $?"
spiked=$(offset_error "$TMP/spiked.json")
ls_ "$TMP/spiked.csv" -o "$TMP/excl.json" --exclude 49.95:60.05 >"$TMP/out.txt" \
    || fail "exclude: exit $?"
excl=$(offset_error "$TMP/excl.json")
python3 -c "import sys; c,s,e=map(float,sys.argv[1:]); sys.exit(0 if s > 100*c and e < 3*c else 1)" \
    "$clean" "$spiked" "$excl" || fail "offsets: clean $clean, spiked $spiked, excluded $excl nT"
echo "offset error vs truth (nT): clean $clean, burst $spiked, burst excluded $excl"
grep -q '1899 samples' "$TMP/out.txt" || fail "exclude: not 1899 samples: $(head -3 "$TMP/out.txt")"
grep -q 'prepare: calibrated on 1899 of 2000 samples' "$TMP/out.txt" || fail "exclude: no summary"
grep -q 'excluded by the operator: 49.95 s to 60.05 s (101 samples)' "$TMP/out.txt" \
    || fail "exclude: range not reported"
python3 - "$TMP/excl.json" <<'PY' || fail "exclude: file's preparation"
import json, sys
p = json.load(open(sys.argv[1]))['preparation']
assert p['samples_total'] == 2000 and p['samples_kept'] == 1899, p
assert p['excluded'] == [{'t0_s': 49.95, 't1_s': 60.05, 'reason': 'operator', 'samples': 101}], p
assert p['window'] is None and p['skipped_rows'] == 0, p
PY
# Without exclusions the file says so: "preparation": null.
grep -q '"preparation": null' "$TMP/clean.json" || fail "clean: preparation not null"

# A saved session's exclusions metadata applies the same.
{ echo '# tensorcal-log v1'; echo '# exclusions=49.95:60.05:operator'; grep -v '^# tensorcal-log' "$TMP/spiked.csv"; } >"$TMP/session.csv"
ls_ "$TMP/session.csv" -o "$TMP/session.json" >"$TMP/out.txt" || fail "session: exit $?"
grep -q '1899 samples' "$TMP/out.txt" || fail "session metadata not applied"

# --window: 100 s to 149.95 s = 500 samples; --window and --exclude together.
ls_ "$TMP/clean.csv" -o "$TMP/w.json" --window 100:149.95 >"$TMP/out.txt" || fail "window: exit $?"
grep -q ', 500 samples' "$TMP/out.txt" || fail "window: not 500 samples"
ls_ "$TMP/clean.csv" -o "$TMP/w.json" --window 100:149.95 --exclude 0:109.95 --exclude 140:200 \
    >"$TMP/out.txt" || fail "window+exclude: exit $?"
grep -q ', 300 samples' "$TMP/out.txt" || fail "window+exclude: not 300 samples"

# Bad times: usage errors naming the option; a window holding nothing: bad input.
ls_ "$TMP/clean.csv" -o "$TMP/x.json" --exclude 5:4 2>"$TMP/err.txt" >/dev/null
rc=$?; [ $rc -eq 1 ] || fail "reversed range: exit $rc, expected 1 (usage)"
grep -q -- "--exclude '5:4': T0 must not be after T1" "$TMP/err.txt" || fail "reversed: $(cat "$TMP/err.txt")"
ls_ "$TMP/clean.csv" -o "$TMP/x.json" --window 500:600 2>"$TMP/err.txt" >/dev/null
rc=$?; [ $rc -eq 2 ] || fail "empty window: exit $rc"
grep -q 'leave no sample of 2000 samples' "$TMP/err.txt" || fail "empty window: $(cat "$TMP/err.txt")"
[ ! -f "$TMP/x.json" ] || fail "empty window: file written"

# --exclude-moving on holds of 2 s: the threshold is reported, no held sample is lost.
"$CLI" simulate --scenario random --samples 100 --dwell 20 --noise 0.2 -o "$TMP/dwell.csv" \
    >/dev/null || fail "simulate dwell"
ls_ "$TMP/dwell.csv" -o "$TMP/d.json" --exclude-moving >"$TMP/out.txt" || fail "moving: exit $?"
grep -q 'stillness threshold of' "$TMP/out.txt" || fail "moving: no threshold"
grep -q ', 2000 samples' "$TMP/out.txt" || fail "moving: held samples lost"
grep -q '"moving_threshold_nT": [0-9]' "$TMP/d.json" || fail "moving: threshold not in the file"

# --skip-bad-rows: three broken rows; strict by default.
awk 'NR==40{$0="oops"} NR==41{sub(/,[^,]*$/,",x")} NR==300{$0="1,2,3"} {print}' \
    "$TMP/clean.csv" >"$TMP/broken.csv"
ls_ "$TMP/broken.csv" -o "$TMP/b.json" 2>"$TMP/err.txt" >/dev/null
rc=$?; [ $rc -eq 2 ] || fail "broken strict: exit $rc"
grep -q 'broken.csv:40:' "$TMP/err.txt" || fail "broken strict: $(cat "$TMP/err.txt")"
ls_ "$TMP/broken.csv" -o "$TMP/b.json" --skip-bad-rows >"$TMP/out.txt" || fail "skip: exit $?"
grep -q '3 unreadable rows were skipped (lines 40, 41, 300)' "$TMP/out.txt" \
    || fail "skip: $(grep -i skipped "$TMP/out.txt")"
grep -q ', 1997 samples' "$TMP/out.txt" || fail "skip: not 1997 samples"
python3 -c "import json,sys; p=json.load(open(sys.argv[1]))['preparation']; sys.exit(0 if p['skipped_rows']==3 and p['skipped_lines']==[40,41,300] else 1)" \
    "$TMP/b.json" || fail "skip: file's preparation"
echo "ok"
