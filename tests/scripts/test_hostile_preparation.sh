#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# A saved session's data preparation is never overridden without a word: every exclusions=
# line applies (their union), a second different window= is refused, --window against the
# log's own window is refused, and a bad exclusions line is named by file and line.
# Args: BIN_DIR TESTS_DIR
set -u
bin=$(cd "$1" && pwd)/tensorcal-cli
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fails=0 checks=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
run() {
  local want=$1; shift
  checks=$((checks + 1))
  "$@" >"$work/out" 2>&1
  local got=$?
  [ "$got" -eq "$want" ] || { fail "exit $got (want $want): $*"; sed 's/^/  | /' "$work/out" | head -5; }
}
contains() {
  [ -s "$work/out" ] || fail "empty output (wanted '$1')"
  grep -qF -- "$1" "$work/out" || { fail "output lacks '$1'"; sed 's/^/  | /' "$work/out" | head -3; }
}
# kept: the samples calibrate kept, from its "prepare:" line ("kept N of M samples" or similar).
"$bin" simulate --scenario random -o "$work/r.csv" 2>/dev/null || fail "simulate"
# The simulated log: 360 samples at 10 Hz, t = 0 .. 35.9 s. Metadata lines go after line 1.
with_meta() {  # OUT META-LINE...
  local out=$1; shift
  { head -1 "$work/r.csv"; for m in "$@"; do echo "$m"; done; tail -n +2 "$work/r.csv"; } >"$out"
}
samples() { grep -o 'model paper, [^,]*, [^,]*, [0-9]* samples' "$work/out" | grep -o '[0-9]* samples'; }

# Two exclusions lines: both apply. 0:9.95 leaves out 100 samples, 20:29.95 another 100.
with_meta "$work/two.csv" '# exclusions=0:9.95:operator' '# exclusions=20:29.95:operator'
run 0 "$bin" calibrate "$work/two.csv" -o "$work/c.json" -q
[ "$(samples)" = "160 samples" ] || fail "two exclusions lines: $(samples), want 160 samples"
with_meta "$work/one.csv" '# exclusions=20:29.95:operator'
run 0 "$bin" calibrate "$work/one.csv" -o "$work/c.json" -q
[ "$(samples)" = "260 samples" ] || fail "one exclusions line: $(samples), want 260 samples"

# Two different window lines: refused with the second one's line; two equal ones are one.
with_meta "$work/win2.csv" '# window=0:10' '# window=5:20'
run 2 "$bin" calibrate "$work/win2.csv" -o "$work/c.json" -q
contains "win2.csv:3: a second metadata window='5:20' after window='0:10': a log has one time window"
with_meta "$work/winsame.csv" '# window=0:9.95' '# window=0:9.95'
run 0 "$bin" calibrate "$work/winsame.csv" -o "$work/c.json" -q
[ "$(samples)" = "100 samples" ] || fail "window 0:9.95: $(samples), want 100 samples"

# --window against the log's own window: refused, naming both; the same window is fine.
run 2 "$bin" calibrate "$work/winsame.csv" -o "$work/c.json" -q --window 10:20
contains "--window 10:20 conflicts with $work/winsame.csv's window=0:9.95"
run 0 "$bin" calibrate "$work/winsame.csv" -o "$work/c.json" -q --window 0:9.95
# Without a window in the log, --window applies.
run 0 "$bin" calibrate "$work/r.csv" -o "$work/c.json" -q --window 0:9.95
[ "$(samples)" = "100 samples" ] || fail "--window 0:9.95: $(samples), want 100 samples"

# A malformed exclusions line is named by its line (the third of the file here).
with_meta "$work/bad.csv" '# site=lab' '# exclusions=0:5:operator;7:x:moving'
run 2 "$bin" calibrate "$work/bad.csv" -o "$work/c.json" -q
contains "bad.csv:3: metadata exclusions: '7:x:moving' is not T0:T1:REASON"
run 2 "$bin" invariants "$work/bad.csv"
contains "bad.csv:3: metadata exclusions:"

[ "$checks" -ge 9 ] || fail "only $checks checks ran"
[ "$fails" -eq 0 ] && echo "test_hostile_preparation: all $checks checks passed"
exit $((fails > 0))
