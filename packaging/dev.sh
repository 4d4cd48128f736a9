#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# One entry point for developers and CI.
#   packaging/dev.sh demo      install what is missing, build, start the GUI on its demo
#   packaging/dev.sh test      install what is missing, build, run the whole test suite
#   packaging/dev.sh sanitize  the test suite under AddressSanitizer + UBSan (preset asan)
#   packaging/dev.sh fuzz [S]  build the libFuzzer targets with clang and run each S seconds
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
    setup
    install_packages clang libclang-rt-14-dev
    cmake --preset fuzz >/dev/null
    cmake --build --preset fuzz -j "$jobs" --target fuzz_log fuzz_calfile fuzz_protocol fuzz_header fuzz_calvalidate fuzz_import
    secs=${2:-60}
    for f in build-fuzz/bin/fuzz_*; do
      name=$(basename "$f")
      corpus=$(mktemp -d)
      cp -r "tests/fuzz/corpus/${name#fuzz_}/." "$corpus/" 2>/dev/null || true
      echo "dev.sh: $name for $secs s"
      if ! "$f" -max_total_time="$secs" -print_final_stats=1 "$corpus" >"$corpus.log" 2>&1; then
        grep -v '^#[0-9]' "$corpus.log" | tail -n 40  # the finding, without progress lines
        rm -rf "$corpus" "$corpus.log"
        exit 1
      fi
      tail -n 3 "$corpus.log"
      rm -rf "$corpus" "$corpus.log"
    done
    ;;
  *)
    sed -n '2,8p' "$0"
    exit 1
    ;;
esac
