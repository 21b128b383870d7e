// SPDX-License-Identifier: GPL-3.0-or-later
// CGAL's Delaunay triangulation of the points of an input file, the reference of the
// whole-command benchmarks (bench/run_triangulate.sh):
//   hodt_bench_delaunay FILE
// prints the CPU seconds (std::clock) of reading nothing else: the file is read first, then
// only hodt::time_cgal_delaunay is timed, three times, and the least is printed.
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <exception>

#include "bench_util.hpp"
#include "hodt/delaunay.hpp"
#include "hodt/io.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s FILE\n", argv[0]);
    return 2;
  }
  try {
    const hodt::Domain d = hodt::read_domain(argv[1]);
    double best = 1e300;
    for (int run = 0; run < 3; ++run) {
      const std::clock_t c0 = std::clock();
      hodt::time_cgal_delaunay(d.points());
      best = std::min(best, double(std::clock() - c0) / CLOCKS_PER_SEC);
    }
    std::printf("%.3f\n", best);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hodt_bench_delaunay: %s\n", e.what());
    return 2;
  }
  return 0;
}
