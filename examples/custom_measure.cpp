// SPDX-License-Identifier: GPL-3.0-or-later
// A user-defined decomposable measure through the C++ API: minimise the sum of squared edge
// lengths (each interior edge is shared by two triangles, so it counts half in each).
// Run: build/examples/custom_measure
#include <cstdio>

#include "hodt/solve_polygon.hpp"

int main() {
  // A small non-convex polygon on integer coordinates (either orientation is accepted).
  const hodt::Domain polygon =
      hodt::Domain::polygon({{6, 1}, {3, 1}, {5, 6}, {0, 5}, {0, 4}, {1, 2}, {2, 1}, {3, 0}});

  hodt::Measure squared;
  squared.name = "min-sum-squared-edges";
  squared.combine = hodt::Combine::Sum;
  squared.sense = hodt::Sense::Minimize;
  squared.cost = [](const hodt::TriangleView& t) {
    double s = 0;
    for (int i = 0; i < 3; ++i) {
      const hodt::Point2 &p = t.p(i), &q = t.p((i + 1) % 3);
      const double l2 = (p.x - q.x) * (p.x - q.x) + (p.y - q.y) * (p.y - q.y);
      s += t.boundary_edge[i] ? l2 : 0.5 * l2;
    }
    return s;
  };

  const hodt::OrderK ok(polygon.points(), /*max_k=*/2);
  for (int k = 0; k <= 2; ++k) {
    const hodt::SolveResult r = hodt::solve_polygon(polygon, ok, k, squared);
    if (!r.found) {
      std::printf("k = %d: no order-%d triangulation (lowest order %d)\n", k, k, *r.lowest_order);
      continue;
    }
    std::printf("k = %d: value %.4f, max order %d, triangles:", k, r.value,
                r.triangulation.max_order);
    for (const auto& tri : r.triangulation.triangles)
      std::printf(" (%d %d %d)", tri[0], tri[1], tri[2]);
    std::printf("\n");
  }
  return 0;
}
