#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# No built executable has an empty RUNPATH (or RPATH) entry: the loader reads an empty entry
# as the current directory, so a program started from a folder holding a libqwt.so.6 (or any
# library it needs) would load that one. CMake's built-in chrpath padded the build RPATH with
# a trailing ':'; CMAKE_NO_BUILTIN_CHRPATH (top-level CMakeLists.txt) links it exact.
# Args: BIN_DIR TESTS_DIR.
set -u
bin="$1"
command -v readelf >/dev/null || { echo "FAIL: readelf is not installed (Debian binutils)"; exit 1; }
failures=0
checked=0
for f in "$bin"/*; do
    [ -f "$f" ] && [ -x "$f" ] || continue
    head -c 4 "$f" | grep -q 'ELF' || continue  # scripts and data beside the programs
    checked=$((checked + 1))
    while read -r path; do
        case ":$path:" in
            *::*) echo "FAIL: $(basename "$f") has an empty entry in its run path [$path]"
                  failures=$((failures + 1)) ;;
        esac
    done < <(readelf -d "$f" | sed -n 's/.*(R\(UN\)\{0,1\}PATH).*\[\(.*\)\]/\2/p')
done
[ "$checked" -gt 0 ] || { echo "FAIL: no executable in $bin"; exit 1; }
[ "$failures" -eq 0 ] || exit 1
echo "ok: $checked executables, no empty run path entry"
