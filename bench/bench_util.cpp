// SPDX-License-Identifier: GPL-3.0-or-later
// The baseline of the benchmarks' ratios: CGAL's Delaunay triangulation of the points alone.
#include "bench_util.hpp"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <chrono>
#include <utility>

namespace hodt {

double time_cgal_delaunay(const std::vector<Point2>& points) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
  using Tds = CGAL::Triangulation_data_structure_2<Vb>;
  using DT = CGAL::Delaunay_triangulation_2<K, Tds>;
  const auto t0 = std::chrono::steady_clock::now();
  DT dt;
  std::vector<std::pair<K::Point_2, int>> input;
  input.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    input.emplace_back(K::Point_2(points[i].x, points[i].y), static_cast<int>(i));
  dt.insert(input.begin(), input.end());  // spatially sorted insertion
  const auto t1 = std::chrono::steady_clock::now();
  return std::chrono::duration<double>(t1 - t0).count();
}

}  // namespace hodt
