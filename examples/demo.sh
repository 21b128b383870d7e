#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The hodt demo: the order-2 structure of a 200-point terrain, and optimal order-2
# triangulations of a 60-vertex polygon.
#
#   bash examples/demo.sh BUILD/hodt OUTDIR
#
# Terrain: writes OUTDIR/edges-k2.json (useful and fixed order-2 edges), OUTDIR/analyze-k2.json
# (their counts and regions), OUTDIR/edges-k2.svg (a picture: useful edges light, fixed edges
# heavy) and OUTDIR/terrain-k2.json / .svg (the order-2 TIN of least total edge length). The
# input, examples/data/terrain-200.xyz, is made by examples/data/make_terrain.py (fixed seed).
# Polygon: writes OUTDIR/polygon-k2.json and OUTDIR/polygon-k2.svg (the order-2 triangulation of
# least total edge length, triangles shaded by order) and OUTDIR/polygon-k2-angle.svg (the one
# with the largest smallest angle), and compares the optimal values for k = 0, 2 and inf. The
# input, examples/data/polygon-60.poly, is made by examples/data/make_polygon.py (fixed seed).
# Terrain polygon: generates OUTDIR/lake-300.poly (hodt generate polygon --z) and writes the
# order-0 and order-3 triangulations with the fewest local minima (OUTDIR/lake-k0.json,
# lake-k3.json, lake-k3.svg with the pits marked).
# Prints a short summary.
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
# The whole terrain: its fixed order-k edges cut it into regions, each solved, joined.
"$hodt" triangulate "$input" --k "$k" --measure min-weight -o "$out/terrain-k$k.json"
"$hodt" triangulate "$input" --k "$k" --measure min-weight --format svg -o "$out/terrain-k$k.svg"
tv() { sed -n 's/.*"value":\([^,]*\),.*/\1/p' <<<"$("$hodt" triangulate "$input" --k "$1" --measure min-weight)"; }
echo "  optimal min-weight TIN: k = 0 $(LC_ALL=C printf '%.1f' "$(tv 0)"), k = $k $(LC_ALL=C printf '%.1f' "$(tv "$k")") (total edge length)"
echo "  wrote $out/terrain-k$k.json, $out/terrain-k$k.svg"
# Fewest artificial pits in the terrain TIN: min-local-minima on the point set (a proven lower
# bound is reported when the answer is not proven optimal).
pits() {
  "$hodt" triangulate "$input" --k "$1" --measure min-local-minima -o "$out/terrain-pits-k$1.json" 2>/dev/null
  sed -n 's/.*"value":\([0-9]*\),.*/\1/p' "$out/terrain-pits-k$1.json"
}
line="  fewest local minima (pits):"
for kk in 0 1 3 5; do line="$line k = $kk: $(pits "$kk")"; done
if grep -q '"optimal":false' "$out"/terrain-pits-k*.json; then
  echo "$line (some only bounded: see lower_bound in the JSON)"
else
  echo "$line (each proven optimal)"
fi
"$hodt" triangulate "$input" --k 3 --measure min-local-minima --format svg -o "$out/terrain-pits-k3.svg" 2>/dev/null
echo "  wrote $out/terrain-pits-k{0,1,3,5}.json, $out/terrain-pits-k3.svg (pits in red)"

# ---- polygon: optimal order-k triangulations --------------------------------------------------
poly="$here/data/polygon-60.poly"
"$hodt" triangulate "$poly" --k "$k" --measure min-weight -o "$out/polygon-k$k.json"
"$hodt" triangulate "$poly" --k "$k" --measure min-weight --format svg -o "$out/polygon-k$k.svg"
"$hodt" triangulate "$poly" --k "$k" --measure max-min-angle --format svg \
  -o "$out/polygon-k$k-angle.svg"

# The optimal value for measure $1 and order $2 ("none" when no order-$2 triangulation exists).
value() {
  local json rc=0
  json=$("$hodt" triangulate "$poly" --k "$2" --measure "$1" 2>/dev/null) || rc=$?
  if [[ $rc -eq 3 ]]; then
    echo "none"
  elif [[ $rc -ne 0 ]]; then
    echo "hodt triangulate failed (exit $rc)" >&2
    exit 1
  else
    local v
    v=$(sed -n 's/.*"value":\([^,]*\),.*/\1/p' <<<"$json")
    LC_ALL=C printf '%.6g' "$v"
  fi
}
nv=$(grep -v '^#' "$poly" | head -n 1 | cut -d' ' -f1)
echo "hodt demo: optimal triangulations of a $nv-vertex polygon ($(basename "$poly"))"
printf '  %-16s %14s %14s %14s\n' "measure" "k = 0" "k = $k" "k = inf"
same=""
for m in min-weight max-min-angle; do
  v0=$(value "$m" 0) vk=$(value "$m" "$k") vinf=$(value "$m" inf)
  printf '  %-16s %14s %14s %14s\n' "$m" "$v0" "$vk" "$vinf"
  [[ $v0 == "$vk" && $vk == "$vinf" ]] && same="$same $m"
