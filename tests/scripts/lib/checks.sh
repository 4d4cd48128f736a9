# SPDX-License-Identifier: GPL-3.0-or-later
# Shared checks for tests/scripts/test_*.sh (source it after defining fail()). Every check
# fails on empty or non-numeric input: an extraction that found nothing is a failure, never
# a comparison that happens to hold ("" <= 1e-6 is true for awk as strings).
# tests/scripts/test_helpers_selftest.sh feeds each of them the empty case.

# isnum X: X is one decimal number (sign, digits, optional fraction and exponent), nothing else.
isnum() {
  [[ $1 =~ ^[+-]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][+-]?[0-9]+)?$ ]]
}

# _num2 A B MSG: both numbers, or fail naming the one that is not.
_num2() {
  isnum "$1" || { fail "$3: '$1' is not a number"; return 1; }
  isnum "$2" || { fail "$3: '$2' is not a number"; return 1; }
}

# le A B MSG: A <= B as numbers.
le() {
  _num2 "$1" "$2" "$3" || return 1
  awk -v a="$1" -v b="$2" 'BEGIN { exit !(a + 0 <= b + 0) }' || { fail "$3: $1 > $2"; return 1; }
}

# ge A B MSG: A >= B as numbers.
ge() {
  _num2 "$1" "$2" "$3" || return 1
  awk -v a="$1" -v b="$2" 'BEGIN { exit !(a + 0 >= b + 0) }' || { fail "$3: $1 < $2"; return 1; }
}

# near A B TOL MSG: |A - B| < TOL, all numbers.
near() {
  _num2 "$1" "$2" "$4" || return 1
  isnum "$3" || { fail "$4: tolerance '$3' is not a number"; return 1; }
  awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d < t + 0) }' ||
    { fail "$4: |$1 - $2| >= $3"; return 1; }
}

# nonempty VALUE MSG: VALUE holds something other than white space.
nonempty() {
  [[ $1 =~ [^[:space:]] ]] || { fail "$2: empty"; return 1; }
}

# nonempty_file FILE MSG: FILE exists and is not empty.
nonempty_file() {
  [ -s "$1" ] || { fail "$2: $1 is missing or empty"; return 1; }
}

# need_tool NAME: the tool is installed, or the test fails (a missing tool is not a pass).
need_tool() {
  command -v "$1" >/dev/null || { fail "$1 is not installed (the test needs it)"; return 1; }
}
