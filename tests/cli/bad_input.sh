#!/usr/bin/env bash
# One bad-input case: perpgyro must exit 2 with one line on stderr containing EXPECT, print
# nothing on stdout, and leave existing output files byte-identical with no temporary left.
# Usage: bad_input.sh PERPGYRO SOURCE_DIR EXPECT ARGS...   (@SRC@ in ARGS: SOURCE_DIR)
set -euo pipefail
bin=$1 src=$2 expect=$3
shift 3
args=()
for a in "$@"; do args+=("${a//@SRC@/$src}"); done

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir "$tmp/work" "$tmp/orig"
cd "$tmp/work"
printf 'Omega,old\n1,2\n' > out.csv
printf '<svg xmlns="http://www.w3.org/2000/svg"/>\n' > out.svg
cp out.csv out.svg "$tmp/orig/"

fail() {
  echo "FAIL: $* (args: ${args[*]:-})" >&2
  echo "--- stderr:" >&2
  cat "$tmp/stderr" >&2
  exit 1
}

check() {
  local rc=0
  "$bin" "$@" > "$tmp/stdout" 2> "$tmp/stderr" || rc=$?
  [ "$rc" -eq 2 ] || fail "exit code $rc, expected 2"
  [ ! -s "$tmp/stdout" ] || fail "stdout not empty: $(head -c 200 "$tmp/stdout")"
  [ "$(wc -l < "$tmp/stderr")" -eq 1 ] || fail "stderr is not exactly one line"
  grep -qF -- "$expect" "$tmp/stderr" || fail "stderr lacks '$expect'"
  cmp -s out.csv "$tmp/orig/out.csv" || fail "out.csv changed"
  cmp -s out.svg "$tmp/orig/out.svg" || fail "out.svg changed"
  [ "$(ls -A | tr '\n' ' ')" = "out.csv out.svg " ] || fail "files left behind: $(ls -A)"
}

check "${args[@]}"
# A sweep or compare that names no output file is run a second time writing to the existing
# files.
if [ "${args[0]:-}" = sweep ] || [ "${args[0]:-}" = compare ]; then
  for a in "${args[@]}"; do
    case $a in -o | --output | --output=* | --plot | --plot=*) exit 0 ;; esac
  done
  check "${args[@]}" -o out.csv --plot out.svg
fi
