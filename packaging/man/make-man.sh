#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Writes one program's man page, gzipped as Debian wants it, from its own --help and --version
# (help2man, Debian package help2man). tensorcal-cli's page gets a section per command from
# `tensorcal-cli COMMAND --help`, so every option is on the one page. Run by the build
# (target tensorcal_man), never by hand:
#
#   packaging/man/make-man.sh PROGRAM NAME "ONE-LINE DESCRIPTION" OUT.1.gz
set -euo pipefail

[ $# -eq 4 ] || { sed -n '3,8p' "$0" >&2; exit 1; }
program="$1" name="$2" description="$3" out="$4"
command -v help2man >/dev/null ||
    { echo "make-man: help2man not found (Debian package help2man, packaging/deps/debian-packages.txt)" >&2; exit 1; }
[ -x "$program" ] || { echo "make-man: $program is not an executable" >&2; exit 1; }
# Run by its name from PATH, so the usage lines say "tensorcal-cli", not the build path.
PATH="$(cd "$(dirname "$program")" && pwd):$PATH"
program="$(basename "$program")"

work="$(mktemp -d "${TMPDIR:-/tmp}/make-man.XXXXXX")"
trap 'rm -rf "$work"' EXIT
# The GUI and the report writer need a Qt platform even for --help.
export QT_QPA_PLATFORM=offscreen
# A sanitizer build's leak report at exit would fail --help; the page needs only the text.
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"

# Text as roff that is shown as it is: backslashes escaped, no line read as a request.
verbatim() { sed -e 's/\\/\\e/g' -e "s/^\\([.']\\)/\\\\\\&\\1/"; }

include="$work/include.h2m"
{
    if [ "$name" = tensorcal-cli ]; then
        commands="$("$program" --help | awk '/^(SUBCOMMANDS|Subcommands):/ {on = 1; next} on && /^[^ ]/ {on = 0} on && /^  [a-z]/ {print $1}')"
        [ -n "$commands" ] || { echo "make-man: $program --help lists no SUBCOMMANDS" >&2; exit 1; }
        echo "[COMMANDS]"
        for c in $commands; do
            echo ".SS $c"
            echo ".nf"
            "$program" "$c" --help | verbatim
            echo ".fi"
        done
        echo "[EXIT STATUS]"
        echo "0: done (calibrate: the outcome is calibrated). 1: usage, or an output that would"
        echo "overwrite an input, a FIFO, a device or a link to a file descriptor. 2: bad input"
        echo "(the message names the file and line) or a cancelled calibration. 3: calibrate did"
        echo "not calibrate (not_identifiable, not_converged, made_worse; the calibration file is"
        echo "still written, with its outcome), export of a file that is not calibrated, or"
        echo "history diff with a limit that failed."
    fi
    echo "[SEE ALSO]"
    for other in tensorcal tensorcal-cli tensorcal-sim tensorcal-report; do
        [ "$other" = "$name" ] || echo ".BR $other (1),"
    done
    echo "and the manual in /usr/share/doc/tensorcal/docs/ (Help > Manual in tensorcal)."
} >"$include"

# The version string alone, so the page is named after the program ("TensorCal 0.2.0" would
# name the GUI's page TensorCal).
version="$("$program" --version 2>/dev/null | grep -oE '[0-9]+\.[0-9]+\.[0-9]+' | sed -n 1p || true)"
[ -n "$version" ] || { echo "make-man: $program --version prints no version" >&2; exit 1; }
help2man --no-info --section 1 --name "$description" --version-string "$version" \
    --include "$include" --output "$work/$name.1" "$program" ||
    { echo "make-man: help2man failed on $program" >&2; exit 1; }
grep -q '^\.SH DESCRIPTION\|^\.SH SYNOPSIS\|^\.SH OPTIONS\|^\.TP' "$work/$name.1" ||
    { echo "make-man: $work/$name.1 has no usage text (did $program --help print nothing?)" >&2; exit 1; }
gzip -9n -c "$work/$name.1" >"$out.tmp"
mv "$out.tmp" "$out"
