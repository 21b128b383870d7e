// SPDX-License-Identifier: GPL-3.0-or-later
// The decomposable walk solver of the region phase (domain_regions.hpp: DecomposableWalks):
// Equation (1) on each walk. Most regions of a point set are triangles, quadrilaterals and
// short walks, so these are solved directly: a triangle is itself, a quadrilateral one of its
// two diagonals, and a walk of at most kSmallWalk positions by a memoised DP on a dense
// position-pair table without building the chord graph (the same chords, splits, values and
// ties as the walk graph, which region_speed_paths_test checks). Longer walks go through
// build_walk_graph and optimum_on_graph.
#include <cstdint>
#include <optional>
#include <span>

#include "chord_graph.hpp"
#include "domain_regions.hpp"
#include "hodt/error.hpp"

namespace hodt::detail {

namespace {

/// Per-thread scratch of solve_small_walk: one cell per position pair (s, t), row-major.
struct SmallWalkCell {
  std::int8_t state;  // 0 unknown, 1 no triangulation (or not a usable chord), 2 solved
  std::int8_t side;   // cx.on_boundary(walk[s], walk[t]): -1 not asked yet, else 0 or 1
  int q, order;       // the best split
  double value;
};

/// The result of solve_walk for a walk of at most kSmallWalk positions, in one pass without
/// building the chord graph: the same chords (WalkChords' test, evaluated on the walk directly:
/// the deduplicated edge and vertex lists of WalkChords give the same answers), the same
/// splits in the same order (OrderK's third points of order <= k, each at its occurrences
/// strictly between s and t, by position), the same values (cost, then the left, then the right
/// child combined) and ties broken the same way (the first best split); the triangles are
/// listed in the order of detail::reconstruct (a chord's triangle, then its left sub-chord's,
/// then its right one's).
RegionOut solve_small_walk(const Context& cx, const Measure& m, const std::vector<int>& walk) {
  const int L = static_cast<int>(walk.size());
  HODT_ASSERT(L >= 3 && static_cast<std::size_t>(L) <= kSmallWalk);
  // Per-thread scratch; a nested call on the same thread (a measure that runs parallel work
  // may let this worker take another region meanwhile) gets its own.
  thread_local std::vector<SmallWalkCell> shared_cells;
  thread_local std::vector<Sign> shared_side_of;
  thread_local bool in_use = false;
  std::vector<SmallWalkCell> own_cells;
  std::vector<Sign> own_side_of;
  const bool nested = in_use;
  std::vector<SmallWalkCell>& cells = nested ? own_cells : shared_cells;
  std::vector<Sign>& side_of =
      nested ? own_side_of : shared_side_of;  // of walk vertices w.r.t. a chord
  in_use = true;
  struct Release {
    bool nested;
    ~Release() {
      if (!nested) in_use = false;
    }
  } release{nested};
  cells.assign(static_cast<std::size_t>(L) * static_cast<std::size_t>(L),
               SmallWalkCell{0, -1, 0, 0, 0.0});
  side_of.resize(static_cast<std::size_t>(L));
  const auto cell = [&](int s, int t) -> SmallWalkCell& {
    return cells[static_cast<std::size_t>(s) * static_cast<std::size_t>(L) +
                 static_cast<std::size_t>(t)];
  };
  const auto P = [&](int v) -> const Point2& { return cx.pts[static_cast<std::size_t>(v)]; };
  const auto W = [&](int i) { return walk[static_cast<std::size_t>((i + L) % L)]; };
  // cx.on_boundary between the vertices at positions s < t, asked once per pair.
  const auto on_boundary = [&](int s, int t) {
    std::int8_t& b = cell(s, t).side;
    if (b < 0)
      b = cx.on_boundary(walk[static_cast<std::size_t>(s)], walk[static_cast<std::size_t>(t)]) ? 1
                                                                                               : 0;
    return b == 1;
  };
  // WalkChords::operator() for a short walk (the scan), on the walk's own edges and vertices.
  const auto is_chord = [&](int s, int t) {
    const int a = walk[static_cast<std::size_t>(s)], b = walk[static_cast<std::size_t>(t)];
    if (!inside_angle(P(a), P(W(s - 1)), P(W(s + 1)), W(s - 1) == W(s + 1), P(b))) return false;
    if (!inside_angle(P(b), P(W(t - 1)), P(W(t + 1)), W(t - 1) == W(t + 1), P(a))) return false;
    const Edge ab = sorted_edge(a, b);
    for (int i = 0, j = 1; i < L; ++i, j = j + 1 == L ? 0 : j + 1)
      if (sorted_edge(walk[static_cast<std::size_t>(i)], walk[static_cast<std::size_t>(j)]) == ab)
        return false;  // a walk edge
    // Through a vertex of the walk?
    for (int i = 0; i < L; ++i) {
      const int w = walk[static_cast<std::size_t>(i)];
      if (w == a || w == b) continue;
      const Sign o = orient(P(a), P(b), P(w));
      side_of[static_cast<std::size_t>(i)] = o;
      if (o == Sign::Zero && on_segment(P(a), P(b), P(w))) return false;
    }
    // Crossing a walk edge (u, v) that touches neither end?
    for (int i = 0; i < L; ++i) {
      const int j = i + 1 == L ? 0 : i + 1;
      const int u = walk[static_cast<std::size_t>(i)], v = walk[static_cast<std::size_t>(j)];
      if (u == a || u == b || v == a || v == b) continue;
      const Sign o1 = side_of[static_cast<std::size_t>(i)],
                 o2 = side_of[static_cast<std::size_t>(j)];
      if (o1 == Sign::Zero || o2 == Sign::Zero || o1 == o2) continue;
      const Sign o3 = orient(P(u), P(v), P(a)), o4 = orient(P(u), P(v), P(b));
      if (o3 != Sign::Zero && o4 != Sign::Zero && o3 != o4) return false;
    }
    return true;
  };
  // Best triangulation of the sub-polygon of chord (s, t), t > s + 1; false when it has none
  // (or (s, t) is not a usable chord). Depth at most L.
  const auto solve = [&](const auto& self, int s, int t) -> bool {
    SmallWalkCell& c = cell(s, t);
    if (c.state != 0) return c.state == 2;
    c.state = 1;
    const int a = walk[static_cast<std::size_t>(s)], b = walk[static_cast<std::size_t>(t)];
    if (a == b) return false;
    const auto e = cx.ok.find_edge(a, b);
    if (!e) return false;
    // The sub-polygon lies right of a -> b: side 1 of edge (min, max) when a is its first end
    // (OrderK::edge lists the smaller index first). Its third points are fetched before the
    // chord test, which hides the memory latency behind the test's arithmetic.
    const int side = a < b ? 1 : 0;
    const std::span<const ThirdPoint> third = cx.ok.third_points(*e, side);
    if (!third.empty()) __builtin_prefetch(third.data());
    if (!(s == 0 && t == L - 1) && !is_chord(s, t)) return false;
    const bool ab_boundary = on_boundary(s, t);
    bool have = false;
    double best = 0;
    int best_q = 0, best_order = 0;
    for (const ThirdPoint& tp : third) {
      if (tp.order > cx.k) continue;
      for (int q = s + 1; q < t; ++q) {
        if (walk[static_cast<std::size_t>(q)] != tp.c) continue;
        if (q != s + 1 && !self(self, s, q)) continue;
        if (t != q + 1 && !self(self, q, t)) continue;
        TriangleView v{&cx.pts,
                       &cx.z,
                       a,
                       tp.c,
                       b,
                       tp.order,
                       {on_boundary(s, q), on_boundary(q, t), ab_boundary}};
        double x = m.cost(v);
        if (q != s + 1) x = combine(m, x, cell(s, q).value);
        if (t != q + 1) x = combine(m, x, cell(q, t).value);
        if (!have || better(m, x, best)) {
          have = true;
          best = x;
          best_q = q;
          best_order = tp.order;
        }
      }
    }
    if (!have) return false;
    SmallWalkCell& d = cell(s, t);
    d.state = 2;
    d.q = best_q;
    d.order = best_order;
    d.value = best;
    return true;
  };
  RegionOut out;
  if (!solve(solve, 0, L - 1)) return out;
  out.found = true;
  out.value = cell(0, L - 1).value;
  out.triangles.reserve(static_cast<std::size_t>(L - 2));
  out.orders.reserve(static_cast<std::size_t>(L - 2));
  // Pre-order: a chord's triangle, then its left sub-chord, then its right one.
  const auto emit = [&](const auto& self, int s, int t) -> void {
    const SmallWalkCell& c = cell(s, t);
    out.triangles.push_back({walk[static_cast<std::size_t>(s)], walk[static_cast<std::size_t>(c.q)],
                             walk[static_cast<std::size_t>(t)]});
    out.orders.push_back(c.order);
    const int q = c.q;
    if (q != s + 1) self(self, s, q);
    if (t != q + 1) self(self, q, t);
  };
  emit(emit, 0, L - 1);
  return out;
}

/// A region of four boundary vertices (distinct, no component): one of its two diagonals.
RegionOut solve_quadrilateral(const Context& cx, const Measure& m, const std::vector<int>& q) {
  RegionOut best;
  const auto P = [&](int i) -> const Point2& {
    return cx.pts[static_cast<std::size_t>(q[static_cast<std::size_t>(i % 4)])];
  };
  for (int d = 0; d < 2; ++d) {
    // Diagonal q[d] - q[d + 2] of the simple quadrilateral: inside iff both triangles are
    // counter-clockwise (the two other corners convex); and both of order <= k.
    if (orient(P(d), P(d + 1), P(d + 2)) != Sign::Positive ||
        orient(P(d), P(d + 2), P(d + 3)) != Sign::Positive)
      continue;
    const int a = q[static_cast<std::size_t>(d)], b = q[static_cast<std::size_t>(d + 1)],
              c = q[static_cast<std::size_t>(d + 2)], e = q[static_cast<std::size_t>((d + 3) % 4)];
    // OrderK::triangle_order(a, b, c) and (a, c, e), both from the diagonal's third points
    // (an empty triangle of order <= max_k is listed at each of its edges; without the
    // diagonal stored, neither triangle is one).
    std::optional<int> o1, o2;
    if (const auto diag = cx.ok.find_edge(a, c))
      for (int side = 0; side < 2; ++side)
        for (const ThirdPoint& tp : cx.ok.third_points(*diag, side)) {
          if (tp.c == b && !o1) o1 = tp.order;
          if (tp.c == e && !o2) o2 = tp.order;
        }
    if (!o1 || !o2 || *o1 > cx.k || *o2 > cx.k) continue;
    TriangleView t1{
        &cx.pts, &cx.z, a, b, c, *o1, {cx.on_boundary(a, b), cx.on_boundary(b, c), false}};
    TriangleView t2{
        &cx.pts, &cx.z, a, c, e, *o2, {false, cx.on_boundary(c, e), cx.on_boundary(e, a)}};
    const double v = combine(m, m.cost(t1), m.cost(t2));
    if (best.found && !better(m, v, best.value)) continue;
    best.found = true;
    best.value = v;
    best.triangles = {{a, b, c}, {a, c, e}};
    best.orders = {*o1, *o2};
  }
  return best;
}

/// Best triangulation of one walk through its walk graph, or not found.
RegionOut solve_walk_graph(const Context& cx, const Measure& m, const std::vector<int>& walk) {
  RegionOut out;
  const WalkChords chords(cx.pts, walk);
  const detail::ChordGraph g =
      detail::build_walk_graph(cx.ok, cx.k, walk, [&](int s, int t) { return chords(s, t); });
  if (!g.feasible()) return out;
  const auto boundary = [&](int s, int t) {
    return cx.on_boundary(walk[static_cast<std::size_t>(s)], walk[static_cast<std::size_t>(t)]);
  };
  const detail::GraphOptimum opt = detail::optimum_on_graph(cx.pts, cx.z, walk, g, m, boundary);
  Triangulation t = detail::reconstruct(walk, g, 0, [&](int c, int) {
    return detail::Pick{opt.choice[static_cast<std::size_t>(c)], 0, 0};
  });
  out.found = true;
  out.value = opt.value;
  out.triangles = std::move(t.triangles);
  out.orders = std::move(t.orders);
  return out;
}

}  // namespace

RegionOut DecomposableWalks::solve(const std::vector<int>& walk, int) const {
  if (walk.size() <= kSmallWalk && !force_walk_graph_) return solve_small_walk(cx, m, walk);
  return solve_walk_graph(cx, m, walk);
}

RegionOut DecomposableWalks::solve_boundary(const std::vector<int>& bnd, int region) const {
  if (bnd.size() == 3) {  // a triangle: itself, if its order is <= k
    RegionOut out;
    const auto o = cx.ok.triangle_order(bnd[0], bnd[1], bnd[2]);
    if (!o || *o > cx.k) return out;
    out.found = true;
    out.triangles.push_back({bnd[0], bnd[1], bnd[2]});
    out.orders.push_back(*o);
    TriangleView v{&cx.pts, &cx.z, bnd[0], bnd[1], bnd[2], *o, {}};
    for (int i = 0; i < 3; ++i)
      v.boundary_edge[i] = cx.on_boundary(bnd[static_cast<std::size_t>(i)],
                                          bnd[static_cast<std::size_t>((i + 1) % 3)]);
    out.value = m.cost(v);
    return out;
  }
  if (bnd.size() == 4 && bnd[0] != bnd[2] && bnd[1] != bnd[3])
    return solve_quadrilateral(cx, m, bnd);
  return solve(bnd, region);
}

void DecomposableWalks::merge(RegionOut& best, RegionOut&& next) const {
  if (!best.found || better(m, next.value, best.value)) best = std::move(next);
}

}  // namespace hodt::detail