done
echo "  (min-weight: total edge length, smaller is better; max-min-angle: smallest angle in"
echo "  degrees, larger is better; a larger k allows more triangulations, k = inf all of them)"
if [[ -n $same ]]; then
  echo "  (the same for every k:$same -- forced by the shape of the polygon: even the best"
  echo "  of all its triangulations, k = inf, does no better than the Delaunay one, k = 0)"
fi
echo "  wrote $out/polygon-k$k.json, $out/polygon-k$k.svg, $out/polygon-k$k-angle.svg"

# ---- terrain polygon: fewest local minima (pits) ------------------------------------------------
lake="$out/lake-300.poly"
"$hodt" generate polygon --n 300 --seed 11 --z -o "$lake"
pits() {  # the fewest local minima over the order-$1 triangulations
  sed -n 's/.*"value":\([0-9]*\),.*/\1/p' <<<"$("$hodt" triangulate "$lake" --k "$1" --measure min-local-minima)"
}
"$hodt" triangulate "$lake" --k 0 --measure min-local-minima -o "$out/lake-k0.json"
"$hodt" triangulate "$lake" --k 3 --measure min-local-minima -o "$out/lake-k3.json"
"$hodt" triangulate "$lake" --k 3 --measure min-local-minima --format svg -o "$out/lake-k3.svg"
echo "hodt demo: a 300-vertex terrain polygon ($lake, elevations from fractal noise)"
printf '  %-28s %8s %8s %8s %8s\n' "local minima (pits)" "k = 0" "k = 1" "k = 3" "k = 5"
printf '  %-28s %8s %8s %8s %8s\n' "fewest (min-local-minima)" "$(pits 0)" "$(pits 1)" \
  "$(pits 3)" "$(pits 5)"
echo "  (k = 0 is the Delaunay triangulation; a higher order removes artificial pits)"
echo "  wrote $out/lake-k0.json, $out/lake-k3.json, $out/lake-k3.svg (pits in red)"

# ---- a real DEM: the Jacksboro fault (USGS), chosen points, fewest pits -----------------------
npz=/usr/share/matplotlib/mpl-data/sample_data/jacksboro_fault_dem.npz
if [[ -r $npz ]] && command -v gdalwarp >/dev/null && "$hodt" triangulate --help | grep -q -- --max-error; then
  /usr/bin/python3 "$(dirname "$0")/jacksboro_to_geotiff.py" "$npz" "$out/jacksboro-wgs84.tif"
  # hodt refuses degrees (circles in degrees are not circles on the ground): UTM zone 17N.
  gdalwarp -q -overwrite -t_srs EPSG:32617 -r bilinear -dstnodata -9999 \
    "$out/jacksboro-wgs84.tif" "$out/jacksboro.tif"
  for k in 0 3; do
    "$hodt" triangulate "$out/jacksboro.tif" --max-error 10 --k "$k" --measure min-local-minima \
      -o "$out/jacksboro-k$k.json" 2>/dev/null
  done
  "$hodt" triangulate "$out/jacksboro.tif" --max-error 10 --k 3 --measure min-local-minima \
    -o "$out/jacksboro-k3.gpkg" 2>/dev/null
  "$hodt" triangulate "$out/jacksboro.tif" --max-error 10 --k 3 --measure min-local-minima \
    --format svg -o "$out/jacksboro-k3.svg" 2>/dev/null
  field() { grep -o "\"$1\":[0-9.e+-]*" "$2" | head -1 | cut -d: -f2; }
  echo "hodt demo: the Jacksboro fault DEM (USGS, 344 x 403 cells, reprojected to UTM 17N)"
  echo "  --max-error 10 chose $(field chosen "$out/jacksboro-k0.json") of" \
       "$(field input_points "$out/jacksboro-k0.json") cells (every cell within 10 m of their Delaunay TIN)"
  printf '  %-28s %8s %8s\n' "local minima (pits)" "k = 0" "k = 3"
  printf '  %-28s %8s %8s\n' "fewest (min-local-minima)" "$(field value "$out/jacksboro-k0.json")" \
    "$(field value "$out/jacksboro-k3.json")"
  echo "  wrote $out/jacksboro-k3.gpkg (layers triangles, vertices), $out/jacksboro-k3.svg"
fi
