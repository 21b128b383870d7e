// Optimal order-k triangulations of a simple polygon (Silveira & van Kreveld, Section 3,
// Theorem 1): Klincsek's Equation (1),
//     L[i, j] = best over i < q < j of  mu(p_i, p_q, p_j) (+) L[i, q] (+) L[q, j],
// restricted to empty triangles of order <= k and memoised over candidate diagonals only.
//
// Subproblems are keyed by OrderK edge ids (arrays of size edge_count(), no n x n table). A
// chord (s, t), s < t positions along the counter-clockwise boundary, stands for the
// sub-polygon p_s, ..., p_t; it lies to the right of p_s -> p_t, so its third points are the
// OrderK third points on that side whose positions lie strictly between s and t (O(k) of them).
// A chord is used only if it is a polygon edge or an OrderK edge that is a diagonal of the
// polygon; the DFS from the root chord (p_0, p_{n-1}) reaches a diagonal only through an
// order-<=k triangle on its outer side and gives it a value only with one on its inner side,
// so the chords that matter are exactly the candidate diagonals (both sides inside the
// polygon bound order-<=k triangles), each tested and solved at most once. Diagonals are NOT restricted to useful edges of the vertex set: a polygon's
// order-k triangulation may use an edge that no order-k triangulation of its vertex set has.
//
// Diagonal test: a constrained Delaunay triangulation (CGAL, exact predicates) of the boundary,
// faces marked inside / outside; a segment p_u p_v is a diagonal iff the walk from p_u toward
// p_v through the CDT starts in an inside face, crosses no constrained edge and meets no
// vertex before p_v. Cost: the number of CDT edges the segment crosses.
//
// Invariant of the iterative DFS: a chord is computed only after all its valid sub-chords;
// sub-chords are strictly nested, so there are no cycles. No native recursion (10^6 vertices).
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "hodt/error.hpp"
#include "hodt/solve.hpp"

namespace hodt {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
using Fbc = CGAL::Constrained_triangulation_face_base_2<K>;
using Fb = CGAL::Triangulation_face_base_with_info_2<char, K, Fbc>;  // 1: inside the polygon
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;

/// Answers "is the segment between two polygon vertices a diagonal?" by walking a CDT.
class DiagonalOracle {
 public:
  DiagonalOracle(const std::vector<Point2>& pts, const std::vector<int>& boundary) : pts_(pts) {
    std::vector<std::pair<K::Point_2, int>> input;
    input.reserve(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i)
      input.emplace_back(K::Point_2(pts[i].x, pts[i].y), static_cast<int>(i));
    cdt_.insert(input.begin(), input.end());
    HODT_ASSERT(cdt_.number_of_vertices() == pts.size());
    vh_.resize(pts.size());
    for (auto v = cdt_.finite_vertices_begin(); v != cdt_.finite_vertices_end(); ++v)
      vh_[static_cast<std::size_t>(v->info())] = v;
    const std::size_t n = boundary.size();
    for (std::size_t i = 0; i < n; ++i)
      cdt_.insert_constraint(vh_[static_cast<std::size_t>(boundary[i])],
                             vh_[static_cast<std::size_t>(boundary[(i + 1) % n])]);
    HODT_ASSERT(cdt_.number_of_vertices() == pts.size());  // no constraint intersections
    // Outside: reachable from the infinite face without crossing a polygon edge.
    for (auto f = cdt_.all_faces_begin(); f != cdt_.all_faces_end(); ++f) f->info() = 1;
    std::vector<CDT::Face_handle> stack{cdt_.infinite_face()};
    cdt_.infinite_face()->info() = 0;
    while (!stack.empty()) {
      const CDT::Face_handle f = stack.back();
      stack.pop_back();
      for (int i = 0; i < 3; ++i) {
        if (f->is_constrained(i)) continue;
        const CDT::Face_handle g = f->neighbor(i);
        if (g->info() == 0) continue;
        g->info() = 0;
        stack.push_back(g);
      }
    }
  }

