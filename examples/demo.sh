#!/usr/bin/env bash
# The hodt demo: the order-2 structure of a 200-point terrain.
#
#   bash examples/demo.sh BUILD/hodt OUTDIR
#
# Writes OUTDIR/edges-k2.json (useful and fixed order-2 edges), OUTDIR/analyze-k2.json (their
# counts) and OUTDIR/edges-k2.svg (a picture: useful edges light, fixed edges heavy), and prints
# a short summary. The input, examples/data/terrain-200.xyz, is made by
# examples/data/make_terrain.py (fixed seed).
set -euo pipefail

if [[ $# -ne 2 ]]; then
  echo "usage: bash examples/demo.sh BUILD/hodt OUTDIR" >&2
  exit 2
fi
hodt=$1
out=$2
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
input="$here/data/terrain-200.xyz"
k=2

mkdir -p "$out"
"$hodt" edges "$input" --k "$k" --fixed -o "$out/edges-k$k.json"
"$hodt" analyze "$input" --k "$k" -o "$out/analyze-k$k.json"
"$hodt" edges "$input" --k "$k" --format svg -o "$out/edges-k$k.svg"
delaunay=$("$hodt" analyze "$input" --k 0)

# A field of the one-line JSON of `hodt analyze`.
field() { sed -n "s/.*\"$2\":\([0-9]*\).*/\1/p" <<<"$1"; }
analyze=$(cat "$out/analyze-k$k.json")
n=$(field "$analyze" points)
edges=$(field "$analyze" useful_edges)
fixed=$(field "$analyze" fixed_edges)
triangles=$(field "$analyze" triangles)
dt_edges=$(field "$delaunay" useful_edges)

echo "hodt demo: $n terrain points ($(basename "$input")), order k = $k"
echo "  Delaunay triangulation (k = 0): $dt_edges edges"
echo "  useful order-$k edges:  $edges (edges of at least one order-$k triangulation)"
echo "  fixed order-$k edges:   $fixed ($((100 * fixed / edges))% of the useful ones; in every order-$k triangulation)"
echo "  useful order-$k triangles: $triangles"
echo "  wrote $out/edges-k$k.json, $out/analyze-k$k.json, $out/edges-k$k.svg"
