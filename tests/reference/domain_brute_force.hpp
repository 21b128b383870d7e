// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// \file domain_brute_force.hpp
/// Brute-force reference for optimal (order-k) triangulations of domains that are not simple
/// polygons (tests only): (a) a whole point set (domain = its convex hull, every point a
/// vertex) and (b) a simple polygon with points inside and, optionally, interior constraint
/// segments (every polygon edge and every interior segment is an edge).
///
/// Independent of the library: its own exact predicates on GMP rationals (no CGAL, no hodt
/// predicates, no hodt OrderK, no hodt measures), an exhaustive enumeration of ALL
/// triangulations of the domain, and the cost functions of reference_measures()
/// (polygon_brute_force.hpp, themselves written independently of hodt::Measure).
/// Meant for n <= 10 or so (hard limit 12).
///
/// Definitions (no general-position assumption; grid points, collinear and cocircular points
/// are fine):
/// - a triangulation of the domain: a set of non-degenerate triangles on the input points with
///   pairwise disjoint interiors, whose union is the domain; every triangle is empty (no input
///   point in the closed triangle other than its corners), so every input point is a vertex and
///   triangles meet edge to edge; every polygon edge and interior segment is an edge;
/// - order of a triangle: number of input points strictly inside its circumcircle (every input
///   point counts, polygon edges are ignored; a point on the circle is not inside);
/// - order-k triangulation: every triangle has order <= k;
/// - boundary edges (RefTriangle::boundary_edge, used by min-weight): the convex hull edges
///   split at collinear hull points (point set), or the polygon's edges. Interior segments are
///   interior edges (a triangle on each side).
///
/// Method: see domain_brute_force.cpp.

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "hodt/predicates.hpp"
#include "reference/polygon_brute_force.hpp"

namespace hodt::reference {

/// Answer of the domain reference for one (measure, k).
struct DomainOptimum {
  bool found = false;                      ///< an order-k triangulation exists
  double value = 0;                        ///< when found: the optimum value
  std::vector<RefTriangle> triangulation;  ///< when found: one optimal triangulation
  int lowest_order = 0;  ///< the lowest k with a triangulation of that order (always filled)
  std::size_t order_k_count = 0;  ///< number of order-k triangulations
  std::size_t optimal_count = 0;  ///< how many of them are optimal (values within 1e-9 rel.)
};

/// Every triangulation of a point set or of a polygon with points / segments inside, with
/// exact orders.
class BruteDomain {
 public:
  /// \param points input points, pairwise distinct, not all collinear, 3 <= n <= 12
  /// \param boundary empty: a point set (the convex hull is the domain); else the vertices of
  ///        a simple polygon in order (either orientation), each an index into points; every
  ///        point not on it must lie strictly inside it
  /// \param segments interior constraint segments (index pairs), strictly inside the polygon,
  ///        no point on their relative interiors, not crossing each other; only with a boundary
  /// Throws std::invalid_argument when the input is out of range or not as described (as far
  /// as the reference checks: n, distinctness, collinearity, no triangulation at all), and
  /// std::logic_error when a self-check of the enumeration fails.
  explicit BruteDomain(std::vector<hodt::Point2> points, std::vector<int> boundary = {},
                       std::vector<std::array<int, 2>> segments = {});

  std::size_t size() const { return pts_.size(); }
  const std::vector<hodt::Point2>& points() const { return pts_; }
  bool is_point_set() const { return point_set_; }
  /// Directed outer boundary edges (u, v), domain on the left: hull edges split at collinear
  /// points, or the polygon edges counter-clockwise.
  const std::vector<std::array<int, 2>>& outer_edges() const { return outer_; }
  /// Number of candidate triangles (empty, non-degenerate, inside, crossing no constraint).
  std::size_t candidate_count() const { return cand_.size(); }

  /// All triangulations; each triangle counter-clockwise, input indices.
  const std::vector<std::vector<RefTriangle>>& triangulations() const { return tris_; }
  /// Largest triangle order of triangulations()[i].
  int max_order(std::size_t i) const { return max_order_[i]; }
  /// The lowest order of a triangulation (the min-max-order optimum).
  int lowest_order() const { return lowest_order_; }
  /// Index into triangulations() of the triangulation with exactly these triangles (corner
  /// order and triangle order ignored), if any.
  std::optional<std::size_t> find(std::vector<std::array<int, 3>> triangles) const;

  /// Optimum of `m` over the order-k triangulations (k = nullopt: no limit).
  DomainOptimum optimum(const RefMeasure& m, std::optional<int> k) const;
  /// The value of a triangulation under m (the combine of its triangles' costs).
  double value(const RefMeasure& m, const std::vector<RefTriangle>& t) const;

 private:
  std::vector<hodt::Point2> pts_;
  bool point_set_ = true;
  std::vector<std::array<int, 2>> outer_;
  std::vector<RefTriangle> cand_;
  std::vector<std::vector<RefTriangle>> tris_;
  std::vector<std::vector<std::array<int, 3>>> keys_;  // sorted key of each triangulation
  std::vector<int> max_order_;
  int lowest_order_ = 0;
};

/// Exact (GMP) position of p against the simple polygon `poly` (vertices in order, either
/// orientation): +1 strictly inside, 0 on its boundary, -1 outside.
int exact_point_in_polygon(const std::vector<hodt::Point2>& poly, const hodt::Point2& p);

/// Exact (GMP): the closed segments [a, b] and [c, d] have a common point.
bool exact_segments_meet(const hodt::Point2& a, const hodt::Point2& b, const hodt::Point2& c,
                         const hodt::Point2& d);

/// Exact (GMP): p lies on the closed segment [a, b] (a != b).
bool exact_on_segment(const hodt::Point2& a, const hodt::Point2& b, const hodt::Point2& p);

/// The domain as C++ source (for failure messages): points (exact hexadecimal floating
/// coordinates), boundary and segments.
std::string domain_as_code(const std::vector<hodt::Point2>& points,
                           const std::vector<int>& boundary,
                           const std::vector<std::array<int, 2>>& segments);

}  // namespace hodt::reference
