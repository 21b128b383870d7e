#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Reproduces the polygon tables of bench/RESULTS.md:  bash bench/run_polygon.sh [BUILD_DIR]
set -euo pipefail
build=${1:-build-release}
bin="$build/bench/hodt_bench_polygon"
[ -x "$bin" ] || { echo "build first: make release" >&2; exit 1; }
echo "| n | k | measure | Delaunay s | OrderK s | DP s | (OrderK + DP) / Delaunay | value | peak MB |"
echo "|---|---|---|---|---|---|---|---|---|"
for n in ${HODT_BENCH_N:-10000 100000 1000000}; do
  for k in ${HODT_BENCH_K:-1 3 5}; do
    for m in min-weight max-min-angle; do "$bin" "$n" "$k" "$m" 1; done
  done
done
echo
echo "| n | k | order-k run s | unrestricted DP s | speed-up | order-k value | unrestricted value |"
echo "|---|---|---|---|---|---|---|"
# The order-k run is about 10 ms: the median of 9 runs in the process (HODT_BENCH_REPEAT).
for n in 1000 2000; do HODT_BENCH_REPEAT=${HODT_BENCH_REPEAT:-9} "$bin" --klincsek "$n" 3 1 2>/dev/null; done