  /// True when segment (u, v) (vertex indices, not a polygon edge) is a diagonal: inside the
  /// polygon, crossing no boundary edge, no vertex in its relative interior.
  bool is_diagonal(int u, int v) const {
    const CDT::Vertex_handle a = vh_[static_cast<std::size_t>(u)];
    const CDT::Vertex_handle target = vh_[static_cast<std::size_t>(v)];
    const Point2& pa = pts_[static_cast<std::size_t>(u)];
    const Point2& q = pts_[static_cast<std::size_t>(v)];
    const auto P = [&](CDT::Vertex_handle h) -> const Point2& {
      return pts_[static_cast<std::size_t>(h->info())];
    };
    CDT::Face_handle f;
    CDT::Vertex_handle r, l;  // edge (r, l) of f is crossed next; r right of a->q, l left
    auto fc = cdt_.incident_faces(a), done = fc;
    do {
      if (cdt_.is_infinite(fc)) continue;
      const int ia = fc->index(a);
      const CDT::Vertex_handle x = fc->vertex(CDT::ccw(ia)), y = fc->vertex(CDT::cw(ia));
      // The segment runs along a CDT edge (a, x) or (a, y): either it is that edge or it
      // passes through a vertex before v.
      for (int s = 0; s < 2; ++s) {
        const CDT::Vertex_handle w = s == 0 ? x : y;
        if (orientation(pa, P(w), q) == Sign::Zero && on_segment(pa, q, P(w))) {
          if (w != target) return false;
          const int opp = s == 0 ? CDT::cw(ia) : CDT::ccw(ia);
          return !fc->is_constrained(opp) && fc->info() == 1;
        }
      }
      if (orientation(pa, P(x), q) == Sign::Positive &&
          orientation(pa, P(y), q) == Sign::Negative) {
        f = fc;
        r = x;
        l = y;
      }
    } while (++fc != done);
    if (f == CDT::Face_handle() || f->info() != 1) return false;
    for (;;) {
      const int iopp = 3 - f->index(r) - f->index(l);
      if (f->is_constrained(iopp)) return false;  // crosses a polygon edge
      const CDT::Face_handle g = f->neighbor(iopp);
      if (cdt_.is_infinite(g)) return false;  // cannot happen for a segment inside the hull
      const CDT::Vertex_handle c = g->vertex(g->index(f));
      if (c == target) return true;
      const Sign o = orientation(pa, q, P(c));
      if (o == Sign::Zero) return false;  // a vertex on the segment before v
      (o == Sign::Positive ? l : r) = c;
      f = g;
    }
  }

