#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# min-max-degree and min-local-minima on terrain point sets (issue 5, item 3): the value, the
# proven lower bound ("-" when the value is proven optimal) and the CPU seconds of the whole
# `hodt triangulate` (one thread).   bash bench/run_nd_points.sh [BUILD_DIR]
set -euo pipefail
build=${1:-build-release}
hodt="$build/hodt"
[ -x "$hodt" ] || { echo "build first: make release" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "| n | k | measure | value | lower bound | CPU s | peak MB |"
echo "|---|---|---|---|---|---|---|"
for n in ${HODT_BENCH_N:-20000 100000}; do
  "$hodt" generate terrain --n "$n" --seed 4 -o "$tmp/t.xyz"
  for k in ${HODT_BENCH_K:-1 3 5}; do
    for m in min-max-degree min-local-minima; do
      /usr/bin/time -f "%U %S %M" -o "$tmp/time" \
        "$hodt" triangulate "$tmp/t.xyz" --k "$k" --measure "$m" --threads 1 -o "$tmp/out.json" 2>/dev/null
      read -r user sys kb < "$tmp/time"
      python3 - "$tmp/out.json" "$n" "$k" "$m" "$user" "$sys" "$kb" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
n, k, m, u, s, kb = sys.argv[2:]
lb = d.get("lower_bound", "-")
print(f"| {n} | {k} | {m} | {d['value']} | {lb} | {float(u) + float(s):.2f} | {int(kb) / 1024:.0f} |")
PY
    done
  done
done
