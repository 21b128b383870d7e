#!/usr/bin/env bash
# Reproduces the OrderK table of bench/RESULTS.md:  bash bench/run.sh [BUILD_DIR]
set -euo pipefail
build=${1:-build}
bin="$build/bench/hodt_bench_order_k"
[ -x "$bin" ] || { echo "build first: make build" >&2; exit 1; }
echo "| n | K | Delaunay s | OrderK s | OrderK / Delaunay | stored edges/pt | useful edges/pt | triangles/pt | peak MB |"
echo "|---|---|---|---|---|---|---|---|---|"
for n in ${HODT_BENCH_N:-100000 1000000}; do
  for k in ${HODT_BENCH_K:-1 3 5 10}; do
    "$bin" "$n" "$k" 1
  done
done
