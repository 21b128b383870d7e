// Optimal order-k triangulations of polygons with components inside (Silveira & van Kreveld,
// Section 5, Theorem 5) and of whole point sets through their fixed-edge regions (Section 6).
// See solve_domain.hpp for the method.
//
// A region is turned into a weakly simple polygon by one connection edge per component, from
// its highest vertex u to a higher vertex z (an OrderK edge, inside the region, crossing
// nothing). Components are processed from the highest u down, so z is on the outer boundary or
// on a component already connected, and the connections form a forest hanging from the outer
// boundary. The boundary walk of the cut region is the face traversal of its planar graph
// (outer walk, component edges, connections; angles compared exactly), and the DP of Equation
// (1) runs over walk positions (chord_graph.hpp: build_walk_graph). A chord (s, t) is usable
// when the segment leaves walk[s] inside the interior angle of occurrence s, arrives at walk[t]
// inside that of occurrence t, crosses no edge of the walk and passes through no vertex: then it
// lies inside the cut region, and every triangulation of the region that contains the
// connections is a triangulation of the walk (and conversely). The best over all combinations
// of connections is optimal: every order-k triangulation has, for each component, an edge from
// u to a higher vertex (u is surrounded by its neighbours), which is one of the candidates.
//
// Polygons with points, segments and holes: every face of the constraint graph (a
// constrained Delaunay triangulation labels them) is a region; faces with a hole point are left
// out. Point sets: fixed edges are in every order-k triangulation, so an order-k triangulation is
// the union of order-k triangulations of the regions, which are independent; orders count
// every input point (the OrderK's), triangle sides on the convex hull are the domain boundary.
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdint>
#include <mutex>
#include <numeric>
#include <optional>
#include <span>
#include <vector>

#include "chord_graph.hpp"
#include "hodt/error.hpp"
#include "hodt/regions.hpp"
#include "hodt/solve_domain.hpp"

