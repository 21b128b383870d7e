// SPDX-License-Identifier: GPL-3.0-or-later
// Optimal order-k triangulations of a simple polygon (Silveira & van Kreveld, Section 3,
// Theorem 1): Klincsek's Equation (1),
//     L[i, j] = best over i < q < j of  mu(p_i, p_q, p_j) (+) L[i, q] (+) L[q, j],
// restricted to empty triangles of order <= k and memoised over candidate diagonals only.
//
// The candidates (chords: sub-polygons p_s..p_t, and their splits: order-<=k empty triangles
// whose other sides are polygon edges or usable chords) form the chord graph of
// chord_graph.hpp: O(kn) chords, O(k) splits each, built once per (polygon, k) with an exact
// diagonal test per candidate chord. Diagonals are NOT restricted to useful edges of the
// vertex set (a polygon's order-k triangulation may use an edge that no order-k triangulation
// of its vertex set has). Equation (1) is then one forward pass over the graph in topological
// order. Ties are broken by the first best split in OrderK's sweep order.
#include "polygon_dp.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

#include "../detail/check_input.hpp"
#include "chord_graph.hpp"
#include "hodt/error.hpp"
#include "hodt/nondecomposable.hpp"
#include "hodt/solve_polygon.hpp"

namespace hodt {

/// The DP of Theorem 1 without the lowest-order fallback, over a built chord graph.
SolveResult detail::solve_on_graph(const Domain& polygon, const detail::ChordGraph& g,
                                   const Measure& m) {
  SolveResult res;
  if (!g.feasible()) return res;
  const detail::GraphOptimum opt =
      detail::optimum_on_polygon(polygon.points(), polygon.z(), polygon.boundary(), g, m);
  res.triangulation = detail::reconstruct(polygon, g, 0, [&](int c, int) {
    return detail::Pick{opt.choice[static_cast<std::size_t>(c)], 0, 0};
  });
  res.found = true;
  res.value = measure_value(m, polygon, res.triangulation);
  return res;
}

namespace {
/// a and b are the same cycle (up to rotation and direction).
bool same_cycle(const std::vector<int>& a, const std::vector<int>& b) {
  const std::size_t m = a.size();
  if (m != b.size()) return false;
  if (m == 0) return true;
  const auto it = std::find(b.begin(), b.end(), a[0]);
  if (it == b.end()) return false;
  const std::size_t s = static_cast<std::size_t>(it - b.begin());
  bool fwd = true, bwd = true;
  for (std::size_t i = 0; i < m && (fwd || bwd); ++i) {
    fwd = fwd && a[i] == b[(s + i) % m];
    bwd = bwd && a[i] == b[(s + m - i) % m];
  }
  return fwd || bwd;
}
}  // namespace

void detail::check_solver_input(const Domain& polygon, const OrderK& ok, int k,
                                const std::string& name, bool needs_z) {
  if (!polygon.is_simple_polygon())
    throw InputError("solve_polygon: the domain is not a simple polygon without inner points");
  check_measure_input(polygon, name, needs_z);
  check_order_k_fits(polygon, ok, k, "solve_polygon", "polygon");
  if (ok.restricted() && !same_cycle(ok.polygon_boundary(), polygon.boundary()))
    throw InputError(
        "solve_polygon: the OrderK was built for another polygon (OrderK::for_polygon)");
}

namespace {

/// The DP of Theorem 1 without the lowest-order fallback.
SolveResult solve_impl(const Domain& polygon, const OrderK& ok, int k, const Measure& m) {
  return detail::solve_on_graph(polygon, detail::polygon_chord_graph(polygon, ok, k), m);
}

void check_input(const Domain& polygon, const OrderK& ok, int k, const Measure& m) {
  detail::check_measure_input(polygon, m.name, false, static_cast<bool>(m.cost));
  detail::check_solver_input(polygon, ok, k, m.name, m.needs_z);
}

}  // namespace

SolveResult solve_polygon(const Domain& polygon, const OrderK& ok, int k, const Measure& m,
                          bool find_lowest_order) {
  check_input(polygon, ok, k, m);
  const int n = static_cast<int>(polygon.size());
  SolveResult res = solve_impl(polygon, ok, std::min(k, std::max(0, n - 3)), m);
  if (!res.found && find_lowest_order) res.lowest_order = lowest_order(polygon, ok);
  return res;
}

int lowest_order(const Domain& polygon, const OrderK& ok) {
  const Measure& mo = decomposable_measure("min-max-order");
  check_input(polygon, ok, 0, mo);
  const int n = static_cast<int>(polygon.size());
  const int top = std::max(0, n - 3);  // every triangle has order <= n - 3
  SolveResult r = solve_impl(polygon, ok, ok.max_k(), mo);
  if (r.found) return r.triangulation.max_order;
  // Small polygons: Klincsek's DP over all triangles (cheaper than OrderK for a large K).
  constexpr int kKlincsekUpTo = 400;
  if (n <= kKlincsekUpTo) return solve_polygon_unrestricted(polygon, mo).triangulation.max_order;
  int K = ok.max_k();
  while (!r.found) {
    if (K >= top) throw InternalError("lowest_order: no triangulation at k = n - 3");
    K = std::min(top, std::max(1, 2 * K));
    const OrderK bigger = polygon_order_k(polygon, K);  // the polygon's pairs only
    r = solve_impl(polygon, bigger, K, mo);
  }
  return r.triangulation.max_order;
}

SolveResult solve_polygon_by_name(const Domain& polygon, const OrderK& ok, int k,
                                  const std::string& measure, bool find_lowest_order) {
  const MeasureInfo& m = measure_info(measure);
  switch (m.kind) {
    case MeasureKind::Decomposable:
      return solve_polygon(polygon, ok, k, *m.decomposable, find_lowest_order);
    case MeasureKind::MaxDegree:
      return solve_polygon_max_degree(polygon, ok, k, find_lowest_order);
    case MeasureKind::LocalMinima:
      return solve_polygon_local_minima(polygon, ok, k, find_lowest_order);
    case MeasureKind::Pair:
      return solve_polygon_pairs(polygon, ok, k, *m.pair, find_lowest_order);
  }
  throw InternalError("solve_polygon_by_name: unknown measure kind");
}

}  // namespace hodt
