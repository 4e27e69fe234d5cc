#!/bin/sh
# Every figure of bench/README.md in one run: the solver benchmarks (bench_solver), the least
# cost of the certificate with mass (massive_floor), the NumPy peer and its ratio
# (compare_peer.sh), one CSV number (csv_format), and the whole `perpgyro sweep` process with
# its CSV (wall clock, CPU and peak memory from /usr/bin/time). Run it on an otherwise idle
# machine.
# Usage: bench/figures.sh BUILD_DIR   (a Release build with the benchmarks and the tool)
set -eu
build=${1:-build}
here=$(dirname "$0")
tool="$build/src/cli/perpgyro"
date -u
uptime
echo "== bench_solver"
"$build/bench/bench_solver" --benchmark_min_time=0.3 2>/dev/null | sed -n '/^base/,$p'
echo "== the certificate with mass at the least (massive_floor)"
"$build/bench/massive_floor"
echo "== NumPy peer"
"$here/compare_peer.sh" "$build" | grep -v '^ *[0-9.]* *]$'
echo "== one CSV number (csv_format)"
"$build/bench/csv_format"
echo "== whole process: perpgyro sweep -q --omax N --threads T"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"; [ -z "${load:-}" ] || kill "$load" 2>/dev/null; true' EXIT
for n in 100000 1000000; do
  for t in 1 2; do
    printf 'N = %s, T = %s, CSV to /dev/null: ' "$n" "$t"
    /usr/bin/time -f '%e s wall, %U s user, %S s sys, %M kB max RSS' \
      "$tool" sweep -q --omax "$n" --threads "$t" -o /dev/null 2>&1
  done
done
# Contention: the same 10^6-point sweep (CSV to /dev/null) with the default thread count (all
# cores) against --threads 1, run in turn, 5 pairs; the median of the pairs' ratios. Loaded:
# one core kept busy by a shell loop in a session of its own (setsid), as another user's job
# or a build in another terminal would be; the kernel then shares the cores between sessions.
wall() { /usr/bin/time -f %e -o "$tmp/wall" "$@" > /dev/null 2>&1; cat "$tmp/wall"; }
contention() {  # LABEL
  for _ in 1 2 3 4 5; do
    a=$(wall "$tool" sweep -q --step 0.001 --omax 1000 -o /dev/null)
    b=$(wall "$tool" sweep -q --step 0.001 --omax 1000 --threads 1 -o /dev/null)
    echo "$a $b"
  done | awk '{ print $1 / $2, $1, $2 }' | sort -n | sed -n 3p |
    awk -v l="$1" '{ printf "%s: default threads / --threads 1 = %.3f (%s s / %s s)\n", l, $1, $2, $3 }'
}
echo "== contention: sweep -q --step 0.001 --omax 1000 -o /dev/null (10^6 points)"
contention idle
setsid sh -c 'while :; do :; done' &
load=$!
sleep 1
contention "one core busy"
kill "$load"
load=
printf 'N = 1000000, T = 2, CSV to a file: '
/usr/bin/time -f '%e s wall, %U s user, %S s sys, %M kB max RSS' \
  "$tool" sweep -q --omax 1000000 --threads 2 -o "$tmp/big.csv" 2>&1
echo "  ($(wc -c < "$tmp/big.csv") bytes, $(wc -l < "$tmp/big.csv") lines)"
# Start-up: the whole process of a run that computes nothing, the mean of 50 in a row (time's
# 10 ms steps cannot see one).
t0=$(date +%s%N)
for _ in $(seq 50); do "$tool" --version > /dev/null; done
t1=$(date +%s%N)
echo "$t0 $t1" | awk '{ printf "perpgyro --version, whole process (mean of 50): %.1f ms\n", ($2 - $1) / 5e7 }'
# Plates: the square plate's set-up (its plate solve) per parameter set, and maps over the
# square's side (a plate solve per value) and over its thickness (one solve, rescaled).
echo "== square plate"
PERPGYRO_BENCH_BASE=square-plate "$build/bench/bench_solver" --benchmark_filter=solver_setup \
  --benchmark_min_time=0.5 2>/dev/null | grep 'solver setup'
printf 'a 2 x 3 rectangle: '
PERPGYRO_BENCH_BASE=rectangular-plate PERPGYRO_BENCH_SIDES=2x3 "$build/bench/bench_solver" \
  --benchmark_filter=solver_setup --benchmark_min_time=0.5 2>/dev/null | grep 'solver setup'
for v in "side 1.5 3" "thickness 0.005 0.02"; do
  set -- $v
  printf 'map --base square-plate --vary %s --count 20 --omax 100 --step 10: ' "$1"
  /usr/bin/time -f '%e s wall' "$tool" map -q --base square-plate --vary "$1" --from "$2" \
    --to "$3" --count 20 --omax 100 --step 10 -o /dev/null 2>&1
done
uptime
if [ -e "$build/python/perpgyro/__init__.py" ]; then
  echo "== Python package (bench/python.py)"
  PYTHONPATH="$build/python" /usr/bin/env python3 "$here/python.py" "$build" 7 2>/dev/null
fi
