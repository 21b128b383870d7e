// SPDX-License-Identifier: GPL-3.0-or-later
// The diagonal oracle (diagonal_oracle.hpp): a triangulation that has every polygon edge (the
// Delaunay triangulation of the vertices when it has them, as OrderK keeps it; else CGAL's
// constrained Delaunay triangulation of the boundary), only its inside triangles kept, as flat
// arrays: per vertex its neighbours counter-clockwise with two flags per half-edge (constraint;
// triangle on the left kept). A segment p_u p_v is a diagonal iff it is an unconstrained edge of a
// kept triangle, or it leaves p_u strictly inside the wedge of a kept triangle, then crosses only
// unconstrained edges into kept triangles and meets no vertex before p_v. Every decision is an
// exact orientation (inline filter, exact fallback) or a comparison of coordinates.
#include "diagonal_oracle.hpp"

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

}  // namespace hodt::detail
