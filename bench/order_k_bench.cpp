// SPDX-License-Identifier: GPL-3.0-or-later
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
// HODT_BENCH_VERBOSE=1 also prints, on stderr, the time of each phase of the build and its
// event counts (pencils, gathers, ...), when the library is configured with
// -DHODT_PHASE_COUNTERS=ON (e.g. cmake -B build-phases -DHODT_PHASE_COUNTERS=ON ...).
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <random>
#include <vector>

#include "bench_util.hpp"
#include "hodt/delaunay.hpp"
#include "hodt/detail/order_k_phases.hpp"
#include "hodt/order_k.hpp"

namespace {
void print_phases(double total) {
  const auto ph = hodt::detail::order_k_phases();
  if (!ph.enabled) {
    std::fprintf(stderr,
                 "phase counters: not compiled in (configure with "
                 "-DHODT_PHASE_COUNTERS=ON)\n");
    return;
  }
  // The counters read the time stamp counter: wall time, which on a loaded machine includes the
  // time the thread waited for a core. The CPU column scales them to the build's CPU time.
  double sum = 0;
  for (const auto& [name, s] : ph.seconds) sum += s;
  const double cpu = sum > 0 ? total / sum : 0;
  std::fprintf(stderr, "| phase | counter s | CPU s (scaled) | %% |\n|---|---|---|---|\n");
  for (const auto& [name, s] : ph.seconds)
    if (s > 0)
      std::fprintf(stderr, "| %s | %.3f | %.2f | %.1f |\n", name.c_str(), s, s * cpu,
                   100 * s / sum);
  std::fprintf(stderr, "| sum of phases | %.3f | %.2f (build CPU) | 100 |\n", sum, total);
  std::uint64_t pencils = 0, points = 0;
  for (const auto& [name, c] : ph.counts) {
    std::fprintf(stderr, "%s: %llu\n", name.c_str(), static_cast<unsigned long long>(c));
    if (name == "pencils") pencils = c;
    if (name == "points evaluated") points = c;
  }
  double pencil_s = 0;
  for (const auto& [name, s] : ph.seconds)
    if (name == "gather" || name == "key scan" || name == "certificate" || name == "graph search" ||
        name == "post-processing" || name == "closure")
      pencil_s += s;
  if (pencils > 0)
    std::fprintf(
        stderr,
        "pencils per point: %.2f; CPU us per pencil (gather, key scan, certificate, "
        "graph search, post-processing, closure): %.3f\n",
        static_cast<double>(pencils) / static_cast<double>(std::max<std::uint64_t>(points, 1)),
        1e6 * pencil_s * cpu / static_cast<double>(pencils));
}
}  // namespace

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
  const bool verbose = std::getenv("HODT_BENCH_VERBOSE") != nullptr;
  if (verbose) hodt::detail::reset_order_k_phases();
  const std::clock_t c1 = std::clock();
  const auto w1 = std::chrono::steady_clock::now();
  hodt::OrderK ok(pts, k, threads);
  const auto w2 = std::chrono::steady_clock::now();
  const std::clock_t c2 = std::clock();
  const double td = double(c1 - c0) / CLOCKS_PER_SEC, tk = double(c2 - c1) / CLOCKS_PER_SEC;
  const double tw = std::chrono::duration<double>(w2 - w1).count();
  if (verbose) print_phases(tk);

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
    std::printf(
        "| %ld | %d | %u | %.3f | %.3f | %.3f | %.1f | %.1f | %.2f | %.2f | %.2f | %.0f |\n", n, k,
        threads, td, tk, tw, tw / td, tk / td, ok.edge_count() / dn, useful / dn,
        ok.stats().triangles / dn, ru.ru_maxrss / 1024.0);
  return 0;
}
