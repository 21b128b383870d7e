// SPDX-License-Identifier: GPL-3.0-or-later
// Internal: the chord graph of the order-k polygon DPs and the diagonal oracle (see
// chord_graph.hpp).
//
// Diagonal test: a triangulation that has every polygon edge (the Delaunay triangulation of
// the vertices when it has them, as OrderK keeps it; else CGAL's constrained Delaunay
// triangulation of the boundary), only its inside triangles kept, as flat arrays: per vertex
// its neighbours counter-clockwise with two flags per half-edge (constraint; triangle on the
// left kept). A segment p_u p_v is a diagonal iff it is an unconstrained edge of a kept
// triangle, or it leaves p_u strictly inside the wedge of a kept triangle, then crosses only
// unconstrained edges into kept triangles and meets no vertex before p_v. Every decision is an
// exact orientation (inline filter, exact fallback) or a comparison of coordinates.
//
// Graph construction: an iterative DFS from the root chord over OrderK edges (no native
// recursion: 10^6 vertices). A chord is reached only through an order-<=k triangle on its
// outer side and kept only with one on its inner side, so the chords kept are exactly the
// candidate diagonals (both sides inside the polygon bound order-<=k triangles whose other
// sides are usable), each tested and solved at most once. Diagonals are NOT restricted to
// useful edges of the vertex set: a polygon's order-k triangulation may use an edge that no
// order-k triangulation of its vertex set has. Sub-chords are strictly nested, so there are
// no cycles, and a chord is finished (post-order) only after all its sub-chords: the
// post-order is a topological order. A chord's candidate splits are found once, when it is
// expanded, and kept on a stack until it is finished.
#include "chord_graph.hpp"

#include <algorithm>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "../detail/cdt_faces.hpp"
#include "../detail/orientation.hpp"
#include "hodt/error.hpp"

namespace hodt::detail {

namespace {
using K = cdt::K;
using CDT = cdt::CDT;  // face label 1: kept (inside)

/// p on the closed segment [a, b], for p collinear with a and b (exact: comparisons only).
bool between_collinear(const Point2& a, const Point2& b, const Point2& p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

// A half-edge a -> adj[i]: the neighbour's rank in the low 30 bits, two flags above.
constexpr std::uint32_t kCon = 1u << 30;   // the edge is a constraint
constexpr std::uint32_t kLeft = 1u << 31;  // the triangle on its left is kept
constexpr std::uint32_t kRank = kCon - 1;
constexpr std::size_t kMaxVertices = kRank;
}  // namespace

// The triangulation as flat arrays, no CGAL type at query time: per vertex (a rank: the input
// index for a polygon oracle, the position among the sorted vertices for a free-segment one)
// its neighbours counter-clockwise (CSR), each half-edge a -> adj[i] with two flags packed in:
// the edge is a constraint; the triangle (a, adj[i], adj[i + 1]) on its left is kept (a polygon
// oracle keeps the triangles inside the polygon, a free-segment one every finite triangle). A query
// looks at the neighbours of u, then walks the triangles the segment crosses, each found from the
// crossed edge's half-edge in the neighbour lists.
struct DiagonalOracle::Impl {
  // Every point a vertex; the polygon's edges constrained; only the inside faces kept.
  Impl(const std::vector<Point2>& pts, const std::vector<int>& boundary) : pts_(pts) {
    build_cdt_polygon(boundary);
  }
  // The same from a Delaunay triangulation of pts, when it has every boundary edge.
  Impl(const std::vector<Point2>& pts, const std::vector<int>& boundary,
       const DelaunayTriangulation& dt)
      : pts_(pts) {
    if (!build_from_delaunay(boundary, dt)) build_cdt_polygon(boundary);
  }
  // Only `vertices`, the `constraints` constrained, every finite face kept.
  Impl(const std::vector<Point2>& pts, const std::vector<int>& vertices,
       const std::vector<std::array<int, 2>>& constraints)
      : pts_(pts) {
    vkeys_ = vertices;
    std::sort(vkeys_.begin(), vkeys_.end());
    local_.reserve(vkeys_.size());
    for (const int v : vkeys_) local_.push_back(pts[static_cast<std::size_t>(v)]);
    P_ = local_.data();
    CDT cdt;
    insert(cdt, vertices, constraints);
    if (cdt.dimension() < 2) {  // all vertices collinear: answered by a scan
      collinear_ = true;
      cons_ = constraints;
      return;
    }
    for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info() = 1;
    flatten(cdt);
  }

