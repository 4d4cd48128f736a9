#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Every C++ source is formatted by the repository's .clang-format (clang-format 14, Debian 12).
# Args: BIN_DIR TESTS_DIR. Fix with: clang-format -i $(git ls-files '*.cpp' '*.h')
set -u
root=$(cd "$2/.." && pwd)
command -v clang-format >/dev/null || { echo "FAIL: clang-format is not installed"; exit 1; }
mapfile -t files < <(cd "$root" && find app core ui tests -name '*.cpp' -o -name '*.h' | sort)
[ ${#files[@]} -gt 50 ] || { echo "FAIL: only ${#files[@]} sources found under $root"; exit 1; }
out=$(cd "$root" && clang-format --dry-run --Werror "${files[@]}" 2>&1)
rc=$?
# Either sign is a failure: a non-zero status with no diagnostics (a crash, an unreadable
# .clang-format) as well as diagnostics with a zero status.
if [ $rc -ne 0 ] || [ -n "$out" ]; then
  echo "$out" | grep 'error:' | cut -d: -f1 | sort | uniq -c | sed 's/^/FAIL: not formatted: /'
  echo "$out" | grep -v 'error:\|^ \|^\s*^' | head -5 | sed 's/^/FAIL: clang-format: /'
  echo "FAIL: clang-format exited $rc"
  exit 1
fi
echo "ok: ${#files[@]} sources formatted"
