#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# End-to-end: simulate -> invariants -> apply, exit codes and messages for bad input.
# Args: BIN_DIR TESTS_DIR
set -u
bin=$1/tensorcal-cli
tests=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
# expect CODE CMD...: runs CMD, stdout+stderr into $work/out, checks the exit code.
expect() {
  local want=$1; shift
  "$@" >"$work/out" 2>&1
  local got=$?
  [ "$got" -eq "$want" ] || { fail "exit $got (want $want): $*"; sed 's/^/  | /' "$work/out" | head -5; }
}
contains() { grep -qF -- "$1" "$work/out" || fail "output of the last command lacks '$1'"; }
# C_T column N (3 = min, 4 = max ...) of `invariants` text output.
ct() { awk '/^C_T/ { print $(2 + '"$1"') }' "$work/out"; }
# le/ge/near/nonempty: numeric checks that fail on an empty extraction (a missing C_T line).
. "$tests/scripts/lib/checks.sh"

# Paper scenario: C_T before correction is 1799..3295 nT/m (method notes, independent model).
expect 0 "$bin" simulate --scenario paper -o "$work/p.csv" --truth "$work/truth.json"
expect 0 "$bin" invariants "$work/p.csv"
le 1799 "$(ct 3)" "raw min C_T"
le "$(ct 4)" 3296 "raw max C_T"
le "$(ct 3)" 1800 "raw min C_T"
# The true corrections remove it to rounding level.
expect 0 "$bin" invariants "$work/p.csv" --cal "$work/truth.json"
le "$(ct 4)" 1e-6 "corrected max C_T"
expect 0 "$bin" apply "$work/truth.json" "$work/p.csv" -o "$work/c.csv"
expect 0 "$bin" invariants "$work/c.csv"
le "$(ct 4)" 1e-6 "applied max C_T"
grep -q '^# corrected=true' "$work/c.csv" || fail "apply did not mark the log corrected"
expect 0 "$bin" invariants "$work/p.csv" --json
contains '"per_sample"'
contains '"samples": 360'

# Two-pass rig with noise: paired by step, corrected by the truth to the noise level.
expect 0 "$bin" simulate --scenario random --seed 4 --two-pass --noise 0.05 -o "$work/r.csv" --truth "$work/rt.json"
expect 0 "$bin" invariants "$work/r.csv" --cal "$work/rt.json"
contains "two-pass, paired by step"
contains "720 rows, 360 complete samples"
le "$(ct 4)" 5 "two-pass corrected max C_T (noise 0.05 nT over 0.2 m)"
# One row: counted in the singular.
head -n "$(grep -n '^t,' "$work/p.csv" | cut -d: -f1)" "$work/p.csv" >"$work/one.csv"
grep -v '^#' "$work/p.csv" | sed -n 2p >>"$work/one.csv"
expect 0 "$bin" invariants "$work/one.csv"
contains "1 row, 1 complete sample"
grep -q "complete samples" "$work/out" && fail "one sample counted as 'samples'"

# Bad input: exit 2 and the reader's message naming file and line.
while IFS=$'\t' read -r file message; do
  case "$file" in \#*|"") continue ;; esac
  case "$message" in OK*) expect 0 "$bin" invariants "$tests/data/bad/$file"; continue ;; esac
  expect 2 "$bin" invariants "$tests/data/bad/$file"
  contains "${message/FILE/$tests/data/bad/$file}"
  expect 2 "$bin" apply "$work/truth.json" "$tests/data/bad/$file" -o "$work/x.csv"
done <"$tests/data/bad/expected.txt"
[ -e "$work/x.csv" ] && fail "apply wrote output for a bad log"
expect 2 "$bin" apply "$tests/data/bad/cal_version2.json" "$work/p.csv" -o "$work/x.csv"
contains "calibration file version 2 is not supported"
expect 2 "$bin" invariants "$work/missing.csv"
contains "$work/missing.csv: cannot open"
printf '# tensorcal-log v1\n# layout=single\nt,b1x,b1y,b1z\n0,1,2,3\n' >"$work/single.csv"
expect 2 "$bin" invariants "$work/single.csv"
contains "has no gradient tensor"
expect 2 "$bin" invariants "$work/single.csv" --cal "$work/truth.json"

# Usage: exit 1; --help shows examples.
expect 1 "$bin" invariants
expect 1 "$bin" simulate --scenario nosuch -o "$work/y.csv"
expect 1 "$bin" simulate --target 1,2 -o "$work/y.csv"
for sub in simulate apply invariants; do
  expect 0 "$bin" "$sub" --help
  contains "Examples:"
done

[ "$fails" -eq 0 ] && echo "test_cli_io: all checks passed"
exit $((fails > 0))
