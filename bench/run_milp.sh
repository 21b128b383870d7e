#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Issue 15's figures (bench/RESULTS.md): the whole `hodt triangulate` where regions with many
# components go to the 0/1 program (--region-solver auto), each row timed in this run.
#   bash bench/run_milp.sh [BUILD_DIR]        (HODT_BENCH_QUICK=1: the small rows only)
# Rows:
#  1. a square with N uniform points inside (.poly) against the same points with the square's
#     corners as a point set, k = 3, min-weight: the ratio of the two wall times;
#  2. N uniform points, k = 7, 8, 10, min-weight and max-min-angle: wall time, regions, regions
#     by the MILP, value;
#  3. --k inf on N uniform points (the whole set as one 0/1 program).
set -euo pipefail
build=${1:-build}
hodt="$build/hodt"
[ -x "$hodt" ] || { echo "build first: cmake --build $build --target hodt_cli" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
secs() { /usr/bin/time -f %e -o "$tmp/t" "$@" >/dev/null && cat "$tmp/t"; }
json() { /usr/bin/python3 -c "import json,sys; d=json.load(open('$1')); print(d['value'], d.get('optimal', True))"; }

square() {  # square.poly and square.xyz: N points in (0,1)^2 plus the unit square's corners
  local n=$1
  "$hodt" generate points --n "$n" --seed 15 -o "$tmp/p.xyz"
  /usr/bin/python3 - "$tmp" <<'EOF'
import sys
d = sys.argv[1]
pts = [tuple(map(float, l.split()[:2])) for l in open(d + "/p.xyz") if l.strip() and not l.startswith("#")]
# Scale into (0.001, 0.999) so no point is on the square's sides.
pts = [(0.001 + 0.998 * x, 0.001 + 0.998 * y) for x, y in pts]
corners = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]
allp = corners + pts
with open(d + "/square.poly", "w") as f:
    f.write(f"{len(allp)} 2 0 0\n")
    for i, (x, y) in enumerate(allp):
        f.write(f"{i} {x!r} {y!r}\n")
    f.write("4 0\n0 0 1\n1 1 2\n2 2 3\n3 3 0\n0\n")
with open(d + "/square.xyz", "w") as f:
    for x, y in allp:
        f.write(f"{x!r} {y!r}\n")
EOF
}

echo "| input | n | k | measure | polygon s | point set s | ratio | values equal |"
echo "|---|---|---|---|---|---|---|---|"
for n in ${HODT_BENCH_SQUARE_N:-10000 100000}; do
  [ -n "${HODT_BENCH_QUICK:-}" ] && [ "$n" -gt 10000 ] && continue
  square "$n"
  a=$(secs "$hodt" triangulate "$tmp/square.poly" --k 3 --measure min-weight -o "$tmp/a.json")
  b=$(secs "$hodt" triangulate "$tmp/square.xyz" --k 3 --measure min-weight -o "$tmp/b.json")
  va=$(json "$tmp/a.json"); vb=$(json "$tmp/b.json")
  echo "| square with points vs point set | $((n + 4)) | 3 | min-weight | $a | $b | $(/usr/bin/python3 -c "print(round($a / $b, 2))") | $([ "$va" = "$vb" ] && echo yes || echo "no: $va / $vb") |"
done
echo
echo "| n | k | measure | wall s | value | optimal |"
echo "|---|---|---|---|---|---|"
for n in ${HODT_BENCH_N:-10000}; do
  "$hodt" generate points --n "$n" --seed 15 -o "$tmp/u.xyz"
  for k in ${HODT_BENCH_K:-7 8 10}; do
    for m in min-weight max-min-angle; do
      t=$(secs "$hodt" triangulate "$tmp/u.xyz" --k "$k" --measure "$m" -o "$tmp/u.json")
      echo "| $n | $k | $m | $t | $(json "$tmp/u.json" | tr ' ' '|') |"
    done
  done
done
echo
echo "| --k inf, n | measure | wall s | value |"
echo "|---|---|---|---|"
for n in ${HODT_BENCH_INF_N:-50 100 150}; do
  "$hodt" generate points --n "$n" --seed 15 -o "$tmp/i.xyz"
  t=$(secs "$hodt" triangulate "$tmp/i.xyz" --k inf --measure min-weight -o "$tmp/i.json")
  echo "| $n | min-weight | $t | $(json "$tmp/i.json" | cut -d' ' -f1) |"
done
