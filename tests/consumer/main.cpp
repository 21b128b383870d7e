// SPDX-License-Identifier: GPL-3.0-or-later
// Uses an installed hodt through its public headers: the optimal order-1 triangulation of least
// total edge length of a 5 x 5 integer grid (cocircular cells), printed as "triangles value".
#include <cstdio>

#include "hodt/domain.hpp"
#include "hodt/measure.hpp"
#include "hodt/order_k.hpp"
#include "hodt/solve_domain.hpp"

int main() {
  std::vector<hodt::Point2> pts;
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 5; ++x) pts.push_back({double(x), double(y)});
  const hodt::Domain domain = hodt::Domain::point_set(pts);
  const hodt::OrderK ok(domain.points(), 1);
  const auto r = hodt::solve_domain(domain, ok, 1, hodt::decomposable_measure("min-weight"));
  if (r.status != hodt::DomainSolveResult::Status::Found) return 1;
  std::printf("%zu %.6f\n", r.result.triangulation.triangles.size(), r.result.value);
  return 0;
}
