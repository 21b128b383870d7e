// Internal: the chord graph of the order-k polygon DPs and the diagonal oracle (see
// chord_graph.hpp).
//
// Diagonal test: a constrained Delaunay triangulation (CGAL, exact predicates) of the boundary,
// faces marked inside / outside; a segment p_u p_v is a diagonal iff the walk from p_u toward
// p_v through the CDT starts in an inside face, crosses no constrained edge and meets no
// vertex before p_v.
//
// Graph construction: an iterative DFS from the root chord over OrderK edges (no native
// recursion: 10^6 vertices). A chord is reached only through an order-<=k triangle on its
// outer side and kept only with one on its inner side, so the chords kept are exactly the
// candidate diagonals (both sides inside the polygon bound order-<=k triangles whose other
// sides are usable), each tested and solved at most once. Diagonals are NOT restricted to
// useful edges of the vertex set: a polygon's order-k triangulation may use an edge that no
// order-k triangulation of its vertex set has. Sub-chords are strictly nested, so there are
// no cycles, and a chord is finished (post-order) only after all its sub-chords: the
// post-order is a topological order.
#include "chord_graph.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "hodt/error.hpp"

namespace hodt::detail {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
using Fbc = CGAL::Constrained_triangulation_face_base_2<K>;
using Fb = CGAL::Triangulation_face_base_with_info_2<char, K, Fbc>;  // 1: inside the polygon
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;
}  // namespace

struct DiagonalOracle::Impl {
  Impl(const std::vector<Point2>& pts, const std::vector<int>& boundary) : pts_(pts) {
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

  const std::vector<Point2>& pts_;
  CDT cdt_;
  std::vector<CDT::Vertex_handle> vh_;
};


DiagonalOracle::DiagonalOracle(const std::vector<Point2>& pts, const std::vector<int>& boundary)
    : impl_(std::make_unique<Impl>(pts, boundary)) {}
DiagonalOracle::~DiagonalOracle() = default;
bool DiagonalOracle::is_diagonal(int u, int v) const { return impl_->is_diagonal(u, v); }

ChordGraph build_chord_graph(const Domain& polygon, const OrderK& ok, int k,
                             const DiagonalOracle& oracle, const ChordFilter& allowed) {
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
  const std::size_t E = ok.edge_count();
  std::vector<std::int8_t> diag(E, kUnknown), state(E, kNew);
  std::vector<std::int32_t> index(E, -1);  // chord index once done, -1: no split

  struct Ch {
    int s, t, side;
  };
  const auto chord_of = [&](std::size_t e) {
    const auto [a, b] = ok.edge(e);
    int s = pos[static_cast<std::size_t>(a)], t = pos[static_cast<std::size_t>(b)];
    // The sub-polygon p_s..p_t lies right of p_s -> p_t: side 1 when p_s is the lower index.
    const int side = s < t ? 1 : 0;
    if (s > t) std::swap(s, t);
    return Ch{s, t, side};
  };
  // Sub-chord (s, t): -1 for a polygon edge, -2 when unusable, else the edge id.
  const auto sub = [&](int s, int t) -> long {
    if (t == s + 1) return -1;
    const auto e = ok.find_edge(bnd[s], bnd[t]);
    if (!e) return -2;
    if (diag[*e] == kUnknown)
      diag[*e] = (!allowed || allowed(s, t)) && oracle.is_diagonal(bnd[s], bnd[t]) ? kYes : kNo;
    return diag[*e] == kYes ? static_cast<long>(*e) : -2;
  };
  const auto split = [&](const Ch& ch, const ThirdPoint& tp, int& q, long& l, long& r) {
    q = pos[static_cast<std::size_t>(tp.c)];
    if (tp.order > k || q <= ch.s || q >= ch.t) return false;
    l = sub(ch.s, q);
    if (l == -2) return false;
    r = sub(q, ch.t);
    return r != -2;
  };

  std::vector<std::size_t> stack{*root};
  while (!stack.empty()) {
    const std::size_t e = stack.back();
    if (state[e] == kDone) {
      stack.pop_back();
      continue;
    }
    const Ch ch = chord_of(e);
    const auto tps = ok.third_points(e, ch.side);
    if (state[e] == kNew) {
      state[e] = kExpanded;
      for (const ThirdPoint& tp : tps) {
        int q;
        long l, r;
        if (!split(ch, tp, q, l, r)) continue;
        if (l >= 0 && state[static_cast<std::size_t>(l)] == kNew)
          stack.push_back(static_cast<std::size_t>(l));
        if (r >= 0 && state[static_cast<std::size_t>(r)] == kNew)
          stack.push_back(static_cast<std::size_t>(r));
      }
      continue;
    }
    // Every usable sub-chord is done: keep the splits whose children have splits.
    const auto first = static_cast<std::uint32_t>(g.splits.size());
    for (const ThirdPoint& tp : tps) {
      int q;
      long l, r;
      if (!split(ch, tp, q, l, r)) continue;
      HODT_ASSERT(l < 0 || state[static_cast<std::size_t>(l)] == kDone);
      HODT_ASSERT(r < 0 || state[static_cast<std::size_t>(r)] == kDone);
      const int li = l >= 0 ? index[static_cast<std::size_t>(l)] : -1;
      const int ri = r >= 0 ? index[static_cast<std::size_t>(r)] : -1;
      if ((l >= 0 && li < 0) || (r >= 0 && ri < 0)) continue;
      g.splits.push_back({q, tp.order, li, ri});
    }
    const auto last = static_cast<std::uint32_t>(g.splits.size());
    if (last > first) {
      index[e] = static_cast<std::int32_t>(g.chords.size());
      g.chords.push_back({ch.s, ch.t, first, last});
    }
    state[e] = kDone;
    stack.pop_back();
  }
  // The root is the last chord finished; without a split it is absent (infeasible).
  if (index[*root] < 0) g.chords.clear(), g.splits.clear();
  return g;
}

Triangulation reconstruct(const Domain& polygon, const ChordGraph& g, int root_state,
                          const std::function<Pick(int chord, int state)>& pick) {
  const std::vector<int>& bnd = polygon.boundary();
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
    tri.triangles.push_back({bnd[static_cast<std::size_t>(ch.s)], bnd[static_cast<std::size_t>(sp.q)],
                             bnd[static_cast<std::size_t>(ch.t)]});
    tri.orders.push_back(sp.order);
    tri.max_order = std::max(tri.max_order, sp.order);
    if (sp.right >= 0) stack.emplace_back(sp.right, p.right_state);
    if (sp.left >= 0) stack.emplace_back(sp.left, p.left_state);
  }
  HODT_ASSERT(static_cast<int>(tri.triangles.size()) == g.n - 2);
  return tri;
}

}  // namespace hodt::detail
