// SPDX-License-Identifier: GPL-3.0-or-later
// User-defined measures of two triangles sharing an edge (Silveira & van Kreveld, Theorem 4)
// through the C++ API: a min-max function and a count of a property of the quadrilateral.
//  - "min-max-quad-perimeter": minimise the largest perimeter of the quadrilateral formed by
//    the two triangles of an interior edge;
//  - "min-obtuse-pairs": minimise the number of interior edges whose two opposite angles are
//    both obtuse (flipping such an edge would make a better-shaped pair).
// Run: build/examples/custom_pair_measure
#include <cmath>
#include <cstdio>

#include "hodt/nondecomposable.hpp"

namespace {
double dist(const hodt::Point2& p, const hodt::Point2& q) {
  return std::hypot(p.x - q.x, p.y - q.y);
}
/// True when the angle at o of the triangle (o, u, v) is obtuse (exact for these integers).
bool obtuse(const hodt::Point2& o, const hodt::Point2& u, const hodt::Point2& v) {
  return (u.x - o.x) * (v.x - o.x) + (u.y - o.y) * (v.y - o.y) < 0;
}
}  // namespace

int main() {
  const hodt::Domain polygon = hodt::Domain::polygon(
      {{0, 0}, {4, 0}, {7, 1}, {9, 4}, {7, 7}, {4, 8}, {1, 7}, {-1, 4}, {2, 3}});

  hodt::PairMeasure perimeter;
  perimeter.name = "min-max-quad-perimeter";
  perimeter.combine = hodt::Combine::Max;   // the largest over the interior edges ...
  perimeter.sense = hodt::Sense::Minimize;  // ... as small as possible
  perimeter.no_edge_value = 0;
  // QuadView: triangles (a, b, c) and (b, a, d), counter-clockwise, sharing the edge a-b.
  perimeter.cost = [](const hodt::QuadView& q) {
    return dist(q.p(q.a), q.p(q.c)) + dist(q.p(q.c), q.p(q.b)) + dist(q.p(q.b), q.p(q.d)) +
           dist(q.p(q.d), q.p(q.a));
  };

  hodt::PairMeasure obtuse_pairs;
  obtuse_pairs.name = "min-obtuse-pairs";
  obtuse_pairs.combine = hodt::Combine::Sum;  // a count: 1 per edge with the property
  obtuse_pairs.sense = hodt::Sense::Minimize;
  obtuse_pairs.cost = [](const hodt::QuadView& q) {
    return obtuse(q.p(q.c), q.p(q.a), q.p(q.b)) && obtuse(q.p(q.d), q.p(q.a), q.p(q.b)) ? 1.0 : 0.0;
  };

  const hodt::OrderK ok(polygon.points(), /*max_k=*/3);
  for (const hodt::PairMeasure* m : {&perimeter, &obtuse_pairs})
    for (int k = 0; k <= 3; ++k) {
      const hodt::SolveResult r = hodt::solve_polygon_pairs(polygon, ok, k, *m);
      if (!r.found) {
        std::printf("%s, k = %d: no order-%d triangulation (lowest order %d)\n", m->name.c_str(), k,
                    k, *r.lowest_order);
        continue;
      }
      std::printf("%s, k = %d: value %.4f, max order %d\n", m->name.c_str(), k, r.value,
                  r.triangulation.max_order);
    }
  return 0;
}