 private:
  const std::vector<Point2>& pts_;
  CDT cdt_;
  std::vector<CDT::Vertex_handle> vh_;
};

constexpr std::int8_t kUnknown = 0, kYes = 1, kNo = 2;
constexpr std::int8_t kNew = 0, kExpanded = 1, kDone = 2;

/// The DP of Theorem 1 without the lowest-order fallback.
SolveResult solve_impl(const Domain& polygon, const OrderK& ok, int k, const Measure& m) {
  const std::vector<Point2>& pts = polygon.points();
  const std::vector<int>& bnd = polygon.boundary();
  const int n = static_cast<int>(bnd.size());
  std::vector<int> pos(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) pos[static_cast<std::size_t>(bnd[i])] = i;

  SolveResult res;
  const auto root = ok.find_edge(bnd[0], bnd[n - 1]);
  if (!root) return res;

  const DiagonalOracle oracle(pts, bnd);
  const std::size_t E = ok.edge_count();
  std::vector<std::int8_t> diag(E, kUnknown), state(E, kNew);
  std::vector<double> val(E, 0.0);
  std::vector<std::int32_t> choice(E, -1);  // index into third_points of the best, -1: none

  struct Chord {
    int s, t, side;
  };
  const auto chord_of = [&](std::size_t e) {
    const auto [a, b] = ok.edge(e);
    int s = pos[static_cast<std::size_t>(a)], t = pos[static_cast<std::size_t>(b)];
    // The sub-polygon p_s..p_t lies right of p_s -> p_t: side 1 when p_s is the lower index.
    const int side = s < t ? 1 : 0;
    if (s > t) std::swap(s, t);
    return Chord{s, t, side};
  };
  // Sub-chord (s, t): -1 for a polygon edge (cost identity), -2 when unusable, else edge id.
  const auto sub = [&](int s, int t) -> long {
    if (t == s + 1) return -1;
    const auto e = ok.find_edge(bnd[s], bnd[t]);
    if (!e) return -2;
    if (diag[*e] == kUnknown) diag[*e] = oracle.is_diagonal(bnd[s], bnd[t]) ? kYes : kNo;
    return diag[*e] == kYes ? static_cast<long>(*e) : -2;
  };
  // The two sub-chords (s, q), (q, t) of third point tp of chord ch, when tp is a usable
  // third point: order <= k, strictly between s and t along the polygon, both sides usable.
  const auto split = [&](const Chord& ch, const ThirdPoint& tp, int& q, long& l, long& r) {
    q = pos[static_cast<std::size_t>(tp.c)];
    if (tp.order > k || q <= ch.s || q >= ch.t) return false;
    l = sub(ch.s, q);
    if (l == -2) return false;
    r = sub(q, ch.t);
    return r != -2;
  };
  const auto view = [&](int s, int q, int t, int order, bool root_chord) {
    TriangleView v{&pts, &polygon.z(), bnd[s], bnd[q], bnd[t], order, {}};
    v.boundary_edge[0] = q == s + 1;
    v.boundary_edge[1] = t == q + 1;
    v.boundary_edge[2] = root_chord;
    return v;
  };

  std::vector<std::size_t> stack{*root};
  while (!stack.empty()) {
    const std::size_t e = stack.back();
    if (state[e] == kDone) {
      stack.pop_back();
      continue;
    }
    const Chord ch = chord_of(e);
    const auto tps = ok.third_points(e, ch.side);
    if (state[e] == kNew) {
      state[e] = kExpanded;
      for (const ThirdPoint& tp : tps) {
        int q;
        long l, r;
        if (!split(ch, tp, q, l, r)) continue;
        if (l >= 0 && state[static_cast<std::size_t>(l)] == kNew) stack.push_back(static_cast<std::size_t>(l));
        if (r >= 0 && state[static_cast<std::size_t>(r)] == kNew) stack.push_back(static_cast<std::size_t>(r));
      }
      continue;
    }
    // All valid sub-chords are done: evaluate Equation (1).
    const bool root_chord = ch.s == 0 && ch.t == n - 1;
    int best = -1;
    double best_val = 0;
    for (std::size_t i = 0; i < tps.size(); ++i) {
      const ThirdPoint& tp = tps[i];
      int q;
      long l, r;
      if (!split(ch, tp, q, l, r)) continue;
      HODT_ASSERT(l < 0 || state[static_cast<std::size_t>(l)] == kDone);
      HODT_ASSERT(r < 0 || state[static_cast<std::size_t>(r)] == kDone);
      if (l >= 0 && choice[static_cast<std::size_t>(l)] < 0) continue;
      if (r >= 0 && choice[static_cast<std::size_t>(r)] < 0) continue;
      double v = m.cost(view(ch.s, q, ch.t, tp.order, root_chord));
      if (l >= 0) v = combine(m, v, val[static_cast<std::size_t>(l)]);
      if (r >= 0) v = combine(m, v, val[static_cast<std::size_t>(r)]);
      if (best < 0 || better(m, v, best_val)) {
        best = static_cast<int>(i);
        best_val = v;
      }
    }
    choice[e] = best;
    val[e] = best_val;
    state[e] = kDone;
    stack.pop_back();
  }
  if (choice[*root] < 0) return res;

  // Reconstruct: triangles (p_s, p_q, p_t) are counter-clockwise.
  Triangulation& tri = res.triangulation;
  tri.triangles.reserve(static_cast<std::size_t>(n - 2));
  tri.orders.reserve(static_cast<std::size_t>(n - 2));
  stack.assign(1, *root);
  while (!stack.empty()) {
    const std::size_t e = stack.back();
    stack.pop_back();
    const Chord ch = chord_of(e);
    const ThirdPoint& tp = ok.third_points(e, ch.side)[static_cast<std::size_t>(choice[e])];
    const int q = pos[static_cast<std::size_t>(tp.c)];
    tri.triangles.push_back({bnd[ch.s], tp.c, bnd[ch.t]});
    tri.orders.push_back(tp.order);
    tri.max_order = std::max(tri.max_order, tp.order);
    const long l = sub(ch.s, q), r = sub(q, ch.t);
    HODT_ASSERT(l != -2 && r != -2);
    if (r >= 0) stack.push_back(static_cast<std::size_t>(r));
    if (l >= 0) stack.push_back(static_cast<std::size_t>(l));
  }
  HODT_ASSERT(static_cast<int>(tri.triangles.size()) == n - 2);
  res.found = true;
  res.value = measure_value(m, polygon, tri);
  return res;
}

void check_input(const Domain& polygon, const OrderK& ok, int k, const Measure& m) {
  if (!polygon.is_simple_polygon())
    throw InputError("solve_polygon: the domain is not a simple polygon without inner points");
  if (m.needs_z && !polygon.has_z())
    throw InputError("measure '" + m.name + "' needs elevations (z) and the input has none");
  if (!m.cost) throw InputError("measure '" + m.name + "' has no cost function");
  if (k < 0) throw InputError("solve_polygon: k must be non-negative, got " + std::to_string(k));
  if (ok.size() != polygon.size())
    throw InputError("solve_polygon: the OrderK was built on " + std::to_string(ok.size()) +
                     " points, the polygon has " + std::to_string(polygon.size()));
  const int n = static_cast<int>(polygon.size());
  if (ok.max_k() < std::min(k, std::max(0, n - 3)))
    throw InputError("solve_polygon: k = " + std::to_string(k) + " exceeds the OrderK's max_k " +
                     std::to_string(ok.max_k()));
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
    const OrderK bigger(polygon.points(), K);
    r = solve_impl(polygon, bigger, K, mo);
  }
  return r.triangulation.max_order;
}

}  // namespace hodt
