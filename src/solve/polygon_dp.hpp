// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal: what the polygon DPs share (Theorem 1 in polygon_dp.cpp; Theorems 2-4 in
// max_degree_dp.cpp, local_minima_dp.cpp, pair_dp.cpp), all over the chord graph of
// chord_graph.hpp in one forward pass, children before parents.
//
// Conventions. A chord (s, t) stands for the sub-polygon p_s..p_t WITHOUT the edge p_s p_t
// itself; a split q adds the triangle (p_s, p_q, p_t) with its edges p_s p_q and p_q p_t and the
// sub-polygons of (s, q) and (q, t). Every vertex strictly between s and t has all its edges
// inside the sub-polygon, so its final degree / whether it is a local minimum is settled there;
// only the two ends carry state upward. The root chord (p_0, p_{n-1}) is a polygon edge: its
// sub-polygon is the whole polygon and its edge is added at the end.
#include <algorithm>
#include <string>

#include "chord_graph.hpp"
#include "hodt/domain.hpp"
#include "hodt/measure.hpp"
#include "hodt/order_k.hpp"
#include "hodt/solve_polygon.hpp"

namespace hodt::detail {

/// The decomposable DP (Equation (1)) over a built graph; not found when infeasible.
SolveResult solve_on_graph(const Domain& polygon, const ChordGraph& g, const Measure& m);

/// The checks every polygon solver makes. \throws InputError
void check_solver_input(const Domain& polygon, const OrderK& ok, int k, const std::string& name,
                        bool needs_z);

/// r, with the lowest order that has a triangulation when r is not found and `find`.
inline SolveResult with_lowest(SolveResult r, const Domain& polygon, const OrderK& ok, bool find) {
  if (!r.found && find) r.lowest_order = lowest_order(polygon, ok);
  return r;
}

/// k clamped to n - 3 (every triangle of the polygon has order <= n - 3).
inline int clamp_k(const Domain& polygon, int k) {
  return std::min(k, std::max(0, static_cast<int>(polygon.size()) - 3));
}

/// The polygon's chord graph for k (clamped).
inline ChordGraph graph_for(const Domain& polygon, const OrderK& ok, int k) {
  return polygon_chord_graph(polygon, ok, clamp_k(polygon, k));
}

}  // namespace hodt::detail
