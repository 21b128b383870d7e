#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Old and new build trees alternately under the same load (issue 14's src/solve/ restructuring):
# the point-set bench (n = 10^5, k = 1, 3, 5) and the non-decomposable measures on a terrain
# point set (n = 20000, k = 1, 3, one thread), each pair twice; says whether each pair wrote the
# same JSON.   bash bench/compare_solve_split.sh OLD_BUILD_DIR NEW_BUILD_DIR
set -u
old=$1 new=$2
for k in 1 3 5; do
  for rep in 1 2; do
    echo "old k=$k $("$old/bench/hodt_bench_points" 100000 $k 1 1)"
    echo "new k=$k $("$new/bench/hodt_bench_points" 100000 $k 1 1)"
  done
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$old/hodt" generate terrain --n 20000 --seed 4 -o "$tmp/t.xyz"
for k in 1 3; do
  for m in min-max-degree min-local-minima max-convex-edges; do
    for rep in 1 2; do
      for which in old new; do
        dir=$old; [ $which = new ] && dir=$new
        /usr/bin/time -f "%U %S %M" -o "$tmp/time" "$dir/hodt" triangulate "$tmp/t.xyz" --k $k \
          --measure $m --threads 1 -o "$tmp/$which.json" 2>/dev/null
        echo "$which $m k=$k CPU $(awk '{print $1 + $2, $3 / 1024 " MB"}' "$tmp/time")"
      done
      cmp -s "$tmp/old.json" "$tmp/new.json" && echo "  same output" || echo "  OUTPUT DIFFERS"
    done
  done
done
