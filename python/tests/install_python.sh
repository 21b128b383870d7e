#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# CTest python_install: `cmake --install` of this build tree into a fresh prefix, then
# `import hodt` from there with Debian's interpreter (lib/python3.X/dist-packages under any
# prefix but /usr), and a DESTDIR install with --prefix /usr (lib/python3/dist-packages).
#   install_python.sh BUILD_DIR PYTHON
set -euo pipefail
build=$1
python=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
ver=$("$python" -c 'import sys; print(f"{sys.version_info[0]}.{sys.version_info[1]}")')
check() {  # check SITE_DIR: import hodt from SITE_DIR only, and triangulate a square
  out=$(cd "$tmp" && PYTHONPATH="$1" "$python" -c '
import hodt, numpy as np
assert hodt.__file__.startswith("'"$1"'"), hodt.__file__
t = hodt.triangulate(np.array([[0, 0], [1, 0], [1, 1], [0, 1], [0.4, 0.6]]), k=1)
print(len(t.triangles), t.triangles.dtype)')
  echo "import hodt from $1: $out"
  [ "$out" = "4 int32" ] || { echo "unexpected output: $out" >&2; exit 1; }
}
cmake --install "$build" --prefix "$tmp/prefix" >/dev/null
check "$tmp/prefix/lib/python$ver/dist-packages"
DESTDIR="$tmp/root" cmake --install "$build" --prefix /usr >/dev/null
check "$tmp/root/usr/lib/python3/dist-packages"
