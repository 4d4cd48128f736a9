#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Hostile CSV dialects for import: time units from the column name or refused when they
# contradict it, non-finite rates, a UTF-8 BOM, CR-only line ends, headers wider than the log
# reader's 4096 columns, a baseline no reader takes. Args: BIN_DIR TESTS_DIR
set -u
bin=$(cd "$1" && pwd)/tensorcal-cli
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fails=0 checks=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
# AddressSanitizer reserves terabytes of address space for its shadow memory: under the
# sanitizer preset the memory limit goes (as in test_hostile_inputs.sh).
vmem=1048576
[ "${TENSORCAL_SANITIZED:-0}" = 1 ] && vmem=unlimited
run() {
  local want=$1; shift
  checks=$((checks + 1))
  (ulimit -v "$vmem" 2>/dev/null; exec timeout -k 1 20 "$@") >"$work/out" 2>&1
  local got=$?
  [ "$got" -eq "$want" ] || { fail "exit $got (want $want; 124 = a hang): $*"; sed 's/^/  | /' "$work/out" | head -5; }
}
contains() {
  [ -s "$work/out" ] || fail "empty output (wanted '$1')"
  grep -qF -- "$1" "$work/out" || { fail "output lacks '$1'"; sed 's/^/  | /' "$work/out" | head -3; }
}
# last_t LOG: the t of the last row.
last_t() { tail -1 "$1" | cut -d, -f1; }

# --time stamp_ms: 10 ms is 0.01 s; --time-unit s contradicts the name.
printf 'stamp_ms,mx_uT,my_uT,mz_uT\n0,40,20,5\n10,40,20,5\n' >"$work/ms.csv"
run 0 "$bin" import "$work/ms.csv" -o "$work/ms-log.csv" --time stamp_ms -q
[ "$(last_t "$work/ms-log.csv")" = 0.01 ] || fail "stamp_ms 10 read as $(last_t "$work/ms-log.csv") s"
run 2 "$bin" import "$work/ms.csv" -o "$work/x.csv" --time stamp_ms --time-unit s -q
contains "--time-unit s contradicts the time column 'stamp_ms', which says ms"
run 0 "$bin" import "$work/ms.csv" -o "$work/ms-log.csv" --time stamp_ms --time-unit ms -q
[ "$(last_t "$work/ms-log.csv")" = 0.01 ] || fail "stamp_ms with --time-unit ms"
printf 'stamp_us,mx_uT,my_uT,mz_uT\n0,40,20,5\n2500,40,20,5\n' >"$work/us.csv"
run 0 "$bin" import "$work/us.csv" -o "$work/us-log.csv" --time stamp_us -q
[ "$(last_t "$work/us-log.csv")" = 0.0025 ] || fail "stamp_us 2500 read as $(last_t "$work/us-log.csv") s"
# An auto-detected t_s with --time-unit ms: refused; a plain t takes --time-unit.
printf 't_s,mx_uT,my_uT,mz_uT\n0,40,20,5\n10,40,20,5\n' >"$work/ts.csv"
run 2 "$bin" import "$work/ts.csv" -o "$work/x.csv" --time-unit ms -q
contains "--time-unit ms contradicts the time column 't_s', which says s"
printf 't,mx_uT,my_uT,mz_uT\n0,40,20,5\n10,40,20,5\n' >"$work/t.csv"
run 0 "$bin" import "$work/t.csv" -o "$work/t-log.csv" --time-unit ms -q
[ "$(last_t "$work/t-log.csv")" = 0.01 ] || fail "t with --time-unit ms"

# --rate-Hz: inf, nan, 0 and -5 are refused as usage errors, naming the option.
printf 'mx_uT,my_uT,mz_uT\n40,20,5\n40,20,5\n' >"$work/norate.csv"
for r in inf nan; do
  run 1 "$bin" import "$work/norate.csv" -o "$work/x.csv" --rate-Hz "$r" -q
  contains "--rate-Hz: '$r' is not a finite number"
done
for r in 0 -5; do
  run 1 "$bin" import "$work/norate.csv" -o "$work/x.csv" --rate-Hz "$r" -q
  contains "--rate-Hz must be a finite sample rate > 0 Hz"
