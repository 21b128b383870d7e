// SPDX-License-Identifier: GPL-3.0-or-later
// Optimal triangulation of a simple polygon with no order limit: Klincsek's O(n^3) dynamic
// program (Equation (1) of Silveira & van Kreveld over all triangles). A reference for the
// order-k DP (k >= n - 3) and a baseline for benchmarks.
//
// Independent of OrderK and of the CDT walk of polygon_dp.cpp: every pair of vertices is tested
// for being a diagonal by the textbook O(n) test (cone at both ends, no boundary edge touched),
// with exact predicates only (src/detail/segments.hpp). O(n^3) time, O(n^2) memory. Orders of the
// triangles are counted point by point (O(n) each) only when the measure reads them.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "../detail/check_input.hpp"
#include "../detail/segments.hpp"
#include "hodt/error.hpp"
#include "hodt/solve_polygon.hpp"

namespace hodt {

namespace {

/// The direction from P[s] to x lies strictly inside the polygon's interior angle at s
/// (counter-clockwise polygon).
bool in_cone(const std::vector<Point2>& P, int s, const Point2& x) {
  const int n = static_cast<int>(P.size());
  const Point2& prev = P[static_cast<std::size_t>((s + n - 1) % n)];
  const Point2& next = P[static_cast<std::size_t>((s + 1) % n)];
  return detail::inside_angle(P[static_cast<std::size_t>(s)], prev, next, false, x);
}

/// P[s] P[t] (positions along the counter-clockwise boundary, not adjacent) is a diagonal.
bool is_diagonal(const std::vector<Point2>& P, int s, int t) {
  const int n = static_cast<int>(P.size());
  const Point2 &a = P[static_cast<std::size_t>(s)], &b = P[static_cast<std::size_t>(t)];
  if (!in_cone(P, s, b) || !in_cone(P, t, a)) return false;
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    const bool ei = i == s || i == t, ej = j == s || j == t;
    if (ei && ej) continue;
    if (ei || ej) {  // shares an end with the segment: only its other end may touch it
      const Point2& o = P[static_cast<std::size_t>(ei ? j : i)];
      if (orientation(a, b, o) == Sign::Zero && on_segment(a, b, o)) return false;
      continue;
    }
    if (detail::closed_segments_meet(a, b, P[static_cast<std::size_t>(i)],
                                     P[static_cast<std::size_t>(j)]))
      return false;
  }
  return true;
}

int brute_order(const std::vector<Point2>& pts, int a, int b, int c) {
  int count = 0;
  for (const Point2& p : pts)
    if (in_circle(pts[static_cast<std::size_t>(a)], pts[static_cast<std::size_t>(b)],
                  pts[static_cast<std::size_t>(c)], p) == Sign::Positive)
      ++count;
  return count;
}

}  // namespace

SolveResult solve_polygon_unrestricted(const Domain& polygon, const Measure& m) {
  if (!polygon.is_simple_polygon())
    throw InputError(
        "solve_polygon_unrestricted: the domain is not a simple polygon without inner points");
  detail::check_measure_input(polygon, m);
  const std::vector<Point2>& pts = polygon.points();
  const std::vector<int>& bnd = polygon.boundary();
  const int n = static_cast<int>(bnd.size());
  const std::size_t N = static_cast<std::size_t>(n);
  std::vector<Point2> P(N);
  for (std::size_t i = 0; i < N; ++i) P[i] = pts[static_cast<std::size_t>(bnd[i])];

  // Symmetric tables: row s holds (s, q) for every q, so the inner loop reads rows s and t.
  const auto at = [N](int i, int j) {
    return static_cast<std::size_t>(i) * N + static_cast<std::size_t>(j);
  };
  std::vector<std::uint8_t> ok(N * N, 0);  // 1: polygon edge or diagonal
  for (int s = 0; s < n; ++s)
    for (int t = s + 1; t < n; ++t) {
      const bool edge = t == s + 1 || (s == 0 && t == n - 1);
      ok[at(s, t)] = ok[at(t, s)] = edge || is_diagonal(P, s, t);
    }
  std::vector<double> L(N * N, 0.0);
  std::vector<std::int32_t> ch(N * N, -1);  // best third position; -1: infeasible
  for (int s = 0; s + 1 < n; ++s) ch[at(s, s + 1)] = ch[at(s + 1, s)] = s;  // polygon edges
  const bool bottleneck = (m.combine == Combine::Max && m.sense == Sense::Minimize) ||
                          (m.combine == Combine::Min && m.sense == Sense::Maximize);
  for (int len = 2; len < n; ++len) {
    for (int s = 0; s + len < n; ++s) {
      const int t = s + len;
      if (!ok[at(s, t)]) continue;
      const bool root_chord = s == 0 && t == n - 1;
      const std::uint8_t* oks = &ok[at(s, 0)];
      const std::uint8_t* okt = &ok[at(t, 0)];
      const std::int32_t* chs = &ch[at(s, 0)];
      const std::int32_t* cht = &ch[at(t, 0)];
      int best = -1;
      double best_val = 0;
      for (int q = s + 1; q < t; ++q) {
        if (!oks[q] || !okt[q] || chs[q] < 0 || cht[q] < 0) continue;
        // Children first: under a bottleneck (max to minimise, min to maximise) a triangle
        // cannot help once its sub-polygons alone are no better than the best so far.
        const bool has_l = q > s + 1, has_r = t > q + 1;
        double kids = 0;
        if (has_l) kids = L[at(s, q)];
        if (has_r) kids = has_l ? combine(m, kids, L[at(q, t)]) : L[at(q, t)];
        if (bottleneck && best >= 0 && (has_l || has_r) && !better(m, kids, best_val)) continue;
        const int a = bnd[static_cast<std::size_t>(s)], b = bnd[static_cast<std::size_t>(q)],
                  c = bnd[static_cast<std::size_t>(t)];
        TriangleView v{&pts, &polygon.z(), a, b, c, m.needs_order ? brute_order(pts, a, b, c) : -1,
                       {}};
        v.boundary_edge[0] = q == s + 1;
        v.boundary_edge[1] = t == q + 1;
        v.boundary_edge[2] = root_chord;
        double val = m.cost(v);
        if (has_l || has_r) val = combine(m, val, kids);
        if (best < 0 || better(m, val, best_val)) {
          best = q;
          best_val = val;
        }
      }
      ch[at(s, t)] = ch[at(t, s)] = best;
      L[at(s, t)] = L[at(t, s)] = best_val;
    }
  }
  SolveResult res;
  if (ch[at(0, n - 1)] < 0) throw InternalError("Klincsek: a simple polygon has no triangulation");
  std::vector<std::array<int, 3>> tris;
  tris.reserve(N - 2);
  std::vector<std::pair<int, int>> stack{{0, n - 1}};
  while (!stack.empty()) {
    const auto [s, t] = stack.back();
    stack.pop_back();
    const int q = ch[at(s, t)];
    tris.push_back({bnd[static_cast<std::size_t>(s)], bnd[static_cast<std::size_t>(q)],
                    bnd[static_cast<std::size_t>(t)]});
    if (t > q + 1) stack.emplace_back(q, t);
    if (q > s + 1) stack.emplace_back(s, q);
  }
  res.found = true;
  res.triangulation = make_triangulation(pts, std::move(tris));
  res.value = measure_value(m, polygon, res.triangulation);
  return res;
}

}  // namespace hodt
