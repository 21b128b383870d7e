#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Reproduces the OrderK table of bench/RESULTS.md:  bash bench/run.sh [BUILD_DIR]
# HODT_BENCH_THREADS="2" adds the table of parallel builds (CPU and wall seconds).
set -euo pipefail
build=${1:-build-release}
bin="$build/bench/hodt_bench_order_k"
[ -x "$bin" ] || { echo "build first: make release" >&2; exit 1; }
echo "| n | K | Delaunay s | OrderK s | OrderK / Delaunay | stored edges/pt | useful edges/pt | triangles/pt | peak MB |"
echo "|---|---|---|---|---|---|---|---|---|"
for n in ${HODT_BENCH_N:-100000 1000000}; do
  for k in ${HODT_BENCH_K:-1 3 5 10}; do
    "$bin" "$n" "$k" 1
  done
done
if [ -n "${HODT_BENCH_THREADS:-}" ]; then
  echo
  echo "| n | K | threads | Delaunay s | OrderK CPU s | OrderK wall s | wall / Delaunay | CPU / Delaunay | stored edges/pt | useful edges/pt | triangles/pt | peak MB |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
  for n in ${HODT_BENCH_N:-100000 1000000}; do
    for k in ${HODT_BENCH_K:-1 3 5 10}; do
      for t in $HODT_BENCH_THREADS; do
        "$bin" "$n" "$k" 1 "$t"
      done
    done
  done
fi
