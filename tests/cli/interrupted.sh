#!/usr/bin/env bash
# Output integrity: a sweep that does not finish leaves no output file (neither a partial one
# nor a temporary beside it), leaves an existing one untouched, exits non-zero and says why
# on stderr.
# Usage: interrupted.sh PERPGYRO CASE   CASE: sigint | sigterm | dev_full | dev_full_stdout
set -euo pipefail
bin=$1 case=$2

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp"

fail() {
  echo "FAIL ($case): $*" >&2
  echo "--- stderr:" >&2
  cat "$tmp/stderr" >&2 || true
  exit 1
}

# 10^8 points: minutes of work, so the signal always lands mid-sweep
long=(sweep --omax 1e6 --step 0.01 -q --threads 1)

interrupt() {  # interrupt SIGNAL EXPECTED_TEXT TARGET...
  local sig=$1 expect=$2
  shift 2
  # job control on: a non-interactive shell would start the job with SIGINT ignored, as
  # POSIX asks, and the tool keeps an ignored signal ignored (nohup)
  set -m
  "$bin" "${long[@]}" "$@" 2> "$tmp/stderr" &
  local pid=$! rc=0
  set +m
  # wait until the first block is written to the temporary file (or 20 s), then signal
  for _ in $(seq 200); do
    compgen -G 'out.csv.tmp.*' > /dev/null && [ -s "$(compgen -G 'out.csv.tmp.*' | head -1)" ] &&
      break
    sleep 0.1
  done
  compgen -G 'out.csv.tmp.*' > /dev/null || fail "no temporary file while sweeping"
  kill -s "$sig" "$pid"
  wait "$pid" || rc=$?
  [ "$rc" -ne 0 ] || fail "exit code 0 after $sig"
  [ "$rc" -gt 128 ] || fail "exit code $rc: not ended by the signal"
  grep -qF -- "$expect" "$tmp/stderr" || fail "stderr lacks '$expect'"
  grep -qF "removed" "$tmp/stderr" || fail "stderr does not say the output was removed"
}

case $case in
  sigint | sigterm)
    sig=${case#sig}
    sig=${sig^^}
    interrupt "$sig" "error: " -o out.csv --plot out.svg
    [ "$(ls -A)" = "stderr" ] || fail "files left behind: $(ls -A | tr '\n' ' ')"
    # an existing output file survives an interrupted run byte for byte
    printf 'Omega,old\n1,2\n' > out.csv
    cp out.csv keep.csv
    interrupt "$sig" "error: " -o out.csv
    cmp -s out.csv keep.csv || fail "the existing out.csv changed"
    [ "$(ls -A | tr '\n' ' ')" = "keep.csv out.csv stderr " ] ||
      fail "files left behind: $(ls -A | tr '\n' ' ')"
    ;;
  dev_full)  # a full disk: the device is written in place, the first failed write ends the run
    rc=0
    timeout 60 "$bin" "${long[@]}" -o /dev/full 2> "$tmp/stderr" || rc=$?
    [ "$rc" -eq 1 ] || fail "exit code $rc, expected 1"
    grep -qF "error: writing '/dev/full' failed: No space left on device" "$tmp/stderr" ||
      fail "no disk-full message"
    ;;
  dev_full_stdout)
    rc=0
    timeout 60 "$bin" "${long[@]}" > /dev/full 2> "$tmp/stderr" || rc=$?
    [ "$rc" -eq 1 ] || fail "exit code $rc, expected 1"
    grep -qF "error: writing stdout failed: No space left on device" "$tmp/stderr" ||
      fail "no disk-full message"
    ;;
  *) fail "unknown case" ;;
esac
[ "$(wc -l < "$tmp/stderr")" -le 2 ] || fail "more than two lines on stderr"
