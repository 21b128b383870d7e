#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Reproduces the non-decomposable tables of bench/RESULTS.md:  bash bench/run_nd.sh [BUILD_DIR]
set -euo pipefail
build=${1:-build-release}
bin="$build/bench/hodt_bench_nd"
[ -x "$bin" ] || { echo "build first: make release" >&2; exit 1; }
echo "| n | k | measure | OrderK s | solve s | solve / min-weight solve | value | peak MB |"
echo "|---|---|---|---|---|---|---|---|"
for n in ${HODT_BENCH_N:-10000 100000}; do
  for k in ${HODT_BENCH_K:-1 2 3 4 5}; do
    "$bin" "$n" "$k" 1
  done
done
echo
echo "min-max-degree, k = 3, growth with n:"
echo
echo "| n | k | measure | OrderK s | solve s | solve / min-weight solve | value | peak MB |"
echo "|---|---|---|---|---|---|---|---|"
for n in 1000 3000 10000 30000 100000; do "$bin" "$n" 3 1 min-weight,min-max-degree; done
