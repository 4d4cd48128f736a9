#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Output safety: no output may destroy an input, a device or a FIFO; the report and
# the simulator's --link write only what they own; temporaries never outlive a run; a FIFO log
# is read once and hashed as read; a log shrinking under the reader is an error, not SIGBUS.
# Args: BIN_DIR TESTS_DIR
set -u
bindir=$(cd "$1" && pwd)
bin=$bindir/tensorcal-cli
sim=$bindir/tensorcal-sim
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
expect() {
  local want=$1; shift
  timeout -k 1 60 "$@" >"$work/out" 2>&1
  local got=$?
  [ "$got" -eq "$want" ] || { fail "exit $got (want $want): $*"; sed 's/^/  | /' "$work/out" | head -5; }
}
contains() { grep -qF -- "$1" "$work/out" || { fail "output of the last command lacks '$1'"; sed 's/^/  | /' "$work/out" | head -3; }; }
# unchanged FILE COPY: FILE still holds COPY's bytes (and is a regular file, not a link).
unchanged() { [ -f "$1" ] && [ ! -L "$1" ] && cmp -s "$1" "$2" || fail "$1 was changed"; }

cd "$work" || exit 1
expect 0 "$bin" simulate -o in.csv --truth cal.json
cp in.csv in.copy
cp cal.json cal.copy

# Outputs that are an input (the issue's five repros, then a hard link and a symlink): exit 1.
expect 1 "$bin" apply cal.json in.csv -o in.csv
contains "in.csv: is the same file as the input in.csv"
expect 1 "$bin" calibrate in.csv -o in.csv
contains "refusing to overwrite an input"
if [ -x "$bindir/tensorcal-report" ]; then
  expect 1 "$bin" report in.csv cal.json -o in.csv
  contains "is the same file as the input in.csv"
elif [ "${TENSORCAL_SANITIZED:-0}" = 1 ]; then
  # The sanitizer preset builds core and the CLI only: no Qt, so no report program.
  echo "note: tensorcal-report is not in this build (sanitizer preset); its checks skipped"
else
  fail "tensorcal-report is not built"
fi
expect 1 "$bin" apply cal.json in.csv -o cal.json
contains "is the same file as the input cal.json"
expect 1 "$bin" simulate -o s.csv --truth s.csv
contains "is the same file as the output s.csv"
[ -e s.csv ] && fail "simulate wrote s.csv although it refused"
ln in.csv hard.csv
expect 1 "$bin" apply cal.json in.csv -o hard.csv
contains "is the same file as the input in.csv"
ln -s "$work/in.csv" soft.csv
expect 1 "$bin" calibrate soft.csv -o ./in.csv
# export: the same check (it compared paths only, and let a FIFO or a folder through).
expect 1 "$bin" export cal.json --format csv -o cal.json
contains "cal.json: is the same file as the input cal.json"
ln cal.json hard.json
expect 1 "$bin" export cal.json --format c-header -o hard.json
contains "hard.json: is the same file as the input cal.json"
ln -s "$work/cal.json" soft.json
expect 1 "$bin" export soft.json --format json -o ./cal.json
contains "is the same file as the input soft.json"
mkfifo export.fifo
expect 1 "$bin" export cal.json --format csv -o export.fifo
contains "export.fifo: exists and is not a regular file"
[ -p export.fifo ] || fail "export.fifo is no longer a FIFO"
cmp -s hard.json cal.copy || fail "hard.json (a link to cal.json) was changed"
unchanged in.csv in.copy
unchanged cal.json cal.copy

# Non-regular targets are refused, not replaced by a regular file.
mkfifo fifo.out
expect 1 "$bin" apply cal.json in.csv -o fifo.out
contains "not a regular file"
[ -p fifo.out ] || fail "fifo.out is no longer a FIFO"
mkdir dir.out
expect 1 "$bin" simulate -o dir.out

# tensorcal-sim --link takes only a free path or its own earlier link to a pty.
echo DATA >keep.txt
cp keep.txt keep.copy
expect 1 "$sim" --link keep.txt --reader-timeout 1
contains "exists and is not a link this program made"
ln -s keep.txt link-to-keep
expect 1 "$sim" --link link-to-keep --reader-timeout 1
contains "not to a pseudo-terminal"
unchanged keep.txt keep.copy
[ -L link-to-keep ] || fail "link-to-keep was removed"
ln -s /dev/pts/nonexistent old-link
timeout 20 "$sim" --link old-link --reader-timeout 1 >/dev/null 2>&1
[ -e old-link ] || [ -L old-link ] && fail "tensorcal-sim left its --link behind"
# A file put at the link's path while the simulator runs is not its link: it stays at exit.
"$sim" --link swapped --reader-timeout 3 >/dev/null 2>&1 &
simpid=$!
for _ in $(seq 50); do [ -L swapped ] && break; sleep 0.1; done
rm -f swapped
echo MINE >swapped
wait "$simpid"
[ "$(cat swapped 2>/dev/null)" = MINE ] || fail "tensorcal-sim removed a file it did not create at its --link path"

# The report: one atomic writer, so four at once leave one whole PDF and a planted
# temporary-name symlink redirects nothing.
if [ -x "$bindir/tensorcal-report" ]; then
  echo VICTIM >victim.txt
  cp victim.txt victim.copy
  ln -s victim.txt .r2.pdf.part
  expect 0 "$bin" report in.csv cal.json -o r2.pdf
  unchanged victim.txt victim.copy
  for k in 1 2 3 4; do "$bin" report in.csv cal.json -o r4.pdf >"rep$k.log" 2>&1 & done
  wait
  head -c 5 r4.pdf | grep -q '%PDF-' || fail "concurrent reports: r4.pdf is not a PDF"
  tail -c 7 r4.pdf | grep -q '%%EOF' || fail "concurrent reports: r4.pdf is truncated"
  ls -a | grep -q 'r4.pdf.tmp-' && fail "concurrent reports left temporaries"
