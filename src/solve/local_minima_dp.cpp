// SPDX-License-Identifier: GPL-3.0-or-later
// Local minima (Theorem 3): per chord and per state (is p_s "killed" inside, is p_t killed
// inside; killed = has a neighbour at most as high, so it is not a minimum) the fewest minima
// among the inner vertices. A split combines the 4 x 4 states of its children; p_q is a
// minimum iff no child killed it and z_s > z_q and z_t > z_q. The base case is the polygon
// edge (no inner vertex, nobody killed), NOT a triangle.
// Over the chord graph (chord_graph.hpp; the conventions in polygon_dp.hpp).
#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <numeric>
#include <span>
#include <utility>
#include <vector>

#include "../detail/check_input.hpp"
#include "chord_graph.hpp"
#include "hodt/error.hpp"
#include "hodt/nondecomposable.hpp"
#include "polygon_dp.hpp"
#include "walk_dp.hpp"

namespace hodt {

// ---------------------------------------------------------------------------------------------
// Local minima (Theorem 3)

namespace detail {

WalkNdResult local_minima_on_walk(const std::vector<double>& z, const std::vector<int>& bnd,
                                  const ChordGraph& g, const std::vector<char>& counted) {
  WalkNdResult res;
  if (!g.feasible()) return res;
  const auto Z = [&](int pos) {
    return z[static_cast<std::size_t>(bnd[static_cast<std::size_t>(pos)])];
  };
  const auto C = [&](int pos) { return counted[static_cast<std::size_t>(pos)] != 0; };
  constexpr int kInf = INT_MAX / 4;
  // State st = 2 * (p_s killed) + (p_t killed).
  std::vector<std::array<int, 4>> F(g.chords.size());
  std::vector<std::array<Pick, 4>> pick(g.chords.size());
  static constexpr std::array<int, 4> kAll{0, 1, 2, 3};
  static constexpr std::array<int, 1> kEdge{0};
  for (std::size_t c = 0; c < g.chords.size(); ++c) {
    const Chord& ch = g.chords[c];
    F[c].fill(kInf);
    const double zs = Z(ch.s), zt = Z(ch.t);
    for (std::uint32_t i = ch.split_begin; i < ch.split_end; ++i) {
      const Split& sp = g.splits[i];
      const double zq = Z(sp.q);
      const bool q_by_ends = zs <= zq || zt <= zq;
      const int q_counts = C(sp.q) ? 1 : 0;
      const std::span<const int> ls =
          sp.left >= 0 ? std::span<const int>(kAll) : std::span<const int>(kEdge);
      const std::span<const int> rs =
          sp.right >= 0 ? std::span<const int>(kAll) : std::span<const int>(kEdge);
      for (const int l : ls) {
        const int fl =
            sp.left >= 0 ? F[static_cast<std::size_t>(sp.left)][static_cast<std::size_t>(l)] : 0;
        if (fl >= kInf) continue;
        for (const int r : rs) {
          const int fr = sp.right >= 0
                             ? F[static_cast<std::size_t>(sp.right)][static_cast<std::size_t>(r)]
                             : 0;
          if (fr >= kInf) continue;
          const bool q_killed = q_by_ends || (l & 1) || (r >> 1);
          const bool s_killed = (l >> 1) || zq <= zs;
          const bool t_killed = (r & 1) || zq <= zt;
          const int v = fl + fr + (q_killed ? 0 : q_counts);
          const int st = 2 * s_killed + t_killed;
          if (v < F[c][static_cast<std::size_t>(st)]) {
            F[c][static_cast<std::size_t>(st)] = v;
            pick[c][static_cast<std::size_t>(st)] = {i, l, r};
          }
        }
      }
    }
  }
  // The root edge p_0 p_{n-1} joins the ends.
  const std::size_t root = static_cast<std::size_t>(g.root());
  const double z0 = Z(0), z1 = Z(g.n - 1);
  int best = -1, best_v = kInf;
  for (int st = 0; st < 4; ++st) {
    if (F[root][static_cast<std::size_t>(st)] >= kInf) continue;
    const bool k0 = (st >> 1) || z1 <= z0, k1 = (st & 1) || z0 <= z1;
    const int v = F[root][static_cast<std::size_t>(st)] + (!k0 && C(0)) + (!k1 && C(g.n - 1));
    if (v < best_v) best_v = v, best = st;
  }
  HODT_ASSERT(best >= 0);
  res.triangulation = reconstruct(bnd, g, best, [&](int c, int st) {
    return pick[static_cast<std::size_t>(c)][static_cast<std::size_t>(st)];
  });
  res.found = true;
  res.value = best_v;
  return res;
}

}  // namespace detail

SolveResult solve_polygon_local_minima(const Domain& polygon, const OrderK& ok, int k,
                                       bool find_lowest_order) {
  detail::check_solver_input(polygon, ok, k, "min-local-minima", true);
  const detail::ChordGraph g = detail::graph_for(polygon, ok, k);
  SolveResult res;
  if (!g.feasible()) return detail::with_lowest(res, polygon, ok, find_lowest_order);
  const std::vector<char> all(polygon.size(), 1);
  detail::WalkNdResult w = detail::local_minima_on_walk(polygon.z(), polygon.boundary(), g, all);
  res.triangulation = std::move(w.triangulation);
  res.found = true;
  res.value = static_cast<double>(local_minima(polygon, res.triangulation).size());
  HODT_ASSERT(res.value == w.value);
  return res;
}

}  // namespace hodt
