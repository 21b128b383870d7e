// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// \file solve_polygon.hpp
/// Optimal order-k triangulations of simple polygons (Silveira & van Kreveld, Section 3,
/// Theorem 1) and the unrestricted O(n^3) dynamic program of Klincsek (k = infinity).

#include <optional>

#include "hodt/domain.hpp"
#include "hodt/measure.hpp"
#include "hodt/order_k.hpp"
#include "hodt/triangulation.hpp"

namespace hodt {

/// Outcome of a solver: an optimal triangulation, or the statement that none exists.
struct SolveResult {
  bool found = false;               ///< false: no order-k triangulation of the domain exists
  Triangulation triangulation;      ///< when found: triangles counter-clockwise, with orders
  double value = 0;                 ///< when found: the measure's value of the triangulation
  std::optional<int> lowest_order;  ///< when not found: the lowest order that has one
};

/// The OrderK a simple polygon's solvers need, restricted to its own pairs
/// (OrderK::for_polygon with the exact diagonal test of the DPs): solve_polygon,
/// solve_polygon_by_name and lowest_order give the same answers on it as on the full
/// OrderK(polygon.points(), max_k, threads), usually at a fraction of its time and memory.
/// \param threads as for OrderK (0: all cores); the result is the same for every count
/// \throws InputError if the domain is not a simple polygon or max_k < 0
OrderK polygon_order_k(const Domain& polygon, int max_k, unsigned threads = 1);

/// Optimal order-k triangulation of a simple polygon for a decomposable measure (Theorem 1):
/// the dynamic program of Equation (1) restricted to empty triangles of order <= k, memoised
/// over candidate diagonals only: OrderK edges that are diagonals of the polygon (NOT only the
/// useful edges of the vertex set) and bound order-<=k triangles inside the polygon on both
/// sides. O(k^2 n) after building `ok`, plus a constrained Delaunay triangulation of the
/// boundary for the diagonal tests (O(n log n); each test walks the faces the segment crosses).
/// Memory O(edges of ok). Ties are broken deterministically (the first best third point in
/// OrderK's order).
/// \param polygon a Domain with is_simple_polygon()
/// \param ok the OrderK of polygon.points(), with ok.max_k() >= min(k, n - 3)
/// \param k the order limit (k >= n - 3 means no limit)
/// \param find_lowest_order when no order-k triangulation exists, compute lowest_order (may
///        cost much more than the DP itself: see lowest_order); false leaves it empty
/// \returns triangles counter-clockwise with their orders; value = measure_value of them
/// \throws InputError if the domain is not a simple polygon, the measure needs z and the
///         domain has none, k < 0, or ok does not fit (other size, max_k too small)
SolveResult solve_polygon(const Domain& polygon, const OrderK& ok, int k, const Measure& m,
                          bool find_lowest_order = true);

/// Optimal triangulation of a simple polygon with no order limit: Klincsek's O(n^3) dynamic
/// program over all triangles, with the textbook O(n) diagonal test for each of the O(n^2)
/// pairs. O(n^2) memory. When m.needs_order, each candidate triangle's order is counted over
/// all points (O(n)); bottleneck measures skip triangles that cannot improve. Independent of
/// OrderK (a reference for the order-k DP). \throws InputError as solve_polygon
SolveResult solve_polygon_unrestricted(const Domain& polygon, const Measure& m);

/// The lowest k for which the polygon has an order-k triangulation (min-max-order's optimum).
/// Tries the DP on `ok` (k = ok.max_k()); failing that, Klincsek's DP for n <= 400, else
/// OrderKs rebuilt for doubling K until one has a triangulation (slow when the answer is large:
/// each build is about K^1.5 n). \throws InputError as solve_polygon
int lowest_order(const Domain& polygon, const OrderK& ok);

}  // namespace hodt
