// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// \file brute_force.hpp
/// Brute-force reference for the order-k structure (tests only).
///
/// Independent of the library: exact GMP rational arithmetic (no CGAL, no hodt predicates),
/// every point tested against every circle, and an exhaustive enumeration of ALL order-k
/// triangulations of the convex hull. Meant for n <= 12 or so (hard limit 16).
///
/// Definitions (no general-position assumption):
/// - order of a triangle: number of input points strictly inside its circumcircle;
/// - empty triangle: no input point in the closed triangle except its corners;
/// - order-k triangulation: triangulation of the convex hull whose vertices are all the
///   points, every triangle empty and of order <= k;
/// - useful order-k edge: an edge of at least one order-k triangulation;
/// - fixed order-k edge: a useful edge properly crossed by no other useful edge;
/// - useful triangle: empty triangle of order <= k whose three edges are useful.

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "hodt/order_k.hpp"
#include "hodt/predicates.hpp"

namespace hodt::reference {

struct BruteOrderK {
  /// Union of the edges of all order-k triangulations; [a, b], a < b, sorted.
  std::vector<std::array<int, 2>> useful_edges;
  /// Useful edges that no other useful edge properly crosses; sorted.
  std::vector<std::array<int, 2>> fixed_edges;
  /// Every empty triangle of order <= k (a < b < c), sorted.
  std::vector<hodt::OrderKTriangle> triangles;
  /// Triangles of `triangles` whose three edges are useful; sorted.
  std::vector<hodt::OrderKTriangle> useful_triangles;
  /// Number of distinct order-k triangulations.
  std::size_t triangulation_count = 0;
  /// Extra (self-check of the reference): intersection of the edge sets of all order-k
  /// triangulations, computed by the enumeration independently of `fixed_edges` (the two
  /// must agree). Sorted; empty when there is no order-k triangulation.
  std::vector<std::array<int, 2>> edges_in_every_triangulation;
};

/// Brute-force order-k structure of pts (pairwise distinct, not all collinear, n <= 16).
/// Throws std::invalid_argument otherwise.
BruteOrderK brute_order_k(const std::vector<hodt::Point2>& pts, int k);

/// Same as brute_order_k(pts, k) for every k = 0..max_k (shares the exact predicates).
std::vector<BruteOrderK> brute_order_k_all(const std::vector<hodt::Point2>& pts, int max_k);

/// Exact predicates of the reference (GMP rationals), for tests:
/// sign of the orientation of (a, b, c): +1 counter-clockwise, 0 collinear, -1 clockwise.
int exact_orientation(const hodt::Point2& a, const hodt::Point2& b, const hodt::Point2& c);
/// +1 when d is strictly inside the circle through a, b, c (not collinear), 0 on it, -1
/// outside.
int exact_in_circle(const hodt::Point2& a, const hodt::Point2& b, const hodt::Point2& c,
                    const hodt::Point2& d);

}  // namespace hodt::reference
