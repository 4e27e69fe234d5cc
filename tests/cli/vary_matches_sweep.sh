#!/usr/bin/env bash
# `map --vary P --from v --to v` must compute exactly what `sweep --P v` computes, for every
# physical parameter P the tool knows (the keys `perpgyro params` prints, so a parameter added
# later is covered without a change here). On the rectangular plate every parameter enters the
# model, the plate's sides and the torsional inertia included.
# Usage: vary_matches_sweep.sh PERPGYRO
set -euo pipefail
bin=$1
base=(--base rectangular-plate --omin 0 --omax 300 --step 150)
keys=$("$bin" params --base rectangular-plate |
       sed -n 's/^#\{0,1\} *\([A-Za-z][A-Za-z0-9-]*\) = \([^ ]*\).*/\1 \2/p' |
       grep -v -E '^(model|base|omin|omax|step) ')
[ "$(wc -l <<< "$keys")" -ge 18 ] || { echo "FAIL: too few parameters in params: $keys" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
checked=0
while read -r key value; do
  # a value off the default (10% up; the Poisson ratio down, to stay below 0.5; a density from
  # 0, the massless beam, to aluminium's)
  v=$(awk -v x="$value" -v k="$key" 'BEGIN { printf "%.6g", (k == "nu") ? x * 0.9 : x == 0 ? 2700 : x * 1.1 }')
  "$bin" map --vary "$key" --from "$v" --to "$v" --count 1 "${base[@]}" > "$tmp/map.csv"
  "$bin" sweep --"$key" "$v" "${base[@]}" --format long > "$tmp/sweep.csv"
  # map: P,Omega,branch,omega,status; sweep --format long: Omega,branch,omega,status
  cut -d, -f2- "$tmp/map.csv" | tail -n +2 > "$tmp/a"
  tail -n +2 "$tmp/sweep.csv" > "$tmp/b"
  [ -s "$tmp/a" ] || { echo "FAIL: --vary $key: no rows" >&2; exit 1; }
  if ! cmp -s "$tmp/a" "$tmp/b"; then
    echo "FAIL: map --vary $key = $v differs from sweep --$key $v:" >&2
    diff "$tmp/a" "$tmp/b" | head -5 >&2
    exit 1
  fi
  # and the value changes the result: the comparison can fail
  "$bin" sweep "${base[@]}" --format long | tail -n +2 > "$tmp/default"
  if cmp -s "$tmp/b" "$tmp/default"; then
    echo "FAIL: --$key $v leaves every eigenfrequency at its default" >&2
    exit 1
  fi
  checked=$((checked + 1))
done <<< "$keys"
echo "map --vary matches sweep for $checked parameters"
