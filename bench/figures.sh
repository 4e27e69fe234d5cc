#!/bin/sh
# Every figure of bench/README.md in one run: the solver benchmarks (bench_solver), the NumPy
# peer and its ratio (compare_peer.sh), and the whole `perpgyro sweep` process with its CSV
# (wall clock, CPU and peak memory from /usr/bin/time). Run it on an otherwise idle machine.
# Usage: bench/figures.sh BUILD_DIR   (a Release build with the benchmarks and the tool)
set -eu
build=${1:-build}
here=$(dirname "$0")
tool="$build/src/cli/perpgyro"
date -u
uptime
echo "== bench_solver"
"$build/bench/bench_solver" --benchmark_min_time=0.3 2>/dev/null | sed -n '/^base/,$p'
echo "== NumPy peer"
"$here/compare_peer.sh" "$build" | grep -v '^ *[0-9.]* *]$'
echo "== whole process: perpgyro sweep -q --omax N --threads T"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for n in 100000 1000000; do
  for t in 1 2; do
    printf 'N = %s, T = %s, CSV to /dev/null: ' "$n" "$t"
    /usr/bin/time -f '%e s wall, %U s user, %S s sys, %M kB max RSS' \
      "$tool" sweep -q --omax "$n" --threads "$t" -o /dev/null 2>&1
  done
done
printf 'N = 1000000, T = 2, CSV to a file: '
/usr/bin/time -f '%e s wall, %U s user, %S s sys, %M kB max RSS' \
  "$tool" sweep -q --omax 1000000 --threads 2 -o "$tmp/big.csv" 2>&1
echo "  ($(wc -c < "$tmp/big.csv") bytes, $(wc -l < "$tmp/big.csv") lines)"
uptime
