// OrderK build against CGAL's Delaunay triangulation of the same points, in one process:
//   hodt_bench_order_k N K [SEED [THREADS]]
// prints one Markdown table row; with THREADS = 1 (the default):
//   | n | K | Delaunay s | OrderK s | ratio | edges/pt | useful(K)/pt | triangles/pt | peak MB |
// with THREADS != 1 (0 = all cores), the build's wall time too:
//   | n | K | threads | Delaunay s | OrderK CPU s | OrderK wall s | wall / Delaunay |
//   CPU / Delaunay | edges/pt | useful(K)/pt | triangles/pt | peak MB |
// Times are process CPU seconds (std::clock, all threads), so other load on the machine does
// not inflate them, except the wall seconds of a parallel build; the Delaunay time (one
// thread) is measured first, on the same points, in the same run.
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <random>
#include <vector>

#include "hodt/delaunay.hpp"
#include "hodt/order_k.hpp"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s N K [SEED [THREADS]]\n", argv[0]);
    return 2;
  }
  const long n = std::atol(argv[1]);
  const int k = std::atoi(argv[2]);
  const unsigned seed = argc > 3 ? static_cast<unsigned>(std::atol(argv[3])) : 1u;
  const unsigned threads = argc > 4 ? static_cast<unsigned>(std::atol(argv[4])) : 1u;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<hodt::Point2> pts(static_cast<std::size_t>(n));
  for (auto& p : pts) p = {u(rng), u(rng)};

  const std::clock_t c0 = std::clock();
  hodt::time_cgal_delaunay(pts);
  const std::clock_t c1 = std::clock();
  const auto w1 = std::chrono::steady_clock::now();
  hodt::OrderK ok(pts, k, threads);
  const auto w2 = std::chrono::steady_clock::now();
  const std::clock_t c2 = std::clock();
  const double td = double(c1 - c0) / CLOCKS_PER_SEC, tk = double(c2 - c1) / CLOCKS_PER_SEC;
  const double tw = std::chrono::duration<double>(w2 - w1).count();

  std::size_t useful = 0;
  for (std::size_t e = 0; e < ok.edge_count(); ++e) useful += ok.useful_order(e) <= k;
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  const double dn = static_cast<double>(n);
  if (threads == 1)
    std::printf("| %ld | %d | %.3f | %.3f | %.1f | %.2f | %.2f | %.2f | %.0f |\n", n, k, td, tk,
                tk / td, ok.edge_count() / dn, useful / dn, ok.stats().triangles / dn,
                ru.ru_maxrss / 1024.0);
  else
    std::printf("| %ld | %d | %u | %.3f | %.3f | %.3f | %.1f | %.1f | %.2f | %.2f | %.2f | %.0f |\n",
                n, k, threads, td, tk, tw, tw / td, tk / td, ok.edge_count() / dn, useful / dn,
                ok.stats().triangles / dn, ru.ru_maxrss / 1024.0);
  return 0;
}
