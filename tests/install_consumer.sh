#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# CTest install_consumer: `cmake --install` of this build tree into a fresh prefix, then
# tests/consumer (its own CMake project: find_package(hodt), hodt::hodt) configured, built and
# run against it; its output must be the optimal order-1 TIN of a 5 x 5 grid, and the
# installed `hodt` must run.
#   install_consumer.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" >/dev/null
cmake -S "$src/tests/consumer" -B "$tmp/consumer" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$tmp/prefix" >/dev/null
cmake --build "$tmp/consumer" >/dev/null
out=$("$tmp/consumer/consumer")
echo "consumer: $out"
# 32 triangles; order 1 lets no diagonal longer than sqrt(2) in: weight 40 + 16 sqrt(2)
[ "$out" = "32 62.627417" ] || { echo "unexpected consumer output: $out" >&2; exit 1; }
"$tmp/prefix/bin/hodt" --version