fi

# Temporaries: a stale one of our pattern (unlocked: its writer is gone) is removed by the
# next write; one a live writer holds (locked) is kept.
touch out.json.tmp-AbC123 out.json.tmp-Live42
flock out.json.tmp-Live42 sleep 5 >/dev/null 2>&1 &
sleep 0.2
expect 0 "$bin" calibrate in.csv -o out.json
[ -e out.json.tmp-AbC123 ] && fail "a stale temporary was not removed"
[ -e out.json.tmp-Live42 ] || fail "a locked (live) temporary was removed"
wait
# SIGINT in the middle of a large write leaves no temporary and no output. The signal goes
# once the write is under way, not after a guessed delay that a fast machine outruns: when
# the process holds an output temporary in this folder with bytes in it (unnamed, O_TMPFILE:
# "/folder/#N (deleted)" in /proc; or the named fallback big.csv.tmp-XXXXXX). The run then
# ends by the signal (status 130).
writing() {
  local fd target
  for fd in /proc/"$1"/fd/*; do
    target=$(readlink "$fd" 2>/dev/null) || continue
    case $target in
      "$work"/*' (deleted)' | "$work"/big.csv.tmp-*)
        [ "$(stat -L -c %s "$fd" 2>/dev/null || echo 0)" -gt 0 ] && return 0 ;;
    esac
  done
  return 1
}
"$bin" simulate --samples 1000000 -o big.csv >/dev/null 2>&1 &
pid=$!
started=
for _ in $(seq 1200); do
  writing "$pid" && { started=1; break; }
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.05
done
if [ -z "$started" ]; then
  fail "simulate ended (or 60 s passed) before its output temporary held data: no interrupted write was tested"
  kill -KILL "$pid" 2>/dev/null
  wait "$pid"
else
  kill -INT "$pid" || fail "simulate was gone before the SIGINT"
  wait "$pid"
  rc=$?
  [ "$rc" -eq 130 ] || fail "SIGINT during the write: exit $rc, want 130 (ended by the signal)"
  ls -a | grep -q 'big.csv.tmp-' && fail "SIGINT left a temporary file"
  [ -e big.csv ] && fail "SIGINT during the write left a partial big.csv"
fi

# A FIFO log is read once: calibrate neither hangs nor hashes empty input.
mkfifo log.fifo
# The writers give up after 20 s, so a reader that never opens cannot hang the test.
timeout 20 bash -c 'cat in.csv >log.fifo' >/dev/null 2>&1 &
expect 0 "$bin" calibrate log.fifo -o fifo.json
want=$(sha256sum in.csv | cut -d' ' -f1)
grep -q "\"sha256\": \"$want\"" fifo.json || fail "calibrate of a FIFO recorded another hash than the log's"
mkfifo cal.fifo
timeout 20 bash -c 'cat cal.json >cal.fifo' >/dev/null 2>&1 &
expect 0 "$bin" apply cal.fifo in.csv -o viafifo.csv
grep -q "^# calibration_sha256=$(sha256sum cal.json | cut -d' ' -f1)" viafifo.csv ||
  fail "apply recorded another hash than the calibration's"

# A non-UTF-8 log path: calibrate writes (no abort), the path is kept byte for byte.
bad=$(printf 'r\xff\xfe.csv')
cp in.csv "$bad"
expect 0 "$bin" calibrate "$bad" -o utf.json
grep -q '"path_bytes": "72fffe2e637376"' utf.json || fail "the non-UTF-8 path is not kept in hex"
expect 0 "$bin" apply utf.json in.csv -o utf.csv

# Outputs the reader would reject are never written: a calibration that makes infinities.
sed 's/^\( *\)1\.0,$/\11e308,/' cal.json >inf.json
expect 2 "$bin" apply inf.json in.csv -o inf.csv
contains "not a sensor correction"
expect 2 "$bin" invariants in.csv --cal inf.json
[ -e inf.csv ] && fail "apply wrote a log from a non-physical calibration"

# Locating nothing: no anomaly over the background gives no position (it gave sd 0 and a NaN
# ellipsoid with exit 0), exit 3 as the help promises.
expect 0 "$bin" simulate --scenario paper --samples 1 --dwell 40 --target 1.25,1.285,-0.75,0,0,0 -o zero.csv  # still
expect 3 "$bin" locate zero.csv --background zero.csv
contains "the target is not located: no measurable anomaly"

# A log that shrinks while it is read: an error or a complete read, never a signal.
expect 0 "$bin" simulate --samples 1000000 -o shrink.csv
for delay in 0.01 0.05 0.1; do
  cp shrink.csv s2.csv
  "$bin" invariants s2.csv >"$work/out" 2>&1 &
  pid=$!
  sleep "$delay"
  truncate -s 0 s2.csv
  wait "$pid"
  got=$?
  case $got in
    0) ;;
    2) grep -qE "changed while it was read|no data rows|truncated last row|is empty" "$work/out" ||
         fail "shrinking log: exit 2 without saying why: $(head -1 "$work/out")" ;;
    *) fail "shrinking log (after $delay s): exit $got" ;;
  esac
done

# Four concurrent calibrations to one output leave one complete calibration file.
for k in 1 2 3 4; do "$bin" calibrate in.csv -o same.json >/dev/null 2>&1 & done
wait
expect 0 "$bin" invariants in.csv --cal same.json
ls -a | grep -q 'same.json.tmp-' && fail "concurrent calibrations left temporaries"

[ "$fails" -eq 0 ] && echo "test_hostile_outputs: all checks passed"
exit $((fails > 0))
