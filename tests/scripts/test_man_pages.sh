#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The man pages the build generates (target tensorcal_man, help2man) for every program built:
# each exists, `man -l` renders it with its NAME, SYNOPSIS or usage and the program's version,
# and tensorcal-cli's page has a section for every command its --help lists, with that
# command's own options. Missing pages fail: the .deb installs them.
#   tests/scripts/test_man_pages.sh BIN_DIR TESTS_DIR
set -euo pipefail
bin="$(cd "${1:?usage: test_man_pages.sh BIN_DIR TESTS_DIR}" && pwd)"
man_dir="$bin/../man"
fail() { echo "test_man_pages: FAIL: $*" >&2; exit 1; }
command -v man >/dev/null || fail "man not found (Debian package man-db, packaging/deps/debian-packages.txt)"

programs=(tensorcal-cli tensorcal-sim)  # always built
for p in tensorcal tensorcal-report; do [ -x "$bin/$p" ] && programs+=("$p"); done
export QT_QPA_PLATFORM=offscreen

for p in "${programs[@]}"; do
    [ -x "$bin/$p" ] || fail "$bin/$p is not built"
    page="$man_dir/$p.1.gz"
    [ -s "$page" ] || fail "no man page $page (build the target tensorcal_man; help2man must be installed)"
    text="$(MANWIDTH=100 man -l "$page" 2>&1)" || fail "man -l $page failed: $text"
    [ -n "$text" ] || fail "man -l $page printed nothing"
    grep -q '^NAME' <<<"$text" || fail "$p.1: no NAME section"
    grep -q "$p - " <<<"$(sed -n '/^NAME/,/^[A-Z]/p' <<<"$text")" || fail "$p.1: NAME does not say '$p - ...'"
    grep -qi 'usage\|^SYNOPSIS' <<<"$text" || fail "$p.1: no usage or SYNOPSIS"
    version="$("$bin/$p" --version 2>/dev/null | grep -oE '[0-9]+\.[0-9]+\.[0-9]+' | sed -n 1p)"
    [ -n "$version" ] || fail "$p --version prints no version"
    grep -q "$version" <<<"$text" || fail "$p.1 does not carry version $version ($p was rebuilt after the page?)"
    grep -q '^SEE ALSO' <<<"$text" || fail "$p.1: no SEE ALSO section"
done

# tensorcal-cli: one section per command, each with an option of that command's own --help.
cli_text="$(MANWIDTH=100 man -l "$man_dir/tensorcal-cli.1.gz")"
commands="$("$bin/tensorcal-cli" --help | awk '/^(SUBCOMMANDS|Subcommands):/ {on = 1; next} on && /^[^ ]/ {on = 0} on && /^  [a-z]/ {print $1}')"
[ "$(echo "$commands" | wc -w)" -ge 8 ] || fail "tensorcal-cli --help lists too few commands: $commands"
grep -q '^COMMANDS' <<<"$cli_text" || fail "tensorcal-cli.1: no COMMANDS section"
grep -q '^EXIT STATUS' <<<"$cli_text" || fail "tensorcal-cli.1: no EXIT STATUS section"
for c in $commands; do
    section="$(echo "$cli_text" | awk -v c="$c" '/^COMMANDS/ {in_cmds = 1; next}
        in_cmds && /^[A-Z]/ {in_cmds = 0; on = 0}
        in_cmds && $0 == "   " c {on = 1; next}
        in_cmds && /^   [a-z]/ {on = 0}
        on')"
    [ -n "$section" ] || fail "tensorcal-cli.1 has no section for the command $c"
    opt="$("$bin/tensorcal-cli" "$c" --help | grep -oE -- '--[a-z][a-z-]+' | grep -v -- '--help' | sed -n 1p || true)"
    [ -z "$opt" ] || grep -q -- "$opt" <<<"$section" || fail "tensorcal-cli.1: the $c section lacks its option $opt"
done
echo "test_man_pages: OK (${programs[*]}; tensorcal-cli commands: $(echo $commands))"
