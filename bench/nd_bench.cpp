// SPDX-License-Identifier: GPL-3.0-or-later
// Non-decomposable measures on random terrain polygons (issue 4), in one process:
//   hodt_bench_nd N K [SEED] [MEASURES]
// The polygon is random_delaunay_polygon(N, SEED) with terrain_elevations(vertices, SEED) as z.
// One OrderK build (K), then every measure's solver on it (MEASURES: a comma-separated list,
// default min-weight,min-local-minima,min-max-area-ratio,max-convex-edges,min-max-degree);
// prints one Markdown row per measure:
//   | n | k | measure | OrderK s | solve s | solve / min-weight solve | value | peak MB |
// Times are process CPU seconds (std::clock); min-weight is solved first, in the same run.
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <sstream>
#include <string>
#include <vector>

#include "bench_util.hpp"
#include "hodt/domain.hpp"
#include "hodt/generate.hpp"
#include "hodt/nondecomposable.hpp"
#include "hodt/order_k.hpp"

using hodt::bench::peak_mb;
using hodt::bench::seconds_since;

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s N K [SEED] [MEASURES]\n", argv[0]);
    return 2;
  }
  const std::size_t n = std::strtoull(argv[1], nullptr, 10);
  const int k = std::atoi(argv[2]);
  const std::uint64_t seed = argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 1;
  std::vector<std::string> measures{"min-weight", "min-local-minima", "min-max-area-ratio",
                                    "max-convex-edges", "min-max-degree"};
  if (argc > 4) {
    measures.clear();
    std::istringstream in(argv[4]);
    for (std::string m; std::getline(in, m, ',');) measures.push_back(m);
    if (measures.empty() || measures[0] != "min-weight")
      measures.insert(measures.begin(), "min-weight");
  }
  auto verts = hodt::random_delaunay_polygon(n, seed);
  auto z = hodt::terrain_elevations(verts, seed);
  const hodt::Domain poly = hodt::Domain::polygon(std::move(verts), std::move(z));

  std::clock_t t = std::clock();
  const hodt::OrderK ok(poly.points(), k);
  const double tk = seconds_since(t);
  double t_weight = 0;
  for (const auto& m : measures) {
    t = std::clock();
    const hodt::SolveResult r = hodt::solve_polygon_by_name(poly, ok, k, m, false);
    const double ts = seconds_since(t);
    if (m == "min-weight") t_weight = ts;
    std::printf("| %zu | %d | %s | %.3f | %.3f | %.1f | %s | %.0f |\n", n, k, m.c_str(), tk, ts,
                t_weight > 0 ? ts / t_weight : 0.0,
                r.found ? std::to_string(r.value).c_str() : "none", peak_mb());
    std::fflush(stdout);
  }
  return 0;
}
