#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The licence, as checks: an SPDX line in every source file git tracks, the licence declared
# to CPack (in the configured build's CPackConfig.cmake) and in the AppStream metainfo, and
# the metainfo valid for appstreamcli. Args: BIN_DIR TESTS_DIR.
set -u
bin="$1"
root=$(cd "$2/.." && pwd)
build=$(cd "$bin/.." && pwd)
spdx='SPDX-License-Identifier: GPL-3.0-or-later'
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# --- SPDX in every source file (the line within the first three: after a shebang) ----------
if git -C "$root" rev-parse --is-inside-work-tree >/dev/null 2>&1; then
    mapfile -t files < <(git -C "$root" ls-files -- '*.cpp' '*.h' '*.inc' '*.sh' '*.py' '*.cmake' \
        'CMakeLists.txt' '*/CMakeLists.txt')
else  # a source tarball: the same kinds of file, found on disk
    mapfile -t files < <(cd "$root" && find . -path ./build -prune -o -type f \( -name '*.cpp' \
        -o -name '*.h' -o -name '*.inc' -o -name '*.sh' -o -name '*.py' -o -name '*.cmake' \
        -o -name CMakeLists.txt \) -print | sed 's|^\./||')
fi
[ ${#files[@]} -gt 100 ] || fail "only ${#files[@]} source files found under $root"
missing=0
for f in "${files[@]}"; do
    [ -f "$root/$f" ] || continue  # deleted in the worktree, not yet committed
    if ! head -n 3 "$root/$f" | grep -qF "$spdx"; then
        fail "$f has no '$spdx' line in its first three lines"
        missing=$((missing + 1))
    fi
done
[ $missing -eq 0 ] && echo "ok: ${#files[@]} source files carry '$spdx'"

# --- CPack: the licence file and its identifier, as CPack sees them ------------------------
cpack_config="$build/CPackConfig.cmake"
if [ ! -f "$cpack_config" ]; then
    fail "no $cpack_config: configure the build first"
else
    before=$failures
    grep -qE 'set\(CPACK_RESOURCE_FILE_LICENSE ".*/LICENSE"\)' "$cpack_config" ||
        fail "CPackConfig.cmake does not set CPACK_RESOURCE_FILE_LICENSE to LICENSE"
    licence_file=$(sed -n 's/^set(CPACK_RESOURCE_FILE_LICENSE "\(.*\)")$/\1/p' "$cpack_config")
    if [ -n "$licence_file" ]; then
        grep -q 'GNU GENERAL PUBLIC LICENSE' "$licence_file" &&
            grep -q 'Version 3, 29 June 2007' "$licence_file" ||
            fail "$licence_file is not the GPL-3.0 text"
    fi
    grep -qF 'set(CPACK_PACKAGE_LICENSE "GPL-3.0-or-later")' "$cpack_config" ||
        fail "CPackConfig.cmake does not declare CPACK_PACKAGE_LICENSE GPL-3.0-or-later"
    grep -qF 'set(CPACK_RPM_PACKAGE_LICENSE "GPL-3.0-or-later")' "$cpack_config" ||
        fail "CPackConfig.cmake does not declare CPACK_RPM_PACKAGE_LICENSE GPL-3.0-or-later"
    [ $failures -eq "$before" ] && echo "ok: CPack declares GPL-3.0-or-later with $licence_file"
fi
grep -q '^License: GPL-3.0-or-later$' "$root/packaging/linux/copyright" ||
    fail "packaging/linux/copyright (the .deb's copyright file) does not say GPL-3.0-or-later"

# --- AppStream metainfo ------------------------------------------------------------------
metainfo="$root/packaging/linux/io.tensorcal.TensorCal.metainfo.xml"
grep -qF '<project_license>GPL-3.0-or-later</project_license>' "$metainfo" ||
    fail "$metainfo lacks <project_license>GPL-3.0-or-later</project_license>"
if ! command -v appstreamcli >/dev/null; then
    fail "appstreamcli is not installed (Debian package appstream)"
elif ! out=$(appstreamcli validate --no-net "$metainfo" 2>&1); then
    fail "appstreamcli validate --no-net $metainfo:"
    echo "$out"
else
    echo "ok: appstreamcli validate: $(echo "$out" | tail -1)"
fi

[ $failures -eq 0 ] || { echo "$failures failure(s)"; exit 1; }
echo "ok: licence checks"