namespace hodt {

namespace {

using Edge = std::array<int, 2>;

Edge sorted_edge(int a, int b) { return a < b ? Edge{a, b} : Edge{b, a}; }

/// a is higher than b: larger y, then larger x.
bool higher(const Point2& a, const Point2& b) { return a.y > b.y || (a.y == b.y && a.x > b.x); }

/// For collinear v, a, b (a, b != v): a and b lie on the same ray from v. Exact.
bool same_ray(const Point2& v, const Point2& a, const Point2& b) {
  return (a.x > v.x) == (b.x > v.x) && (a.x < v.x) == (b.x < v.x) && (a.y > v.y) == (b.y > v.y) &&
         (a.y < v.y) == (b.y < v.y);
}

/// Direction d (a point) strictly inside the interior angle at v of the walk p -> v -> x
/// (interior on the left: counter-clockwise from the ray v->x to the ray v->p). `tip`: p and x
/// are the same vertex (v ends an edge dangling into the interior: all but that ray).
bool inside_angle(const Point2& v, const Point2& p, const Point2& x, bool tip, const Point2& d) {
  const Sign ox = orientation(v, x, d);
  if (tip) return !(ox == Sign::Zero && same_ray(v, x, d));
  const Sign turn = orientation(v, x, p);
  const Sign op = orientation(v, p, d);
  if (turn == Sign::Positive) return ox == Sign::Positive && op == Sign::Negative;
  if (turn == Sign::Negative) return ox == Sign::Positive || op == Sign::Negative;
  // p, v, x collinear, p opposite x (a straight angle): the left half-plane of v->x.
  return ox == Sign::Positive;
}

/// a before b in counter-clockwise angular order around o, from the direction +x (exact).
bool ccw_before(const Point2& o, const Point2& a, const Point2& b) {
  const bool ha = a.y > o.y || (a.y == o.y && a.x > o.x);
  const bool hb = b.y > o.y || (b.y == o.y && b.x > o.x);
  if (ha != hb) return ha;
  return orientation(o, a, b) == Sign::Positive;
}

/// The walk around the face of the planar graph `edges` that has the directed edge
/// from -> to on its boundary with the face on its left.
std::vector<int> face_walk(const std::vector<Point2>& pts, const std::vector<Edge>& edges, int from,
                           int to) {
  // Local adjacency, each list in counter-clockwise order.
  std::vector<int> verts;
  verts.reserve(2 * edges.size());
  for (const auto& e : edges) verts.insert(verts.end(), {e[0], e[1]});
  std::sort(verts.begin(), verts.end());
  verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
  const auto id = [&](int v) {
    return static_cast<std::size_t>(std::lower_bound(verts.begin(), verts.end(), v) - verts.begin());
  };
  std::vector<std::vector<int>> nb(verts.size());
  for (const auto& e : edges) {
    nb[id(e[0])].push_back(e[1]);
    nb[id(e[1])].push_back(e[0]);
  }
  for (std::size_t i = 0; i < verts.size(); ++i) {
    const Point2& o = pts[static_cast<std::size_t>(verts[i])];
    std::sort(nb[i].begin(), nb[i].end(), [&](int a, int b) {
      return ccw_before(o, pts[static_cast<std::size_t>(a)], pts[static_cast<std::size_t>(b)]);
    });
  }
  std::vector<int> walk;
  int w = from, v = to;
  walk.push_back(from);
  for (std::size_t guard = 0;; ++guard) {
    HODT_ASSERT(guard <= 2 * edges.size());
    // Arriving at v from w: the next edge is the first clockwise from v -> w.
    const auto& list = nb[id(v)];
    const auto it = std::find(list.begin(), list.end(), w);
    HODT_ASSERT(it != list.end());
    const std::size_t i = static_cast<std::size_t>(it - list.begin());
    const int x = list[(i + list.size() - 1) % list.size()];
    if (v == from && x == to) break;
    walk.push_back(v);
    w = v;
    v = x;
  }
  return walk;
}

/// Decides the chords of one walk: interior angles at both occurrences, then a free segment
/// (crossing no walk edge, through no vertex): by scanning the edges for a short walk, by a
/// constrained Delaunay triangulation of the walk for a long one.
class WalkChords {
 public:
  WalkChords(const std::vector<Point2>& pts, const std::vector<int>& walk) : pts_(pts), walk_(walk) {
    for (std::size_t i = 0; i < walk.size(); ++i)
      edges_.push_back(sorted_edge(walk[i], walk[(i + 1) % walk.size()]));
    std::sort(edges_.begin(), edges_.end());
    edges_.erase(std::unique(edges_.begin(), edges_.end()), edges_.end());
    verts_ = walk;
    std::sort(verts_.begin(), verts_.end());
    verts_.erase(std::unique(verts_.begin(), verts_.end()), verts_.end());
    if (walk.size() > kScanUpTo) oracle_.emplace(pts, verts_, edges_);
  }

  bool operator()(int s, int t) const {
    const int L = static_cast<int>(walk_.size());
    const int a = walk_[static_cast<std::size_t>(s)], b = walk_[static_cast<std::size_t>(t)];
    const auto P = [&](int v) -> const Point2& { return pts_[static_cast<std::size_t>(v)]; };
    const auto W = [&](int i) { return walk_[static_cast<std::size_t>((i + L) % L)]; };
    if (!inside_angle(P(a), P(W(s - 1)), P(W(s + 1)), W(s - 1) == W(s + 1), P(b))) return false;
    if (!inside_angle(P(b), P(W(t - 1)), P(W(t + 1)), W(t - 1) == W(t + 1), P(a))) return false;
    if (oracle_) return oracle_->is_diagonal(a, b);
    if (std::binary_search(edges_.begin(), edges_.end(), sorted_edge(a, b))) return false;
    for (const int w : verts_)
      if (w != a && w != b && orientation(P(a), P(b), P(w)) == Sign::Zero &&
          on_segment(P(a), P(b), P(w)))
        return false;
    for (const auto& [u, v] : edges_) {
      if (u == a || u == b || v == a || v == b) continue;
      const Sign o1 = orientation(P(a), P(b), P(u)), o2 = orientation(P(a), P(b), P(v));
      if (o1 == Sign::Zero || o2 == Sign::Zero || o1 == o2) continue;
      const Sign o3 = orientation(P(u), P(v), P(a)), o4 = orientation(P(u), P(v), P(b));
      if (o3 != Sign::Zero && o4 != Sign::Zero && o3 != o4) return false;
    }
    return true;
  }

