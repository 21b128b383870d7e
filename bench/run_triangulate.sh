#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The whole `hodt triangulate` command on a point set against CGAL's Delaunay triangulation of
# the same points (issue 5's target: 10^6 uniform points, k = 3, min-weight, at most 15 x).
#   bash bench/run_triangulate.sh [BUILD_DIR]
# For each n: `hodt generate points --n N --seed 1`, then `hodt_bench_delaunay` (CPU seconds of
# CGAL's Delaunay triangulation alone, least of 3), then `hodt triangulate --k K --measure
# min-weight -o FILE` with the default threads and with --threads 1: wall and CPU (user + sys)
# seconds of the whole process (reading, OrderK, regions, writing the JSON) and its peak memory.
set -euo pipefail
build=${1:-build-release}
hodt="$build/hodt"
del="$build/bench/hodt_bench_delaunay"
[ -x "$hodt" ] && [ -x "$del" ] || { echo "build first: make release" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "| n | k | threads | Delaunay s | triangulate wall s | triangulate CPU s | wall / Delaunay | CPU / Delaunay | peak MB |"
echo "|---|---|---|---|---|---|---|---|---|"
for n in ${HODT_BENCH_N:-100000 1000000}; do
  "$hodt" generate points --n "$n" --seed 1 -o "$tmp/p.xyz"
  d=$("$del" "$tmp/p.xyz")
  for k in ${HODT_BENCH_K:-3}; do
    for t in ${HODT_BENCH_THREADS:-0 1}; do
      /usr/bin/time -f "%e %U %S %M" -o "$tmp/time" \
        "$hodt" triangulate "$tmp/p.xyz" --k "$k" --measure min-weight --threads "$t" -o "$tmp/out.json"
      read -r wall user sys kb < "$tmp/time"
      awk -v n="$n" -v k="$k" -v t="$t" -v d="$d" -v w="$wall" -v u="$user" -v s="$sys" -v kb="$kb" \
        'BEGIN { tn = t == 0 ? "all" : t; c = u + s;
                 printf "| %d | %d | %s | %.3f | %.2f | %.2f | %.1f | %.1f | %.0f |\n", n, k, tn, d, w, c, w / d, c / d, kb / 1024 }'
    done
  done
done