  void insert(CDT& cdt, const std::vector<int>& vertices,
              const std::vector<std::array<int, 2>>& cons) const {
    std::vector<std::pair<K::Point_2, int>> input;
    input.reserve(vertices.size());
    for (const int v : vertices)
      input.emplace_back(
          K::Point_2(pts_[static_cast<std::size_t>(v)].x, pts_[static_cast<std::size_t>(v)].y), v);
    cdt.insert(input.begin(), input.end());
    HODT_ASSERT(cdt.number_of_vertices() == vertices.size());
    std::vector<std::pair<int, CDT::Vertex_handle>> vh;  // by input index
    vh.reserve(vertices.size());
    for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v)
      vh.emplace_back(v->info(), v);
    std::sort(vh.begin(), vh.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    const auto handle = [&](int v) {
      const auto it = std::lower_bound(vh.begin(), vh.end(), v,
                                       [](const auto& p, int x) { return p.first < x; });
      HODT_ASSERT(it != vh.end() && it->first == v);
      return it->second;
    };
    for (const auto& [a, b] : cons) cdt.insert_constraint(handle(a), handle(b));
    HODT_ASSERT(cdt.number_of_vertices() == vertices.size());  // no constraint intersections
  }

  // Rank of vertex u: u itself (polygon oracles: every point a vertex) or its position among
  // vkeys_; -1 when u is not a vertex.
  long rank_of(int u) const {
    if (vkeys_.empty()) return u >= 0 && static_cast<std::size_t>(u) < pts_.size() ? u : -1;
    const auto it = std::lower_bound(vkeys_.begin(), vkeys_.end(), u);
    return it != vkeys_.end() && *it == u ? it - vkeys_.begin() : -1;
  }

  void build_cdt_polygon(const std::vector<int>& boundary) {
    P_ = pts_.data();
    std::vector<int> all(pts_.size());
    for (std::size_t i = 0; i < pts_.size(); ++i) all[i] = static_cast<int>(i);
    std::vector<std::array<int, 2>> cons;
    const std::size_t n = boundary.size();
    cons.reserve(n);
    for (std::size_t i = 0; i < n; ++i) cons.push_back({boundary[i], boundary[(i + 1) % n]});
    CDT cdt;
    insert(cdt, all, cons);
    for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info() = 1;
    // Outside: reachable from the infinite face without crossing a polygon edge.
    cdt::flood_faces(cdt.infinite_face(), 0, 1);
    flatten(cdt);
  }

  // The neighbour lists and flags of `cdt` (faces with info() == 1 kept).
  void flatten(CDT& cdt) {
    const std::size_t V = vkeys_.empty() ? pts_.size() : vkeys_.size();
    std::vector<CDT::Vertex_handle> by_rank(V);
    for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v)
      by_rank[static_cast<std::size_t>(rank_of(v->info()))] = v;
    if (V > kMaxVertices) throw InternalError("DiagonalOracle: too many vertices");
    begin_.assign(V + 1, 0);
    adj_.clear();
    adj_.reserve(6 * V);
    for (std::size_t r = 0; r < V; ++r) {
      const CDT::Vertex_handle a = by_rank[r];
      if (a != CDT::Vertex_handle()) {
        // Faces counter-clockwise around a: face (a, x, y) gives neighbour x, the half-edge
        // a -> x having the face on its left.
        auto fc = cdt.incident_faces(a), done = fc;
        do {
          const int i = fc->index(a);
          const CDT::Vertex_handle x = fc->vertex(CDT::ccw(i)), y = fc->vertex(CDT::cw(i));
          if (cdt.is_infinite(x)) continue;
          std::uint32_t h = static_cast<std::uint32_t>(rank_of(x->info()));
          if (fc->is_constrained(CDT::cw(i))) h |= kCon;  // edge (a, x) is opposite y
          if (!cdt.is_infinite(y) && fc->info() == 1) h |= kLeft;
          adj_.push_back(h);
        } while (++fc != done);
      }
      begin_[r + 1] = static_cast<int>(adj_.size());
    }
  }

