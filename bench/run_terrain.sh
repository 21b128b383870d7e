#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The terrain targets of issue 17 (figures in bench/RESULTS.md):
#   bash bench/run_terrain.sh BUILD [N] [E]
# 1. an N x N synthetic DEM (bench/make_dem.py, default N = 4000) through the greedy selection
#    with --max-error E (default 0.5), against CGAL's Delaunay of the chosen points, one process;
# 2. the whole run to a GeoPackage against the same chosen points given as .xyz, written as JSON;
# 3. reading a 10^7-point LAS file with hodt's reader.
set -euo pipefail
build=$1 n=${2:-4000} e=${3:-0.5}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
/usr/bin/python3 "$(dirname "$0")/make_dem.py" "$n" "$work/dem.tif"
echo "== selection, ${n} x ${n} cells, --max-error $e"
"$build/bench/hodt_bench_terrain" select "$work/dem.tif" "$e"
echo "== whole run to a GeoPackage vs the chosen points as .xyz to JSON (k = 3, min-weight)"
/usr/bin/time -f "gpkg %e s wall, %U s user, %S s sys, %M KB" "$build/hodt" triangulate "$work/dem.tif" --max-error "$e" \
  --k 3 --measure min-weight -o "$work/tin.gpkg" 2>&1 | grep -v '^hodt: note'
"$build/hodt" triangulate "$work/dem.tif" --max-error "$e" --k 0 --measure min-weight \
  -o "$work/sel.json"
/usr/bin/python3 -c "
import json,sys
j=json.load(open('$work/sel.json'))
open('$work/sel.xyz','w').write(''.join('%r %r %r\n' % tuple(v) for v in j['vertices']))"
/usr/bin/time -f "xyz->json %e s wall, %U s user, %S s sys, %M KB" "$build/hodt" triangulate "$work/sel.xyz" --k 3 \
  --measure min-weight -o "$work/tin.json" 2>&1 | grep -v '^hodt: note'
echo "== LAS, 10^7 points"
"$build/bench/hodt_bench_terrain" las 10000000 "$work/big.las"
