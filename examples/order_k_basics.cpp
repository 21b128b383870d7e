// SPDX-License-Identifier: GPL-3.0-or-later
// The order-k structure of a small point set through the C++ API: build once for K, query
// every k <= K. Run: build/examples/order_k_basics
#include <cstdio>

#include "hodt/order_k.hpp"

int main() {
  // A 4 x 4 integer grid: every cell is cocircular, every row collinear.
  std::vector<hodt::Point2> pts;
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) pts.push_back({double(x), double(y)});

  const hodt::OrderK ok(pts, /*max_k=*/3);
  for (int k = 0; k <= ok.max_k(); ++k)
    std::printf("k = %d: %zu useful edges, %zu fixed, %zu empty triangles of order <= k\n", k,
                ok.useful_edges(k).size(), ok.fixed_edges(k).size(), ok.triangles(k).size());

  // The triangles on each side of the diagonal 0-5 (corner cell, both diagonals are useful).
  if (const auto e = ok.find_edge(0, 5)) {
    const auto [a, b] = ok.edge(*e);
    std::printf("edge %d-%d: useful from k = %d\n", a, b, ok.useful_order(*e));
    for (int side = 0; side < 2; ++side)
      for (const hodt::ThirdPoint& t : ok.third_points(*e, side))
        std::printf("  side %d: triangle (%d, %d, %d) of order %d\n", side, a, b, t.c, t.order);
  }
  return 0;
}