  // The polygon's triangles from `dt`; false (nothing built) unless every point is a boundary
  // vertex and every boundary edge an edge of dt.
  bool build_from_delaunay(const std::vector<int>& boundary, const DelaunayTriangulation& dt) {
    const std::size_t N = pts_.size(), n = boundary.size();
    if (n != N || n < 3 || N > kMaxVertices || dt.adjacency_begin.size() != N + 1 ||
        static_cast<std::size_t>(dt.adjacency_begin[N]) != dt.adjacency.size())
      return false;
    for (const int a : boundary)
      if (a < 0 || static_cast<std::size_t>(a) >= N) return false;
    P_ = pts_.data();
    // The polygon's orientation, at its lowest (lexicographic) vertex: a strictly convex one.
    std::size_t lo = 0;
    for (std::size_t i = 1; i < n; ++i) {
      const Point2& p = P_[boundary[i]];
      const Point2& q = P_[boundary[lo]];
      if (p.x < q.x || (p.x == q.x && p.y < q.y)) lo = i;
    }
    const Sign o =
        orientation(P_[boundary[(lo + n - 1) % n]], P_[boundary[lo]], P_[boundary[(lo + 1) % n]]);
    if (o == Sign::Zero) return false;
    const bool ccw = o == Sign::Positive;
    std::vector<int> nb(2 * N, -1);  // the two cycle neighbours: next, previous
    for (std::size_t i = 0; i < n; ++i) {
      const int a = boundary[i], b = boundary[(i + 1) % n];
      nb[2 * static_cast<std::size_t>(a)] = b;
      nb[2 * static_cast<std::size_t>(b) + 1] = a;
    }
    begin_ = dt.adjacency_begin;
    adj_.resize(dt.adjacency.size());
    std::size_t kept = 0;
    for (std::size_t a = 0; a < N; ++a) {
      const int b = begin_[a], e = begin_[a + 1];
      const int nx = nb[2 * a], pv = nb[2 * a + 1];
      int jn = -1, jp = -1;
      for (int j = b; j < e; ++j) {
        const int w = dt.adjacency[static_cast<std::size_t>(j)];
        if (w < 0 || static_cast<std::size_t>(w) >= N) return false;
        adj_[static_cast<std::size_t>(j)] = static_cast<std::uint32_t>(w);
        if (w == nx) jn = j;
        if (w == pv) jp = j;
      }
      if (jn < 0 || jp < 0) return false;  // a boundary edge that is not a Delaunay edge
      adj_[static_cast<std::size_t>(jn)] |= kCon;
      adj_[static_cast<std::size_t>(jp)] |= kCon;
      // The inside wedge at a runs counter-clockwise from next to previous (a counter-
      // clockwise polygon; the other way round for a clockwise one).
      const int from = ccw ? jn : jp, to = ccw ? jp : jn;
      for (int j = from; j != to; j = j + 1 == e ? b : j + 1) {
        adj_[static_cast<std::size_t>(j)] |= kLeft;
        ++kept;
      }
    }
    // Each of the n - 2 triangles of a simple polygon, at its three corners.
    return kept == 3 * (n - 2);
  }

  int next_slot(int a, int j) const {
    return j + 1 == begin_[static_cast<std::size_t>(a) + 1] ? begin_[static_cast<std::size_t>(a)]
                                                            : j + 1;
  }
  int prev_slot(int a, int j) const {
    return j == begin_[static_cast<std::size_t>(a)] ? begin_[static_cast<std::size_t>(a) + 1] - 1
                                                    : j - 1;
  }
  // The half-edge a -> b (b a neighbour of a).
  int slot(int a, int b) const {
    int j = begin_[static_cast<std::size_t>(a)];
    while (static_cast<int>(adj_[static_cast<std::size_t>(j)] & kRank) != b) ++j;
    return j;
  }
  int rank_at(int j) const { return static_cast<int>(adj_[static_cast<std::size_t>(j)] & kRank); }
  std::uint32_t flags_at(int j) const { return adj_[static_cast<std::size_t>(j)]; }

