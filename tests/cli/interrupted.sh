#!/usr/bin/env bash
# Output integrity: a sweep that does not finish leaves no output file (neither a partial one
# nor a temporary beside it), leaves an existing one untouched, exits non-zero and says why
# on stderr.
# Usage: interrupted.sh PERPGYRO CASE
#   CASE: sigint | sigterm | sigkill | dev_full | dev_full_stdout | dev_full_all | closed_pipe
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
    compgen -G "$partial" > /dev/null && [ -s "$(compgen -G "$partial" | head -1)" ] && break
    sleep 0.1
  done
  compgen -G "$partial" > /dev/null || fail "no temporary file while sweeping"
  kill -s "$sig" "$pid"
  wait "$pid" || rc=$?
  [ "$rc" -ne 0 ] || fail "exit code 0 after $sig"
  [ "$rc" -gt 128 ] || fail "exit code $rc: not ended by the signal"
  [ "$sig" = KILL ] && return
  grep -qF -- "$expect" "$tmp/stderr" || fail "stderr lacks '$expect'"
  grep -qF "removed" "$tmp/stderr" || fail "stderr does not say the output was removed"
}
# the temporary file beside out.csv: hidden, and not named like any output
partial='.out.csv.perpgyro-partial.??????'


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
  sigkill)  # no handler runs: the old file keeps its bytes and inode, the temporary is hidden
    printf 'Omega,old\n1,2\n' > out.csv
    cp out.csv keep.csv
    inode=$(stat -c %i out.csv)
    interrupt KILL "" -o out.csv
    cmp -s out.csv keep.csv || fail "the existing out.csv changed"
    [ "$(stat -c %i out.csv)" = "$inode" ] || fail "out.csv was replaced"
    [ "$(ls | tr '\n' ' ')" = "keep.csv out.csv stderr " ] ||
      fail "visible files left behind: $(ls | tr '\n' ' ')"
    [ "$(compgen -G "$partial" | wc -l)" -eq 1 ] || fail "no single hidden partial file"
    [ "$(ls -A | wc -l)" -eq 4 ] || fail "files left behind: $(ls -A | tr '\n' ' ')"
    ;;
  dev_full_all)  # every command and every output option: exit 1, one line naming the device
    printf 'Omega,old\n1,2\n' > out.csv
    cp out.csv keep.csv
    full() {  # EXPECT ARGS...
      local expect=$1 rc=0
      shift
      timeout 60 "$bin" "$@" 2> "$tmp/stderr" || rc=$?
      [ "$rc" -eq 1 ] || fail "$*: exit code $rc, expected 1"
      [ "$(wc -l < "$tmp/stderr")" -eq 1 ] || fail "$*: not one line on stderr"
      grep -qF "error: writing $expect failed: No space left on device" "$tmp/stderr" ||
        fail "$*: no disk-full message"
      cmp -s out.csv keep.csv || fail "$*: out.csv changed"
      [ "$(ls -A | tr '\n' ' ')" = "keep.csv out.csv stderr " ] ||
        fail "$*: files left behind: $(ls -A | tr '\n' ' ')"
    }
    dev="'/dev/full'"
    small=(--omax 5 -q)
    map=(map -q --vary L --from 0.1 --to 0.2 --count 2 --omax 5)
    plate=(plate --base circular-plate --Omega 1 --branch 1)
    full "$dev" sweep "${small[@]}" -o /dev/full
    # many chunks on several threads: the write fails while other chunks are being solved
    full "$dev" sweep -q --omax 200000 --threads 3 -o /dev/full
    full "$dev" sweep -q --omax 20000 --threads 2 --whirl -o /dev/full
    full "$dev" sweep "${small[@]}" -o out.csv --plot /dev/full
    full "$dev" sweep "${small[@]}" -o /dev/null --crossings /dev/full
    full "$dev" compare "${small[@]}" -o /dev/full
    full "$dev" compare "${small[@]}" -o out.csv --plot /dev/full
    full "$dev" "${map[@]}" -o /dev/full
    full "$dev" "${map[@]}" -o out.csv --plot /dev/full
    full "$dev" critical -q --orders 1 -o /dev/full
    full "$dev" asymptotes -q -o /dev/full
    full "$dev" modes --Omega 1 -o /dev/full
    full "$dev" modes --Omega 1 -o out.csv --plot /dev/full
    full "$dev" modes --Omega 1 --model parallel -o /dev/full
    full "$dev" "${plate[@]}" -o /dev/full
    full "$dev" "${plate[@]}" -o out.csv --plot /dev/full
    for cmd in "sweep ${small[*]}" "compare ${small[*]}" "${map[*]}" "critical -q --orders 1" \
               "asymptotes -q" "modes --Omega 1" "${plate[*]} -o -" params "sweep --help" \
               --version; do
      # shellcheck disable=SC2086
      full stdout $cmd > /dev/full
    done
    ;;
  closed_pipe)  # see the README: killed by SIGPIPE, silently; with SIGPIPE ignored, exit 1
    printf 'Omega,old\n1,2\n' > out.csv
    cp out.csv keep.csv
    # a big sweep into `head`: the conventional end of a filter
    set +e
    "$bin" sweep --omax 1e6 --step 0.01 -q --threads 1 --plot out.svg 2> "$tmp/stderr" |
      head -c 100 > head.txt
    codes=("${PIPESTATUS[@]}")
    set -e
    [ "${codes[0]}" -eq 141 ] || fail "sweep | head: exit code ${codes[0]}, expected 141 (SIGPIPE)"
    [ "$(wc -c < head.txt)" -eq 100 ] || fail "head did not get 100 bytes"
    [ ! -s "$tmp/stderr" ] || fail "sweep | head: stderr not empty"
    [ "$(ls -A | tr '\n' ' ')" = "head.txt keep.csv out.csv stderr " ] ||
      fail "files left behind: $(ls -A | tr '\n' ' ')"
    rm head.txt
    # every command, into a pipe already closed, SIGPIPE at its default and ignored
    python3 - "$bin" <<'PY' || fail "closed pipe"
import os, signal, subprocess, sys
bin = sys.argv[1]
small = ["--omax", "5", "-q"]
runs = [["sweep"] + small, ["sweep"] + small + ["--plot", "out.svg", "--crossings", "c.csv"],
        ["compare"] + small, ["map", "-q", "--vary", "L", "--from", "0.1", "--to", "0.2",
        "--count", "2", "--omax", "5", "--plot", "m.svg"], ["critical", "-q", "--orders", "1"],
        ["asymptotes", "-q"], ["modes", "--Omega", "1", "--plot", "m.svg"],
        ["plate", "--base", "circular-plate", "--Omega", "1", "--branch", "1", "-o", "-",
         "--plot", "p.svg"], ["params"], ["sweep", "--help"], ["--version"]]
def ignore():
    signal.signal(signal.SIGPIPE, signal.SIG_IGN)
bad = []
for args in runs:
    for pre, want in ((None, -signal.SIGPIPE), (ignore, 1)):
        r, w = os.pipe()
        os.close(r)  # the reader is gone before the first byte
        p = subprocess.run([bin] + args, stdout=w, stderr=subprocess.PIPE, preexec_fn=pre)
        os.close(w)
        left = sorted(set(os.listdir(".")) - {"keep.csv", "out.csv", "stderr"})
        if p.returncode != want or p.stderr or left:
            bad.append((args, pre is not None, p.returncode, p.stderr[:200], left))
        for f in left:
            os.remove(f)
for b in bad:
    print(b)
sys.exit(1 if bad else 0)
PY
    cmp -s out.csv keep.csv || fail "out.csv changed"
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
