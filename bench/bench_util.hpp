// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What the benchmark programs share: CPU seconds, the peak resident memory of the process and
// the time of CGAL's Delaunay triangulation (the baseline of every ratio).
#include <sys/resource.h>

#include <ctime>
#include <vector>

#include "hodt/predicates.hpp"

namespace hodt {
/// Seconds CGAL takes to build the Delaunay triangulation of `points` alone (insertion with
/// spatial sorting, vertex info), for benchmarks reporting ratios against it (bench_util.cpp:
/// the benchmarks' only CGAL code).
double time_cgal_delaunay(const std::vector<Point2>& points);
}  // namespace hodt

namespace hodt::bench {

/// Process CPU seconds (all threads) since `t` (a std::clock() value).
inline double seconds_since(std::clock_t t) {
  return double(std::clock() - t) / CLOCKS_PER_SEC;
}

/// Peak resident set of the process so far, in MB.
inline double peak_mb() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_maxrss / 1024.0;
}

}  // namespace hodt::bench
