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
// The combinations are enumerated as the paper describes (connections.hpp): consecutive ones
// differ in one edge (a mixed-radix Gray order), and the crossing counters of the candidate
// edges are updated incrementally, so a combination's connections are known to be pairwise
// non-crossing in O(1) instead of O(h^2) segment tests.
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
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <array>
#include <atomic>
#include <cstdint>
#include <limits>
#include <mutex>
#include <numeric>
#include <optional>
#include <span>
#include <unordered_map>
#include <vector>

#include "chord_graph.hpp"
#include "connections.hpp"
#include "orient_filter.hpp"
#include "nd_walk.hpp"
#include "hodt/nondecomposable.hpp"
#include "hodt/error.hpp"
#include "hodt/regions.hpp"
#include "hodt/solve_domain.hpp"

namespace hodt {

namespace {

using Edge = std::array<int, 2>;

Edge sorted_edge(int a, int b) { return a < b ? Edge{a, b} : Edge{b, a}; }

/// hodt::orientation, with its floating-point filter inlined (orient_filter.hpp; exact).
inline Sign orient(const Point2& a, const Point2& b, const Point2& c) {
  return detail::orientation_filtered(a, b, c);
}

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
  const Sign ox = orient(v, x, d);
  if (tip) return !(ox == Sign::Zero && same_ray(v, x, d));
  const Sign turn = orient(v, x, p);
  const Sign op = orient(v, p, d);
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
  return orient(o, a, b) == Sign::Positive;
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
      if (w != a && w != b && orient(P(a), P(b), P(w)) == Sign::Zero &&
          on_segment(P(a), P(b), P(w)))
        return false;
    for (const auto& [u, v] : edges_) {
      if (u == a || u == b || v == a || v == b) continue;
      const Sign o1 = orient(P(a), P(b), P(u)), o2 = orient(P(a), P(b), P(v));
      if (o1 == Sign::Zero || o2 == Sign::Zero || o1 == o2) continue;
      const Sign o3 = orient(P(u), P(v), P(a)), o4 = orient(P(u), P(v), P(b));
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
  int id = -1;  // index among the domain's regions
};

struct RegionOut {
  bool found = false;
  double value = 0;
  std::vector<std::array<int, 3>> triangles;
  std::vector<int> orders;
  // Degree lower-bound mode: per shared vertex of the region (sorted), the fewest diagonals
  // at it over the region's triangulations (0 where it is repeated in a walk).
  std::vector<std::pair<int, int>> min_diagonals;
  // Degree mode: per vertex with diagonals in the returned triangulation, how many (sorted).
  std::vector<std::pair<int, int>> used_diagonals;
  // PairsCollect: (directed walk side a -> b as a << 32 | b, a third corner some triangulation
  // of the region has on it), over every combination of connections.
  std::vector<std::pair<std::uint64_t, int>> side_apex;
};

/// Shared, read-only context of one solve_domain call.
struct Context {
  Context(const std::vector<Point2>& p, const std::vector<double>& zz, const OrderK& o, int kk,
          const Measure& mm)
      : pts(p), z(zz), ok(o), k(kk), m(mm) {}
  const std::vector<Point2>& pts;
  const std::vector<double>& z;
  const OrderK& ok;
  int k;
  const Measure& m;
  std::vector<Edge> domain_boundary;  // sorted: triangle sides on the domain's boundary
  std::vector<char> boundary_vertex;  // per vertex: an end of a domain_boundary edge
  // Non-decomposable measures (solve_domain_nondecomposable): the per-occurrence DPs of
  // nd_walk.hpp replace Equation (1) and a region's value is the DP's. Minima: vertices in
  // more than one region (`shared`) and vertices repeated in a walk are not counted in the
  // lower-bound mode, all occurrences are in the upper-bound mode.
  // Minima: a shared vertex with exactly one region that can give it a lower neighbour is
  // decided there alone, so that region counts it (owner, -1 for none). Degree: with caps,
  // the most diagonals a region may put at each of its shared vertices (per region, sorted).
  // DegreeProbe: with the budgets as caps (relaxed: an occurrence may take all of its vertex's
  // budget its other occurrences do not need) and degree_bound everywhere, is the region
  // feasible, and how few diagonals must each vertex then get (min_diagonals)?
  // MinimaGiven: one region re-solved with the rest fixed: an occurrence counts unless its
  // vertex already has a neighbour at most as high outside the region (`given`, per vertex).
  // PairsCollect: no DP, only the third corners the region's triangulations have on each walk
  // side (RegionOut::side_apex). PairsRelax (solve_domain_pairs' bound): the DP of Theorem 4
  // per walk, a walk side that is not on the domain boundary carrying the best term over the
  // triangles the other side may have (`apexes`, from PairsCollect); for a Sum only one side
  // of an edge does (the one whose other side has fewer triangles: exact when that is one, as
  // next to a triangle region), so every edge counts once. PairsGiven: one region re-solved
  // with the rest fixed (`current`): a side's term pairs its triangle with the current one
  // across it. Edges with both sides on one walk: see solve_walk_pairs.
  enum class Nd { None, MinimaLower, MinimaUpper, MinimaGiven, Degree, DegreeProbe, PairsCollect,
                  PairsRelax, PairsGiven } nd = Nd::None;
  const PairMeasure* pm = nullptr;  // the pair modes
  // PairsRelax: directed edge (a << 32 | b) -> the third corners (left of a -> b) that the
  // triangulations of the region on that side can have, sorted.
  const std::unordered_map<std::uint64_t, std::vector<int>>* apexes = nullptr;
  // PairsRelax with a Sum: Lagrange multipliers of the edge a - b, keyed by the directed side
  // b -> a that does not carry the term, one per entry of apexes[b -> a]: the carrier a -> b
  // takes the best of cost + lambda over the third corners y across, the other side pays
  // -lambda of its own third corner (any lambda keeps the bound; solve_domain_pairs tunes them).
  const std::unordered_map<std::uint64_t, std::vector<double>>* lambda = nullptr;
  // PairsGiven: directed edge (a << 32 | b) of the current triangulation -> (the third corner
  // of its triangle, left of a -> b; that triangle's region).
  const std::unordered_map<std::uint64_t, std::pair<int, int>>* current = nullptr;
  const std::vector<char>* given = nullptr;
  int degree_bound = 0;
  const std::vector<char>* shared = nullptr;  // per input vertex
  const std::vector<int>* owner = nullptr;    // per input vertex
  const std::vector<std::vector<std::pair<int, int>>>* diagonal_caps = nullptr;  // per region
  const std::vector<Edge>* fixed_edges = nullptr;  // sorted: edges every triangulation has
  // OrderK neighbours of the vertices that are the highest of some component (CSR).
  std::vector<int> nb_vertex, nb_begin, nb;

