#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# `tensorcal --help` and `--version` with no display (no DISPLAY, no WAYLAND_DISPLAY, no
# QT_QPA_PLATFORM): they print and exit 0 instead of aborting for want of a screen.
# Args: BIN_DIR TESTS_DIR.
set -euo pipefail
bin="${1:?bin dir}"
if [ ! -x "$bin/tensorcal" ] && [ "${TENSORCAL_SANITIZED:-0}" = 1 ]; then
  echo "note: the GUI is not in this build (sanitizer preset: core and CLI only); skipped"
  exit 0
fi
fail() { echo "test_gui_info: FAIL: $*" >&2; exit 1; }
headless() { env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM timeout 20 "$bin/tensorcal" "$@"; }

out="$(headless --help 2>&1)" || fail "--help exited with $?: $out"
grep -q -- "--demo" <<<"$out" || fail "--help does not list --demo: $out"
grep -q -- "--lang" <<<"$out" || fail "--help does not list --lang: $out"
out="$(headless --version 2>&1)" || fail "--version exited with $?: $out"
grep -Eq "TensorCal [0-9]+\.[0-9]+" <<<"$out" || fail "--version says: $out"
echo "tensorcal --help and --version work with no display"
