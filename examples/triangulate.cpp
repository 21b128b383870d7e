// SPDX-License-Identifier: GPL-3.0-or-later
// The library's one call: read a domain, triangulate it optimally, print the result.
// Run: build/examples/triangulate examples/data/terrain-200.xyz 2 min-weight
#include "hodt/triangulate.hpp"

#include <cstdio>
#include <cstdlib>

#include "hodt/io.hpp"

int main(int argc, char** argv) {
  if (argc != 4) return std::fprintf(stderr, "usage: triangulate FILE K MEASURE\n"), 2;
  const hodt::Domain domain = hodt::read_domain(argv[1]);
  const hodt::TriangulateResult r = hodt::triangulate(domain, std::atoi(argv[2]), argv[3]);
  if (r.status != hodt::TriangulateStatus::Found) return std::puts("no order-k triangulation"), 3;
  std::printf("%zu triangles, %s = %.17g, max order %d%s\n", r.triangulation.triangles.size(),
              argv[3], r.value, r.triangulation.max_order,
              r.optimal ? "" : " (not proven optimal)");
}
