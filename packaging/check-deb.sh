#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Builds the .deb and .tar.gz with CPack from an existing build directory, unpacks both into a
# temporary folder and runs the programs from there (the bundled Qwt must be found through the
# RPATH, nothing from the build tree), and lists and renders the man pages it ships. With
# --install it also installs the .deb with dpkg -i, runs /usr/bin/tensorcal-cli --version and
# removes the package again (needs root).
#
#   packaging/check-deb.sh [BUILD_DIR] [--install]     BUILD_DIR defaults to build/
set -euo pipefail

here="$(cd "$(dirname "$0")" && pwd)"
repo="$(cd "$here/.." && pwd)"
build="build"
install=0
for arg in "$@"; do
    case "$arg" in
        --install) install=1 ;;
        -h|--help) sed -n '2,8p' "$0"; exit 0 ;;
        *) build="$arg" ;;
    esac
done
[[ "$build" = /* ]] || build="$repo/$build"

fail() { echo "check-deb: FAIL: $*" >&2; exit 1; }
note() { echo "check-deb: $*"; }

[ -f "$build/CPackConfig.cmake" ] || fail "no CPackConfig.cmake in $build (configure it first: cmake -S $repo -B $build -DQWT_ROOT=...)"
command -v cpack >/dev/null || fail "cpack not found (Debian package cmake)"
command -v dpkg-deb >/dev/null || fail "dpkg-deb not found (Debian package dpkg)"
command -v dpkg-shlibdeps >/dev/null || fail "dpkg-shlibdeps not found (Debian package dpkg-dev)"
grep -q '^TENSORCAL_BUILD_UI:BOOL=ON' "$build/CMakeCache.txt" ||
    fail "$build was configured with TENSORCAL_BUILD_UI=OFF: the package must contain the GUI"

programs=(tensorcal tensorcal-cli tensorcal-sim tensorcal-report)
note "building ${programs[*]} and their man pages in $build (no-op when up to date)"
cmake --build "$build" -j2 --target "${programs[@]}" tensorcal_man >"$build/check-deb-build.log" 2>&1 ||
    { tail -20 "$build/check-deb-build.log" >&2; fail "building the programs failed (log: $build/check-deb-build.log)"; }

out="$build/packages"
rm -rf "$out"
mkdir -p "$out"
note "cpack -G DEB;TGZ into $out"
(cd "$build" && cpack -G "DEB;TGZ" -B "$out") >"$out/cpack.log" 2>&1 ||
    { tail -30 "$out/cpack.log" >&2; fail "cpack failed (log: $out/cpack.log)"; }
deb="$(ls "$out"/*.deb 2>/dev/null | head -1)"
tgz="$(ls "$out"/*.tar.gz 2>/dev/null | head -1)"
[ -n "$deb" ] || fail "cpack wrote no .deb (log: $out/cpack.log)"
[ -n "$tgz" ] || fail "cpack wrote no .tar.gz (log: $out/cpack.log)"
note "built $(basename "$deb") ($(du -k "$deb" | cut -f1) KiB) and $(basename "$tgz")"

# --- Depends: resolved by dpkg-shlibdeps, real Debian packages, no Qwt --------------------
depends="$(dpkg-deb -f "$deb" Depends)"
note "Depends: $depends"
[ -n "$depends" ] || fail "the .deb has no Depends field (dpkg-shlibdeps did not run?)"
echo "$depends" | grep -q 'libqt6widgets6' || fail "Depends lacks libqt6widgets6: shlibdeps missed the Qt libraries"
echo "$depends" | grep -qi 'qwt' && fail "Depends names Qwt, which Debian 12 does not ship: it must be bundled"
missing=()
for pkg in $(echo "$depends" | tr ',|' '\n\n' | sed 's/(.*)//; s/ //g' | grep -v '^$' | sort -u); do
    apt-cache show "$pkg" >/dev/null 2>&1 || dpkg -s "$pkg" >/dev/null 2>&1 || missing+=("$pkg")
done
[ ${#missing[@]} -eq 0 ] || fail "Depends names packages this Debian does not know: ${missing[*]}"

# --- Contents --------------------------------------------------------------------------
stage="$(mktemp -d "${TMPDIR:-/tmp}/check-deb.XXXXXX")"
trap 'rm -rf "$stage"' EXIT
dpkg-deb -x "$deb" "$stage/deb"
root="$stage/deb/usr"
for f in bin/tensorcal bin/tensorcal-cli bin/tensorcal-sim bin/tensorcal-report lib/tensorcal/libqwt.so.6 \
         share/applications/tensorcal.desktop share/metainfo/io.tensorcal.TensorCal.metainfo.xml \
         share/icons/hicolor/48x48/apps/tensorcal.png share/icons/hicolor/256x256/apps/tensorcal.png \
         share/icons/hicolor/scalable/apps/tensorcal.svg share/doc/tensorcal/copyright share/doc/tensorcal/LICENSE; do
    [ -e "$root/$f" ] || fail "the .deb lacks /usr/$f"
done
# Man pages: one per program, listed, and each must render (man -l, Debian package man-db).
command -v man >/dev/null || fail "man not found (Debian package man-db)"
for p in "${programs[@]}"; do
    page="$root/share/man/man1/$p.1.gz"
    [ -s "$page" ] || fail "the .deb lacks /usr/share/man/man1/$p.1.gz"
    text="$(MANWIDTH=80 man -l "$page" 2>&1)" || fail "man -l $p.1.gz failed: $text"
    grep -q "^NAME" <<<"$text" || fail "man -l $p.1.gz shows no NAME section: $(echo "$text" | head -3)"
    grep -q "$p" <<<"$text" || fail "man -l $p.1.gz does not name $p"
done
note "man pages: $(cd "$root/share/man/man1" && ls | tr '\n' ' ')"
for f in share/doc/tensorcal/README.md share/doc/tensorcal/CHANGELOG.md share/doc/tensorcal/docs/gui.md; do
    [ -e "$root/$f" ] || fail "the .deb lacks /usr/$f"
done
if command -v desktop-file-validate >/dev/null; then
    desktop-file-validate "$root/share/applications/tensorcal.desktop" || fail "desktop file invalid"
fi
if command -v appstreamcli >/dev/null; then
    appstreamcli validate --no-net "$root/share/metainfo/io.tensorcal.TensorCal.metainfo.xml" >/dev/null ||
        fail "AppStream metainfo invalid (appstreamcli validate --no-net)"
fi

# --- Run from the unpacked trees: the bundled Qwt must resolve through the RPATH ------------
run_checks() {  # $1 = prefix holding bin/ and lib/tensorcal/
    local prefix="$1" what="$2"
    local qwt
    qwt="$(env -u LD_LIBRARY_PATH ldd "$prefix/bin/tensorcal" | grep 'libqwt' || true)"
    echo "$qwt" | grep -q "$prefix/bin/../lib/tensorcal/libqwt.so.6\|$prefix/lib/tensorcal/libqwt.so.6" ||
        fail "$what: tensorcal does not load the bundled Qwt: ${qwt:-no libqwt in ldd}"
    env -u LD_LIBRARY_PATH ldd "$prefix/bin/tensorcal" | grep -q 'not found' &&
        fail "$what: unresolved libraries: $(env -u LD_LIBRARY_PATH ldd "$prefix/bin/tensorcal" | grep 'not found')"
    local v
    v="$(env -u LD_LIBRARY_PATH "$prefix/bin/tensorcal-cli" --version 2>&1)" ||
        fail "$what: tensorcal-cli --version failed: $v"
    echo "$v" | grep -q '^tensorcal-cli [0-9]' || fail "$what: unexpected tensorcal-cli --version output: $v"
    note "$what: $v"
    v="$(env -u LD_LIBRARY_PATH "$prefix/bin/tensorcal-sim" --version 2>&1)" ||
        fail "$what: tensorcal-sim --version failed: $v"
    v="$(env -u LD_LIBRARY_PATH QT_QPA_PLATFORM=offscreen timeout 20 "$prefix/bin/tensorcal-report" --version 2>&1)" ||
        fail "$what: tensorcal-report --version failed: $v"
    v="$(env -u LD_LIBRARY_PATH "$prefix/bin/tensorcal-cli" report 2>&1 || true)"
    echo "$v" | grep -q 'required' || fail "$what: tensorcal-cli report does not reach its argument check: $v"
    v="$(env -u LD_LIBRARY_PATH QT_QPA_PLATFORM=offscreen timeout 20 "$prefix/bin/tensorcal" --version 2>&1)" ||
        fail "$what: tensorcal --version failed: $v"
    note "$what: GUI starts and reports: $(echo "$v" | tail -1)"
}
run_checks "$root" ".deb"
mkdir -p "$stage/tgz"
tar -xzf "$tgz" -C "$stage/tgz"
run_checks "$(ls -d "$stage"/tgz/*/ | head -1 | sed 's#/$##')" ".tar.gz"

if [ "$install" = 1 ]; then
    [ "$(id -u)" = 0 ] || fail "--install needs root (dpkg -i)"
    dpkg -i "$deb" >"$out/dpkg-install.log" 2>&1 || { tail "$out/dpkg-install.log" >&2; fail "dpkg -i failed"; }
    v="$(/usr/bin/tensorcal-cli --version 2>&1)" || { dpkg -r tensorcal >/dev/null 2>&1; fail "installed tensorcal-cli --version failed: $v"; }
    note "installed: $v"
    dpkg -r tensorcal >/dev/null 2>&1 || fail "dpkg -r tensorcal failed"
fi
note "OK"