  /// True when segment (u, v) (vertex indices, not a polygon edge) is a diagonal: inside the
  /// polygon, crossing no boundary edge, no vertex in its relative interior.
  bool is_diagonal(int iu, int iv) const {
    if (collinear_) return is_free_collinear(iu, iv);
    const long ru = rank_of(iu), rv = rank_of(iv);
    if (ru < 0 || rv < 0 || ru == rv) return false;
    const int u = static_cast<int>(ru), v = static_cast<int>(rv);
    const Point2& pu = P_[u];
    const Point2& pv = P_[v];
    const int b = begin_[static_cast<std::size_t>(u)], e = begin_[static_cast<std::size_t>(u) + 1];
    if (b == e) return false;
    // An edge of the triangulation: a diagonal iff it is not a constraint and has a kept
    // triangle on one side. (No other neighbour can then lie on the segment.)
    for (int j = b; j < e; ++j)
      if (rank_at(j) == v) {
        const std::uint32_t f = flags_at(j), fp = flags_at(prev_slot(u, j));
        return !(f & kCon) && ((f | fp) & kLeft);
      }
    // Around u (v is not a neighbour): a neighbour on the segment, which then passes through
    // it, or the kept triangle (u, w_j, w_j+1) whose wedge at u holds v strictly inside.
    int r = -1, l = -1;
    Sign o_first = Sign::Zero, o_prev = Sign::Zero;
    for (int j = b; j < e; ++j) {
      const int w = rank_at(j);
      const Sign o = orient(pu, P_[w], pv);
      if (o == Sign::Zero && between_collinear(pu, pv, P_[w])) return false;
      if (j == b) {
        o_first = o;
      } else if (o_prev == Sign::Positive && o == Sign::Negative && (flags_at(j - 1) & kLeft)) {
        // v strictly inside this triangle's wedge: no neighbour lies on the segment.
        r = rank_at(j - 1);
        l = w;
        break;
      }
      o_prev = o;
    }
    if (r < 0 && o_prev == Sign::Positive && o_first == Sign::Negative &&
        (flags_at(e - 1) & kLeft)) {
      r = rank_at(e - 1);
      l = rank_at(b);
    }
    if (r < 0) return false;  // v's direction leaves the kept triangles at u
    // Walk: the edge (r, l) is crossed next, r right of u -> v, l left; h is the half-edge
    // l -> r, whose left triangle (l, r, c) lies beyond the edge.
    int h = slot(l, r);
    for (;;) {
      const std::uint32_t f = flags_at(h);
      if (f & kCon) return false;      // crosses a constraint
      if (!(f & kLeft)) return false;  // leaves the kept triangles (not for a segment inside)
      const int hn = next_slot(l, h);
      const int c = rank_at(hn);
      if (c == v) return true;
      const Sign o = orient(pu, pv, P_[c]);
      if (o == Sign::Zero) return false;  // a vertex on the segment before v
      if (o == Sign::Positive) {
        l = c;  // next edge (r, c): half-edge c -> r
        h = slot(c, r);
      } else {
        r = c;  // next edge (c, l): half-edge l -> c
        h = hn;
      }
    }
  }

  // Free-segment test when every vertex lies on one line: no vertex strictly between u and v,
  // and (u, v) not a constraint (a constraint between collinear vertices has none inside).
  bool is_free_collinear(int u, int v) const {
    if (u == v || rank_of(u) < 0 || rank_of(v) < 0) return false;
    for (const auto& [a, b] : cons_)
      if ((a == u && b == v) || (a == v && b == u)) return false;
    const Point2& pu = pts_[static_cast<std::size_t>(u)];
    const Point2& pv = pts_[static_cast<std::size_t>(v)];
    for (const int w : vkeys_)
      if (w != u && w != v && between_collinear(pu, pv, pts_[static_cast<std::size_t>(w)]))
        return false;
    return true;
  }

  const std::vector<Point2>& pts_;
  const Point2* P_ = nullptr;       // points by rank
  std::vector<Point2> local_;       // free-segment oracle: its vertices' points, by rank
  std::vector<int> vkeys_;          // free-segment oracle: its vertices, sorted; empty: all points
  std::vector<int> begin_;          // CSR offsets by rank
  std::vector<std::uint32_t> adj_;  // half-edges: neighbour ranks counter-clockwise, flags
  bool collinear_ = false;          // free-segment oracle on collinear vertices only
  std::vector<std::array<int, 2>> cons_;
};

DiagonalOracle::DiagonalOracle(const std::vector<Point2>& pts, const std::vector<int>& boundary)
    : impl_(std::make_unique<Impl>(pts, boundary)) {}
DiagonalOracle::DiagonalOracle(const std::vector<Point2>& pts, const std::vector<int>& boundary,
                               const DelaunayTriangulation& dt)
    : impl_(std::make_unique<Impl>(pts, boundary, dt)) {}
DiagonalOracle::DiagonalOracle(const std::vector<Point2>& pts, const std::vector<int>& vertices,
                               const std::vector<std::array<int, 2>>& constraints)
    : impl_(std::make_unique<Impl>(pts, vertices, constraints)) {}
DiagonalOracle::~DiagonalOracle() = default;
bool DiagonalOracle::is_diagonal(int u, int v) const {
  return impl_->is_diagonal(u, v);
}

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
