#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Reproduces the point-set table of bench/RESULTS.md:  bash bench/run_points.sh [BUILD_DIR]
set -euo pipefail
build=${1:-build-release}
bin="$build/bench/hodt_bench_points"
[ -x "$bin" ] || { echo "build first: make release" >&2; exit 1; }
echo "| n | k | Delaunay s | OrderK s | regions s (CPU) | regions s (wall) | (OrderK + regions) / Delaunay | regions | largest region (Delaunay triangles) | most components | result | peak MB |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
for n in ${HODT_BENCH_N:-100000 1000000}; do
  for k in ${HODT_BENCH_K:-1 2 3 4 5 6}; do "$bin" "$n" "$k" 1 1; done
done
