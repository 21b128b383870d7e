// SPDX-License-Identifier: GPL-3.0-or-later
// Optimal order-k triangulation of uniform random point sets through the fixed-edge regions
// (issue 5), in one process:
//   hodt_bench_points N K [SEED] [THREADS]
// prints one Markdown row:
//   | n | k | Delaunay s | OrderK s | regions s (CPU) | regions s (wall) | (OrderK + regions) /
//     Delaunay | regions | largest region (Delaunay triangles) | most components | found | peak MB
//     |
// CPU times are process CPU seconds (std::clock: all threads); the regions are solved with
// THREADS threads (default 1, so CPU and wall agree); the Delaunay time is CGAL's on the same
// points, in the same run; the ratio uses CPU seconds.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <vector>

#include "bench_util.hpp"
#include "hodt/delaunay.hpp"
#include "hodt/domain.hpp"
#include "hodt/generate.hpp"
#include "hodt/measure.hpp"
#include "hodt/order_k.hpp"
#include "hodt/regions.hpp"
#include "hodt/solve_domain.hpp"

using hodt::bench::peak_mb;
using hodt::bench::seconds_since;

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s N K [SEED] [THREADS]\n", argv[0]);
    return 2;
  }
  const std::size_t n = std::strtoull(argv[1], nullptr, 10);
  const int k = std::atoi(argv[2]);
  const std::uint64_t seed = argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 1;
  const unsigned threads = argc > 4 ? static_cast<unsigned>(std::atoi(argv[4])) : 1;
  const hodt::Domain d = hodt::Domain::point_set(hodt::random_points(n, seed));

  std::clock_t t = std::clock();
  hodt::time_cgal_delaunay(d.points());
  const double td = seconds_since(t);
  t = std::clock();
  const hodt::OrderK ok(d.points(), k);
  const double tk = seconds_since(t);
  hodt::DomainSolveOptions opt;
  opt.threads = threads;
  opt.max_components = 64;
  t = std::clock();
  const auto w0 = std::chrono::steady_clock::now();
  const hodt::DomainSolveResult r =
      hodt::solve_domain(d, ok, k, hodt::decomposable_measure("min-weight"), opt);
  const double tr = seconds_since(t);
  const double wr = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  const hodt::RegionFigures f = hodt::FixedEdgePartition(ok).figures(k);
  // HODT_BENCH_BREAKDOWN=R: to stderr, the region phase's parts (CPU s, best of R runs):
  // partition construction, regions(k), and solve_domain repeated R times (profiling aid).
  if (const char* env = std::getenv("HODT_BENCH_BREAKDOWN")) {
    const int reps = std::max(1, std::atoi(env));
    double best_ctor = 1e30, best_regions = 1e30, best_solve = 1e30;
    for (int i = 0; i < reps; ++i) {
      t = std::clock();
      const hodt::FixedEdgePartition part(ok);
      best_ctor = std::min(best_ctor, seconds_since(t));
      t = std::clock();
      const auto regs = part.regions(k);
      best_regions = std::min(best_regions, seconds_since(t));
      t = std::clock();
      const auto again =
          hodt::solve_domain(d, ok, k, hodt::decomposable_measure("min-weight"), opt);
      best_solve = std::min(best_solve, seconds_since(t));
      if (again.result.value != r.result.value) std::fprintf(stderr, "value differs\n");
      if (i == 0 && std::getenv("HODT_BENCH_HISTOGRAM")) {  // boundary lengths (components)
        std::vector<std::size_t> hist(66, 0);
        std::size_t with_components = 0;
        for (const auto& g : regs) {
          ++hist[std::min<std::size_t>(g.boundary.size(), 65)];
          with_components += !g.components.empty();
        }
        for (std::size_t L = 0; L < hist.size(); ++L)
          if (hist[L]) std::fprintf(stderr, "walk %zu: %zu\n", L, hist[L]);
        std::fprintf(stderr, "with components: %zu\n", with_components);
      }
    }
    std::fprintf(stderr,
                 "breakdown n=%zu k=%d: partition ctor %.3f s, regions(k) %.3f s, solve_domain "
                 "%.3f s, value %.17g\n",
                 n, k, best_ctor, best_regions, best_solve, r.result.value);
  }
  std::printf("| %zu | %d | %.3f | %.3f | %.3f | %.3f | %.1f | %zu | %zu | %zu | %s | %.0f |\n", n,
              k, td, tk, tr, wr, (tk + tr) / td, r.regions, f.max_size, r.max_components,
              r.result.found ? "found" : "none", peak_mb());
  return r.result.found ? 0 : 1;
}
