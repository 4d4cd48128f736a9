#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Mutation report (not gating): each mutant in tests/mutation/mutants.txt is a named edit of
# one decision in core (outcome rules, robust weights, outlier threshold, export outcome,
# journal, number parsing, log header keys). For each: apply it to a copy of the sources,
# rebuild only the test binaries named, run them; a mutant the tests do not fail "survived"
# (a missing test). The checkout is never edited: the copy is build-mutation/src, whose
# build shares ccache with build/ (same relative paths), so a mutant costs one object file,
# the core library and its tests' links.
#   tests/mutation/run.sh [NAME_REGEX]     all mutants, or those whose name matches
# Prints one line per mutant (killed / SURVIVED / NOT APPLIED / NOT BUILT) and a summary;
# exits 1 if any mutant survived, did not apply or did not build. On 2 shared cores: about
# 6 minutes for the first build of the copy, then 20 s to a minute per mutant.
set -uo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
filter=${1:-.}
list=$root/tests/mutation/mutants.txt
copy=$root/build-mutation/src
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$(dirname "$root")}
export TENSORCAL_QWT_ROOT=${TENSORCAL_QWT_ROOT:-$HOME/.cache/tensorcal/qwt-6.3.0-qt6}
jobs=${TENSORCAL_MUTATION_JOBS:-2}

# The copy: the checkout's sources as they are now (tracked and new files, no builds).
mkdir -p "$copy"
(cd "$root" && tar --exclude='./build*' --exclude='./.git' --exclude='./out' -cf - .) |
  (cd "$copy" && tar -xf -) || { echo "mutation: cannot copy the sources"; exit 1; }
cd "$copy" || exit 1
# tar kept the checkout's times: a file a killed run left mutated would look older than its
# mutant's object. Every file the list mutates is touched, so it is rebuilt from the original.
grep -v '^#' "$list" | awk -F'|' 'NF > 2 { gsub(/ /, "", $2); print $2 }' | sort -u |
  while read -r f; do touch "$copy/$f"; done
# The files the mutants edit (and log_rows.cpp, number_cell.h's one user) compile at -O0 in
# this copy: a mutant then costs a quick compile instead of minutes of -O3 on Eigen and Ceres
# templates. The verdicts do not depend on the optimisation level.
mutated=$(grep -v '^#' "$list" | awk -F'|' 'NF > 2 { gsub(/ /, "", $2); print $2 }' | sort -u |
  grep '^core/src/.*\.cpp$' | sed 's|^core/||' | tr '\n' ' ')
printf '\nset_source_files_properties(%s src/io/log_rows.cpp PROPERTIES COMPILE_OPTIONS -O0)\n' \
  "$mutated" >>core/CMakeLists.txt
if [ ! -f build/CMakeCache.txt ]; then
  cmake --preset default -DTENSORCAL_BUILD_UI=OFF -DCMAKE_CXX_COMPILER_LAUNCHER=ccache \
    -DCMAKE_C_COMPILER_LAUNCHER=ccache >build-configure.log 2>&1 ||
    { tail -20 build-configure.log; echo "mutation: configure failed"; exit 1; }
fi

# Every test binary any mutant names, built once unmutated: each must pass as it is.
mapfile -t all_targets < <(grep -v '^#' "$list" | grep -v '^$' | awk -F'|' '{ print $4 }' |
  tr ',' '\n' | sed 's/^ *//; s/ *$//' | sort -u)
echo "mutation: building ${all_targets[*]} (unmutated)"
nice cmake --build build -j "$jobs" --target "${all_targets[@]}" >build.log 2>&1 ||
  { tail -30 build.log; echo "mutation: the unmutated build failed"; exit 1; }
# Each target with each filter the mutants use (a failing test outside them does not count).
while IFS='|' read -r t f; do
  build/bin/"$t" --gtest_brief=1 --gtest_filter="$f" >run.log 2>&1 ||
    { tail -20 run.log; echo "mutation: $t ($f) fails unmutated: fix that first"; exit 1; }
done < <(grep -v '^#' "$list" | awk -F'|' 'NF > 3 {
  f = $5; gsub(/ /, "", f); if (f == "") f = "*"
  n = split($4, ts, ","); for (i = 1; i <= n; ++i) { gsub(/ /, "", ts[i]); print ts[i] "|" f } }' | sort -u)

killed=0 survived=0 broken=0 total=0
survivors=()
while IFS='|' read -r name file expr targets filter_tests; do
  name=$(echo "$name" | xargs)
  [ -z "$name" ] || [[ $name == \#* ]] && continue
  [[ $name =~ $filter ]] || continue
  file=$(echo "$file" | xargs)
  targets=$(echo "$targets" | tr ',' ' ')
  filter_tests=$(echo "${filter_tests:-*}" | xargs)
  total=$((total + 1))
  cp "$root/$file" "$copy/$file"  # the original, whatever the previous mutant did
  perl -0pi -e "$expr" "$copy/$file"
  if cmp -s "$root/$file" "$copy/$file"; then
    printf '%-34s NOT APPLIED (the pattern no longer matches %s)\n' "$name" "$file"
    broken=$((broken + 1))
    survivors+=("$name (not applied)")
    continue
  fi
  # shellcheck disable=SC2086
  if ! nice cmake --build build -j "$jobs" --target $targets >build.log 2>&1; then
    # A mutant that does not compile tests nothing (an unused variable under -Werror): the
    # mutant is to be fixed, so it counts with the ones not applied.
    printf '%-34s NOT BUILT (the mutant does not compile: %s)\n' "$name" \
      "$(grep -m1 'error:' build.log | sed 's/.*error: //' | cut -c1-80)"
    broken=$((broken + 1))
    survivors+=("$name (not built)")
    cp "$root/$file" "$copy/$file"
    continue
  fi
  caught=
  for t in $targets; do
    if ! timeout 600 build/bin/"$t" --gtest_brief=1 --gtest_filter="$filter_tests" >run.log 2>&1; then
      caught=$t
      break
    fi
  done
  if [ -n "$caught" ]; then
    first=$(grep -m1 -E '^\[  FAILED  \]' run.log | sed 's/^\[  FAILED  \] //')
    printf '%-34s killed by %s %s\n' "$name" "$caught" "${first:+($first)}"
    killed=$((killed + 1))
  else
    printf '%-34s SURVIVED (%s)\n' "$name" "$targets"
    survived=$((survived + 1))
    survivors+=("$name")
  fi
  cp "$root/$file" "$copy/$file"
done <"$list"
# The copy ends unmutated, so the next run starts from a clean build.
echo "mutation: $total mutants: $killed killed, $survived survived, $broken not applied or not built"
[ ${#survivors[@]} -eq 0 ] || printf 'mutation: survivor: %s\n' "${survivors[@]}"
[ $((survived + broken)) -eq 0 ]
