#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Screenshots of the results views and page 1 of the report, for the README (a tool, not a test).
# Usage: tests/scripts/screenshots_results.sh BIN_DIR [OUT_DIR]
#   BIN_DIR  the build's bin/ (holding test_calib_flow)
#   OUT_DIR  where to put the PNGs (default: resources/screenshots of this checkout)
set -euo pipefail
bin=${1:?usage: screenshots_results.sh BIN_DIR [OUT_DIR]}
here=$(cd "$(dirname "$0")/../.." && pwd)
out=${2:-$here/resources/screenshots}
mkdir -p "$out"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export HOME=$work QT_QPA_PLATFORM=${QT_QPA_PLATFORM:-offscreen} TENSORCAL_SCREENSHOT_DIR=$work
"$bin/test_calib_flow" screenshots
for f in "$work"/results-*.png; do cp "$f" "$out/"; done
pdftoppm -png -r 60 -f 1 -l 1 "$work/report.pdf" "$work/page"
# pdftoppm pads the page number to the page count's width (page-1.png, page-01.png).
page=$(ls "$work"/page-*1.png | head -1)
cp "$page" "$out/report-page1.png"
ls -l "$out"/results-*.png "$out/report-page1.png"
