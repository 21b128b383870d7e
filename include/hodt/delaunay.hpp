// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// \file delaunay.hpp
/// The Delaunay triangulation of a point set, exposed as plain arrays. The only place CGAL's
/// triangulation types appear is its implementation.

#include <array>
#include <vector>

#include "hodt/predicates.hpp"

namespace hodt {

/// One Delaunay triangulation (when four or more points are cocircular, CGAL's choice).
struct DelaunayTriangulation {
  std::vector<std::array<int, 3>> triangles;  ///< counter-clockwise, indices into the points
  std::vector<int> adjacency_begin;           ///< CSR offsets, size n + 1
  std::vector<int> adjacency;                 ///< neighbours of each vertex, counter-clockwise
  std::vector<int> hull;                      ///< convex hull vertices, counter-clockwise

  /// Neighbour count of vertex v.
  int degree(int v) const { return adjacency_begin[v + 1] - adjacency_begin[v]; }
};

/// Delaunay triangulation of distinct, not all collinear points. O(n log n) expected.
/// \pre points pairwise distinct, at least 3, not all collinear (Domain guarantees it).
DelaunayTriangulation delaunay(const std::vector<Point2>& points);

}  // namespace hodt
