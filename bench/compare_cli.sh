#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Compares two hodt binaries on every input of tests/data and examples/data: `hodt triangulate`
# for every measure at k = 0, 1, 2, 3 and inf (JSON, OFF and SVG), and `hodt analyze`, `edges
# --fixed`, `triangles` at k = 2. Stdout, stderr and the exit code must be byte-identical.
# Usage: bench/compare_cli.sh OLD_HODT NEW_HODT   (prints the runs compared and any difference)
set -u
old=$1 new=$2
cd "$(dirname "$0")/.."
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
measures=$("$new" triangulate --help | awk '/^Measures/{on=1;next} on&&/^  [a-z]/{print $1} on&&/^$/{exit}')
[ -n "$measures" ] || { echo "no measures found in --help" >&2; exit 1; }
runs=0 diffs=0
compare() {
  "$old" "$@" >"$tmp/o1" 2>"$tmp/e1"; local r1=$?
  "$new" "$@" >"$tmp/o2" 2>"$tmp/e2"; local r2=$?
  runs=$((runs + 1))
  if [ $r1 != $r2 ] || ! cmp -s "$tmp/o1" "$tmp/o2" || ! cmp -s "$tmp/e1" "$tmp/e2"; then
    diffs=$((diffs + 1))
    echo "DIFFERENT ($r1 vs $r2): hodt $*"
  fi
}
for f in tests/data/*.poly tests/data/*.xyz tests/data/*.csv tests/data/*.node tests/data/*.txt \
         examples/data/*.poly examples/data/*.xyz; do
  case "$f" in *bad-*|*diag-*) continue ;; esac
  for m in $measures; do
    for k in 0 1 2 3 inf; do
      # --k inf on point sets is k = n - 3: keep to the small inputs.
      if [ $k = inf ] && [ "$(wc -l <"$f")" -gt 60 ]; then continue; fi
      compare triangulate "$f" --k $k --measure "$m"
    done
    compare triangulate "$f" --k 1 --measure "$m" --format off
    compare triangulate "$f" --k 1 --measure "$m" --format svg
  done
  compare analyze "$f" --k 2 --regions
  compare edges "$f" --k 2 --fixed
  compare triangles "$f" --k 2
done
echo "$runs runs compared, $diffs different"
[ $diffs = 0 ]