 private:
  static constexpr std::size_t kScanUpTo = 48;
  const std::vector<Point2>& pts_;
  const std::vector<int>& walk_;
  std::vector<Edge> edges_;
  std::vector<int> verts_;
  std::optional<detail::DiagonalOracle> oracle_;
};

/// A region to solve: the outer walk and its components.
struct RegionIn {
  const std::vector<int>* boundary;
  const std::vector<RegionComponent>* components;
};

struct RegionOut {
  bool found = false;
  double value = 0;
  std::vector<std::array<int, 3>> triangles;
  std::vector<int> orders;
};

/// Shared, read-only context of one solve_domain call.
struct Context {
  const std::vector<Point2>& pts;
  const std::vector<double>& z;
  const OrderK& ok;
  int k;
  const Measure& m;
  std::vector<Edge> domain_boundary;  // sorted: triangle sides on the domain's boundary
  // OrderK neighbours of the vertices that are the highest of some component (CSR).
  std::vector<int> nb_vertex, nb_begin, nb;

  bool on_boundary(int a, int b) const {
    return std::binary_search(domain_boundary.begin(), domain_boundary.end(), sorted_edge(a, b));
  }
  std::span<const int> neighbours(int v) const {
    const auto it = std::lower_bound(nb_vertex.begin(), nb_vertex.end(), v);
    if (it == nb_vertex.end() || *it != v) return {};
    const auto i = static_cast<std::size_t>(it - nb_vertex.begin());
    return {nb.data() + nb_begin[i], static_cast<std::size_t>(nb_begin[i + 1] - nb_begin[i])};
  }
};

int highest(const std::vector<Point2>& pts, const RegionComponent& c) {
  int u = c.vertices.front();
  for (const int v : c.vertices)
    if (higher(pts[static_cast<std::size_t>(v)], pts[static_cast<std::size_t>(u)])) u = v;
  return u;
}

/// Best triangulation of one walk, or not found.
RegionOut solve_walk(const Context& cx, const std::vector<int>& walk) {
  RegionOut out;
  const WalkChords chords(cx.pts, walk);
  const detail::ChordGraph g =
      detail::build_walk_graph(cx.ok, cx.k, walk, [&](int s, int t) { return chords(s, t); });
  if (!g.feasible()) return out;
  const auto boundary = [&](int s, int t) {
    return cx.on_boundary(walk[static_cast<std::size_t>(s)], walk[static_cast<std::size_t>(t)]);
  };
  const detail::GraphOptimum opt = detail::optimum_on_graph(cx.pts, cx.z, walk, g, cx.m, boundary);
  Triangulation t = detail::reconstruct(walk, g, 0, [&](int c, int) {
    return detail::Pick{opt.choice[static_cast<std::size_t>(c)], 0, 0};
  });
  out.found = true;
  out.value = opt.value;
  out.triangles = std::move(t.triangles);
  out.orders = std::move(t.orders);
  return out;
}

/// A region of four boundary vertices (distinct, no component): one of its two diagonals.
RegionOut solve_quadrilateral(const Context& cx, const std::vector<int>& q) {
  RegionOut best;
  const auto P = [&](int i) -> const Point2& { return cx.pts[static_cast<std::size_t>(q[static_cast<std::size_t>(i % 4)])]; };
  for (int d = 0; d < 2; ++d) {
    // Diagonal q[d] - q[d + 2] of the simple quadrilateral: inside iff both triangles are
    // counter-clockwise (the two other corners convex); and both of order <= k.
    if (orientation(P(d), P(d + 1), P(d + 2)) != Sign::Positive ||
        orientation(P(d), P(d + 2), P(d + 3)) != Sign::Positive)
      continue;
    const int a = q[static_cast<std::size_t>(d)], b = q[static_cast<std::size_t>(d + 1)],
              c = q[static_cast<std::size_t>(d + 2)], e = q[static_cast<std::size_t>((d + 3) % 4)];
    const auto o1 = cx.ok.triangle_order(a, b, c), o2 = cx.ok.triangle_order(a, c, e);
    if (!o1 || !o2 || *o1 > cx.k || *o2 > cx.k) continue;
    TriangleView t1{&cx.pts, &cx.z, a, b, c, *o1, {cx.on_boundary(a, b), cx.on_boundary(b, c), false}};
    TriangleView t2{&cx.pts, &cx.z, a, c, e, *o2, {false, cx.on_boundary(c, e), cx.on_boundary(e, a)}};
    const double v = combine(cx.m, cx.m.cost(t1), cx.m.cost(t2));
    if (best.found && !better(cx.m, v, best.value)) continue;
    best.found = true;
    best.value = v;
    best.triangles = {{a, b, c}, {a, c, e}};
    best.orders = {*o1, *o2};
  }
  return best;
}

bool segments_cross(const std::vector<Point2>& pts, const Edge& e, const Edge& f) {
  const auto P = [&](int v) -> const Point2& { return pts[static_cast<std::size_t>(v)]; };
  if (e[0] == f[0] || e[0] == f[1] || e[1] == f[0] || e[1] == f[1]) {
    // Sharing an end: they overlap only when collinear in the same direction.
    int c = e[0] == f[0] || e[0] == f[1] ? e[0] : e[1];
    const int a = e[0] == c ? e[1] : e[0], b = f[0] == c ? f[1] : f[0];
    return orientation(P(c), P(a), P(b)) == Sign::Zero && same_ray(P(c), P(a), P(b));
  }
  const Sign o1 = orientation(P(e[0]), P(e[1]), P(f[0])), o2 = orientation(P(e[0]), P(e[1]), P(f[1]));
  const Sign o3 = orientation(P(f[0]), P(f[1]), P(e[0])), o4 = orientation(P(f[0]), P(f[1]), P(e[1]));
  if (o1 != o2 && o3 != o4 && o1 != Sign::Zero && o2 != Sign::Zero && o3 != Sign::Zero &&
      o4 != Sign::Zero)
    return true;
  // Touching: an end on the other segment.
  return (o1 == Sign::Zero && on_segment(P(e[0]), P(e[1]), P(f[0]))) ||
         (o2 == Sign::Zero && on_segment(P(e[0]), P(e[1]), P(f[1]))) ||
         (o3 == Sign::Zero && on_segment(P(f[0]), P(f[1]), P(e[0]))) ||
         (o4 == Sign::Zero && on_segment(P(f[0]), P(f[1]), P(e[1])));
}

/// Best triangulation of a region with components: every combination of connections.
RegionOut solve_region(const Context& cx, const RegionIn& r) {
  const std::vector<int>& bnd = *r.boundary;
  if (r.components->empty()) {
    if (bnd.size() == 3) {  // a triangle: itself, if its order is <= k
      RegionOut out;
      const auto o = cx.ok.triangle_order(bnd[0], bnd[1], bnd[2]);
      if (!o || *o > cx.k) return out;
      out.found = true;
      out.triangles.push_back({bnd[0], bnd[1], bnd[2]});
      out.orders.push_back(*o);
      TriangleView v{&cx.pts, &cx.z, bnd[0], bnd[1], bnd[2], *o, {}};
      for (int i = 0; i < 3; ++i)
        v.boundary_edge[i] = cx.on_boundary(bnd[static_cast<std::size_t>(i)], bnd[static_cast<std::size_t>((i + 1) % 3)]);
      out.value = cx.m.cost(v);
      return out;
    }
    if (bnd.size() == 4 && bnd[0] != bnd[2] && bnd[1] != bnd[3]) return solve_quadrilateral(cx, bnd);
    return solve_walk(cx, bnd);
  }
  // Components from the highest top vertex down; candidates: OrderK edges to higher vertices
  // that are free segments of the region (outer walk and component edges as constraints).
  std::vector<std::pair<int, const RegionComponent*>> comps;
  for (const auto& c : *r.components) comps.emplace_back(highest(cx.pts, c), &c);
  std::sort(comps.begin(), comps.end(), [&](const auto& a, const auto& b) {
    return higher(cx.pts[static_cast<std::size_t>(a.first)], cx.pts[static_cast<std::size_t>(b.first)]);
  });
  std::vector<Edge> base;
  for (std::size_t i = 0; i < bnd.size(); ++i) base.push_back(sorted_edge(bnd[i], bnd[(i + 1) % bnd.size()]));
  std::vector<int> verts = bnd;
  for (const auto& [u, c] : comps) {
    base.insert(base.end(), c->edges.begin(), c->edges.end());
    verts.insert(verts.end(), c->vertices.begin(), c->vertices.end());
  }
  std::sort(base.begin(), base.end());
  base.erase(std::unique(base.begin(), base.end()), base.end());
  std::sort(verts.begin(), verts.end());
  verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
  const detail::DiagonalOracle free_seg(cx.pts, verts, base);
  std::vector<std::vector<Edge>> cand(comps.size());
  for (std::size_t i = 0; i < comps.size(); ++i) {
    const int u = comps[i].first;
    for (const int zv : cx.neighbours(u)) {
      if (!higher(cx.pts[static_cast<std::size_t>(zv)], cx.pts[static_cast<std::size_t>(u)])) continue;
      if (!std::binary_search(verts.begin(), verts.end(), zv)) continue;
      if (std::binary_search(base.begin(), base.end(), sorted_edge(u, zv))) continue;
      if (free_seg.is_diagonal(u, zv)) cand[i].push_back({u, zv});
    }
    if (cand[i].empty()) return {};  // u cannot be joined by an order-k edge
  }
  RegionOut best;
  std::vector<std::size_t> pick(comps.size(), 0);
  std::vector<Edge> edges;
  for (;;) {
    bool ok = true;
    for (std::size_t i = 0; i < comps.size() && ok; ++i)
      for (std::size_t j = 0; j < i && ok; ++j)
        if (segments_cross(cx.pts, cand[i][pick[i]], cand[j][pick[j]])) ok = false;
    if (ok) {
      edges = base;
      for (std::size_t i = 0; i < comps.size(); ++i) edges.push_back(sorted_edge(cand[i][pick[i]][0], cand[i][pick[i]][1]));
      const std::vector<int> walk = face_walk(cx.pts, edges, bnd[0], bnd[1]);
      RegionOut o = solve_walk(cx, walk);
      if (o.found && (!best.found || better(cx.m, o.value, best.value))) best = std::move(o);
    }
    std::size_t i = 0;
    while (i < comps.size() && ++pick[i] == cand[i].size()) pick[i++] = 0;
    if (i == comps.size()) break;
  }
  return best;
}

/// The faces of a polygon domain's constraint graph (the boundary and the interior segments):
/// every face inside the boundary that holds no hole point becomes a region, with its outer
/// walk and its components (segment pieces and points strictly inside it). A constrained
/// Delaunay triangulation of all points labels its triangles by face (a flood across the
/// unconstrained edges); `domain_boundary` gets the edges with the domain on one side only.
std::vector<Region> constraint_faces(const Domain& d, std::vector<Edge>& domain_boundary) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
  using Fbc = CGAL::Constrained_triangulation_face_base_2<K>;
  using Fb = CGAL::Triangulation_face_base_with_info_2<int, K, Fbc>;  // face label, -1 outside
  using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
  using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;
  const auto& pts = d.points();
  CDT cdt;
  std::vector<std::pair<K::Point_2, int>> input;
  for (std::size_t i = 0; i < pts.size(); ++i)
    input.emplace_back(K::Point_2(pts[i].x, pts[i].y), static_cast<int>(i));
  cdt.insert(input.begin(), input.end());
  std::vector<CDT::Vertex_handle> vh(pts.size());
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v)
    vh[static_cast<std::size_t>(v->info())] = v;
  std::vector<Edge> cons;
  const auto& b = d.boundary();
  for (std::size_t i = 0; i < b.size(); ++i) cons.push_back(sorted_edge(b[i], b[(i + 1) % b.size()]));
  for (const auto& [u, v] : d.segments()) cons.push_back(sorted_edge(u, v));
  for (const auto& [u, v] : cons) cdt.insert_constraint(vh[static_cast<std::size_t>(u)], vh[static_cast<std::size_t>(v)]);
  HODT_ASSERT(cdt.number_of_vertices() == pts.size());
  // Label faces: flood fills across unconstrained edges; the outside first (label -1).
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info() = -2;
  const auto flood = [&](CDT::Face_handle start, int label) {
    std::vector<CDT::Face_handle> stack{start};
    start->info() = label;
    while (!stack.empty()) {
      const CDT::Face_handle f = stack.back();
      stack.pop_back();
      for (int i = 0; i < 3; ++i) {
        if (f->is_constrained(i)) continue;
        const CDT::Face_handle g = f->neighbor(i);
        if (g->info() != -2) continue;
        g->info() = label;
        stack.push_back(g);
      }
    }
  };
  flood(cdt.infinite_face(), -1);
  for (const Point2& h : d.holes()) {
    const CDT::Face_handle f = cdt.locate(K::Point_2(h.x, h.y));
    if (f->info() == -2) flood(f, -1);  // a hole point on a segment is rejected by Domain
  }
  int faces = 0;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
    if (f->info() == -2) flood(f, faces++);
  // Per face: its constrained edges (with the face on the left, for the walk), its vertices.
  std::vector<std::vector<std::pair<int, int>>> sides(static_cast<std::size_t>(faces));
  std::vector<std::vector<int>> verts(static_cast<std::size_t>(faces));
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    const int label = f->info();
    if (label < 0) continue;
    for (int i = 0; i < 3; ++i) {
      verts[static_cast<std::size_t>(label)].push_back(f->vertex(i)->info());
      if (!f->is_constrained(i)) continue;
      const int a = f->vertex(CDT::ccw(i))->info(), c = f->vertex(CDT::cw(i))->info();
      sides[static_cast<std::size_t>(label)].emplace_back(a, c);  // a -> c has f on its left
      if (f->neighbor(i)->info() < 0) domain_boundary.push_back(sorted_edge(a, c));
    }
  }
  std::vector<Region> out;
  for (int label = 0; label < faces; ++label) {
    auto& vs = verts[static_cast<std::size_t>(label)];
    std::sort(vs.begin(), vs.end());
    vs.erase(std::unique(vs.begin(), vs.end()), vs.end());
    const auto& sd = sides[static_cast<std::size_t>(label)];
    std::vector<Edge> edges;
    for (const auto& [a, c] : sd) edges.push_back(sorted_edge(a, c));
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    // The lowest-leftmost vertex is on the outer walk; start there, the face on the left.
    const auto lower = [&](int x, int y) {
      const Point2 &p = pts[static_cast<std::size_t>(x)], &q = pts[static_cast<std::size_t>(y)];
      return p.x < q.x || (p.x == q.x && p.y < q.y);
    };
    const int v0 = *std::min_element(vs.begin(), vs.end(), lower);
    const auto st = std::find_if(sd.begin(), sd.end(), [&](const auto& e) { return e.first == v0; });
    HODT_ASSERT(st != sd.end());
    Region r;
    r.boundary = face_walk(pts, edges, st->first, st->second);
    // Components: the other pieces of the face's constrained edges, and its free vertices.
    std::vector<int> parent(vs.size());
    std::iota(parent.begin(), parent.end(), 0);
    const auto id = [&](int v) {
      return static_cast<int>(std::lower_bound(vs.begin(), vs.end(), v) - vs.begin());
    };
    const auto find = [&](int x) {
      while (parent[static_cast<std::size_t>(x)] != x)
        x = parent[static_cast<std::size_t>(x)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
      return x;
    };
    for (const auto& e : edges) parent[static_cast<std::size_t>(find(id(e[0])))] = find(id(e[1]));
    const int outer = find(id(v0));
    std::vector<int> slot(vs.size(), -1);
    for (std::size_t i = 0; i < vs.size(); ++i) {
      const int root = find(static_cast<int>(i));
      if (root == outer) continue;
      if (slot[static_cast<std::size_t>(root)] < 0) {
        slot[static_cast<std::size_t>(root)] = static_cast<int>(r.components.size());
        r.components.emplace_back();
      }
      r.components[static_cast<std::size_t>(slot[static_cast<std::size_t>(root)])].vertices.push_back(vs[i]);
    }
    for (const auto& e : edges) {
      const int root = find(id(e[0]));
      if (root != outer) r.components[static_cast<std::size_t>(slot[static_cast<std::size_t>(root)])].edges.push_back(e);
    }
    out.push_back(std::move(r));
  }
  return out;
}

