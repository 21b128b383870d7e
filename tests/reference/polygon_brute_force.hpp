// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// \file polygon_brute_force.hpp
/// Brute-force reference for optimal (order-k) triangulations of simple polygons (tests only).
///
/// Independent of the library: its own exact predicates on GMP rationals (no CGAL, no hodt
/// predicates, no hodt measures), an exhaustive enumeration of ALL triangulations of the
/// polygon, and its own cost functions for the 11 decomposable measures of the contract.
/// Meant for n <= 10 or so (hard limit 13: a convex 13-gon has 58786 triangulations).
///
/// Definitions (no general-position assumption; vertices on integer grids are fine):
/// - a triangulation of the polygon uses its vertices only; its triangles are non-degenerate,
///   inside the polygon, and their edges are polygon edges or diagonals (open segments inside
///   the polygon's interior, touching no vertex);
/// - order of a triangle: number of polygon vertices strictly inside its circumcircle (every
///   vertex counts; polygon edges are ignored); a vertex on the circle is not inside;
/// - order-k triangulation: every triangle has order <= k;
/// - the value of a triangulation: the combine (sum / max / min) of its triangles' costs.

#include <array>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "hodt/predicates.hpp"

namespace hodt::reference {

/// A triangle of a polygon triangulation, as the reference sees it.
struct RefTriangle {
  int a, b, c;            ///< corners, counter-clockwise, input indices
  int order;              ///< vertices strictly inside the circumcircle
  bool empty;             ///< no vertex in the closed triangle other than the corners
  bool boundary_edge[3];  ///< edge i (corner i to corner (i + 1) % 3) is a polygon edge
};

enum class RefCombine { Sum, Max, Min };

/// A decomposable measure, written independently of hodt::Measure.
struct RefMeasure {
  std::string name;
  RefCombine combine;
  bool maximise;
  /// Cost of one triangle of the polygon `pts`.
  std::function<double(const std::vector<hodt::Point2>& pts, const RefTriangle& t)> cost;
};

/// The 11 decomposable measures of the contract, in its order: min-weight (total length of
/// all edges, boundary edges included, each once), min-max-edge, max-min-edge, max-min-angle,
/// min-max-angle (degrees), min-max-area, max-min-area, min-max-circumradius,
/// max-min-circumradius, min-max-radius-edge (circumradius / shortest edge), min-max-order.
const std::vector<RefMeasure>& reference_measures();
/// One of reference_measures() by name. Throws std::invalid_argument for an unknown name.
const RefMeasure& reference_measure(const std::string& name);

/// Answer of the reference for one (measure, k).
struct BruteResult {
  bool found = false;                      ///< an order-k triangulation exists
  double value = 0;                        ///< when found: the optimum value
  std::vector<RefTriangle> triangulation;  ///< when found: one optimal triangulation
  int lowest_order = 0;  ///< the lowest k with an order-k triangulation (always filled)
};

/// Every triangulation of a simple polygon, with exact orders. Enumerates by recursion on the
/// edge (0, n-1): each triangulation of the sub-polygon p_i..p_j has exactly one triangle
/// (i, q, j), i < q < j, on the edge (i, j), and the rest triangulates p_i..p_q and p_q..p_j.
class BrutePolygon {
 public:
  /// \param polygon vertices of a simple polygon in order (either orientation), 3 <= n <= 13.
  /// Throws std::invalid_argument otherwise (n out of range, or not a simple polygon as far as
  /// the enumeration can tell: no triangulation).
  explicit BrutePolygon(std::vector<hodt::Point2> polygon);

  std::size_t size() const { return pts_.size(); }
  const std::vector<hodt::Point2>& points() const { return pts_; }
  /// All triangulations (each a list of n - 2 triangles).
  const std::vector<std::vector<RefTriangle>>& triangulations() const { return tris_; }
  /// The lowest order of a triangulation (the min-max-order optimum).
  int lowest_order() const { return lowest_order_; }
  /// True when (a, b), a != b, is a polygon edge or a diagonal.
  bool is_edge_or_diagonal(int a, int b) const;

  /// Optimum of `m` over the order-k triangulations (k = nullopt: no limit).
  BruteResult optimum(const RefMeasure& m, std::optional<int> k) const;

  /// The value of a triangulation under m (the combine of its triangles' costs).
  double value(const RefMeasure& m, const std::vector<RefTriangle>& t) const;

 private:
  std::vector<hodt::Point2> pts_;
  std::vector<std::vector<RefTriangle>> tris_;
  std::vector<int> max_order_;  // per triangulation
  std::vector<char> diag_;      // n * n
  int lowest_order_ = 0;
};

/// The polygon as C++ source (for failure messages): `{{x, y}, {x, y}, ...}` with exact
/// (hexadecimal floating) coordinates.
std::string polygon_as_code(const std::vector<hodt::Point2>& polygon);

}  // namespace hodt::reference
