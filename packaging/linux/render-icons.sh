#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Renders resources/icons/tensorcal.svg to the PNG sizes installed under share/icons/hicolor.
# Needs rsvg-convert (Debian: librsvg2-bin). The PNGs are committed; rerun after editing the SVG.
set -euo pipefail
icons="$(cd "$(dirname "$0")/../../resources/icons" && pwd)"
command -v rsvg-convert >/dev/null || { echo "render-icons: rsvg-convert missing (apt-get install librsvg2-bin)" >&2; exit 1; }
for size in 16 24 32 48 64 128 256 512; do
    rsvg-convert -w "$size" -h "$size" "$icons/tensorcal.svg" -o "$icons/tensorcal-$size.png"
done
echo "render-icons: wrote $icons/tensorcal-{16..512}.png"
