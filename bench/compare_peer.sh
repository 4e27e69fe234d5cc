#!/bin/sh
# Runs the det solver's benchmark and the NumPy peer in one go and prints the ratio.
# Usage: bench/compare_peer.sh BUILD_DIR   (the build must have PERPGYRO_BUILD_BENCH=ON)
set -eu
build=${1:-build}
here=$(dirname "$0")
py=python3
$py -c 'import numpy' 2>/dev/null || py=/usr/bin/python3
out=$("$build/bench/bench_solver" --benchmark_filter='^det_solver' 2>/dev/null)
det=$(echo "$out" | awk '/^det solver  / { print $3 }')
swept=$(echo "$out" | awk '/^det solver sweep/ { print $4 }')
peer_line=$("$build/bench/tip_stiffness" | "$py" "$here/peer_numpy.py")
peer=$(echo "$peer_line" | awk '{ print $3 }')
echo "det solver: $det us per Omega point alone, $swept us per point swept"
echo "$peer_line"
awk -v a="$peer" -v b="$det" -v c="$swept" 'BEGIN {
  printf "ratio: %.1f x (NumPy batched eigvalsh / det solver, each point alone)\n", a / b
  printf "ratio: %.1f x (NumPy batched eigvalsh / det solver sweep, like for like)\n", a / c }'
