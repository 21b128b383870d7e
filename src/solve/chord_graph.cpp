// SPDX-License-Identifier: GPL-3.0-or-later
// Internal: the chord graph of the order-k polygon DPs (see chord_graph.hpp): an iterative DFS from
// the root chord over OrderK edges (no native recursion: 10^6 vertices). A chord is reached only
// through an order-<=k triangle on its outer side and kept only with one on its inner side, so the
// chords kept are exactly the candidate diagonals (both sides inside the polygon bound order-<=k
// triangles whose other sides are usable), each tested and solved at most once. Diagonals are NOT
// restricted to useful edges of the vertex set: a polygon's order-k triangulation may use an edge
// that no order-k triangulation of its vertex set has. Sub-chords are strictly nested, so there are
// no cycles, and a chord is finished (post-order) only after all its sub-chords: the post-order is
// a topological order. A chord's candidate splits are found once, when it is expanded, and kept on
// a stack until it is finished.
#include "chord_graph.hpp"

#include <algorithm>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "../detail/orientation.hpp"
#include "hodt/error.hpp"

namespace hodt::detail {

namespace {
// True when `ok` holds only the polygon's own pairs (OrderK::for_polygon: every stored edge is
// its root edge or a diagonal), so that no diagonal test is needed. Written against any OrderK
// type: false where it has no restricted().
template <class O>
bool only_polygon_pairs(const O& ok) {
  if constexpr (requires { ok.restricted(); })
    return ok.restricted();
  else
    return false;
}
}  // namespace

bool stores_only_diagonals(const OrderK& ok) {
  return only_polygon_pairs(ok);
}

ChordGraph build_chord_graph(const Domain& polygon, const OrderK& ok, int k,
                             const DiagonalOracle& oracle, const ChordFilter& allowed) {
  return build_chord_graph(polygon, ok, k, &oracle, allowed);
}

ChordGraph polygon_chord_graph(const Domain& polygon, const OrderK& ok, int k) {
  // An OrderK of the polygon's own pairs needs no diagonal test.
  if (stores_only_diagonals(ok))
    return build_chord_graph(polygon, ok, k, static_cast<const DiagonalOracle*>(nullptr));
  // The OrderK's Delaunay triangulation usually has every polygon edge: no CDT to build.
  if (ok.points() == polygon.points()) {
    const DiagonalOracle oracle(polygon.points(), polygon.boundary(), ok.delaunay());
    return build_chord_graph(polygon, ok, k, oracle);
  }
  const DiagonalOracle oracle(polygon.points(), polygon.boundary());
  return build_chord_graph(polygon, ok, k, oracle);
}

ChordGraph build_chord_graph(const Domain& polygon, const OrderK& ok, int k,
                             const DiagonalOracle* oracle_or_null, const ChordFilter& allowed) {
  // A structure of the polygon's own pairs holds the chords reached from the root edge it was
  // built for (order_k.cpp, "Restricted build"): for another root edge (the same cycle from
  // another vertex), the polygon's own structure.
  if (stores_only_diagonals(ok)) {
    const std::vector<int>& b = polygon.boundary();
    const std::vector<int>& c = ok.polygon_boundary();
    const bool same_root = !b.empty() && !c.empty() &&
                           std::minmax(b.front(), b.back()) == std::minmax(c.front(), c.back());
    if (!same_root) {
      const OrderK own = polygon_order_k(polygon, ok.max_k());
      return build_chord_graph(polygon, own, k, nullptr, allowed);
    }
  }
  // A structure of the polygon's own pairs needs no test (the same answers: its edges are
  // exactly the pairs the oracle accepts).
  const DiagonalOracle* oracle = stores_only_diagonals(ok) ? nullptr : oracle_or_null;
  HODT_ASSERT(oracle || stores_only_diagonals(ok));
  const std::vector<int>& bnd = polygon.boundary();
  const int n = static_cast<int>(bnd.size());
  ChordGraph g;
  g.n = n;
  std::vector<int> pos(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) pos[static_cast<std::size_t>(bnd[i])] = i;
  const auto root = ok.find_edge(bnd[0], bnd[n - 1]);
  if (!root) return g;

  constexpr std::int8_t kUnknown = 0, kYes = 1, kNo = 2;
  constexpr std::int8_t kNew = 0, kExpanded = 1, kDone = 2;
  struct EdgeInfo {           // per OrderK edge, together for locality
    std::int32_t index = -1;  // chord index once done, -1: no split
    std::int8_t diag = kUnknown;
    std::int8_t state = kNew;
  };
  std::vector<EdgeInfo> info(ok.edge_count());

  // Sub-chord (s, t): -1 for a polygon edge, -2 when unusable, else the edge id.
  const auto sub = [&](int s, int t) -> long {
    if (t == s + 1) return -1;
    const auto e = ok.find_edge(bnd[s], bnd[t]);
    if (!e) return -2;
    EdgeInfo& in = info[*e];
    if (in.diag == kUnknown)
      in.diag = (!allowed || allowed(s, t)) && (!oracle || oracle->is_diagonal(bnd[s], bnd[t]))
                    ? kYes
                    : kNo;
    return in.diag == kYes ? static_cast<long>(*e) : -2;
  };
  // The candidate splits of a chord, found once when it is expanded and kept (in OrderK's
  // order) until it is finished. The DFS is last-in first-out, so the candidates of every
  // chord expanded later are gone by then: one stack holds them all.
  struct Cand {
    int q, order;
    long l, r;  // sub-chords: edge ids, -1 polygon edges
  };
  std::vector<Cand> cands;
  struct Frame {
    std::size_t e;
    int s, t;
    std::size_t first;  // its candidates: cands[first, ...)
  };
  std::vector<Frame> stack{{*root, 0, n - 1, 0}};
  while (!stack.empty()) {
    const std::size_t e = stack.back().e;
    EdgeInfo& ie = info[e];
    if (ie.state == kDone) {
      stack.pop_back();
      continue;
    }
    if (ie.state == kNew) {
      ie.state = kExpanded;
      const int s = stack.back().s, t = stack.back().t;
      // The sub-polygon p_s..p_t lies right of p_s -> p_t: side 1 when p_s is the lower index.
      const int side = bnd[static_cast<std::size_t>(s)] < bnd[static_cast<std::size_t>(t)] ? 1 : 0;
      const std::size_t first = cands.size();
      stack.back().first = first;
      for (const ThirdPoint& tp : ok.third_points(e, side)) {
        if (tp.order > k) continue;
        const int q = pos[static_cast<std::size_t>(tp.c)];
        if (q <= s || q >= t) continue;
        const long l = sub(s, q);
        if (l == -2) continue;
        const long r = sub(q, t);
        if (r == -2) continue;
        cands.push_back({q, tp.order, l, r});
      }
      for (std::size_t i = first; i < cands.size(); ++i) {
        const Cand& c = cands[i];
        if (c.l >= 0 && info[static_cast<std::size_t>(c.l)].state == kNew)
          stack.push_back({static_cast<std::size_t>(c.l), s, c.q, 0});
        if (c.r >= 0 && info[static_cast<std::size_t>(c.r)].state == kNew)
          stack.push_back({static_cast<std::size_t>(c.r), c.q, t, 0});
      }
      continue;
    }
    // Every usable sub-chord is done: keep the splits whose children have splits.
    const Frame fr = stack.back();
    stack.pop_back();
    const auto first = static_cast<std::uint32_t>(g.splits.size());
    for (std::size_t i = fr.first; i < cands.size(); ++i) {
      const Cand& c = cands[i];
      HODT_ASSERT(c.l < 0 || info[static_cast<std::size_t>(c.l)].state == kDone);
      HODT_ASSERT(c.r < 0 || info[static_cast<std::size_t>(c.r)].state == kDone);
      const int li = c.l >= 0 ? info[static_cast<std::size_t>(c.l)].index : -1;
      const int ri = c.r >= 0 ? info[static_cast<std::size_t>(c.r)].index : -1;
      if ((c.l >= 0 && li < 0) || (c.r >= 0 && ri < 0)) continue;
      g.splits.push_back({c.q, c.order, li, ri});
    }
    cands.resize(fr.first);
    const auto last = static_cast<std::uint32_t>(g.splits.size());
    EdgeInfo& done = info[e];
    if (last > first) {
      done.index = static_cast<std::int32_t>(g.chords.size());
      g.chords.push_back({fr.s, fr.t, first, last});
    }
    done.state = kDone;
  }
  // The root is the last chord finished; without a split it is absent (infeasible).
  if (info[*root].index < 0) g.chords.clear(), g.splits.clear();
  return g;
}

Triangulation reconstruct(const Domain& polygon, const ChordGraph& g, int root_state,
                          const std::function<Pick(int chord, int state)>& pick) {
  return reconstruct(polygon.boundary(), g, root_state, pick);
}

Triangulation reconstruct(const std::vector<int>& bnd, const ChordGraph& g, int root_state,
                          const std::function<Pick(int chord, int state)>& pick) {
  Triangulation tri;
  HODT_ASSERT(g.feasible());
  tri.triangles.reserve(static_cast<std::size_t>(g.n - 2));
  tri.orders.reserve(static_cast<std::size_t>(g.n - 2));
  std::vector<std::pair<int, int>> stack{{g.root(), root_state}};
  while (!stack.empty()) {
    const auto [c, st] = stack.back();
    stack.pop_back();
    const Chord& ch = g.chords[static_cast<std::size_t>(c)];
    const Pick p = pick(c, st);
    HODT_ASSERT(p.split >= ch.split_begin && p.split < ch.split_end);
    const Split& sp = g.splits[p.split];
    tri.triangles.push_back({bnd[static_cast<std::size_t>(ch.s)],
                             bnd[static_cast<std::size_t>(sp.q)],
                             bnd[static_cast<std::size_t>(ch.t)]});
    tri.orders.push_back(sp.order);
    tri.max_order = std::max(tri.max_order, sp.order);
    if (sp.right >= 0) stack.emplace_back(sp.right, p.right_state);
    if (sp.left >= 0) stack.emplace_back(sp.left, p.left_state);
  }
  HODT_ASSERT(static_cast<int>(tri.triangles.size()) == g.n - 2);
  return tri;
}

namespace {
// Equation (1) over the graph; `boundary` inlined where the caller's type allows.
template <class Boundary>
GraphOptimum optimum_impl(const std::vector<Point2>& pts, const std::vector<double>& z,
                          const std::vector<int>& walk, const ChordGraph& g, const Measure& m,
                          const Boundary& boundary) {
  GraphOptimum out;
  std::vector<double> val(g.chords.size(), 0.0);
  out.choice.assign(g.chords.size(), 0);
  for (std::size_t c = 0; c < g.chords.size(); ++c) {
    const Chord& ch = g.chords[c];
    bool have = false;
    double best_val = 0;
    const int ws = walk[static_cast<std::size_t>(ch.s)], wt = walk[static_cast<std::size_t>(ch.t)];
    const bool outer = boundary(ch.s, ch.t);
    for (std::uint32_t i = ch.split_begin; i < ch.split_end; ++i) {
      const Split& sp = g.splits[i];
      TriangleView v{&pts, &z, ws, walk[static_cast<std::size_t>(sp.q)], wt, sp.order, {}};
      v.boundary_edge[0] = boundary(ch.s, sp.q);
      v.boundary_edge[1] = boundary(sp.q, ch.t);
      v.boundary_edge[2] = outer;
      double x = m.cost(v);
      if (sp.left >= 0) x = combine(m, x, val[static_cast<std::size_t>(sp.left)]);
      if (sp.right >= 0) x = combine(m, x, val[static_cast<std::size_t>(sp.right)]);
      if (!have || better(m, x, best_val)) {
        have = true;
        out.choice[c] = i;
        best_val = x;
      }
    }
    val[c] = best_val;
  }
  if (!val.empty()) out.value = val.back();
  return out;
}
}  // namespace

GraphOptimum optimum_on_graph(const std::vector<Point2>& pts, const std::vector<double>& z,
                              const std::vector<int>& walk, const ChordGraph& g, const Measure& m,
                              const std::function<bool(int s, int t)>& boundary) {
  return optimum_impl(pts, z, walk, g, m, boundary);
}

GraphOptimum optimum_on_polygon(const std::vector<Point2>& pts, const std::vector<double>& z,
                                const std::vector<int>& walk, const ChordGraph& g,
                                const Measure& m) {
  const int n = g.n;
  // A triangle side is a polygon edge when its positions are consecutive or the root's.
  return optimum_impl(pts, z, walk, g, m,
                      [n](int s, int t) { return t == s + 1 || (s == 0 && t == n - 1); });
}

ChordGraph build_walk_graph(const OrderK& ok, int k, const std::vector<int>& walk,
                            const std::function<bool(int s, int t)>& is_chord) {
  const int L = static_cast<int>(walk.size());
  ChordGraph g;
  g.n = L;
  // Occurrences of each vertex, for the positions of third points.
  std::vector<std::pair<int, int>> occ;  // (vertex, position), sorted
  occ.reserve(walk.size());
  for (int i = 0; i < L; ++i) occ.emplace_back(walk[static_cast<std::size_t>(i)], i);
  std::sort(occ.begin(), occ.end());
  const auto key = [L](int s, int t) {
    return static_cast<std::uint64_t>(s) * static_cast<std::uint64_t>(L) +
           static_cast<std::uint64_t>(t);
  };
  constexpr std::int8_t kNew = 0, kExpanded = 1, kDone = 2;
  struct Info {
    std::int8_t usable = -1;  // -1 unknown, 0 no, 1 yes
    std::int8_t state = kNew;
    std::int32_t index = -1;  // chord index once done with a split
    long edge = -1;           // OrderK edge
    int side = 0;
  };
  // Per chord: a dense table for short walks (most regions), a hash map for long ones. Both
  // keep their elements in place, so pointers stay valid.
  constexpr int kDenseUpTo = 64;
  std::vector<Info> dense(
      L <= kDenseUpTo ? static_cast<std::size_t>(L) * static_cast<std::size_t>(L) : 0);
  std::unordered_map<std::uint64_t, Info> sparse;
  const auto at = [&](int s, int t) -> Info& {
    return L <= kDenseUpTo ? dense[key(s, t)] : sparse[key(s, t)];
  };
  // Chord (s, t) usable: its info, or nullptr. Walk edges (t == s + 1) are not chords.
  const auto chord = [&](int s, int t) -> Info* {
    Info& in = at(s, t);
    if (in.usable < 0) {
      in.usable = 0;
      const int a = walk[static_cast<std::size_t>(s)], b = walk[static_cast<std::size_t>(t)];
      if (a != b) {
        const auto e = ok.find_edge(a, b);
        const bool root = s == 0 && t == L - 1;
        if (e && (root || is_chord(s, t))) {
          in.usable = 1;
          in.edge = static_cast<long>(*e);
          // The sub-polygon lies right of walk[s] -> walk[t].
          in.side = ok.edge(*e)[0] == a ? 1 : 0;
        }
      }
    }
    return in.usable ? &in : nullptr;
  };
  // Splits of a chord: (q, order, left, right), children as chord infos (nullptr: walk edge).
  struct Cand {
    int q, order;
    Info *l, *r;
  };
  // As in build_chord_graph: a chord's candidates are found when it is expanded and kept on
  // one stack until it is finished.
  std::vector<Cand> cands;
  const auto candidates = [&](int s, int t, Info& in) {
    for (const ThirdPoint& tp : ok.third_points(static_cast<std::size_t>(in.edge), in.side)) {
      if (tp.order > k) continue;
      auto it = std::lower_bound(occ.begin(), occ.end(), std::make_pair(tp.c, s + 1));
      for (; it != occ.end() && it->first == tp.c && it->second < t; ++it) {
        const int q = it->second;
        Info* l = q == s + 1 ? nullptr : chord(s, q);
        if (q != s + 1 && !l) continue;
        Info* r = t == q + 1 ? nullptr : chord(q, t);
        if (t != q + 1 && !r) continue;
        cands.push_back({q, tp.order, l, r});
      }
    }
  };
  if (L < 3 || !chord(0, L - 1)) return g;
  struct Frame {
    int s, t;
    std::size_t first;  // its candidates: cands[first, ...)
  };
  std::vector<Frame> stack{{0, L - 1, 0}};
  while (!stack.empty()) {
    const auto [s, t, first_cand] = stack.back();
    Info& in = at(s, t);
    if (in.state == kDone) {
      stack.pop_back();
      continue;
    }
    if (in.state == kNew) {
      in.state = kExpanded;
      const std::size_t first = cands.size();
      stack.back().first = first;
      candidates(s, t, in);
      for (std::size_t i = first; i < cands.size(); ++i) {
        const Cand& c = cands[i];
        if (c.l && c.l->state == kNew) stack.push_back({s, c.q, 0});
        if (c.r && c.r->state == kNew) stack.push_back({c.q, t, 0});
      }
      continue;
    }
    const auto first = static_cast<std::uint32_t>(g.splits.size());
    for (std::size_t i = first_cand; i < cands.size(); ++i) {
      const Cand& c = cands[i];
      if ((c.l && c.l->index < 0) || (c.r && c.r->index < 0)) continue;
      g.splits.push_back({c.q, c.order, c.l ? c.l->index : -1, c.r ? c.r->index : -1});
    }
    cands.resize(first_cand);
    const auto last = static_cast<std::uint32_t>(g.splits.size());
    if (last > first) {
      in.index = static_cast<std::int32_t>(g.chords.size());
      g.chords.push_back({s, t, first, last});
    }
    in.state = kDone;
    stack.pop_back();
  }
  if (at(0, L - 1).index < 0) g.chords.clear(), g.splits.clear();
  return g;
}

}  // namespace hodt::detail
