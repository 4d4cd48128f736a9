#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# One entry point for developers and CI.
#   packaging/dev.sh demo      install what is missing, build, start the GUI on its demo
#   packaging/dev.sh test      install what is missing, build, run the whole test suite
#   packaging/dev.sh sanitize  the test suite under AddressSanitizer + UBSan (preset asan)
#   packaging/dev.sh fuzz [S]  libFuzzer targets (clang): replay the corpora and a fixed-seed
#                              run (gating), then explore S seconds each (reported)
#   packaging/dev.sh setup     only install dependencies (Debian packages, Qwt for Qt6)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
jobs=$(nproc 2>/dev/null || echo 2)
qwt_prefix=${TENSORCAL_QWT_ROOT:-${XDG_CACHE_HOME:-$HOME/.cache}/tensorcal/qwt-6.3.0-qt6}
export TENSORCAL_QWT_ROOT=$qwt_prefix

as_root() { if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi; }

install_packages() {
  local list=("$@") missing=()
  for p in "${list[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "dev.sh: installing ${missing[*]}"
  as_root apt-get update -qq
  as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

system_qwt_qt6() {
  ls /usr/lib/*/libqwt-qt6.so /usr/lib/libqwt-qt6.so /usr/lib64/libqwt-qt6.so 2>/dev/null | grep -q . ||
    pkg-config --exists Qt6Qwt6 2>/dev/null
}

setup() {
  if command -v apt-get >/dev/null; then
    mapfile -t pkgs < <(grep -v '^#' packaging/deps/debian-packages.txt | grep -v '^$')
    install_packages "${pkgs[@]}"
  fi
  if ! system_qwt_qt6; then
    local t0=$SECONDS
    packaging/deps/build-qwt.sh "$qwt_prefix"
    [ $((SECONDS - t0)) -gt 5 ] && echo "dev.sh: Qwt built in $((SECONDS - t0)) s"
  fi
  return 0
}

build() {  # build PRESET
  cmake --preset "$1" >/dev/null
  cmake --build --preset "$1" -j "$jobs"
}

case "${1:-}" in
  setup) setup ;;
  demo)
    setup
    build default
    exec build/bin/tensorcal --demo
    ;;
  test)
    setup
    build default
    ctest --preset default
    ;;
  sanitize)
    setup
    build asan
    ctest --preset asan
    ;;
  fuzz)
    # Gating: every input of tests/fuzz/corpus/<name>/ (seeds and regression-* findings)
    # replayed once, then a fixed run (-seed=1 -runs=N, TENSORCAL_FUZZ_RUNS, default 20000):
    # the same inputs every time, so a failure is a reproducible regression (exit 1).
    # Reported, not gating: S seconds of random exploration per target (exit 2 on a finding,
    # left as crash-*/leak-*/timeout-* in the checkout). S = 0 skips the exploration.
    setup
    install_packages clang libclang-rt-14-dev
    cmake --preset fuzz >/dev/null
    targets=(fuzz_log fuzz_calfile fuzz_protocol fuzz_header fuzz_calvalidate fuzz_import)
    [ -n "${TENSORCAL_FUZZ_TARGETS:-}" ] && read -ra targets <<<"$TENSORCAL_FUZZ_TARGETS"
    cmake --build --preset fuzz -j "$jobs" --target "${targets[@]}"
    secs=${2:-60}
    runs=${TENSORCAL_FUZZ_RUNS:-20000}
    log=$(mktemp)
    trap 'rm -f "$log"' EXIT
    # finding LOG: what libFuzzer said, without its progress lines.
    finding() { grep -v '^#[0-9]' "$1" | tail -n 40 || true; }
    for name in "${targets[@]}"; do
      f=build-fuzz/bin/$name
      corpus=tests/fuzz/corpus/${name#fuzz_}
      inputs=("$corpus"/*)
      [ -f "${inputs[0]}" ] || { echo "dev.sh: FAILED: $name has no inputs in $corpus"; exit 1; }
      echo "dev.sh: $name: replaying ${#inputs[@]} corpus and regression inputs"
      if ! "$f" "${inputs[@]}" >"$log" 2>&1; then
        finding "$log"
        echo "dev.sh: FAILED: $name on a corpus or regression input (gating)"
        exit 1
      fi
      work=$(mktemp -d)
      cp -r "$corpus/." "$work/"
      echo "dev.sh: $name: -seed=1 -runs=$runs"
      if ! "$f" -seed=1 -runs="$runs" -print_final_stats=1 "$work" >"$log" 2>&1; then
        finding "$log"
        rm -rf "$work"
        echo "dev.sh: FAILED: $name in the fixed run (-seed=1 -runs=$runs; gating)"
        exit 1
      fi
      grep -E '^stat::number_of_executed_units' "$log" || true
      rm -rf "$work"
    done
    explore=0
    if [ "$secs" -gt 0 ]; then
      for name in "${targets[@]}"; do
        work=$(mktemp -d)
        cp -r "tests/fuzz/corpus/${name#fuzz_}/." "$work/"
        echo "dev.sh: $name: exploring for $secs s (reported, not gating)"
        if ! "build-fuzz/bin/$name" -max_total_time="$secs" -print_final_stats=1 "$work" >"$log" 2>&1; then
          finding "$log"
          echo "dev.sh: NOT GATING: $name found an input while exploring"
          explore=2
        else
          tail -n 3 "$log"
        fi
        rm -rf "$work"
      done
    fi
    exit "$explore"
    ;;
  *)
    sed -n '2,9p' "$0"
    exit 1
    ;;
esac
