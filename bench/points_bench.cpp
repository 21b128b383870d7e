// Optimal order-k triangulation of uniform random point sets through the fixed-edge regions
// (issue 5), in one process:
//   hodt_bench_points N K [SEED] [THREADS]
// prints one Markdown row:
//   | n | k | Delaunay s | OrderK s | regions s (CPU) | regions s (wall) | (OrderK + regions) /
//     Delaunay | regions | largest region (Delaunay triangles) | most components | found | peak MB |
// CPU times are process CPU seconds (std::clock: all threads); the regions are solved with
// THREADS threads (default 1, so CPU and wall agree); the Delaunay time is CGAL's on the same
// points, in the same run; the ratio uses CPU seconds.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>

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
  std::printf("| %zu | %d | %.3f | %.3f | %.3f | %.3f | %.1f | %zu | %zu | %zu | %s | %.0f |\n", n,
              k, td, tk, tr, wr, (tk + tr) / td, r.regions, f.max_size, r.max_components,
              r.result.found ? "found" : "none", peak_mb());
  return r.result.found ? 0 : 1;
}