/// The OrderK neighbours of the vertices `need`: edges of order-<=k triangles; for a point set
/// only the useful order-k edges (a region's triangulation is part of an order-k triangulation
/// of the whole set, so its edges are useful), which are fewer.
void fill_neighbours(Context& cx, std::vector<int> need, bool useful_only) {
  std::sort(need.begin(), need.end());
  need.erase(std::unique(need.begin(), need.end()), need.end());
  cx.nb_vertex = need;
  std::vector<std::vector<int>> lists(need.size());
  const auto slot = [&](int v) -> long {
    const auto it = std::lower_bound(need.begin(), need.end(), v);
    return it != need.end() && *it == v ? static_cast<long>(it - need.begin()) : -1;
  };
  for (std::size_t e = 0; e < cx.ok.edge_count(); ++e) {
    if (useful_only && cx.ok.useful_order(e) > cx.k) continue;
    const auto [a, b] = cx.ok.edge(e);
    if (const long i = slot(a); i >= 0) lists[static_cast<std::size_t>(i)].push_back(b);
    if (const long i = slot(b); i >= 0) lists[static_cast<std::size_t>(i)].push_back(a);
  }
  cx.nb_begin.assign(1, 0);
  for (auto& l : lists) {
    cx.nb.insert(cx.nb.end(), l.begin(), l.end());
    cx.nb_begin.push_back(static_cast<int>(cx.nb.size()));
  }
}

