#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Build Qwt 6.3.0 for Qt6 into a cached prefix (outside the source tree), once.
# Usage: build-qwt.sh PREFIX
set -euo pipefail
prefix=${1:?usage: build-qwt.sh PREFIX}
here=$(cd "$(dirname "$0")" && pwd)
if [ -f "$prefix/.tensorcal-qwt-ok" ]; then exit 0; fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cache=$(dirname "$prefix")/src
"$here/fetch-qwt.sh" "$cache"
tar -xjf "$cache/qwt_6.3.0.orig.tar.bz2" -C "$work"
src=$(find "$work" -maxdepth 1 -type d -name 'qwt*' | head -n1)
cfg="$src/qwtconfig.pri"
# qwtconfig.pri sets QWT_INSTALL_PREFIX itself; a qmake argument does not override it.
sed -i -E "s|^(\s*QWT_INSTALL_PREFIX\s*=).*|\1 $prefix|" "$cfg"
sed -i -E 's|^(\s*QWT_CONFIG\s*\+=\s*QwtDesigner)|#\1|; s|^(\s*QWT_CONFIG\s*\+=\s*QwtExamples)|#\1|; s|^(\s*QWT_CONFIG\s*\+=\s*QwtPlayground)|#\1|; s|^(\s*QWT_CONFIG\s*\+=\s*QwtTests)|#\1|; s|^(\s*QWT_CONFIG\s*\+=\s*QwtOpenGL)|#\1|' "$cfg"
qmake=$(command -v qmake6 || echo /usr/lib/qt6/bin/qmake)
(cd "$src" && "$qmake" qwt.pro >/dev/null && make -j"$(nproc)" >"$work/build.log" 2>&1 && make install >/dev/null) ||
  { tail -n 40 "$work/build.log" >&2; echo "build-qwt: Qwt build failed" >&2; exit 1; }
touch "$prefix/.tensorcal-qwt-ok"
echo "build-qwt: installed into $prefix"
