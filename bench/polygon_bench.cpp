// SPDX-License-Identifier: GPL-3.0-or-later
// Optimal order-k triangulation of random simple polygons (issue 3), in one process:
//   hodt_bench_polygon N K MEASURE [SEED]      -> one row of the polygon table
//   hodt_bench_polygon --klincsek N K [SEED]   -> one row of the Klincsek table
// Polygons are random_delaunay_polygon(N, SEED) (made of Delaunay triangles, so they have an
// order-k triangulation for every k). Times are process CPU seconds (std::clock); the Delaunay
// time is CGAL's on the same vertices, in the same run.
// HODT_BENCH_ORDERK selects the OrderK: "restricted" (default: polygon_order_k, the polygon's
// own pairs, as `hodt triangulate` builds it), "full" (OrderK of the vertex set), or "both"
// (one row each, restricted first; the measure column says which; peak MB is the process's
// peak so far, so the full row's includes the restricted run's).
// HODT_BENCH_REPEAT=R (Klincsek table only) times the order-k run R times in the process and
// reports the median (the first run includes the process's cold start: page faults, caches);
// every run's time goes to stderr.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#include "bench_util.hpp"
#include "hodt/delaunay.hpp"
#include "hodt/domain.hpp"
#include "hodt/generate.hpp"
#include "hodt/measure.hpp"
#include "hodt/order_k.hpp"
#include "hodt/solve_polygon.hpp"

using hodt::bench::peak_mb;
using hodt::bench::seconds_since;

int main(int argc, char** argv) {
  const bool klincsek = argc > 1 && std::strcmp(argv[1], "--klincsek") == 0;
  const int a0 = klincsek ? 2 : 1;
  if (argc < a0 + 2 + (klincsek ? 0 : 1)) {
    std::fprintf(stderr, "usage: %s N K MEASURE [SEED] | --klincsek N K [SEED]\n", argv[0]);
    return 2;
  }
  const std::size_t n = std::strtoull(argv[a0], nullptr, 10);
  const int k = std::atoi(argv[a0 + 1]);
  const std::string measure = klincsek ? "min-weight" : argv[a0 + 2];
  const int seed_arg = a0 + (klincsek ? 2 : 3);
  const std::uint64_t seed = argc > seed_arg ? std::strtoull(argv[seed_arg], nullptr, 10) : 1;

  const hodt::Domain poly = hodt::Domain::polygon(hodt::random_delaunay_polygon(n, seed));
  const hodt::Measure& m = hodt::decomposable_measure(measure);

  const std::clock_t t0 = std::clock();
  hodt::time_cgal_delaunay(poly.points());
  const double td = seconds_since(t0);
  // HODT_BENCH_THREADS=T builds the OrderK on T threads (0: all cores) and reports its
  // elapsed time instead of its CPU time (the DP runs on one thread either way).
  const char* threads_env = std::getenv("HODT_BENCH_THREADS");
  const unsigned threads = threads_env ? static_cast<unsigned>(std::atoi(threads_env)) : 1;
  const char* which_env = std::getenv("HODT_BENCH_ORDERK");
  const std::string which = which_env ? which_env : "restricted";
  if (which != "restricted" && which != "full" && which != "both") {
    std::fprintf(stderr, "HODT_BENCH_ORDERK must be restricted, full or both\n");
    return 2;
  }
  const bool labelled = which == "both";
  const char* repeat_env = std::getenv("HODT_BENCH_REPEAT");
  const int repeat = klincsek && repeat_env ? std::max(1, std::atoi(repeat_env)) : 1;
  const auto build = [&](bool restricted) {
    return restricted ? hodt::polygon_order_k(poly, k, threads)
                      : hodt::OrderK(poly.points(), k, threads);
  };
  // CPU seconds since `c` on one thread, elapsed seconds since `w` on several.
  const auto since = [&](std::clock_t c, std::chrono::steady_clock::time_point w) {
    return threads == 1
               ? seconds_since(c)
               : std::chrono::duration<double>(std::chrono::steady_clock::now() - w).count();
  };
  const auto run = [&](bool restricted) {
    std::clock_t t = std::clock();
    const auto w0 = std::chrono::steady_clock::now();
    const hodt::OrderK ok = build(restricted);
    const double tk = since(t, w0);
    t = std::clock();
    const hodt::SolveResult r = hodt::solve_polygon(poly, ok, k, m);
    const double tdp = seconds_since(t);
    const std::string name =
        labelled ? measure + (restricted ? " (restricted)" : " (full)") : measure;
    if (!klincsek) {
      std::printf("| %zu | %d | %s | %.3f | %.3f | %.3f | %.1f | %s | %.0f |\n", n, k, name.c_str(),
                  td, tk, tdp, (tk + tdp) / td, r.found ? std::to_string(r.value).c_str() : "none",
                  peak_mb());
      if (std::getenv("HODT_BENCH_VERBOSE"))
        std::fprintf(stderr,
                     "  %s: %zu edges (%.2f per point), %zu triangles, %.0f MB, rounds %zu\n",
                     restricted ? "restricted" : "full", ok.edge_count(),
                     double(ok.edge_count()) / double(n), ok.stats().triangles,
                     double(ok.stats().bytes) / 1048576.0, ok.stats().rounds);
      return;
    }
    // The order-k run; with HODT_BENCH_VERBOSE its parts go to stderr: the build (and its
    // Delaunay stage: renumbering, CGAL's triangulation, its arrays), the DP, and CGAL's
    // Delaunay triangulation of the same vertices alone (medians with HODT_BENCH_REPEAT).
    std::vector<double> ts{tk + tdp}, tks{tk}, tdps{tdp}, tds{ok.stats().delaunay_seconds},
        tcgal{hodt::time_cgal_delaunay(poly.points())};
    if (repeat > 1) std::fprintf(stderr, "  order-k run 1: %.4f s\n", ts[0]);
    for (int i = 1; i < repeat; ++i) {
      std::clock_t c = std::clock();
      const auto w = std::chrono::steady_clock::now();
      const hodt::OrderK again = build(restricted);
      tks.push_back(since(c, w));
      c = std::clock();
      (void)hodt::solve_polygon(poly, again, k, m);
      tdps.push_back(seconds_since(c));
      ts.push_back(tks.back() + tdps.back());
      tds.push_back(again.stats().delaunay_seconds);
      tcgal.push_back(hodt::time_cgal_delaunay(poly.points()));
      std::fprintf(stderr, "  order-k run %d: %.4f s\n", i + 1, ts.back());
    }
    const auto median = [](std::vector<double> v) {
      std::sort(v.begin(), v.end());
      return v[v.size() / 2];
    };
    const double tr = median(ts);
    if (std::getenv("HODT_BENCH_VERBOSE"))
      std::fprintf(stderr,
                   "  parts (medians): build %.4f s (its Delaunay stage %.4f s), DP %.4f s; "
                   "CGAL Delaunay alone %.4f s\n",
                   median(tks), median(tds), median(tdps), median(tcgal));
    t = std::clock();
    const hodt::SolveResult u = hodt::solve_polygon_unrestricted(poly, m);
    const double tu = seconds_since(t);
    std::printf("| %zu | %d | %.4f | %.3f | %.0f | %.6g | %.6g |%s%s\n", n, k, tr, tu, tu / tr,
                r.found ? r.value : -1.0, u.value,
                labelled ? (restricted ? " restricted" : " full") : "",
                repeat > 1 ? (" median of " + std::to_string(repeat)).c_str() : "");
  };
  if (which != "full") run(true);
  if (which != "restricted") run(false);
  return 0;
}
