#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The documentation as a user meets it: the README stays an introduction (at most 300 lines,
# with the two commands CI and new users run), every relative link and image in README.md,
# CHANGELOG.md and docs/*.md resolves (files and #anchors, as GitHub makes them from
# headings), every page and image of docs/ is compiled into the programs (Help > Manual),
# the programs, benchmarks, scripts and benchmark filters docs/performance.md names exist,
# and no file of the tree speaks of the work's history (the words issue, session or stop
# followed by a number).
#   tests/scripts/test_docs.sh BIN_DIR TESTS_DIR
set -euo pipefail
root="$(cd "${2:?usage: test_docs.sh BIN_DIR TESTS_DIR}/.." && pwd)"
fail() { echo "test_docs: FAIL: $*" >&2; exit 1; }

readme="$root/README.md"
[ -f "$readme" ] || fail "no README.md in $root"
lines=$(wc -l <"$readme")
[ "$lines" -le 300 ] || fail "README.md has $lines lines (at most 300: the reference goes to docs/)"
grep -qx '    packaging/dev.sh demo' "$readme" || fail "README.md lacks the command 'packaging/dev.sh demo'"
grep -qx '    packaging/dev.sh test' "$readme" || fail "README.md lacks the command 'packaging/dev.sh test' (CI runs it)"
for page in gui cli method lab formats performance architecture troubleshooting; do
    [ -s "$root/docs/$page.md" ] || fail "docs/$page.md is missing"
done
grep -q '^## Robust fitting and outliers' "$root/docs/method.md" ||
    fail "docs/method.md lacks its 'Robust fitting and outliers' section"

python3 - "$root" <<'PY'
import glob, os, re, sys
root = sys.argv[1]
errors = []

def slug(heading):
    s = re.sub(r'`', '', heading.strip().lower())
    s = re.sub(r'[^\w\- ]', '', s)
    return s.replace(' ', '-')

def prose(path):
    """The lines of a Markdown file outside code blocks, inline code removed."""
    out, fenced = [], False
    for n, line in enumerate(open(path, encoding='utf-8'), 1):
        if line.lstrip().startswith('```'):
            fenced = not fenced
            continue
        if fenced or line.startswith('    ') or line.startswith('\t'):
            continue
        out.append((n, re.sub(r'`[^`]*`', '', line)))
    return out

def anchors(path):
    seen, out = {}, set()
    for _, line in prose(path):
        m = re.match(r'#{1,6} (.*)', line)
        if m:
            s = slug(m.group(1))
            k = seen.get(s, 0)
            out.add(s if k == 0 else f'{s}-{k}')
            seen[s] = k + 1
    return out

pages = [os.path.join(root, 'README.md'), os.path.join(root, 'CHANGELOG.md')] + \
        sorted(glob.glob(os.path.join(root, 'docs', '*.md')))
links = 0
for page in pages:
    if not os.path.exists(page):
        errors.append(f'{os.path.relpath(page, root)} is missing')
        continue
    for n, line in prose(page):
        for target in re.findall(r'\]\(([^)\s]+)\)', line):
            if re.match(r'[a-z]+:', target):
                continue  # a web address
            links += 1
            where = f'{os.path.relpath(page, root)}:{n}'
            path, _, anchor = target.partition('#')
            dest = os.path.normpath(os.path.join(os.path.dirname(page), path)) if path else page
            if not os.path.exists(dest):
                errors.append(f'{where}: {target}: no file {os.path.relpath(dest, root)}')
            elif anchor and dest.endswith('.md') and anchor not in anchors(dest):
                errors.append(f'{where}: {target}: no heading #{anchor} in {os.path.relpath(dest, root)}')
if links < 20:
    errors.append(f'only {links} relative links found in README.md and docs/: the check is not reading them')

# Every docs page and every image the docs show is in the programs' resources.
qrc = open(os.path.join(root, 'resources', 'tensorcal.qrc'), encoding='utf-8').read()
aliases = set(re.findall(r'alias="([^"]+)"', qrc))
for page in glob.glob(os.path.join(root, 'docs', '*.md')):
    name = 'docs/' + os.path.basename(page)
    if name not in aliases:
        errors.append(f'resources/tensorcal.qrc lacks {name} (Help > Manual could not open it)')
    for _, line in prose(page):
        for img in re.findall(r'!\[[^\]]*\]\(\.\./([^)\s]+)\)', line):
            if img not in aliases:
                errors.append(f'resources/tensorcal.qrc lacks {img}, which {name} shows')

# What docs/performance.md tells the reader to run exists.
perf = open(os.path.join(root, 'docs', 'performance.md'), encoding='utf-8').read()
programs = set(re.findall(r'add_executable\(([\w-]+)', open(os.path.join(root, 'app', 'CMakeLists.txt')).read()))
sources = {os.path.splitext(os.path.basename(p))[0]: p for p in glob.glob(os.path.join(root, 'tests', '**', '*.cpp'), recursive=True)}
named = 0
for line in perf.splitlines():
    for binary in re.findall(r'build/bin/([\w-]+)', line):
        named += 1
        if binary not in programs and binary not in sources:
            errors.append(f'docs/performance.md names build/bin/{binary}: no such program, test or benchmark')
        for flt in re.findall(r"--benchmark_filter='?([^'\s`]+)", line):
            if binary in sources:
                fns = re.findall(r'void (BM_\w+)\(', open(sources[binary]).read())
                if not any(re.search(flt, f) for f in fns):
                    errors.append(f'docs/performance.md: --benchmark_filter={flt} matches no benchmark of {binary}')
    for path in re.findall(r'\b((?:tests|packaging)/[\w./-]+\.(?:py|sh|cmake))', line):
        named += 1
        if not os.path.exists(os.path.join(root, path)):
            errors.append(f'docs/performance.md names {path}, which does not exist')
if named < 5:
    errors.append(f'docs/performance.md names only {named} commands: each figure needs the command that reproduces it')

if errors:
    print('\n'.join(errors), file=sys.stderr)
    sys.exit(1)
print(f'test_docs: {links} links, {named} commands checked')
PY

# No history of the work in the tree (docs, comments, tests): say what is checked and why.
pattern='\b(session|stop|issue)s? [0-9]+'
if git -C "$root" rev-parse --is-inside-work-tree >/dev/null 2>&1; then
    hits="$(git -C "$root" grep -nIE -i "$pattern" || true)"
else
    hits="$(grep -rnIE -i --exclude-dir=build --exclude-dir=.git "$pattern" "$root" || true)"
fi
[ -z "$hits" ] || fail "the tree speaks of the work's history; reword to say what is checked and why:
$hits"
echo "test_docs: OK (README.md: $lines lines)"
