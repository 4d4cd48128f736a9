#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Screenshots of the Acquire tab for the README, under Xvfb (a tool, not a test).
#   tests/scripts/screenshots_acquisition.sh BIN_DIR [OUT_DIR]
# 1. acquire-demo.png      the demo 25 s in: live plots scrolling, the guide mid-procedure
# 2. acquire-recovery.png  the next start after a killed session: the recovery offer
# 3. acquire-enough.png    the demo at 10x, plan complete: "Enough data"
set -euo pipefail
BIN=${1:?usage: $0 BIN_DIR [OUT_DIR]}
OUT=${2:-$(cd "$(dirname "$0")/../.." && pwd)/resources/screenshots}
mkdir -p "$OUT"
for tool in xvfb-run import convert; do
    command -v "$tool" > /dev/null || { echo "missing $tool (apt-get install xvfb imagemagick)" >&2; exit 1; }
done
HOME=$(mktemp -d)  # fresh settings and journal folder
export HOME
trap 'rm -rf "$HOME"' EXIT

export OUT BIN

# (xvfb-run is a sh script: the helper is defined inside the session's bash.)
xvfb-run -a -s "-screen 0 1400x900x24" bash -c '
    set -e
    shot() {  # window-sized crop of the root window, palette PNG to stay small
        import -window root "$HOME/raw.png"
        convert "$HOME/raw.png" -crop 1280x820+0+0 +repage -strip PNG8:"$OUT/$1"
        echo "$OUT/$1 $(stat -c %s "$OUT/$1") bytes"
    }
    "$BIN/tensorcal" --demo & app=$!
    sleep 25; shot acquire-demo.png
    kill -9 $app; wait $app 2>/dev/null || true   # a crash: the journal stays open
    TENSORCAL_DEMO_SPEED=10 "$BIN/tensorcal" & app=$!
    sleep 4; shot acquire-recovery.png
    kill $app; wait $app 2>/dev/null || true
    TENSORCAL_DEMO_SPEED=10 "$BIN/tensorcal" --demo & app=$!
    sleep 27; shot acquire-enough.png
    kill $app; wait $app 2>/dev/null || true
'
