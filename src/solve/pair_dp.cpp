// SPDX-License-Identifier: GPL-3.0-or-later
// Pair measures (Theorem 4): per split (sub-polygon plus its triangle on the chord) the best
// value of the sub-polygon's interior edges, including the chord's two inner sides: the edge
// p_s p_q pairs this triangle with the child's chosen triangle on it. O(k) splits per chord,
// each choosing among O(k) child splits per side: O(k^3 n).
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
// Pair measures (Theorem 4)

namespace detail {

WalkPairResult pairs_on_walk(const std::vector<Point2>& pts, const std::vector<double>& z,
                             const std::vector<int>& walk, const ChordGraph& g,
                             const PairMeasure& m, const WalkSideCost* side) {
  WalkPairResult res;
  if (!g.feasible()) return res;
  const auto V = [&](int pos) { return walk[static_cast<std::size_t>(pos)]; };
  const double id = identity(m.combine);
  const auto S = [&](int p, int apex) { return side ? (*side)(p, apex) : id; };
  std::vector<double> H(g.splits.size(), id);
  std::vector<std::int32_t> bl(g.splits.size(), -1), br(g.splits.size(), -1);
  // Best child split of chord `child` (edge a->b, this side's apex c): combine of its value
  // and the quad across a-b.
  const auto best_child = [&](int child, int a, int b, int c, std::int32_t& arg) {
    const Chord& ch = g.chords[static_cast<std::size_t>(child)];
    bool have = false;
    double best = 0;
    for (std::uint32_t j = ch.split_begin; j < ch.split_end; ++j) {
      const double v =
          combine(m.combine, H[j], m.cost(QuadView{&pts, &z, a, b, c, V(g.splits[j].q)}));
      if (!have || better(m.sense, v, best)) {
        have = true;
        best = v;
        arg = static_cast<std::int32_t>(j);
      }
    }
    return best;
  };
  for (std::size_t c = 0; c < g.chords.size(); ++c) {
    const Chord& ch = g.chords[c];
    for (std::uint32_t i = ch.split_begin; i < ch.split_end; ++i) {
      const Split& sp = g.splits[i];
      // The triangle (p_s, p_q, p_t) is counter-clockwise: p_t is left of p_s -> p_q and p_s
      // left of p_q -> p_t; the child triangles are on the right. A side without a child is
      // the walk edge s (q = s + 1) or q (t = q + 1).
      const double lv =
          sp.left >= 0 ? best_child(sp.left, V(ch.s), V(sp.q), V(ch.t), bl[i]) : S(ch.s, V(ch.t));
      const double rv =
          sp.right >= 0 ? best_child(sp.right, V(sp.q), V(ch.t), V(ch.s), br[i]) : S(sp.q, V(ch.s));
      H[i] = combine(m.combine, lv, rv);
    }
  }
  // The root chord (0, L - 1) is the walk edge L - 1 -> 0; its triangle's apex is p_q.
  const Chord& rc = g.chords.back();
  std::uint32_t best = rc.split_begin;
  double best_v = 0;
  for (std::uint32_t i = rc.split_begin; i < rc.split_end; ++i) {
    const double v = combine(m.combine, H[i], S(g.n - 1, V(g.splits[i].q)));
    if (i == rc.split_begin || better(m.sense, v, best_v)) best = i, best_v = v;
  }
  res.triangulation = reconstruct(walk, g, static_cast<int>(best), [&](int, int s) {
    const auto u = static_cast<std::size_t>(s);
    return Pick{static_cast<std::uint32_t>(s), bl[u], br[u]};
  });
  res.found = true;
  res.value = best_v;
  return res;
}

}  // namespace detail

SolveResult solve_polygon_pairs(const Domain& polygon, const OrderK& ok, int k,
                                const PairMeasure& m, bool find_lowest_order) {
  detail::check_measure_input(polygon, m.name, false, static_cast<bool>(m.cost));
  detail::check_solver_input(polygon, ok, k, m.name, m.needs_z);
  const detail::ChordGraph g = detail::graph_for(polygon, ok, k);
  SolveResult res;
  if (!g.feasible()) return detail::with_lowest(res, polygon, ok, find_lowest_order);
  detail::WalkPairResult w =
      detail::pairs_on_walk(polygon.points(), polygon.z(), polygon.boundary(), g, m);
  res.triangulation = std::move(w.triangulation);
  res.found = true;
  res.value = pair_measure_value(m, polygon, res.triangulation);
  return res;
}

}  // namespace hodt
