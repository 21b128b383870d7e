// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// \file triangulation.hpp
/// A triangulation of a domain: its triangles (counter-clockwise, input indices), the order of
/// each triangle, and the checks that it really triangulates its Domain.

#include <array>
#include <string>
#include <vector>

#include "hodt/domain.hpp"
#include "hodt/predicates.hpp"

namespace hodt {

/// A triangulation with the order of each of its triangles.
struct Triangulation {
  std::vector<std::array<int, 3>> triangles;  ///< counter-clockwise, input indices
  std::vector<int> orders;                    ///< orders[i]: order of triangles[i]
  int max_order = 0;                          ///< largest order (0 when there is no triangle)
};

/// Where a list of triangles came from, so that validation errors can name file and line.
struct TriangulationSource {
  std::string file;                 ///< triangulation file ("" when unknown)
  std::vector<long> triangle_line;  ///< 1-based line of each triangle (empty when unknown)
  long end_line = 0;                ///< line for errors about the whole triangulation
};

/// Order of each triangle: the number of points of `pts` strictly inside its circumcircle (a
/// point on the circle is not inside; corners and every other point count alike).
///
/// Builds the Delaunay triangulation of `pts` once and, per triangle, walks from its corners
/// over Delaunay neighbours that lie inside or on the circle (the points of a closed disk
/// induce a connected subgraph of any Delaunay triangulation). Exact predicates throughout.
/// Cost: O(n log n) plus, per triangle, the degrees of the points in its closed circumdisk.
/// \param pts pairwise distinct, at least 3, not all collinear (a validated Domain's points)
/// \param tris triangles as indices into pts, either orientation
/// \throws InputError naming the triangle when an index is out of range or the corners are
///         collinear or repeated
std::vector<int> triangle_orders(const std::vector<Point2>& pts,
                                 const std::vector<std::array<int, 3>>& tris);

/// Triangulation with orders and max_order filled in from `tris` (kept as given).
/// \throws InputError as triangle_orders.
Triangulation make_triangulation(const std::vector<Point2>& pts,
                                 std::vector<std::array<int, 3>> tris);

/// Makes every clockwise triangle counter-clockwise by swapping its last two corners.
/// Triangles with an index out of range or collinear corners are left as they are (for
/// validate_triangulation to report). \returns the number of triangles turned. O(T).
std::size_t orient_counter_clockwise(const std::vector<Point2>& pts,
                                     std::vector<std::array<int, 3>>& tris);

/// Checks that `tris` is a triangulation of exactly the domain: for a point set, of its convex
/// hull with every point a vertex; for a polygon, of the polygon with every vertex a vertex and
/// every interior segment an edge (with hole points: the hole regions left uncovered).
///
/// Checks, in this order: indices in range; corners distinct, not collinear, counter-clockwise;
/// every edge in at most two triangles, one on each side; every edge in one triangle only is a
/// boundary edge of the domain, with the triangle inside, and every boundary edge of the domain
/// (convex hull edges split at collinear points, or the polygon's edges) is in a triangle;
/// every vertex used; Euler's formula V - E + F = 1. With all triangles counter-clockwise the
/// formal sum of the triangles has the domain's boundary as its boundary, so every point of
/// the domain is covered exactly once (winding number 1) and nothing outside is: the areas sum
/// to the domain's area, exactly, without computing an area.
/// O(n log n + T log T).
/// \throws InputError naming the triangle indices (and file/line from `src` when given).
void validate_triangulation(const Domain& domain, const std::vector<std::array<int, 3>>& tris,
                            const TriangulationSource& src = {});

/// Convex hull of pts, counter-clockwise, keeping the points in the relative interior of hull
/// edges (so consecutive entries are the boundary edges of every triangulation of pts).
/// \pre at least 3 points, pairwise distinct, not all collinear. O(n log n).
std::vector<int> convex_hull_with_collinear(const std::vector<Point2>& pts);

}  // namespace hodt
