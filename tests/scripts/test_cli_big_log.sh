#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# `invariants` on a log over 16 MiB, which it reads window by window (readLogRows): the same
# bytes out as the same log through a pipe (read whole, the other reader path), with and
# without --json and --cal; a bad row near the end named by file and line, exit 2, no output.
# Args: BIN_DIR TESTS_DIR
set -u
bin=$1/tensorcal-cli
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

"$bin" simulate --scenario random --samples 100000 --noise 0.3 -o "$work/big.csv" \
  --truth "$work/truth.json" >/dev/null 2>&1 || fail "simulate"
size=$(stat -c %s "$work/big.csv")
[ "$size" -gt 16777216 ] || fail "the log is $size bytes, not over 16 MiB"

# The file and the pipe name the log differently: only the "log" line or field may differ.
for args in "" "--json" "--cal $work/truth.json" "--cal $work/truth.json --json"; do
  # shellcheck disable=SC2086
  "$bin" invariants "$work/big.csv" $args >"$work/file.out" 2>&1 || fail "file $args: exit $?"
  # shellcheck disable=SC2086
  "$bin" invariants /dev/stdin $args <"$work/big.csv" >"$work/pipe.out" 2>&1 ||
    fail "pipe $args: exit $?"
  sed -i "s#$work/big.csv#LOG#; s#/dev/stdin#LOG#" "$work/file.out" "$work/pipe.out"
  cmp -s "$work/file.out" "$work/pipe.out" || fail "file and pipe differ ($args): $(diff "$work/file.out" "$work/pipe.out" | head -3)"
  grep -q "100000" "$work/file.out" || fail "100000 rows not reported ($args)"
done

# A bad row 50 lines before the end (in the second range): its line, exit 2, nothing on stdout.
lines=$(wc -l <"$work/big.csv")
bad=$((lines - 50))
sed -i "${bad}s/.*/1,2,3/" "$work/big.csv"
"$bin" invariants "$work/big.csv" >"$work/out" 2>"$work/err"
got=$?
[ "$got" -eq 2 ] || fail "bad row: exit $got (want 2)"
[ -s "$work/out" ] && fail "bad row: something on stdout"
grep -q "^invariants: $work/big.csv:$bad:[0-9]*: too few cells" "$work/err" ||
  fail "bad row: $(head -1 "$work/err") (want line $bad)"
# Skipped instead: counted, named, and one row fewer.
"$bin" invariants "$work/big.csv" --skip-bad-rows >"$work/out" 2>"$work/err" || fail "skip: exit $?"
grep -q "skipped 1 bad rows (first: $work/big.csv:$bad:" "$work/err" || fail "skip: $(head -1 "$work/err")"
grep -q "99999 rows" "$work/out" || fail "skip: $(head -1 "$work/out")"

[ "$fails" -eq 0 ] && echo "test_cli_big_log: all checks passed"
exit $((fails > 0))
