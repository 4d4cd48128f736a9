#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The shared script checks (tests/scripts/lib/checks.sh) fail on the empty case, on text that
# is not a number, and on the wrong order; they pass on the right one. Args: BIN_DIR TESTS_DIR
set -u
lib=$2/scripts/lib/checks.sh
bad=0
caught=0
fail() { caught=$((caught + 1)); }
. "$lib" || { echo "FAIL: cannot source $lib"; exit 1; }
# must_fail NAME CMD...: the check reports exactly one failure and returns non-zero.
must_fail() {
  local name=$1; shift
  caught=0
  "$@" && { echo "FAIL: $name returned 0"; bad=$((bad + 1)); return; }
  [ $caught -eq 1 ] || { echo "FAIL: $name reported $caught failures, want 1"; bad=$((bad + 1)); }
}
must_pass() {
  local name=$1; shift
  caught=0
  "$@" || { echo "FAIL: $name returned non-zero"; bad=$((bad + 1)); return; }
  [ $caught -eq 0 ] || { echo "FAIL: $name reported $caught failures"; bad=$((bad + 1)); }
}

must_fail "le empty left" le "" 1e-6 x
must_fail "le empty right" le 1e-6 "" x
must_fail "le both empty" le "" "" x
must_fail "le text" le "C_T" 1 x
must_fail "le two numbers" le "1 2" 3 x
must_fail "le greater" le 2 1e-6 x
must_fail "le numeric not string order" le 10 9 x  # "10" <= "9" as strings
must_pass "le equal" le 1e-6 0.000001 x
must_pass "le less" le -3 2.5e1 x
must_pass "le string order is not numeric order" le 9 10 x
must_fail "ge empty" ge "" 0 x
must_fail "ge less" ge 1799 1800 x
must_pass "ge greater" ge 3296 3295.5 x
must_fail "near empty both" near "" "" 0.05 x
must_fail "near empty one" near 1.0 "" 0.05 x
must_fail "near empty tolerance" near 1.0 1.0 "" x
must_fail "near far" near 1.0 1.06 0.05 x
must_pass "near close" near -14.80 -14.79 0.05 x
must_fail "nonempty empty" nonempty "" x
must_fail "nonempty blank" nonempty "  " x
must_pass "nonempty text" nonempty "0" x
tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT
must_fail "nonempty_file empty" nonempty_file "$tmp" x
must_fail "nonempty_file missing" nonempty_file "$tmp.none" x
echo x >"$tmp"
must_pass "nonempty_file" nonempty_file "$tmp" x
must_fail "need_tool missing" need_tool tensorcal-no-such-tool
must_pass "need_tool present" need_tool bash
for n in 0 -1 +2.5 .5 5. 1e-6 1E+9 3296; do must_pass "isnum $n" isnum "$n"; done
for n in "" " 1" "1 " nan inf 1e 0x10 "-" "."; do must_fail "isnum '$n'" eval 'isnum "$n" || { fail; false; }'; done

# The scripts use these, not copies of their own (an awk string comparison passed on "").
for f in "$2"/scripts/test_*.sh; do
  if grep -qE '^[[:space:]]*(le|ge|near|nonempty)\(\)' "$f"; then
    echo "FAIL: $(basename "$f") defines its own le/ge/near/nonempty: source scripts/lib/checks.sh"
    bad=$((bad + 1))
  fi
done
for f in test_cli_io test_cli_real_data test_cli_export; do
  grep -q 'scripts/lib/checks.sh' "$2/scripts/$f.sh" ||
    { echo "FAIL: $f.sh does not source scripts/lib/checks.sh"; bad=$((bad + 1)); }
done

[ $bad -eq 0 ] || { echo "$bad helper check(s) wrong"; exit 1; }
echo "ok: script checks fail on empty, non-numeric and wrong-order input"
