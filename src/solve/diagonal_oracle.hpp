// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal: the exact diagonal test of the polygon DPs and the region walks (the method in
// diagonal_oracle.cpp).
#include <array>
#include <memory>
#include <vector>

#include "hodt/delaunay.hpp"
#include "hodt/predicates.hpp"

namespace hodt::detail {

/// "Is the segment between two polygon vertices a diagonal?", by walking a triangulation of
/// the polygon that has its boundary edges (a constrained Delaunay triangulation, or a
/// Delaunay triangulation that has them), kept as flat arrays, with exact predicates (an
/// inline floating-point filter, exact fallback). Cost per query: the degree of u plus the
/// number of triangulation edges the segment crosses. Const queries are safe from several
/// threads at once.
class DiagonalOracle {
 public:
  /// Every point of pts a vertex, the cycle `boundary` (input indices) constrained.
  DiagonalOracle(const std::vector<Point2>& pts, const std::vector<int>& boundary);
  /// The same oracle (the same answers), from `dt`, a Delaunay triangulation of pts (as
  /// OrderK::delaunay() gives it), when every boundary edge is an edge of it (no CDT to
  /// build); otherwise as the constructor above.
  DiagonalOracle(const std::vector<Point2>& pts, const std::vector<int>& boundary,
                 const DelaunayTriangulation& dt);
  /// A free-segment oracle over `vertices` only (input indices of pts, distinct) with the
  /// `constraints` (edges between them, pairwise non-crossing): is_diagonal(u, v) is then true
  /// when the open segment crosses no constraint and passes through no vertex (nothing is
  /// outside: the caller knows the segment starts inside its region).
  DiagonalOracle(const std::vector<Point2>& pts, const std::vector<int>& vertices,
                 const std::vector<std::array<int, 2>>& constraints);
  ~DiagonalOracle();
  DiagonalOracle(const DiagonalOracle&) = delete;
  DiagonalOracle& operator=(const DiagonalOracle&) = delete;
  /// True when segment (u, v) (vertex indices, not a polygon edge) is a diagonal: inside the
  /// polygon, crossing no boundary edge, no vertex in its relative interior.
  bool is_diagonal(int u, int v) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hodt::detail
