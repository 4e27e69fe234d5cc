#!/bin/sh
# A consumer's compile time at -O2: a file that includes <perpgyro/sweep.hpp> and solves one
# point, compiled with perpgyro::compiled's declarations (PERPGYRO_EXTERN_TEMPLATES) and
# header-only, against a file that includes only <Eigen/Dense> and runs a 6x6 eigensolver.
# Each compile is run RUNS times (default 3); the medians and their ratios are printed.
# Usage: bench/compile_time.sh [RUNS]   (from the repository root, after a build in build/)
set -eu
runs=${1:-3}
root=$(cd "$(dirname "$0")/.." && pwd)
cxx=${CXX:-g++}
eigen=$(pkg-config --cflags eigen3 2>/dev/null || echo "-I/usr/include/eigen3")
flags="-std=c++17 -O2 -I$root/include -I$root/build/include $eigen"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
median() {  # seconds of RUNS compiles of "$@"
  i=0
  while [ "$i" -lt "$runs" ]; do
    s=$(date +%s.%N)
    "$@"
    e=$(date +%s.%N)
    echo "$e - $s" | bc
    i=$((i + 1))
  done | sort -n | awk '{a[NR] = $1} END {print a[int((NR + 1) / 2)]}'
}
t_eigen=$(median $cxx $flags -c "$root/bench/compile/eigen_only.cpp" -o "$tmp/e.o")
compiled=$(median $cxx $flags -DPERPGYRO_EXTERN_TEMPLATES -c "$root/bench/compile/solve_one_point.cpp" -o "$tmp/c.o")
header=$(median $cxx $flags -c "$root/bench/compile/solve_one_point.cpp" -o "$tmp/h.o")
# the compiled consumer must link and run against the library
$cxx "$tmp/c.o" "$root/build/libperpgyro_compiled.a" -o "$tmp/consumer"
"$tmp/consumer" > /dev/null
printf 'median of %s compiles at -O2 (s):\n' "$runs"
printf '  Eigen only, 6x6 eigensolver      %6.1f  1.00x\n' "$t_eigen"
printf '  sweep.hpp + perpgyro::compiled   %6.1f  %.2fx\n' "$compiled" "$(echo "$compiled / $t_eigen" | bc -l)"
printf '  sweep.hpp, header-only           %6.1f  %.2fx\n' "$header" "$(echo "$header / $t_eigen" | bc -l)"