  bool on_boundary(int a, int b) const {
    // Most vertices are on no boundary edge (all but the hull's, for a point set).
    return boundary_vertex[static_cast<std::size_t>(a)] && boundary_vertex[static_cast<std::size_t>(b)] &&
           std::binary_search(domain_boundary.begin(), domain_boundary.end(), sorted_edge(a, b));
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

/// Walks up to this length are solved by solve_small_walk (the dense table and the edge scan
/// of WalkChords); longer ones through build_walk_graph.
constexpr std::size_t kSmallWalk = 48;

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
RegionOut solve_small_walk(const Context& cx, const std::vector<int>& walk) {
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
  std::vector<Sign>& side_of = nested ? own_side_of : shared_side_of;  // of walk vertices w.r.t. a chord
  in_use = true;
  struct Release {
    bool nested;
    ~Release() {
      if (!nested) in_use = false;
    }
  } release{nested};
  cells.assign(static_cast<std::size_t>(L) * static_cast<std::size_t>(L), SmallWalkCell{0, -1, 0, 0, 0.0});
  side_of.resize(static_cast<std::size_t>(L));
  const auto cell = [&](int s, int t) -> SmallWalkCell& {
    return cells[static_cast<std::size_t>(s) * static_cast<std::size_t>(L) + static_cast<std::size_t>(t)];
  };
  const auto P = [&](int v) -> const Point2& { return cx.pts[static_cast<std::size_t>(v)]; };
  const auto W = [&](int i) { return walk[static_cast<std::size_t>((i + L) % L)]; };
  // cx.on_boundary between the vertices at positions s < t, asked once per pair.
  const auto on_boundary = [&](int s, int t) {
    std::int8_t& b = cell(s, t).side;
    if (b < 0) b = cx.on_boundary(walk[static_cast<std::size_t>(s)], walk[static_cast<std::size_t>(t)]) ? 1 : 0;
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
      const Sign o1 = side_of[static_cast<std::size_t>(i)], o2 = side_of[static_cast<std::size_t>(j)];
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
        TriangleView v{&cx.pts, &cx.z, a, tp.c, b, tp.order,
                       {on_boundary(s, q), on_boundary(q, t), ab_boundary}};
        double x = cx.m.cost(v);
        if (q != s + 1) x = combine(cx.m, x, cell(s, q).value);
        if (t != q + 1) x = combine(cx.m, x, cell(q, t).value);
        if (!have || better(cx.m, x, best)) {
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

/// Runs f on options.threads threads (0: in the caller's arena, all cores by default; more than
/// the process may use would only make oneTBB warn).
template <class F>
void with_threads(const DomainSolveOptions& options, F&& f) {
  if (options.threads > 0) {
    const std::size_t limit =
        tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
    tbb::task_arena arena(
        static_cast<int>(std::min<std::size_t>(options.threads, std::max<std::size_t>(limit, 1))));
    arena.execute(f);
  } else {
    f();
  }
}

/// measure_value(cx.m, domain, t) of the joined triangulation, bitwise equal: the same costs
/// (computed in parallel) folded in the same triangle order. For a point set the edges on
/// exactly one triangle of a triangulation of its convex hull are the hull's sides between
/// consecutive hull points, `cx.domain_boundary`, so the boundary flags need no edge sort;
/// other domains go through measure_value.
double joined_value(const Context& cx, const Domain& domain, const Triangulation& t,
                    const DomainSolveOptions& options) {
  if (!domain.is_point_set() || t.triangles.empty() || t.orders.size() != t.triangles.size() ||
      &cx.pts != &domain.points() || &cx.z != &domain.z())
    return measure_value(cx.m, domain, t);
  // The costs of one block of triangles at a time, in parallel, then folded.
  const std::size_t T = t.triangles.size();
  std::vector<double> cost(std::min<std::size_t>(T, std::size_t{1} << 16));
  double value = 0;
  with_threads(options, [&] {
    for (std::size_t b = 0; b < T; b += cost.size()) {
      const std::size_t m = std::min(cost.size(), T - b);
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, m, 1 << 10), [&](const auto& r) {
        for (std::size_t j = r.begin(); j != r.end(); ++j) {
          const auto& tr = t.triangles[b + j];
          TriangleView v{&cx.pts, &cx.z, tr[0], tr[1], tr[2], t.orders[b + j], {}};
          for (int e = 0; e < 3; ++e) {
            const int a = tr[static_cast<std::size_t>(e)], c = tr[static_cast<std::size_t>((e + 1) % 3)];
            v.boundary_edge[e] = cx.on_boundary(a, c);
          }
          cost[j] = cx.m.cost(v);
        }
      });
      for (std::size_t j = 0; j < m; ++j) value = b + j == 0 ? cost[0] : combine(cx.m, value, cost[j]);
    }
  });
  return value;
}

/// Best triangulation of one walk, or not found.
RegionOut solve_walk(const Context& cx, const std::vector<int>& walk) {
  if (walk.size() <= kSmallWalk && !detail::force_walk_graph()) return solve_small_walk(cx, walk);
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

std::uint64_t directed_key(int a, int b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
}
double pair_identity(Combine c) {
  return c == Combine::Sum ? 0.0
         : c == Combine::Max ? -std::numeric_limits<double>::infinity()
                             : std::numeric_limits<double>::infinity();
}
double pair_combine(Combine c, double a, double b) {
  return c == Combine::Sum ? a + b : c == Combine::Max ? std::max(a, b) : std::min(a, b);
}
bool pair_better(Sense s, double a, double b) { return s == Sense::Minimize ? a < b : a > b; }

/// At most so many choices of triangles on the edges with both sides on one walk are solved
/// one by one (solve_walk_pairs).
constexpr std::size_t kMaxTwinChoices = 16;

/// The pair DP over one walk of region `region` (Context::Nd::PairsRelax or PairsGiven).

/// Every walk side p (positions p, p + 1) of the walk graph g, with each apex (a vertex) that
/// a triangle of g on that side can have: f(p, apex), repeats included.
template <class F>
void for_each_side_apex(const detail::ChordGraph& g, const std::vector<int>& walk, F&& f) {
  const auto W = [&](int pos) { return walk[static_cast<std::size_t>(pos)]; };
  for (const detail::Chord& ch : g.chords)
    for (std::uint32_t i = ch.split_begin; i < ch.split_end; ++i) {
      const detail::Split& sp = g.splits[i];
      if (sp.left < 0) f(ch.s, W(ch.t));
      if (sp.right < 0) f(sp.q, W(ch.s));
      if (ch.s == 0 && ch.t == g.n - 1) f(g.n - 1, W(sp.q));
    }
}

RegionOut solve_walk_pairs(const Context& cx, const std::vector<int>& walk, int region) {
  RegionOut out;
  const WalkChords chords(cx.pts, walk);
  const detail::ChordGraph g =
      detail::build_walk_graph(cx.ok, cx.k, walk, [&](int s, int t) { return chords(s, t); });
  if (!g.feasible()) return out;
  const std::size_t L = walk.size();
  if (cx.nd == Context::Nd::PairsCollect) {
    const auto W = [&](int pos) { return walk[static_cast<std::size_t>(pos)]; };
    const auto note = [&](int p, int apex) {
      out.side_apex.emplace_back(directed_key(W(p), W((p + 1) % static_cast<int>(L))), apex);
    };
    for_each_side_apex(g, walk, note);
    std::sort(out.side_apex.begin(), out.side_apex.end());
    out.side_apex.erase(std::unique(out.side_apex.begin(), out.side_apex.end()), out.side_apex.end());
    out.found = true;
    return out;
  }
  const PairMeasure& m = *cx.pm;
  const bool once = m.combine == Combine::Sum;  // a term on one side of its edge only
  const double id = pair_identity(m.combine);
  // Per walk side: the third corners across it that its term takes the best over (none: no
  // term), and the terms computed so far by apex.
  std::vector<std::vector<int>> across(L);
  std::vector<std::vector<std::pair<int, double>>> memo(L);
  // Lagrange multipliers (Context::lambda): of the carrier's across, of a non-carrier's own.
  std::vector<const std::vector<double>*> lam_across(L, nullptr), lam_own(L, nullptr);
  std::vector<const std::vector<int>*> own(L, nullptr);
  const auto multipliers = [&](std::uint64_t key) -> const std::vector<double>* {
    if (!cx.lambda) return nullptr;
    const auto it = cx.lambda->find(key);
    return it == cx.lambda->end() ? nullptr : &it->second;
  };
  for (std::size_t p = 0; p < L; ++p) {
    const int a = walk[p], b = walk[(p + 1) % L];
    if (cx.on_boundary(a, b)) continue;
    if (cx.nd == Context::Nd::PairsRelax) {
      const auto there = cx.apexes->find(directed_key(b, a));
      if (there == cx.apexes->end()) continue;  // nothing can be across (never in a solution)
      if (once) {
        // The side whose other side has fewer triangles carries the term (a < b on a tie).
        const auto here = cx.apexes->find(directed_key(a, b));
        const std::size_t mine = here == cx.apexes->end() ? 0 : here->second.size();
        const std::size_t theirs = there->second.size();
        if (theirs > mine || (theirs == mine && a > b)) {
          if (here != cx.apexes->end() && (lam_own[p] = multipliers(directed_key(a, b))))
            own[p] = &here->second;
          continue;
        }
        lam_across[p] = multipliers(directed_key(b, a));
      }
      across[p] = there->second;
    } else {
      const auto it = cx.current->find(directed_key(b, a));
      if (it == cx.current->end()) continue;  // a connection the current solution lacks
      // The same walk on both sides (a dangling edge, a component's or a connection): the
      // current triangle across stands in for the one this solve picks.
      if (it->second.second == region && once && a > b) continue;
      across[p].push_back(it->second.first);
    }
  }
  // Edges with both sides on this walk (a dangling edge, a component's edge, a connection):
  // when few, every choice of the triangle on one side (`fixed`, the others refused by a
  // penalty) is solved with the exact term on the other (`partner`). The penalty must make a
  // value worse whatever it is combined with: not for a Min minimised or a Max maximised.
  const bool penalties = m.combine == Combine::Sum ||
                         (m.combine == Combine::Max) == (m.sense == Sense::Minimize);
  const double penalty = m.sense == Sense::Minimize ? std::numeric_limits<double>::infinity()
                                                    : -std::numeric_limits<double>::infinity();
  std::vector<int> fixed(L, -1), partner(L, -1);
  struct Twin {
    int p, q;             // p carries the term, q's triangle is chosen
    std::vector<int> ys;  // the third corners q's triangles can have
  };
  std::vector<Twin> twins;
  std::size_t choices = 1;
  // Such an edge a - b makes a vertex occur twice on the walk.
  bool repeats = false;
  {
    std::vector<int> vs = walk;
    std::sort(vs.begin(), vs.end());
    repeats = std::adjacent_find(vs.begin(), vs.end()) != vs.end();
  }
  if (penalties && repeats) {
    std::unordered_map<std::uint64_t, int> at;
    for (std::size_t p = 0; p < L; ++p) at.emplace(directed_key(walk[p], walk[(p + 1) % L]), static_cast<int>(p));
    for (std::size_t p = 0; p < L; ++p) {
      const auto it = at.find(directed_key(walk[(p + 1) % L], walk[p]));
      if (it != at.end() && static_cast<int>(p) < it->second && !cx.on_boundary(walk[p], walk[(p + 1) % L]))
        twins.push_back({static_cast<int>(p), it->second, {}});
    }
    if (!twins.empty()) {
      std::vector<int> twin_of(L, -1);
      for (std::size_t i = 0; i < twins.size(); ++i) twin_of[static_cast<std::size_t>(twins[i].q)] = static_cast<int>(i);
      const auto note = [&](int p, int apex) {
        if (const int i = twin_of[static_cast<std::size_t>(p)]; i >= 0) twins[static_cast<std::size_t>(i)].ys.push_back(apex);
      };
      for_each_side_apex(g, walk, note);
      for (Twin& tw : twins) {
        std::sort(tw.ys.begin(), tw.ys.end());
        tw.ys.erase(std::unique(tw.ys.begin(), tw.ys.end()), tw.ys.end());
        choices *= std::max<std::size_t>(tw.ys.size(), 1);
        if (choices > kMaxTwinChoices) break;
      }
      if (choices > kMaxTwinChoices) twins.clear();
    }
  }
  const detail::WalkSideCost side = [&](int p, int apex) {
    const auto P = static_cast<std::size_t>(p);
    if (fixed[P] >= 0) return apex == fixed[P] ? id : penalty;
    const int a = walk[P], b = walk[(P + 1) % L];
    if (partner[P] >= 0) return m.cost(QuadView{&cx.pts, &cx.z, a, b, apex, partner[P]});
    if (lam_own[P]) {
      const auto it = std::lower_bound(own[P]->begin(), own[P]->end(), apex);
      return it != own[P]->end() && *it == apex ? -(*lam_own[P])[static_cast<std::size_t>(it - own[P]->begin())] : 0.0;
    }
    if (across[P].empty()) return id;
    for (const auto& [x, v] : memo[P])
      if (x == apex) return v;
    double best = 0;
    for (std::size_t i = 0; i < across[P].size(); ++i) {
      const double v = m.cost(QuadView{&cx.pts, &cx.z, a, b, apex, across[P][i]}) +
                       (lam_across[P] ? (*lam_across[P])[i] : 0.0);
      if (i == 0 || pair_better(m.sense, v, best)) best = v;
    }
    memo[P].emplace_back(apex, best);
    return best;
  };
  detail::WalkPairResult w;
  if (twins.empty()) {
    w = detail::pairs_on_walk(cx.pts, cx.z, walk, g, m, &side);
  } else {
    std::vector<std::size_t> pick(twins.size(), 0);
    for (;;) {
      bool possible = true;
      for (std::size_t i = 0; i < twins.size(); ++i) {
        const Twin& tw = twins[i];
        possible = possible && !tw.ys.empty();
        const int y = tw.ys.empty() ? -1 : tw.ys[pick[i]];
        fixed[static_cast<std::size_t>(tw.q)] = y;
        partner[static_cast<std::size_t>(tw.p)] = y;
      }
      if (!possible) break;
      detail::WalkPairResult x = detail::pairs_on_walk(cx.pts, cx.z, walk, g, m, &side);
      if (x.found && x.value != penalty && (!w.found || pair_better(m.sense, x.value, w.value)))
        w = std::move(x);
      std::size_t i = 0;
      while (i < twins.size() && ++pick[i] == twins[i].ys.size()) pick[i++] = 0;
      if (i == twins.size()) break;
    }
  }
  out.found = w.found;
  out.value = w.value;
  out.triangles = std::move(w.triangulation.triangles);
  out.orders = std::move(w.triangulation.orders);
  return out;
}

/// The non-decomposable DPs over one walk of region `region` (see Context::nd).
RegionOut solve_walk_nd(const Context& cx, const std::vector<int>& walk, int region) {
  if (cx.pm) return solve_walk_pairs(cx, walk, region);
  RegionOut out;
  const WalkChords chords(cx.pts, walk);
  const detail::ChordGraph g =
      detail::build_walk_graph(cx.ok, cx.k, walk, [&](int s, int t) { return chords(s, t); });
  if (!g.feasible()) return out;
  const auto shared = [&](int v) { return (*cx.shared)[static_cast<std::size_t>(v)] != 0; };
  detail::WalkNdResult w;
  if (cx.nd == Context::Nd::Degree || cx.nd == Context::Nd::DegreeProbe) {
    // Per vertex of the walk: its positions, and its connection edges (walk edges that are not
    // fixed: the region's diagonals that the combination of connections chose).
    const std::size_t L = walk.size();
    std::vector<std::pair<int, int>> at;  // (vertex, position)
    for (std::size_t p = 0; p < L; ++p) at.emplace_back(walk[p], static_cast<int>(p));
    std::sort(at.begin(), at.end());
    std::vector<Edge> conn;
    for (std::size_t p = 0; p < L; ++p) {
      const Edge e = sorted_edge(walk[p], walk[(p + 1) % L]);
      if (!std::binary_search(cx.fixed_edges->begin(), cx.fixed_edges->end(), e)) conn.push_back(e);
    }
    std::sort(conn.begin(), conn.end());
    conn.erase(std::unique(conn.begin(), conn.end()), conn.end());
    const auto connections = [&](int v) {
      return static_cast<int>(std::count_if(conn.begin(), conn.end(),
                                            [&](const Edge& e) { return e[0] == v || e[1] == v; }));
    };
    std::vector<int> all(L);
    std::iota(all.begin(), all.end(), 0);
    const std::vector<int> mc = detail::min_chords_at(g, all);
    // For each vertex with a budget in this region: its occurrences at[i, j) and what the
    // budget leaves beyond its connections and its occurrences' fewest chords; false when
    // that is negative (no triangulation of this walk keeps to the budget).
    const auto budgets = [&](const auto& assign) {
      const auto& caps = (*cx.diagonal_caps)[static_cast<std::size_t>(region)];
      for (std::size_t i = 0; i < at.size();) {
        std::size_t j = i;
        while (j < at.size() && at[j].first == at[i].first) ++j;
        const int v = at[i].first;
        const auto it = std::lower_bound(caps.begin(), caps.end(), std::pair<int, int>{v, INT_MIN});
        if (it != caps.end() && it->first == v) {
          int rest = it->second - connections(v);
          for (std::size_t x = i; x < j; ++x) rest -= mc[static_cast<std::size_t>(at[x].second)];
          if (rest < 0) return false;
          assign(i, j, rest);
        }
        i = j;
      }
      return true;
    };
    std::vector<int> cap;
    if (cx.nd == Context::Nd::DegreeProbe) {
      // Relaxed: each occurrence may take all the rest.
      cap.assign(L, static_cast<int>(L));
      std::vector<int> chord_cap(L, static_cast<int>(L));
      const bool fits = budgets([&](std::size_t i, std::size_t j, int rest) {
        for (std::size_t x = i; x < j; ++x) {
          const std::size_t p = static_cast<std::size_t>(at[x].second);
          chord_cap[p] = mc[p] + rest;
          cap[p] = 2 + chord_cap[p];
        }
      });
      if (!fits) return out;
      const int D = cx.degree_bound;
      if (!detail::degree_feasible(walk, g, D, &cap)) return out;
      std::vector<int> least_at(L);
      for (std::size_t p = 0; p < L; ++p) {
        // The fewest chords at p with the others' caps: feasibility grows with p's cap.
        int lo = mc[p], hi = std::min(chord_cap[p], static_cast<int>(L));
        const int keep = cap[p];
        while (lo < hi) {
          const int mid = lo + (hi - lo) / 2;
          cap[p] = 2 + mid;
          if (detail::degree_feasible(walk, g, D, &cap))
            hi = mid;
          else
            lo = mid + 1;
        }
        cap[p] = keep;
        least_at[p] = lo;
      }
      for (std::size_t i = 0; i < at.size();) {
        std::size_t j = i;
        const int v = at[i].first;
        int least = connections(v);
        while (j < at.size() && at[j].first == v) least += least_at[static_cast<std::size_t>(at[j++].second)];
        out.min_diagonals.emplace_back(v, least);
        i = j;
      }
      out.found = true;
      return out;
    }
    if (cx.diagonal_caps) {
      // The vertex's budget of diagonals in this region, less its connections, shared among
      // its occurrences (each at least its fewest chords); an occurrence's degree is its two
      // walk edges and its chords.
      cap.assign(L, static_cast<int>(L));
      const bool fits = budgets([&](std::size_t i, std::size_t j, int rest) {
        const int m = static_cast<int>(j - i);
        for (std::size_t x = i; x < j; ++x) {
          const std::size_t p = static_cast<std::size_t>(at[x].second);
          cap[p] = 2 + mc[p] + rest / m + (static_cast<int>(x - i) < rest % m);
        }
      });
      if (!fits) return out;
    }
    w = detail::max_degree_on_walk(walk, g, static_cast<int>(L) - 1, cx.diagonal_caps ? &cap : nullptr);
    if (w.found) {
      // Fewest diagonals per vertex (a lower bound: the sum of each occurrence's fewest) and,
      // with caps, the diagonals the solution uses.
      std::vector<Edge> used;
      for (const auto& t : w.triangulation.triangles)
        for (int e = 0; e < 3; ++e) used.push_back(sorted_edge(t[static_cast<std::size_t>(e)], t[static_cast<std::size_t>((e + 1) % 3)]));
      std::sort(used.begin(), used.end());
      used.erase(std::unique(used.begin(), used.end()), used.end());
      for (std::size_t i = 0; i < at.size();) {
        std::size_t j = i;
        const int v = at[i].first;
        int least = connections(v);
        while (j < at.size() && at[j].first == v) least += mc[static_cast<std::size_t>(at[j++].second)];
        out.min_diagonals.emplace_back(v, least);
        i = j;
      }
      for (const Edge& e : used)
        if (!std::binary_search(cx.fixed_edges->begin(), cx.fixed_edges->end(), e)) {
          out.used_diagonals.emplace_back(e[0], 1);
          out.used_diagonals.emplace_back(e[1], 1);
        }
      std::sort(out.used_diagonals.begin(), out.used_diagonals.end());
      std::vector<std::pair<int, int>> counts;
      for (const auto& [v, one] : out.used_diagonals) {
        if (!counts.empty() && counts.back().first == v)
          ++counts.back().second;
        else
          counts.emplace_back(v, one);
      }
      out.used_diagonals = std::move(counts);
    }
  } else {
    std::vector<char> counted(walk.size(), 1);
    const std::size_t L = walk.size();
    const auto Z = [&](std::size_t p) { return cx.z[static_cast<std::size_t>(walk[p])]; };
    // Occurrences that may get a neighbour at most as high: a walk edge or a chord of the
    // graph (every diagonal of a triangulation is one) to such a vertex.
    std::vector<char> killer(L, 0);
    for (std::size_t p = 0; p < L; ++p)
      killer[p] = Z((p + L - 1) % L) <= Z(p) || Z((p + 1) % L) <= Z(p);
    for (const detail::Chord& c : g.chords) {
      const std::size_t a = static_cast<std::size_t>(c.s), b = static_cast<std::size_t>(c.t);
      if (Z(b) <= Z(a)) killer[a] = 1;
      if (Z(a) <= Z(b)) killer[b] = 1;
    }
    if (cx.nd == Context::Nd::MinimaLower) {
      // A vertex is decided at one occurrence when no other occurrence (here, or in another
      // region) can give it a lower neighbour: counted there (its only killer occurrence, or
      // its first), exactly; else nowhere.
      std::vector<std::pair<int, std::size_t>> at;  // (vertex, position), sorted
      for (std::size_t p = 0; p < L; ++p) at.emplace_back(walk[p], p);
      std::sort(at.begin(), at.end());
      for (std::size_t i = 0; i < at.size();) {
        std::size_t j = i, kills = 0, pick = at[i].second;
        const int v = at[i].first;
        for (; j < at.size() && at[j].first == v; ++j)
          if (killer[at[j].second]) ++kills, pick = at[j].second;
        const bool decided = kills <= 1 && (!shared(v) || (*cx.owner)[static_cast<std::size_t>(v)] == region);
        for (std::size_t x = i; x < j; ++x) counted[at[x].second] = decided && at[x].second == pick;
        i = j;
      }
    }
    for (std::size_t p = 0; p < L && cx.nd != Context::Nd::MinimaLower; ++p) {
      const int v = walk[p];
      const int own = (*cx.owner)[static_cast<std::size_t>(v)];
      if (cx.nd == Context::Nd::MinimaGiven) {
        counted[p] = !(*cx.given)[static_cast<std::size_t>(v)];
      } else {
        counted[p] = own < 0 || own == region;
      }
    }
    w = detail::local_minima_on_walk(cx.z, walk, g, counted);
  }
  out.found = w.found;
  out.value = w.value;
  out.triangles = std::move(w.triangulation.triangles);
  out.orders = std::move(w.triangulation.orders);
  return out;
}

/// Region values: the measure's order for a decomposable one, smaller first otherwise.
bool better_region(const Context& cx, double a, double b) {
  if (cx.pm) return pair_better(cx.pm->sense, a, b);
  return cx.nd == Context::Nd::None ? better(cx.m, a, b) : a < b;
}

/// A region of four boundary vertices (distinct, no component): one of its two diagonals.
RegionOut solve_quadrilateral(const Context& cx, const std::vector<int>& q) {
  RegionOut best;
  const auto P = [&](int i) -> const Point2& { return cx.pts[static_cast<std::size_t>(q[static_cast<std::size_t>(i % 4)])]; };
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
    return orient(P(c), P(a), P(b)) == Sign::Zero && same_ray(P(c), P(a), P(b));
  }
  const Sign o1 = orient(P(e[0]), P(e[1]), P(f[0])), o2 = orient(P(e[0]), P(e[1]), P(f[1]));
  const Sign o3 = orient(P(f[0]), P(f[1]), P(e[0])), o4 = orient(P(f[0]), P(f[1]), P(e[1]));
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
    if (cx.nd != Context::Nd::None) return solve_walk_nd(cx, bnd, r.id);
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
  // The combinations in Gray order with incremental crossing counters (connections.hpp).
  std::vector<std::size_t> radix(comps.size());
  for (std::size_t i = 0; i < comps.size(); ++i) radix[i] = cand[i].size();
  detail::ConnectionCombos combos(std::move(radix), [&](std::size_t i, std::size_t a, std::size_t j, std::size_t b) {
    return segments_cross(cx.pts, cand[i][a], cand[j][b]);
  });
  const std::vector<std::size_t>& pick = combos.pick();
  RegionOut best;
  std::vector<Edge> edges;
  for (;;) {
    if (combos.valid()) {
      edges = base;
      for (std::size_t i = 0; i < comps.size(); ++i) edges.push_back(sorted_edge(cand[i][pick[i]][0], cand[i][pick[i]][1]));
      const std::vector<int> walk = face_walk(cx.pts, edges, bnd[0], bnd[1]);
      RegionOut o = cx.nd == Context::Nd::None ? solve_walk(cx, walk) : solve_walk_nd(cx, walk, r.id);
      if (o.found && cx.nd == Context::Nd::PairsCollect) {
        best.found = true;
        best.side_apex.insert(best.side_apex.end(), o.side_apex.begin(), o.side_apex.end());
      } else if (o.found) {
        // The fewest diagonals at a shared vertex over all combinations.
        if (best.found) {
          std::vector<std::pair<int, int>> merged;
          std::size_t x = 0;
          for (const auto& [v, d] : o.min_diagonals) {
            while (x < best.min_diagonals.size() && best.min_diagonals[x].first < v) ++x;
            const bool both = x < best.min_diagonals.size() && best.min_diagonals[x].first == v;
            merged.emplace_back(v, both ? std::min(d, best.min_diagonals[x].second) : 0);
          }
          o.min_diagonals = std::move(merged);
        }
        if (!best.found || better_region(cx, o.value, best.value))
          best = std::move(o);
        else
          best.min_diagonals = std::move(o.min_diagonals);
      }
    }
    if (!combos.next()) break;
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
/// of the whole set, so its edges are useful), which are fewer. Each block of edges is scanned
/// in parallel and the blocks are appended in edge order, so each list is in edge order.
void fill_neighbours(Context& cx, std::vector<int> need, bool useful_only,
                     const DomainSolveOptions& options) {
  if (need.empty()) {  // no component anywhere: no list (the loop below would scan every edge)
    cx.nb_vertex.clear();
    cx.nb_begin.assign(1, 0);
    cx.nb.clear();
    return;
  }
  std::sort(need.begin(), need.end());
  need.erase(std::unique(need.begin(), need.end()), need.end());
  cx.nb_vertex = need;
  std::vector<int> slot(cx.pts.size(), -1);  // per vertex: its index in need, -1 if not needed
  for (std::size_t i = 0; i < need.size(); ++i) slot[static_cast<std::size_t>(need[i])] = static_cast<int>(i);
  constexpr std::size_t kBlock = std::size_t{1} << 16;
  const std::size_t blocks = (cx.ok.edge_count() + kBlock - 1) / kBlock;
  std::vector<std::vector<std::array<int, 2>>> found(blocks);  // (slot, neighbour)
  with_threads(options, [&] {
    tbb::parallel_for(std::size_t{0}, blocks, [&](std::size_t blk) {
      const std::size_t last = std::min(cx.ok.edge_count(), (blk + 1) * kBlock);
      for (std::size_t e = blk * kBlock; e < last; ++e) {
        if (useful_only && cx.ok.useful_order(e) > cx.k) continue;
        const auto [a, b] = cx.ok.edge(e);
        if (const int i = slot[static_cast<std::size_t>(a)]; i >= 0) found[blk].push_back({i, b});
        if (const int i = slot[static_cast<std::size_t>(b)]; i >= 0) found[blk].push_back({i, a});
      }
    });
  });
  cx.nb_begin.assign(need.size() + 1, 0);
  for (const auto& f : found)
    for (const auto& [i, v] : f) ++cx.nb_begin[static_cast<std::size_t>(i) + 1];
  for (std::size_t i = 0; i < need.size(); ++i) cx.nb_begin[i + 1] += cx.nb_begin[i];
  cx.nb.resize(static_cast<std::size_t>(cx.nb_begin.back()));
  std::vector<int> pos(cx.nb_begin.begin(), cx.nb_begin.end() - 1);
  for (const auto& f : found)
    for (const auto& [i, v] : f) cx.nb[static_cast<std::size_t>(pos[static_cast<std::size_t>(i)]++)] = v;
}

int lowest_domain_order(const Domain& domain, int k, const DomainSolveOptions& options);

}  // namespace

namespace {

/// The regions of a domain that is not a simple polygon, with the context's domain boundary
/// and component neighbours filled in; false (and `res` says why) when a region has more
/// components than the options allow.
bool prepare_regions(const Domain& domain, Context& cx, std::vector<Region>& regions,
                     std::vector<RegionIn>& in, DomainSolveResult& res,
                     const DomainSolveOptions& options) {
  if (domain.is_point_set()) {
    // The Delaunay triangulation's hull: every point on the convex hull, collinear ones
    // included, counter-clockwise (as convex_hull_with_collinear gives it, without a sort).
    const std::vector<int>& hull = cx.ok.delaunay().hull;
    for (std::size_t i = 0; i < hull.size(); ++i)
      cx.domain_boundary.push_back(sorted_edge(hull[i], hull[(i + 1) % hull.size()]));
    with_threads(options, [&] { regions = FixedEdgePartition(cx.ok).regions(cx.k); });
  } else {
    regions = constraint_faces(domain, cx.domain_boundary);
  }
  for (const auto& r : regions)
    in.push_back({&r.boundary, &r.components, static_cast<int>(in.size())});
  std::sort(cx.domain_boundary.begin(), cx.domain_boundary.end());
  cx.domain_boundary.erase(std::unique(cx.domain_boundary.begin(), cx.domain_boundary.end()),
                           cx.domain_boundary.end());
  cx.boundary_vertex.assign(cx.pts.size(), 0);
  for (const Edge& e : cx.domain_boundary)
    cx.boundary_vertex[static_cast<std::size_t>(e[0])] = cx.boundary_vertex[static_cast<std::size_t>(e[1])] = 1;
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
  if (res.status == DomainSolveResult::Status::TooManyComponents) return false;
  fill_neighbours(cx, std::move(need), domain.is_point_set(), options);
  return true;
}

/// Every region solved, in parallel, largest first (they take longest).
std::vector<RegionOut> solve_regions(const Context& cx, const std::vector<RegionIn>& in,
                                     const DomainSolveOptions& options) {
  // Decreasing size, ties in region order: a stable counting sort (sizes are at most n).
  std::vector<std::size_t> size(in.size());
  std::size_t largest = 0;
  for (std::size_t i = 0; i < in.size(); ++i) {
    size[i] = in[i].boundary->size() + in[i].components->size();
    largest = std::max(largest, size[i]);
  }
  std::vector<std::size_t> first(largest + 2, 0);  // first[largest - s]: first slot of size s
  for (const std::size_t s : size) ++first[largest - s + 1];
  for (std::size_t s = 1; s < first.size(); ++s) first[s] += first[s - 1];
  std::vector<std::size_t> order(in.size());
  for (std::size_t i = 0; i < in.size(); ++i) order[first[largest - size[i]]++] = i;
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
  with_threads(options, work);
  return out;
}

/// The union of the regions' triangulations (in region order, so the output does not depend
/// on the threads; each region copied into its own range in parallel); false when a region has
/// none.
bool join_regions(const std::vector<RegionOut>& out, Triangulation& t,
                  const DomainSolveOptions& options) {
  t = {};
  std::vector<std::size_t> tri_at(out.size() + 1, 0), order_at(out.size() + 1, 0);
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (!out[i].found) return false;
    tri_at[i + 1] = tri_at[i] + out[i].triangles.size();
    order_at[i + 1] = order_at[i] + out[i].orders.size();
  }
  t.triangles.resize(tri_at.back());
  t.orders.resize(order_at.back());
  with_threads(options, [&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, out.size(), 1 << 10), [&](const auto& r) {
      for (std::size_t i = r.begin(); i != r.end(); ++i) {
        std::copy(out[i].triangles.begin(), out[i].triangles.end(),
                  t.triangles.begin() + static_cast<std::ptrdiff_t>(tri_at[i]));
        std::copy(out[i].orders.begin(), out[i].orders.end(),
                  t.orders.begin() + static_cast<std::ptrdiff_t>(order_at[i]));
      }
    });
  });
  for (const int o : t.orders) t.max_order = std::max(t.max_order, o);
  return true;
}

/// The checks of both entry points; returns k clamped to n - 3.
int check_domain_input(const Domain& domain, const OrderK& ok, int k) {
  if (k < 0) throw InputError("solve_domain: k must be non-negative, got " + std::to_string(k));
  const int n = static_cast<int>(domain.size());
  if (ok.size() != domain.size())
    throw InputError("solve_domain: the OrderK was built on " + std::to_string(ok.size()) +
                     " points, the domain has " + std::to_string(n));
  if (ok.restricted() && !domain.is_simple_polygon())
    throw InputError("solve_domain: the OrderK was built for a simple polygon "
                     "(OrderK::for_polygon); a point set or a polygon with points needs the full "
                     "build");
  k = std::min(k, std::max(0, n - 3));
  if (ok.max_k() < k)
    throw InputError("solve_domain: k = " + std::to_string(k) + " exceeds the OrderK's max_k " +
                     std::to_string(ok.max_k()));
  return k;
}

/// A simple polygon's exact answer as a domain result (one region, bound = value).
DomainSolveResult polygon_result(SolveResult r) {
  DomainSolveResult res;
  res.regions = 1;
  res.status = r.found ? DomainSolveResult::Status::Found : DomainSolveResult::Status::NoTriangulation;
  res.lower_bound = r.value;
  res.result = std::move(r);
  return res;
}

}  // namespace

DomainSolveResult solve_domain(const Domain& domain, const OrderK& ok, int k, const Measure& m,
                               const DomainSolveOptions& options) {
  if (!m.cost) throw InputError("measure '" + m.name + "' has no cost function");
  if (m.needs_z && !domain.has_z())
    throw InputError("measure '" + m.name + "' needs elevations (z) and the input has none");
  k = check_domain_input(domain, ok, k);
  if (domain.is_simple_polygon()) return polygon_result(solve_polygon(domain, ok, k, m));
  DomainSolveResult res;
  Context cx(domain.points(), domain.z(), ok, k, m);
  std::vector<Region> regions;
  std::vector<RegionIn> in;
  if (!prepare_regions(domain, cx, regions, in, res, options)) return res;
  std::vector<RegionOut> out = solve_regions(cx, in, options);
  // Only the regions' triangulations are read from here on, and only until joined: what is no
  // longer needed goes first (the peak memory of a large point set is here).
  std::vector<RegionIn>().swap(in);
  std::vector<Region>().swap(regions);
  Triangulation& t = res.result.triangulation;
  const bool joined = join_regions(out, t, options);
  std::vector<RegionOut>().swap(out);
  if (!joined) {
    res.status = DomainSolveResult::Status::NoTriangulation;
    res.result = {};
    if (options.find_lowest_order) res.result.lowest_order = lowest_domain_order(domain, k, options);
    return res;
  }
  res.result.found = true;
  res.result.value = joined_value(cx, domain, t, options);  // = measure_value(m, domain, t)
  res.status = DomainSolveResult::Status::Found;
  res.lower_bound = res.result.value;
  return res;
}

DomainSolveResult solve_domain_nondecomposable(const Domain& domain, const OrderK& ok, int k,
                                               const std::string& measure,
                                               const DomainSolveOptions& options) {
  const bool minima = measure == "min-local-minima", degree = measure == "min-max-degree";
  const auto names = nondecomposable_measure_names();
  if (std::find(names.begin(), names.end(), measure) == names.end())
    throw InputError("unknown non-decomposable measure '" + measure + "'");
  if (nondecomposable_needs_z(measure) && !domain.has_z())
    throw InputError("measure '" + measure + "' needs elevations (z) and the input has none");
  k = check_domain_input(domain, ok, k);
  DomainSolveResult res;
  if (domain.is_simple_polygon())
    return polygon_result(solve_polygon_by_name(domain, ok, k, measure, options.find_lowest_order));
  if (!minima && !degree) return solve_domain_pairs(domain, ok, k, pair_measure(measure), options);
  Context cx(domain.points(), domain.z(), ok, k, decomposable_measure("min-max-order"));
  std::vector<Region> regions;
  std::vector<RegionIn> in;
  if (!prepare_regions(domain, cx, regions, in, res, options)) return res;
  // Vertices of more than one region, and the edges every triangulation has (region sides and
  // component edges) per vertex.
  const std::size_t n = domain.size();
  std::vector<int> seen_in(n, -1), regions_of(n, 0);
  std::vector<Edge> fixed;
  for (std::size_t i = 0; i < regions.size(); ++i) {
    const Region& r = regions[i];
    const auto touch = [&](int v) {
      if (seen_in[static_cast<std::size_t>(v)] != static_cast<int>(i)) {
        seen_in[static_cast<std::size_t>(v)] = static_cast<int>(i);
        ++regions_of[static_cast<std::size_t>(v)];
      }
    };
    for (std::size_t j = 0; j < r.boundary.size(); ++j) {
      touch(r.boundary[j]);
      fixed.push_back(sorted_edge(r.boundary[j], r.boundary[(j + 1) % r.boundary.size()]));
    }
    for (const auto& c : r.components) {
      for (const int v : c.vertices) touch(v);
      fixed.insert(fixed.end(), c.edges.begin(), c.edges.end());
    }
  }
  std::vector<char> shared(n, 0);
  for (std::size_t v = 0; v < n; ++v) shared[v] = regions_of[v] > 1;
  cx.shared = &shared;
  std::sort(fixed.begin(), fixed.end());
  fixed.erase(std::unique(fixed.begin(), fixed.end()), fixed.end());

  const auto fail = [&] {
    res.status = DomainSolveResult::Status::NoTriangulation;
    res.result = {};
    if (options.find_lowest_order) res.result.lowest_order = lowest_domain_order(domain, k, options);
    return res;
  };
  std::vector<int> fdeg(n, 0);  // edges every triangulation has at a vertex
  for (const auto& [a, b] : fixed) {
    ++fdeg[static_cast<std::size_t>(a)];
    ++fdeg[static_cast<std::size_t>(b)];
  }
  Triangulation t;
  if (degree) {
    // Lower bound: the largest region value (an occurrence's degree is at most its vertex's),
    // and for every vertex its fixed edges plus the fewest diagonals each region around it
    // must put there (the regions are independent for one vertex).
    cx.nd = Context::Nd::Degree;
    cx.fixed_edges = &fixed;
    const std::vector<RegionOut> out = solve_regions(cx, in, options);
    if (!join_regions(out, t, options)) return fail();
    double lb = 0;
    for (const RegionOut& o : out) lb = std::max(lb, o.value);
    std::vector<int> need = fdeg;  // fixed edges + the regions' fewest diagonals
    std::vector<std::vector<int>> regions_at(n);
    for (std::size_t i = 0; i < out.size(); ++i)
      for (const auto& [v, d] : out[i].min_diagonals) {
        need[static_cast<std::size_t>(v)] += d;
        regions_at[static_cast<std::size_t>(v)].push_back(static_cast<int>(i));
      }
    for (const int d : need) lb = std::max(lb, static_cast<double>(d));
    res.lower_bound = lb;
    // Upper bound: that triangulation; then, for D from the bound up, every region gets at each
    // of its vertices a budget of diagonals (its fewest plus a share of the vertex's slack, the
    // budgets adding up to D less the fixed edges), so that any solution within the budgets
    // has degree <= D everywhere. When regions fail within their budgets, the others give up
    // what they did not use and the failed ones share it, a few rounds.
    int best = max_vertex_degree(domain, t);
    std::vector<std::vector<std::pair<int, int>>> caps(out.size());
    // Raise the bound while it is proven infeasible: propagate the budgets (a region's budget
    // at v is D less v's fixed edges and the fewest diagonals the other regions need there;
    // each region then needs at least so many under those budgets) until they settle; a
    // region with no triangulation within its budgets proves that no triangulation has
    // degree <= D.
    const auto infeasible = [&](int D) {
      std::vector<std::vector<std::pair<int, int>>> mins(out.size());
      for (std::size_t i = 0; i < out.size(); ++i) mins[i] = out[i].min_diagonals;
      for (int round = 0; round < 8; ++round) {
        std::vector<int> total = fdeg;
        for (const auto& mr : mins)
          for (const auto& [v, d] : mr) total[static_cast<std::size_t>(v)] += d;
        for (std::size_t i = 0; i < mins.size(); ++i) {
          caps[i].clear();
          for (const auto& [v, d] : mins[i]) {
            const int b = D - total[static_cast<std::size_t>(v)] + d;
            if (b < d) return true;
            caps[i].emplace_back(v, b);
          }
        }
        cx.nd = Context::Nd::DegreeProbe;
        cx.degree_bound = D;
        cx.diagonal_caps = &caps;
        const std::vector<RegionOut> probe = solve_regions(cx, in, options);
        cx.diagonal_caps = nullptr;
        cx.nd = Context::Nd::Degree;
        bool changed = false;
        for (std::size_t i = 0; i < probe.size(); ++i) {
          if (!probe[i].found) return true;
          changed = changed || probe[i].min_diagonals != mins[i];
          mins[i] = probe[i].min_diagonals;
        }
        if (!changed) return false;
      }
      return false;
    };
    while (lb < best && infeasible(static_cast<int>(lb))) ++lb;
    res.lower_bound = lb;
    const auto least = [&](int r, int v) {
      const auto& md = out[static_cast<std::size_t>(r)].min_diagonals;
      return std::lower_bound(md.begin(), md.end(), std::pair<int, int>{v, INT_MIN})->second;
    };
    for (int D = static_cast<int>(lb); D < best; ++D) {
      // budget[v][j]: region regions_at[v][j]'s budget at v
      std::vector<std::vector<int>> budget(n);
      for (std::size_t v = 0; v < n; ++v) {
        const auto& rs = regions_at[v];
        const int m = static_cast<int>(rs.size());
        if (m == 0) continue;
        const int slack = D - need[v];
        for (int j = 0; j < m; ++j)
          budget[v].push_back(least(rs[static_cast<std::size_t>(j)], static_cast<int>(v)) + slack / m + (j < slack % m));
      }
      // Regions solved within their budgets keep their solution; the others are solved again
      // with what is left at their vertices.
      std::vector<RegionOut> sol(out.size());
      for (int round = 0; round < 12; ++round) {
        for (auto& c : caps) c.clear();
        for (std::size_t v = 0; v < n; ++v)
          for (std::size_t j = 0; j < regions_at[v].size(); ++j)
            caps[static_cast<std::size_t>(regions_at[v][j])].emplace_back(static_cast<int>(v), budget[v][j]);
        std::vector<RegionIn> todo;
        for (std::size_t i = 0; i < sol.size(); ++i)
          if (!sol[i].found) todo.push_back(in[i]);
        cx.diagonal_caps = &caps;
        std::vector<RegionOut> capped = solve_regions(cx, todo, options);
        cx.diagonal_caps = nullptr;
        for (std::size_t x = 0; x < todo.size(); ++x)
          if (capped[x].found) sol[static_cast<std::size_t>(todo[x].id)] = std::move(capped[x]);
        Triangulation tc;
        if (join_regions(sol, tc, options)) {
          const int d = max_vertex_degree(domain, tc);
          HODT_ASSERT(d <= D);
          if (d < best) {
            best = d;
            t = std::move(tc);
          }
          break;
        }
        // Each vertex's slack beyond what the solved regions use goes to the unsolved ones.
        bool changed = false;
        for (std::size_t v = 0; v < n; ++v) {
          const auto& rs = regions_at[v];
          int free = D - fdeg[v];
          std::vector<std::size_t> failed;
          for (std::size_t j = 0; j < rs.size(); ++j) {
            const RegionOut& o = sol[static_cast<std::size_t>(rs[j])];
            if (o.found) {
              const auto& u = o.used_diagonals;
              const auto it = std::lower_bound(u.begin(), u.end(), std::pair<int, int>{static_cast<int>(v), INT_MIN});
              free -= it != u.end() && it->first == static_cast<int>(v) ? it->second : 0;
            } else {
              failed.push_back(j);
              free -= least(rs[j], static_cast<int>(v));
            }
          }
          const int m = static_cast<int>(failed.size());
          for (int x = 0; x < m; ++x) {
            const std::size_t j = failed[static_cast<std::size_t>(x)];
            const int b = least(rs[j], static_cast<int>(v)) + free / m + (x < free % m);
            changed = changed || b != budget[v][j];
            budget[v][j] = b;
          }
        }
        if (!changed) {
          // Stuck: the solved regions around an unsolved one give their diagonals at its
          // vertices up to their fewest, and all of them are solved again.
          std::vector<char> release(sol.size(), 0);
          for (std::size_t v = 0; v < n; ++v) {
            const auto& rs = regions_at[v];
            if (!std::any_of(rs.begin(), rs.end(), [&](int r) { return !sol[static_cast<std::size_t>(r)].found; }))
              continue;
            const int slack = D - need[v];
            const int m = static_cast<int>(rs.size());
            for (int j = 0; j < m; ++j) {
              release[static_cast<std::size_t>(rs[static_cast<std::size_t>(j)])] = 1;
              budget[v][static_cast<std::size_t>(j)] = least(rs[static_cast<std::size_t>(j)], static_cast<int>(v)) + slack / m + (j < slack % m);
            }
          }
          bool any = false;
          for (std::size_t i = 0; i < sol.size(); ++i)
            if (release[i] && sol[i].found) sol[i] = {}, any = true;
          if (!any) break;
        }
      }
      if (best <= D) break;
    }
    res.result.triangulation = std::move(t);
  } else {
    // A shared vertex is a minimum iff it is one in every region around it. The regions that
    // can give it a lower neighbour (an OrderK or fixed edge to a vertex at most as high, both
    // in the region) decide it: none, it is a minimum in every triangulation (counted in the
    // bound); one, that region counts it alone (exactly); several, no region counts it in the
    // lower-bound mode and every one does in the upper-bound mode.
    const std::vector<double>& z = domain.z();
    std::vector<std::vector<int>> low(n);  // neighbours at most as high
    const auto note = [&](int a, int b) {
      if (z[static_cast<std::size_t>(b)] <= z[static_cast<std::size_t>(a)]) low[static_cast<std::size_t>(a)].push_back(b);
      if (z[static_cast<std::size_t>(a)] <= z[static_cast<std::size_t>(b)]) low[static_cast<std::size_t>(b)].push_back(a);
    };
    for (std::size_t e = 0; e < ok.edge_count(); ++e) {
      const auto [a, b] = ok.edge(e);
      note(a, b);
    }
    for (const auto& [a, b] : fixed) note(a, b);
    std::vector<int> killers(n, 0), owner(n, -1), stamp(n, -1);
    for (std::size_t i = 0; i < regions.size(); ++i) {
      const Region& r = regions[i];
      std::vector<int> vs = r.boundary;
      for (const auto& c : r.components) vs.insert(vs.end(), c.vertices.begin(), c.vertices.end());
      for (const int v : vs) stamp[static_cast<std::size_t>(v)] = static_cast<int>(i);
      std::sort(vs.begin(), vs.end());
      vs.erase(std::unique(vs.begin(), vs.end()), vs.end());
      for (const int v : vs) {
        if (!shared[static_cast<std::size_t>(v)]) continue;
        const auto& l = low[static_cast<std::size_t>(v)];
        if (std::any_of(l.begin(), l.end(), [&](int u) { return stamp[static_cast<std::size_t>(u)] == static_cast<int>(i); })) {
          ++killers[static_cast<std::size_t>(v)];
          owner[static_cast<std::size_t>(v)] = static_cast<int>(i);
        }
      }
    }
    double lb = 0;
    for (std::size_t v = 0; v < n; ++v) {
      if (killers[v] != 1) owner[v] = -1;
      lb += shared[v] && killers[v] == 0;
    }
    cx.owner = &owner;
    cx.nd = Context::Nd::MinimaLower;
    const std::vector<RegionOut> lo = solve_regions(cx, in, options);
    if (!join_regions(lo, t, options)) return fail();
    for (const RegionOut& o : lo) lb += o.value;
    res.lower_bound = lb;
    // Upper bound: the better of that triangulation and the upper-bound mode's, then improved
    // region by region: a region around a shared minimum is solved again with the others
    // fixed (its vertices that are killed outside it count nothing) and kept when the total
    // drops. kills[v] counts, over the regions, the edges at v to a vertex at most as high.
    cx.nd = Context::Nd::MinimaUpper;
    std::vector<RegionOut> cur = solve_regions(cx, in, options);
    Triangulation t2;
    if (!join_regions(cur, t2, options) || local_minima(domain, t2).size() >= local_minima(domain, t).size())
      cur = lo;
    const auto region_kills = [&](const RegionOut& o) {
      std::vector<Edge> es;
      for (const auto& tr : o.triangles)
        for (int e = 0; e < 3; ++e) es.push_back(sorted_edge(tr[static_cast<std::size_t>(e)], tr[static_cast<std::size_t>((e + 1) % 3)]));
      std::sort(es.begin(), es.end());
      es.erase(std::unique(es.begin(), es.end()), es.end());
      std::vector<std::pair<int, int>> k;  // (vertex, edges down from it), sorted, with repeats
      for (const auto& [a, b] : es) {
        if (z[static_cast<std::size_t>(b)] <= z[static_cast<std::size_t>(a)]) k.emplace_back(a, 1);
        if (z[static_cast<std::size_t>(a)] <= z[static_cast<std::size_t>(b)]) k.emplace_back(b, 1);
      }
      std::sort(k.begin(), k.end());
      return k;
    };
    std::vector<int> kills(n, 0);
    std::vector<std::vector<int>> verts(regions.size());
    for (std::size_t i = 0; i < regions.size(); ++i) {
      for (const auto& [v, one] : region_kills(cur[i])) kills[static_cast<std::size_t>(v)] += one;
      verts[i] = regions[i].boundary;
      for (const auto& c : regions[i].components) verts[i].insert(verts[i].end(), c.vertices.begin(), c.vertices.end());
      std::sort(verts[i].begin(), verts[i].end());
      verts[i].erase(std::unique(verts[i].begin(), verts[i].end()), verts[i].end());
    }
    std::vector<char> given(n, 0);
    cx.given = &given;
    cx.nd = Context::Nd::MinimaGiven;
    for (int pass = 0; pass < 3; ++pass) {
      bool improved = false;
      for (std::size_t i = 0; i < regions.size(); ++i) {
        const auto& vs = verts[i];
        if (!std::any_of(vs.begin(), vs.end(), [&](int v) {
              return shared[static_cast<std::size_t>(v)] && killers[static_cast<std::size_t>(v)] > 0 &&
                     kills[static_cast<std::size_t>(v)] == 0;
            }))
          continue;
        const auto old_k = region_kills(cur[i]);
        const auto here = [](const std::vector<std::pair<int, int>>& k, int v) {
          const auto [a, b] = std::equal_range(k.begin(), k.end(), std::pair<int, int>{v, 1});
          return static_cast<int>(b - a);
        };
        for (const int v : vs) given[static_cast<std::size_t>(v)] = kills[static_cast<std::size_t>(v)] - here(old_k, v) > 0;
        RegionOut o = solve_region(cx, in[i]);
        if (!o.found) continue;
        const auto new_k = region_kills(o);
        int delta = 0;
        for (const int v : vs) {
          const int before = kills[static_cast<std::size_t>(v)];
          const int after = before - here(old_k, v) + here(new_k, v);
          delta += (after == 0) - (before == 0);
        }
        if (delta >= 0) continue;
        for (const int v : vs)
          kills[static_cast<std::size_t>(v)] += here(new_k, v) - here(old_k, v);
        cur[i] = std::move(o);
        improved = true;
      }
      if (!improved) break;
    }
    Triangulation t3;
    if (join_regions(cur, t3, options) && local_minima(domain, t3).size() <= local_minima(domain, t).size())
      t = std::move(t3);
    res.result.triangulation = std::move(t);
  }
  res.result.found = true;
  res.result.value = nondecomposable_value(measure, domain, res.result.triangulation);
  res.proven_optimal = res.result.value == res.lower_bound;
  res.status = DomainSolveResult::Status::Found;
  return res;
}

DomainSolveResult solve_domain_pairs(const Domain& domain, const OrderK& ok, int k,
                                     const PairMeasure& m, const DomainSolveOptions& options) {
  if (!m.cost) throw InputError("measure '" + m.name + "' has no cost function");
  if (m.needs_z && !domain.has_z())
    throw InputError("measure '" + m.name + "' needs elevations (z) and the input has none");
  k = check_domain_input(domain, ok, k);
  DomainSolveResult res;
  if (domain.is_simple_polygon())
    return polygon_result(solve_polygon_pairs(domain, ok, k, m, options.find_lowest_order));
  Context cx(domain.points(), domain.z(), ok, k, decomposable_measure("min-max-order"));
  cx.pm = &m;
  std::vector<Region> regions;
  std::vector<RegionIn> in;
  if (!prepare_regions(domain, cx, regions, in, res, options)) return res;
  const auto fail = [&] {
    res.status = DomainSolveResult::Status::NoTriangulation;
    res.result = {};
    if (options.find_lowest_order) res.result.lowest_order = lowest_domain_order(domain, k, options);
    return res;
  };
  // The triangles each region's triangulations can have on its sides.
  cx.nd = Context::Nd::PairsCollect;
  std::unordered_map<std::uint64_t, std::vector<int>> apexes;
  {
    std::vector<RegionOut> sides = solve_regions(cx, in, options);
    for (RegionOut& o : sides) {
      if (!o.found) return fail();
      for (const auto& [key, apex] : o.side_apex) apexes[key].push_back(apex);
      o = {};
    }
    for (auto& [key, v] : apexes) {
      std::sort(v.begin(), v.end());
      v.erase(std::unique(v.begin(), v.end()), v.end());
    }
  }
  // The bound: every region on the relaxation (Context::Nd::PairsRelax), combined.
  cx.apexes = &apexes;
  cx.nd = Context::Nd::PairsRelax;
  std::vector<RegionOut> cur = solve_regions(cx, in, options);
  Triangulation t;
  if (!join_regions(cur, t, options)) return fail();
  double bound = pair_identity(m.combine);
  for (const RegionOut& o : cur) bound = pair_combine(m.combine, bound, o.value);
  std::vector<RegionOut> relaxed;  // kept for the Lagrangian bound of a Sum
  if (m.combine == Combine::Sum) relaxed = cur;

  // Then that triangulation improved region by region with the others fixed: the local value
  // of a region (its interior edges and the edges between it and its neighbours, each once)
  // is what a change of that region alone changes, so a region's new triangulation is kept
  // when its local value is better (a Sum changes by the difference; a Max or Min does not
  // get worse, as every term that changed is in the better local value).
  const std::size_t R = in.size();
  std::unordered_map<std::uint64_t, std::pair<int, int>> current;
  current.reserve(3 * t.triangles.size());
  const auto place = [&](const std::vector<std::array<int, 3>>& tris, int region, bool add) {
    for (const auto& tr : tris)
      for (int e = 0; e < 3; ++e) {
        const std::uint64_t key = directed_key(tr[static_cast<std::size_t>(e)], tr[static_cast<std::size_t>((e + 1) % 3)]);
        if (add)
          current[key] = {tr[static_cast<std::size_t>((e + 2) % 3)], region};
        else
          current.erase(key);
      }
  };
  for (std::size_t i = 0; i < R; ++i) place(cur[i].triangles, static_cast<int>(i), true);
  const auto local = [&](std::size_t region, const std::vector<std::array<int, 3>>& tris) {
    std::vector<std::pair<std::uint64_t, int>> dir;  // directed edge -> third corner
    dir.reserve(3 * tris.size());
    for (const auto& tr : tris)
      for (int e = 0; e < 3; ++e)
        dir.emplace_back(directed_key(tr[static_cast<std::size_t>(e)], tr[static_cast<std::size_t>((e + 1) % 3)]),
                         tr[static_cast<std::size_t>((e + 2) % 3)]);
    std::sort(dir.begin(), dir.end());
    double v = pair_identity(m.combine);
    for (const auto& [key, c] : dir) {
      const int a = static_cast<int>(key >> 32), b = static_cast<int>(key & 0xffffffffu);
      const std::uint64_t rev = directed_key(b, a);
      const auto it = std::lower_bound(dir.begin(), dir.end(), std::pair<std::uint64_t, int>{rev, INT_MIN});
      int d = -1;
      if (it != dir.end() && it->first == rev) {
        if (a > b) continue;  // an edge inside the region: once
        d = it->second;
      } else if (const auto f = current.find(rev); f != current.end() && f->second.second != static_cast<int>(region)) {
        d = f->second.first;
      } else {
        continue;  // the domain's boundary
      }
      v = pair_combine(m.combine, v, m.cost(QuadView{&cx.pts, &cx.z, a, b, c, d}));
    }
    return v;
  };
  const auto neighbours = [&](std::size_t region) {
    std::vector<std::size_t> out;
    for (const auto& tr : cur[region].triangles)
      for (int e = 0; e < 3; ++e) {
        const auto f = current.find(directed_key(tr[static_cast<std::size_t>((e + 1) % 3)], tr[static_cast<std::size_t>(e)]));
        if (f != current.end() && f->second.second != static_cast<int>(region))
          out.push_back(static_cast<std::size_t>(f->second.second));
      }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  };
  std::vector<double> value(R);
  for (std::size_t i = 0; i < R; ++i) value[i] = local(i, cur[i].triangles);
  // A triangle region has one triangulation: nothing to re-solve.
  const auto fixed_region = [&](std::size_t i) {
    return in[i].components->empty() && in[i].boundary->size() == 3;
  };
  cx.nd = Context::Nd::PairsGiven;
  cx.current = &current;
  const auto improve = [&](std::size_t i) {
    if (fixed_region(i)) return false;
    RegionOut o = solve_region(cx, in[i]);
    if (!o.found) return false;
    const double v = local(i, o.triangles);
    if (!pair_better(m.sense, v, value[i])) return false;
    place(cur[i].triangles, static_cast<int>(i), false);
    place(o.triangles, static_cast<int>(i), true);
    cur[i] = std::move(o);
    value[i] = v;
    return true;
  };
  if (m.combine != Combine::Sum) {
    // Only the regions at the extreme value matter: those re-solved while that improves.
    for (int round = 0; round < 16; ++round) {
      double worst = pair_identity(m.combine);
      for (const double v : value) worst = pair_combine(m.combine, worst, v);
      bool improved = false;
      for (std::size_t i = 0; i < R; ++i) {
        if (value[i] != worst || !improve(i)) continue;
        improved = true;
        for (const std::size_t j : neighbours(i)) value[j] = local(j, cur[j].triangles);
      }
      if (!improved) break;
    }
  } else {
    // Every region, then those next to a region that changed, a few rounds.
    std::vector<char> dirty(R, 1);
    for (int round = 0; round < 4; ++round) {
      bool improved = false;
      for (std::size_t i = 0; i < R; ++i) {
        if (!dirty[i]) continue;
        dirty[i] = 0;
        if (!improve(i)) continue;
        improved = true;
        for (const std::size_t j : neighbours(i)) {
          value[j] = local(j, cur[j].triangles);  // its side terms changed with region i
          dirty[j] = 1;
        }
      }
      if (!improved) break;
    }
  }
  cx.current = nullptr;
  if (!join_regions(cur, t, options)) return fail();
  res.result.triangulation = std::move(t);
  res.result.found = true;
  res.result.value = pair_measure_value(m, domain, res.result.triangulation);
  if (m.combine == Combine::Sum && res.result.value != bound) {
    // A tighter bound for a Sum: Lagrangian relaxation of "both sides of an edge see the same
    // triangles". With multipliers lambda, the carrier side of a - b takes the best of
    // cost(x, y) + lambda(y) over y across, and the other side, with its own third corner y',
    // -lambda(y'): when y = y' that is the real term, so every lambda gives a bound; the best
    // over the steps is kept. A subgradient step moves lambda where the two sides disagree
    // (y != y' in the relaxation's solution); only the regions next to a changed multiplier
    // are solved again.
    std::unordered_map<std::uint64_t, std::vector<double>> lambda;
    std::vector<RegionOut> rel = std::move(relaxed);
    cx.nd = Context::Nd::PairsRelax;
    cx.lambda = &lambda;
    const double dir = m.sense == Sense::Minimize ? 1.0 : -1.0;  // ascent for a lower bound
    // Polyak's step: the gap to the best value known over the squared subgradient.
    double at_lambda = bound;  // the relaxation's value at the current multipliers
    for (int iter = 0; iter < options.pair_bound_rounds && res.result.value != bound; ++iter) {
      std::unordered_map<std::uint64_t, std::pair<int, int>> sol;  // directed edge -> (apex, region)
      for (std::size_t i = 0; i < R; ++i)
        for (const auto& tr : rel[i].triangles)
          for (int e = 0; e < 3; ++e)
            sol[directed_key(tr[static_cast<std::size_t>(e)], tr[static_cast<std::size_t>((e + 1) % 3)])] = {
                tr[static_cast<std::size_t>((e + 2) % 3)], static_cast<int>(i)};
      std::vector<char> dirty(R, 0);
      bool any = false;
      struct Move {
        std::vector<double>* lam;
        std::size_t up, down;
      };
      std::vector<Move> moves;
      for (const auto& [key, ys] : apexes) {
        const int a = static_cast<int>(key >> 32), b = static_cast<int>(key & 0xffffffffu);
        // key = a -> b; the carrier is the side whose other side has fewer triangles.
        const auto rev = apexes.find(directed_key(b, a));
        if (rev == apexes.end()) continue;
        const std::size_t mine = ys.size(), theirs = rev->second.size();
        if (theirs > mine || (theirs == mine && a > b)) continue;  // a -> b does not carry
        const auto xa = sol.find(key), yb = sol.find(directed_key(b, a));
        if (xa == sol.end() || yb == sol.end() || cx.on_boundary(a, b)) continue;
        const std::vector<int>& Y = rev->second;  // the triangles across a -> b
        std::vector<double>& lam = lambda[directed_key(b, a)];
        if (lam.empty()) lam.assign(Y.size(), 0.0);
        std::size_t ia = 0;
        double best = 0;
        for (std::size_t i = 0; i < Y.size(); ++i) {
          const double v = m.cost(QuadView{&cx.pts, &cx.z, a, b, xa->second.first, Y[i]}) + lam[i];
          if (i == 0 || pair_better(m.sense, v, best)) best = v, ia = i;
        }
        const auto ib = std::lower_bound(Y.begin(), Y.end(), yb->second.first);
        if (ib == Y.end() || *ib != yb->second.first || static_cast<std::size_t>(ib - Y.begin()) == ia) continue;
        moves.push_back({&lam, ia, static_cast<std::size_t>(ib - Y.begin())});
        dirty[static_cast<std::size_t>(xa->second.second)] = dirty[static_cast<std::size_t>(yb->second.second)] = 1;
        any = true;
      }
      if (!any) break;
      // On the grid of 2^-10: with integer costs every sum is then exact in doubles.
      const double grid = 1.0 / 1024;
      const double step = std::max(grid, std::floor(std::fabs(at_lambda - res.result.value) /
                                                    (2.0 * static_cast<double>(moves.size())) / grid) * grid);
      for (const Move& mv : moves) {
        (*mv.lam)[mv.up] += dir * step;
        (*mv.lam)[mv.down] -= dir * step;
      }
      std::vector<RegionIn> todo;
      for (std::size_t i = 0; i < R; ++i)
        if (dirty[i]) todo.push_back(in[i]);
      std::vector<RegionOut> again = solve_regions(cx, todo, options);
      // Feasibility does not depend on the multipliers; should a re-solve fail anyway, the
      // regions would mix two multiplier states, which bounds nothing: stop.
      if (std::any_of(again.begin(), again.end(), [](const RegionOut& o) { return !o.found; }))
        break;
      for (std::size_t x = 0; x < todo.size(); ++x)
        rel[static_cast<std::size_t>(todo[x].id)] = std::move(again[x]);
      double b2 = pair_identity(m.combine);
      for (const RegionOut& o : rel) b2 = pair_combine(m.combine, b2, o.value);
      at_lambda = b2;
      if (pair_better(m.sense, bound, b2)) bound = b2;  // the tighter of the two
    }
    cx.lambda = nullptr;
    // The built-in max-convex-edges counts: its optimum is an integer (and the sums above are
    // exact: 0/1 costs, multipliers on the grid).
    if (m.integral) bound = std::floor(bound);
  }
  // One triangle: no interior edge in any triangulation, the value is m.no_edge_value.
  res.lower_bound = res.result.triangulation.triangles.size() == 1 ? res.result.value : bound;
  res.proven_optimal = res.result.value == res.lower_bound;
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