int lowest_domain_order(const Domain& domain, int k, const DomainSolveOptions& options);

}  // namespace

DomainSolveResult solve_domain(const Domain& domain, const OrderK& ok, int k, const Measure& m,
                               const DomainSolveOptions& options) {
  if (!m.cost) throw InputError("measure '" + m.name + "' has no cost function");
  if (m.needs_z && !domain.has_z())
    throw InputError("measure '" + m.name + "' needs elevations (z) and the input has none");
  if (k < 0) throw InputError("solve_domain: k must be non-negative, got " + std::to_string(k));
  const int n = static_cast<int>(domain.size());
  if (ok.size() != domain.size())
    throw InputError("solve_domain: the OrderK was built on " + std::to_string(ok.size()) +
                     " points, the domain has " + std::to_string(n));
  k = std::min(k, std::max(0, n - 3));
  if (ok.max_k() < k)
    throw InputError("solve_domain: k = " + std::to_string(k) + " exceeds the OrderK's max_k " +
                     std::to_string(ok.max_k()));
  DomainSolveResult res;
  if (domain.is_simple_polygon()) {
    res.result = solve_polygon(domain, ok, k, m);
    res.regions = 1;
    res.status = res.result.found ? DomainSolveResult::Status::Found
                                  : DomainSolveResult::Status::NoTriangulation;
    return res;
  }
  Context cx{domain.points(), domain.z(), ok, k, m, {}, {}, {}, {}};
  // The regions to solve.
  std::vector<Region> regions;
  std::vector<RegionIn> in;
  if (domain.is_point_set()) {
    const std::vector<int> hull = convex_hull_with_collinear(domain.points());
    for (std::size_t i = 0; i < hull.size(); ++i)
      cx.domain_boundary.push_back(sorted_edge(hull[i], hull[(i + 1) % hull.size()]));
    regions = FixedEdgePartition(ok).regions(k);
    for (const auto& r : regions) in.push_back({&r.boundary, &r.components});
  } else {
    regions = constraint_faces(domain, cx.domain_boundary);
    for (const auto& r : regions) in.push_back({&r.boundary, &r.components});
  }
  std::sort(cx.domain_boundary.begin(), cx.domain_boundary.end());
  cx.domain_boundary.erase(std::unique(cx.domain_boundary.begin(), cx.domain_boundary.end()),
                           cx.domain_boundary.end());
  res.regions = in.size();
  std::vector<int> need;
  for (std::size_t i = 0; i < in.size(); ++i) {
    const auto& comps = *in[i].components;
    res.max_components = std::max(res.max_components, comps.size());
    if (comps.size() > options.max_components && res.culprit_boundary.empty()) {
      res.status = DomainSolveResult::Status::TooManyComponents;
      res.culprit_boundary = *in[i].boundary;
      res.culprit_components = comps.size();
    }
    for (const auto& c : comps) need.push_back(highest(cx.pts, c));
  }
  if (res.status == DomainSolveResult::Status::TooManyComponents) return res;
  fill_neighbours(cx, std::move(need), domain.is_point_set());

  // Solve the regions in parallel, largest first (they take longest).
  std::vector<std::size_t> order(in.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return in[a].boundary->size() + in[a].components->size() >
           in[b].boundary->size() + in[b].components->size();
  });
  std::vector<RegionOut> out(in.size());
  std::atomic<std::size_t> done{0};
  std::mutex progress_mutex;
  const auto work = [&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, order.size(), 64), [&](const auto& range) {
      for (std::size_t j = range.begin(); j != range.end(); ++j)
        out[order[j]] = solve_region(cx, in[order[j]]);
      const std::size_t d = done += range.size();
      if (options.progress) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        options.progress(d, order.size());
      }
    });
  };
  if (options.threads > 0) {
    tbb::task_arena arena(static_cast<int>(options.threads));
    arena.execute(work);
  } else {
    work();
  }

  // Join (in region order, so the output does not depend on the threads).
  Triangulation& t = res.result.triangulation;
  for (const RegionOut& o : out) {
    if (!o.found) {
      res.status = DomainSolveResult::Status::NoTriangulation;
      res.result = {};
      if (options.find_lowest_order) res.result.lowest_order = lowest_domain_order(domain, k, options);
      return res;
    }
    t.triangles.insert(t.triangles.end(), o.triangles.begin(), o.triangles.end());
    t.orders.insert(t.orders.end(), o.orders.begin(), o.orders.end());
  }
  for (const int o : t.orders) t.max_order = std::max(t.max_order, o);
  res.result.found = true;
  res.result.value = measure_value(m, domain, t);
  res.status = DomainSolveResult::Status::Found;
  return res;
}

namespace {

/// The lowest order with a triangulation of a domain that has none of order k: the
/// min-max-order optimum over OrderKs of doubling order (K = n - 3 has every triangle).
int lowest_domain_order(const Domain& domain, int k, const DomainSolveOptions& options) {
  const Measure& mo = decomposable_measure("min-max-order");
  const int top = std::max(0, static_cast<int>(domain.size()) - 3);
  DomainSolveOptions o = options;
  o.progress = nullptr;
  o.find_lowest_order = false;
  o.max_components = std::max<std::size_t>(options.max_components, 64);
  for (int K = std::min(top, std::max(1, 2 * k));; K = std::min(top, 2 * K)) {
    const OrderK big(domain.points(), K);
    const DomainSolveResult r = solve_domain(domain, big, K, mo, o);
    if (r.result.found) return r.result.triangulation.max_order;
    if (K >= top) throw InternalError("solve_domain: no triangulation at k = n - 3");
  }
}

}  // namespace

}  // namespace hodt
