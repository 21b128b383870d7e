#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# A square with uniform points inside (issue 15, item 1): the whole `hodt triangulate` of the
# square's .poly against the same points (corners included) as a point set (.xyz), min-weight,
# in the same run, CPU (user + sys) and wall seconds each, and their ratio.
#   bash bench/run_polygon_points.sh [HODT] [HODT_BEFORE]
# HODT defaults to build-release/hodt. With HODT_BEFORE (another build, e.g. main's before the
# change) the small squares are also run with it ("before" columns). Sizes and orders:
# HODT_BENCH_N (default 100000), HODT_BENCH_K (default 0 1 2 3 4 5), HODT_BENCH_SMALL (default
# 10 100 1000, at k = 0 and 3).
set -euo pipefail
hodt=${1:-build-release/hodt}
before=${2:-}
[ -x "$hodt" ] || { echo "build first: make release" >&2; exit 1; }
py=/usr/bin/python3
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT

# square N: $dir/sqN.poly (corners (-0.001, -0.001) .. (1.001, 1.001), the points inside) and
# $dir/sqN.xyz (the same points, corners first).
square() {
  "$hodt" generate points --n "$1" --seed 1 -o "$dir/u$1.xyz"
  "$py" - "$dir/u$1.xyz" "$dir/sq$1.poly" "$dir/sq$1.xyz" <<'EOF'
import sys
pts = [l.split()[:2] for l in open(sys.argv[1]) if l.strip() and not l.startswith('#')]
c = [("-0.001", "-0.001"), ("1.001", "-0.001"), ("1.001", "1.001"), ("-0.001", "1.001")]
allp = c + pts
with open(sys.argv[2], 'w') as f:
    f.write(f"{len(allp)} 2 0 0\n")
    for i, (x, y) in enumerate(allp):
        f.write(f"{i} {x} {y}\n")
    f.write("4 0\n0 0 1\n1 1 2\n2 2 3\n3 3 0\n0\n")
with open(sys.argv[3], 'w') as f:
    for x, y in allp:
        f.write(f"{x} {y}\n")
EOF
}

# run BIN FILE K: prints "cpu wall status" of one triangulate (status: ok or exitN).
run() {
  local rc=0 u s w
  /usr/bin/time -o "$dir/time" -f "%U %S %e" "$1" triangulate "$2" --k "$3" \
    --measure min-weight -o "$dir/out.json" >/dev/null 2>"$dir/err" || rc=$?
  read -r u s w < <(tail -n 1 "$dir/time")
  local st=ok
  [ "$rc" -eq 0 ] || st="exit$rc"
  echo "$(awk -v u="$u" -v s="$s" 'BEGIN { printf "%.2f", u + s }') $w $st"
}

ratio() { awk -v a="$1" -v b="$2" 'BEGIN { if (b > 0) printf "%.2f", a / b; else print "-" }'; }

echo "| n inside | k | polygon CPU s | polygon wall s | point set CPU s | point set wall s | CPU ratio | wall ratio |"
echo "|---|---|---|---|---|---|---|---|"
for n in ${HODT_BENCH_N:-100000}; do
  square "$n"
  for k in ${HODT_BENCH_K:-0 1 2 3 4 5}; do
    read -r pc pw ps <<<"$(run "$hodt" "$dir/sq$n.poly" "$k")"
    read -r xc xw xs <<<"$(run "$hodt" "$dir/sq$n.xyz" "$k")"
    echo "| $n | $k | $pc ($ps) | $pw | $xc ($xs) | $xw | $(ratio "$pc" "$xc") | $(ratio "$pw" "$xw") |"
  done
done

echo
echo "| n inside | k | polygon CPU s | polygon wall s | result | before: CPU s | before: wall s | before: result |"
echo "|---|---|---|---|---|---|---|---|"
for n in ${HODT_BENCH_SMALL:-10 100 1000}; do
  square "$n"
  for k in 0 3; do
    read -r pc pw ps <<<"$(run "$hodt" "$dir/sq$n.poly" "$k")"
    if [ -n "$before" ]; then
      read -r bc bw bs <<<"$(run "$before" "$dir/sq$n.poly" "$k")"
    else
      bc=- bw=- bs=-
    fi
    echo "| $n | $k | $pc | $pw | $ps | $bc | $bw | $bs |"
  done
done
