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
#include <unordered_map>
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
  // Every point a vertex; the polygon's edges constrained; faces marked inside / outside.
  Impl(const std::vector<Point2>& pts, const std::vector<int>& boundary) : pts_(pts) {
    std::vector<int> all(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i) all[i] = static_cast<int>(i);
    std::vector<std::array<int, 2>> cons;
    const std::size_t n = boundary.size();
    cons.reserve(n);
    for (std::size_t i = 0; i < n; ++i) cons.push_back({boundary[i], boundary[(i + 1) % n]});
    init(all, cons);
    // Outside: reachable from the infinite face without crossing a polygon edge.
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
  // Only `vertices`, the `constraints` constrained, no face outside.
  Impl(const std::vector<Point2>& pts, const std::vector<int>& vertices,
       const std::vector<std::array<int, 2>>& constraints)
      : pts_(pts) {
    init(vertices, constraints);
  }

  void init(const std::vector<int>& vertices, const std::vector<std::array<int, 2>>& cons) {
    std::vector<std::pair<K::Point_2, int>> input;
    input.reserve(vertices.size());
    for (const int v : vertices)
      input.emplace_back(K::Point_2(pts_[static_cast<std::size_t>(v)].x,
                                    pts_[static_cast<std::size_t>(v)].y),
                         v);
    cdt_.insert(input.begin(), input.end());
    HODT_ASSERT(cdt_.number_of_vertices() == vertices.size());
    vh_.clear();
    vh_.reserve(vertices.size());
    for (auto v = cdt_.finite_vertices_begin(); v != cdt_.finite_vertices_end(); ++v)
      vh_.emplace_back(v->info(), v);
    std::sort(vh_.begin(), vh_.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [a, b] : cons) cdt_.insert_constraint(handle(a), handle(b));
    HODT_ASSERT(cdt_.number_of_vertices() == vertices.size());  // no constraint intersections
    for (auto f = cdt_.all_faces_begin(); f != cdt_.all_faces_end(); ++f) f->info() = 1;
  }

  CDT::Vertex_handle handle(int v) const {
    const auto it = std::lower_bound(vh_.begin(), vh_.end(), v,
                                     [](const auto& p, int x) { return p.first < x; });
    HODT_ASSERT(it != vh_.end() && it->first == v);
    return it->second;
  }

  /// True when segment (u, v) (vertex indices, not a polygon edge) is a diagonal: inside the
  /// polygon, crossing no boundary edge, no vertex in its relative interior.
  bool is_diagonal(int u, int v) const {
    const CDT::Vertex_handle a = handle(u);
    const CDT::Vertex_handle target = handle(v);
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
  std::vector<std::pair<int, CDT::Vertex_handle>> vh_;  // by input index
};


DiagonalOracle::DiagonalOracle(const std::vector<Point2>& pts, const std::vector<int>& boundary)
    : impl_(std::make_unique<Impl>(pts, boundary)) {}
DiagonalOracle::DiagonalOracle(const std::vector<Point2>& pts, const std::vector<int>& vertices,
                               const std::vector<std::array<int, 2>>& constraints)
    : impl_(std::make_unique<Impl>(pts, vertices, constraints)) {}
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

GraphOptimum optimum_on_graph(const std::vector<Point2>& pts, const std::vector<double>& z,
                              const std::vector<int>& walk, const ChordGraph& g, const Measure& m,
                              const std::function<bool(int s, int t)>& boundary) {
  GraphOptimum out;
  std::vector<double> val(g.chords.size(), 0.0);
  out.choice.assign(g.chords.size(), 0);
  for (std::size_t c = 0; c < g.chords.size(); ++c) {
    const Chord& ch = g.chords[c];
    bool have = false;
    double best_val = 0;
    for (std::uint32_t i = ch.split_begin; i < ch.split_end; ++i) {
      const Split& sp = g.splits[i];
      TriangleView v{&pts, &z, walk[static_cast<std::size_t>(ch.s)],
                     walk[static_cast<std::size_t>(sp.q)], walk[static_cast<std::size_t>(ch.t)],
                     sp.order, {}};
      v.boundary_edge[0] = boundary(ch.s, sp.q);
      v.boundary_edge[1] = boundary(sp.q, ch.t);
      v.boundary_edge[2] = boundary(ch.s, ch.t);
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

bool& force_walk_graph() {
  static bool force = false;
  return force;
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
  const auto key = [L](int s, int t) { return static_cast<std::uint64_t>(s) * static_cast<std::uint64_t>(L) + static_cast<std::uint64_t>(t); };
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
  std::vector<Info> dense(L <= kDenseUpTo ? static_cast<std::size_t>(L) * static_cast<std::size_t>(L) : 0);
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
  std::vector<Cand> cands;
  const auto candidates = [&](int s, int t, Info& in) {
    cands.clear();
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
  };
  std::vector<Frame> stack{{0, L - 1}};
  while (!stack.empty()) {
    const auto [s, t] = stack.back();
    Info& in = at(s, t);
    if (in.state == kDone) {
      stack.pop_back();
      continue;
    }
    candidates(s, t, in);
    if (in.state == kNew) {
      in.state = kExpanded;
      for (const Cand& c : cands) {
        if (c.l && c.l->state == kNew) stack.push_back({s, c.q});
        if (c.r && c.r->state == kNew) stack.push_back({c.q, t});
      }
      continue;
    }
    const auto first = static_cast<std::uint32_t>(g.splits.size());
    for (const Cand& c : cands) {
      if ((c.l && c.l->index < 0) || (c.r && c.r->index < 0)) continue;
      g.splits.push_back({c.q, c.order, c.l ? c.l->index : -1, c.r ? c.r->index : -1});
    }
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