done
run 0 "$bin" import "$work/norate.csv" -o "$work/x.csv" --rate-Hz 4 -q
[ "$(last_t "$work/x.csv")" = 0.25 ] || fail "--rate-Hz 4: t = $(last_t "$work/x.csv")"

# One clock: --rate-Hz with a time column, or --time-unit without one, is refused.
run 2 "$bin" import "$work/t.csv" -o "$work/x.csv" --rate-Hz 100 -q
contains "the sample rate 100 Hz and the time column 't' are two clocks"
run 2 "$bin" import "$work/norate.csv" -o "$work/x.csv" --rate-Hz 4 --time-unit ms -q
contains "a time unit is given but there is no time column (t = row / 4 Hz)"

# A UTF-8 BOM and CR-only line ends (old spreadsheet exports) read like LF files.
printf '\xef\xbb\xbft,mx_uT,my_uT,mz_uT\r0,40,20,5\r0.1,40,20.2166,5\r' >"$work/bomcr.csv"
run 0 "$bin" import "$work/bomcr.csv" -o "$work/bomcr-log.csv"
contains "wrote 2 samples"
tail -1 "$work/bomcr-log.csv" | grep -qx '0.1,40000,20216.6,5000' || fail "CR-only rows misread"
printf '\xef\xbb\xbft,mx_uT,my_uT,mz_uT\r\n0,40,20,5\r\n' >"$work/bomcrlf.csv"
run 0 "$bin" import "$work/bomcrlf.csv" -o "$work/x.csv"
contains "wrote 1 samples"

# Wide headers: 4096 columns (the log reader's limit) import, 4097 and 150 000 are refused at
# once with the reader's words; the duplicate check is linear (150 000 distinct names).
wide() { { printf 't,mx_uT,my_uT,mz_uT'; seq -f ',x%g' 1 "$1" | tr -d '\n'; echo
           printf '0,40,20,5'; seq 1 "$1" | sed 's/.*/,0/' | tr -d '\n'; echo; } >"$2"; }
wide 4092 "$work/w4096.csv"
run 0 "$bin" import "$work/w4096.csv" -o "$work/x.csv" -q
wide 4093 "$work/w4097.csv"
run 2 "$bin" import "$work/w4097.csv" -o "$work/x.csv" -q
contains "w4097.csv:1: 4097 columns in the header; at most 4096 are read"
{ printf 't,mx_uT,my_uT,mz_uT'; seq -f ',x%g' 1 150000 | tr -d '\n'; echo; echo '0,40,20,5'; } >"$work/w150k.csv"
run 2 "$bin" import "$work/w150k.csv" -o "$work/x.csv" -q
contains "150004 columns in the header; at most 4096 are read"
printf 't,mx_uT,my_uT,mz_uT,a,b,a\n0,40,20,5,1,2,3\n' >"$work/dup.csv"
run 2 "$bin" import "$work/dup.csv" -o "$work/x.csv" -q
contains "dup.csv:1: column 'a' appears twice"

# A baseline no reader takes is refused before anything is written.
printf 't,b1x_nT,b1y_nT,b1z_nT,b2x_nT,b2y_nT,b2z_nT,b3x_nT,b3y_nT,b3z_nT,b4x_nT,b4y_nT,b4z_nT\n0,1,2,3,1,2,3,1,2,3,1,2,3\n' >"$work/four.csv"
for b in 1e-320 0.0009 1001; do
  run 1 "$bin" import "$work/four.csv" -o "$work/four-log.csv" --baseline-m "$b" -q
  contains "is outside 0.001..1000 m"
done
[ -e "$work/four-log.csv" ] && fail "a refused import wrote its log"
run 0 "$bin" import "$work/four.csv" -o "$work/four-log.csv" --baseline-m 0.001 -q
run 0 "$bin" invariants "$work/four-log.csv"
contains "C_T"

[ "$checks" -ge 24 ] || fail "only $checks checks ran"
[ "$fails" -eq 0 ] && echo "test_hostile_import: all $checks checks passed"
exit $((fails > 0))
