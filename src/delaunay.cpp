// SPDX-License-Identifier: GPL-3.0-or-later
// Thin wrapper over CGAL's Delaunay_triangulation_2: the only place its types appear besides
// order_k.cpp. Exposes the triangulation as plain arrays.
#include "hodt/delaunay.hpp"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include "hodt/error.hpp"

namespace hodt {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb>;
using DT = CGAL::Delaunay_triangulation_2<K, Tds>;

void build(DT& dt, const std::vector<Point2>& points) {
  std::vector<std::pair<K::Point_2, int>> input;
  input.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    input.emplace_back(K::Point_2(points[i].x, points[i].y), static_cast<int>(i));
  dt.insert(input.begin(), input.end());  // spatially sorted insertion
}
}  // namespace

DelaunayTriangulation delaunay(const std::vector<Point2>& points) {
  DT dt;
  build(dt, points);
  const int n = static_cast<int>(points.size());
  HODT_ASSERT(static_cast<int>(dt.number_of_vertices()) == n);
  HODT_ASSERT(dt.dimension() == 2);
  DelaunayTriangulation out;
  out.triangles.reserve(dt.number_of_faces());
  for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f)
    out.triangles.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
  out.adjacency_begin.assign(n + 1, 0);
  std::vector<DT::Vertex_handle> vh(n);
  for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v) vh[v->info()] = v;
  for (int i = 0; i < n; ++i) {
    auto c = dt.incident_vertices(vh[i]), done = c;
    int d = 0;
    do {
      if (!dt.is_infinite(c)) ++d;
    } while (++c != done);
    out.adjacency_begin[i + 1] = out.adjacency_begin[i] + d;
  }
  out.adjacency.resize(out.adjacency_begin[n]);
  for (int i = 0; i < n; ++i) {
    auto c = dt.incident_vertices(vh[i]), done = c;
    int pos = out.adjacency_begin[i];
    do {
      if (!dt.is_infinite(c)) out.adjacency[pos++] = c->info();
    } while (++c != done);
  }
  auto c = dt.incident_vertices(dt.infinite_vertex()), done = c;
  do {
    out.hull.push_back(c->info());
  } while (++c != done);
  // incident_vertices of the infinite vertex turns clockwise as seen from the hull's inside.
  std::reverse(out.hull.begin(), out.hull.end());
  return out;
}

}  // namespace hodt
