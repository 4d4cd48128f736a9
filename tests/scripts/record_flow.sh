#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# A tool, not a test: records the README's screenshots of the whole flow (simulated device on
# a pty -> live acquisition and guided procedure -> calibration) under Xvfb, by running the
# end-to-end test test_e2e_sim with TENSORCAL_RECORD_DIR set. Frames are PNGs under 300 KB.
#
#   tests/scripts/record_flow.sh [BUILD_DIR] [OUT_DIR]
#   defaults: build/ and resources/screenshots/; TENSORCAL_RECORD_SPEED (default 20) sets how
#   much faster than real time the simulated turntable runs while recording.
set -euo pipefail
repo="$(cd "$(dirname "$0")/../.." && pwd)"
build="${1:-$repo/build}"
out="${2:-$repo/resources/screenshots}"
fail() { echo "record_flow: $*" >&2; exit 1; }
test_bin="$build/bin/test_e2e_sim"
[ -x "$test_bin" ] || fail "$test_bin not built (cmake --build $build --target test_e2e_sim tensorcal-sim)"
[ -x "$build/bin/tensorcal-sim" ] || fail "$build/bin/tensorcal-sim not built"
command -v xvfb-run >/dev/null || fail "xvfb-run missing (Debian: xvfb, xauth)"

frames="$(mktemp -d)"
trap 'rm -rf "$frames"' EXIT
export TENSORCAL_RECORD_DIR="$frames"
export HOME="$frames/home"  # a clean settings and journal location
mkdir -p "$HOME"
# -a picks a free display; 24-bit screen so the plots' colours are kept.
xvfb-run -a -s "-screen 0 1280x800x24" env QT_QPA_PLATFORM=xcb \
    "$test_bin" guidedProcedureRecoversTheTruth >"$frames/test.log" 2>&1 ||
    { tail -20 "$frames/test.log" >&2; fail "the recorded run failed (see above)"; }

ls "$frames"/flow-*.png >/dev/null 2>&1 || fail "no frames were written"
mkdir -p "$out"
rm -f "$out"/flow-*.png
# Keep a short sequence: every other acquisition frame (at most 6), the guide and the result.
mapfile -t acq < <(ls "$frames"/flow-acquire-*.png | sort)
keep=()
for ((i = 0; i < ${#acq[@]} && ${#keep[@]} < 6; i += 2)); do keep+=("${acq[$i]}"); done
keep+=("$frames/flow-guide-done.png" "$frames/flow-calibrated.png")
n=0
for f in "${keep[@]}"; do
    [ -f "$f" ] || continue
    n=$((n + 1))
    name="$(basename "$f" .png | sed 's/^flow-//')"
    dest="$out/flow-$(printf %02d "$n")-${name%-[0-9][0-9]}.png"
    cp "$f" "$dest"
    size=$(stat -c %s "$dest")
    if [ "$size" -gt 300000 ] && command -v pngquant >/dev/null; then
        pngquant --force --quality 60-90 --output "$dest" "$f"
        size=$(stat -c %s "$dest")
    fi
    [ "$size" -le 300000 ] || fail "$dest is $((size / 1024)) KB (> 300 KB); install pngquant"
    echo "record_flow: $dest ($((size / 1024)) KB)"
done
echo "record_flow: $n frames in $out"
