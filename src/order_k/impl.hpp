// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The order-k structure's internal state (OrderK's implementation), shared by the files of
// src/order_k/: the build's types, the arrays the queries read, and the exact predicates on
// internal indices. Not installed.
//
// The order-k Delaunay structure: Silveira & van Kreveld, Section 2 (Lemmas 1-3), without the
// general-position assumption.
//
// Notation. For a pair (a, b) and a point w off the line ab, s(w) is the position of the centre
// of the circle through a, b, w along the normal of ab, in units of |ab|:
//     s(w) = ((w - a) . (w - b)) / cross(b - a, w - a).
// The circles through a and b form a pencil C(s). A point w left of a->b lies strictly inside
// C(s) iff s > s(w); a point right of it iff s < s(w); a point on the line ab outside the
// segment is never inside, a point on the open segment always. So the number of points inside
// C(s) is count(s) = #{left w: s(w) < s} + #{right w: s(w) > s}.
//  - The order-k triangles (a, b, x) on the left are the x with count(s(x)) <= k and
//    triangle (a, b, x) empty; only left points with fewer than k + 1 left points of smaller s
//    qualify (Lemma 2). Emptiness only involves those earlier left points.
//  - Lemma 1: with x1 the left point of least s and y1 the right point of largest s, (a, b) is
//    useful at order k iff count(s(x1)) <= k and count(s(y1)) <= k (a side without points
//    imposes nothing: hull edges). Its useful order is the larger of the two counts.
//  - Fixed edges are Delaunay edges crossed by no useful edge: every useful non-Delaunay edge
//    walks through the Delaunay triangulation and marks the edges it crosses with its useful
//    order.
//
// Locality (what makes it near-linear). Each pair (a, b) is evaluated by a best-first search
// over the Delaunay triangulation from a and b, in increasing s on each side, that stops once
// K + 1 points (and their possible ties) are expanded on each side: every point of a closed
// disk of the pencil holding at most K points is among those, and the points of a closed disk
// induce a connected subgraph of the Delaunay triangulation. The pairs themselves are found
// from the circles the evaluations report: each circle through a, b, x holding at most K points
// makes (a, x) and (b, x) pairs to evaluate. Seen from a, the circles through a holding at most
// K points are the lines of the <= K levels of the plane inverted at a, and each level is a
// connected chain of such moves, so starting from the Delaunay edges every pair of order <= K
// is met. The work is O(K) expansions per pair, O(K n) pairs.
//
// Evaluation on a's neighbourhood (the fast path). All pairs (a, b) of one a are evaluated in a
// row, so the points within a few Delaunay hops of a are gathered once, breadth-first, into flat
// arrays (coordinates relative to a), and each pencil computes its keys there, two at a time,
// hop layer by hop layer, instead of by a graph search with a heap. It stops at the first hop
// d >= hop(b) + 1 whose layer has no point in the closed disk of the pencil that bounds what
// the counts need (evaluate_local gives the argument); when no d up to K + 4 (or a size cap)
// qualifies, the graph search evaluates the pencil. The keys and their error bounds are the
// same floating-point values either way, and the counts, triangles and orders computed from
// them are exact, so both give the same answers; the only order-dependent output, the
// order among third points on one circle (tied in the sweep), is left to the graph search:
// a pencil whose sorted third points have a tie is evaluated again by it.
//
// Parallel build (threads > 1). The pair evaluations of each point depend only on its partner
// set, the least set closed under the rule above, so they can be split: the Hilbert order is
// cut into one contiguous chunk per thread, and each worker runs the sequential loop over its
// chunk with its own scratch and output, keeping the pairs (u, v) whose u lies in a later chunk
// instead of losing them. A sequential repair pass then takes those pairs in increasing u and
// evaluates the ones u's worker did not (with the partners and pairs they lead to, to closure;
// every pair they report is of a later point, repaired in turn). Every partner set then equals
// the sequential build's, so the structure is identical for every thread count. On random
// points each worker finds almost every pair by itself (a point's pairs are connected from its
// Delaunay edges, see above): the repair is a few points. The chunks' results are merged into
// the global arrays in parallel, in pieces of consecutive points, each into its own range.
// The other phases of the build run on the same threads, except the CGAL insertion: the Hilbert
// sort (its quarters), the arrays read from the finished triangulation (circulations only read
// it), the Delaunay edge flags (each point marks its own edges) and the crossing walks (each
// only lowers entries of `cross` by an atomic minimum, so their order does not matter).
//
// Restricted build (OrderK::for_polygon). For a simple polygon only its root edge (the polygon
// solvers' first chord) and the diagonals reached from it and from the Delaunay diagonals
// (through the triangles on each chord's inner side) are evaluated, in rounds of a worklist,
// each by the graph search: see build_restricted.cpp for why that is complete
// for the polygon solvers and independent of the thread count.
//
// Exactness. s is computed in double together with an error bound; whenever two intervals
// overlap or an orientation is uncertain, CGAL's exact filtered predicates decide. No epsilon
// decides anything.
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <new>
#include <optional>
#include <vector>

#include "../detail/threads.hpp"
#include "hodt/error.hpp"
#include "hodt/order_k.hpp"
#include "phases.hpp"

namespace hodt::detail {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using CPoint = Kernel::Point_2;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, Kernel>;
using Fb = CGAL::Triangulation_face_base_with_info_2<int, Kernel>;  // index in delaunay_out
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using DT = CGAL::Delaunay_triangulation_2<Kernel, Tds>;

// Orders are stored as int32 ("--k inf" on a large input means K = n - 3).
using Order = std::int32_t;
constexpr Order kNone = std::numeric_limits<Order>::max();  // "none <= K" / "crossed by nothing"

// A point of the local set seen from a pair (a, b).
struct PencilPoint {
  double s;    // circle parameter (approximate)
  double err;  // |s - exact s| <= err (infinity when unknown)
  int w;       // internal index
};

inline double abs_(double v) {
  return std::fabs(v);
}
// The floating-point filters bound the rounding error of products relative to their size;
// a product that underflows (subnormal or zero) has an absolute error of up to 2^-1075 instead.
// Every filter adds this much to its bound, far above those errors and far below any nonzero
// product of normal-scale coordinates (the build scales the points to unit size by a power of
// two when that is exact: see OrderKImpl::build), so that only such products go to the exact
// predicates.
constexpr double kUnderflow = 1e-300;

// The allocator of the edge arrays: resize() leaves new elements uninitialised, since the merge
// of a parallel build writes every one of them, each worker its own range, and a zero fill
// first would touch all their pages a second time, on one thread.
template <class T>
struct NoInit : std::allocator<T> {
  using value_type = T;
  template <class U>
  struct rebind {
    using other = NoInit<U>;
  };
  NoInit() = default;
  template <class U>
  NoInit(const NoInit<U>&) noexcept {}
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
  template <class U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
};
template <class T>
using Array = std::vector<T, NoInit<T>>;

struct PolygonRestriction;

struct OrderKImpl {
  int n = 0;
  int max_k = 0;
  std::vector<Point2> input_points;  // input order
  std::vector<Point2> P;             // internal (Hilbert) order (during the build only)
  std::vector<CPoint> CP;            // the same, as CGAL points (during the build only)
  std::vector<int> to_input;         // internal -> input index
  std::vector<int> to_internal;      // input -> internal index

  // Delaunay adjacency (internal indices), CSR (during the build only).
  std::vector<int> adj_begin, adj;

  // Edges, CSR by lower internal endpoint; edge e = (from[e], to[e]), from < to internally.
  std::vector<std::size_t> edge_begin;  // size n + 1
  Array<int> from, to;
  Array<Order> useful;              // useful order, kNone when > K
  std::vector<Order> cross;         // least useful order of a crossing edge, kNone when none
  std::vector<std::uint8_t> is_dt;  // Delaunay edge (during the build only)
  // Third points: entries [tri_begin[2e], tri_begin[2e+1]) left of from->to,
  // [tri_begin[2e+1], tri_begin[2e+2]) right of it. Third point indices are INPUT indices.
  Array<std::size_t> tri_begin;
  Array<ThirdPoint> third;

  OrderKStats stats;  // stats.triangles: counted on the first stats() call (count_triangles)
  mutable std::once_flag triangles_counted;
  DelaunayTriangulation delaunay_out;  // the Delaunay triangulation built, in input indices
  // Full build: per half-edge h = 3t + i of delaunay_out (triangles[t][i] ->
  // triangles[t][(i + 1) % 3]), the opposite half-edge (-1 on the hull) and its stored edge
  // (what FixedEdgePartition needs, found here from CGAL's face links and internal indices).
  std::vector<int> dt_twin;
  std::vector<std::uint32_t> dt_edge;

  // Restricted build (OrderK::for_polygon): the polygon it was built for, and during the
  // build its state (null otherwise).
  bool restricted = false;
  std::vector<int> polygon_boundary;  // restricted: the cycle it was built for
  std::unique_ptr<PolygonRestriction> poly;

  // Integer inputs (grids, terrains): when every coordinate is an integer multiple of one
  // power of two 2^q with a quotient below 2^24 in magnitude, IP holds the quotients (internal
  // order, during the build only) and the exact predicates below are decided in 64- and
  // 128-bit integers on them (set_integer_coordinates): the same signs as CGAL's, without its
  // multiprecision fallback on the many exactly cocircular quadruples of a grid.
  bool exact_int = false;
  std::vector<std::array<std::int32_t, 2>> IP;
  void set_integer_coordinates();

  // ---- exact predicates on internal indices ----
  int orient_exact(int i, int j, int l) const {
    if (exact_int) {
      const auto &p = IP[i], &q = IP[j], &r = IP[l];
      // differences below 2^25, products below 2^50: exact in int64
      const std::int64_t d =
          std::int64_t{q[0] - p[0]} * (r[1] - p[1]) - std::int64_t{q[1] - p[1]} * (r[0] - p[0]);
      return (d > 0) - (d < 0);
    }
    return static_cast<int>(CGAL::orientation(CP[i], CP[j], CP[l]));
  }
  // Sign of w against the circle through a, b, x (x off line ab): +1 strictly inside.
  int inside_exact(int a, int b, int x, int w) const {
    const int o = orient_exact(a, b, x);
    if (exact_int) return o * side_of_oriented_circle_int(a, b, x, w);
    return o * static_cast<int>(CGAL::side_of_oriented_circle(CP[a], CP[b], CP[x], CP[w]));
  }
  // CGAL::side_of_oriented_circle (side_of_oriented_circleC2's formula) exactly on IP: the
  // 2 x 2 entries are below 2^52 in magnitude, the determinant below 2^104.
  int side_of_oriented_circle_int(int pi, int qi, int ri, int ti) const {
    const std::int64_t px = IP[pi][0], py = IP[pi][1], qx = IP[qi][0], qy = IP[qi][1];
    const std::int64_t rx = IP[ri][0], ry = IP[ri][1], tx = IP[ti][0], ty = IP[ti][1];
    const std::int64_t qpx = qx - px, qpy = qy - py, rpx = rx - px, rpy = ry - py;
    const std::int64_t tpx = tx - px, tpy = ty - py;
    const std::int64_t m00 = qpx * tpy - qpy * tpx, m01 = tpx * (tx - qx) + tpy * (ty - qy);
    const std::int64_t m10 = qpx * rpy - qpy * rpx, m11 = rpx * (rx - qx) + rpy * (ry - qy);
    const __int128 d = static_cast<__int128>(m00) * m11 - static_cast<__int128>(m01) * m10;
    return (d > 0) - (d < 0);
  }
  // Orientation with a floating-point filter first.
  [[gnu::noinline]] int orient_exact_cold(int i, int j, int l) const {
    return orient_exact(i, j, l);
  }
  [[gnu::always_inline]] int orient(int i, int j, int l) const {
    const Point2 &p = P[i], &q = P[j], &r = P[l];
    const double t1 = (q.x - p.x) * (r.y - p.y), t2 = (q.y - p.y) * (r.x - p.x);
    const double d = t1 - t2, e = 4e-16 * (abs_(t1) + abs_(t2)) + kUnderflow;
    if (d > e) return 1;
    if (d < -e) return -1;
    return orient_exact_cold(i, j, l);
  }

  // restricted_build: the pairs of a polygon only (cycle_nb and is_diagonal set).
  void build(const std::vector<Point2>& points, int K, unsigned threads, bool restricted_build);
  void build_restricted(int K, unsigned threads);  // from cycle_nb and is_diagonal
  // Edge e with third point c (internal) is where triangles() reports the triangle: its first
  // side among (p, q), (p, r), (q, r), p < q < r internal, that lists it (always (p, q) in a
  // full build, where every side of an empty order-<=K triangle lists it; in a restricted
  // one, only the sides it is on the inner side of do).
  bool reports_triangle(std::size_t e, int c) const {
    const int f = from[e], t = to[e];
    if (c > t) return true;  // e = (p, q)
    if (!restricted) return false;
    const auto lists = [this](int u, int v, int x) {  // u < v internal
      const auto e2 = find_internal(u, v);
      if (!e2) return false;
      const int xi = to_input[x];
      for (std::size_t i = tri_begin[2 * *e2]; i < tri_begin[2 * *e2 + 2]; ++i)
        if (third[i].c == xi) return true;
      return false;
    };
    if (c > f) return !lists(f, c, t);          // e = (p, r)
    return !lists(c, f, t) && !lists(c, t, f);  // e = (q, r)
  }
  // Empty triangles of order <= K, each once (at the side that reports it).
  std::size_t count_triangles() const;
  void build_parallel(int K, unsigned threads, int chunks);
  void build_delaunay(DT& dt, std::vector<DT::Vertex_handle>& vh,
                      std::vector<DT::Face_handle>& faces, tbb::task_arena& arena);
  void mark_delaunay_edges(const DT& dt, const std::vector<DT::Face_handle>& faces,
                           tbb::task_arena& arena);
  void mark_crossings(const DT& dt, const std::vector<DT::Vertex_handle>& vh,
                      tbb::task_arena& arena);
  void walk_crossings(const DT& dt, const std::vector<DT::Vertex_handle>& vh, std::size_t e);
  std::optional<std::size_t> find_internal(int a, int b) const;  // a < b internal
};

// The state of a restricted build (OrderK::for_polygon; see build_restricted.cpp): the
// polygon's cycle, the caller's diagonal test and the exact tests built on them.
struct PolygonRestriction {
  explicit PolygonRestriction(const OrderKImpl& impl) : I(impl) {}
  const OrderKImpl& I;
  // The two cycle neighbours of each input point (-1: none), the diagonal test, and (internal
  // indices) each vertex's neighbours along the cycle counter-clockwise: ring[v] = {previous,
  // next}, {-1, -1} off the cycle; convex[v]: orient(previous, v, next) >= 0 (InCone's case);
  // root: the root edge (polygon_boundary's last and first vertex), lower index first.
  std::vector<int> cycle_nb;
  std::function<bool(int, int)> is_diagonal;
  std::function<void(const DelaunayTriangulation&)> on_delaunay;
  std::vector<std::array<int, 2>> ring;
  std::vector<std::uint8_t> convex;
  std::array<int, 2> root{-1, -1};
  // Position of each point along polygon_boundary (internal indices; -1 off the cycle).
  std::vector<int> cycle_pos;
  // x is on the inner side of the chord (a, b) as the polygon solvers read it: the side of
  // the sub-polygon p_s, ..., p_t (s < t the chord's positions; the whole polygon for the root
  // edge), the side away from the root edge. A triangle (a, b, x) inside the polygon is on
  // that side iff s < pos(x) < t; the solvers read no other triangle of a chord, so only
  // these lead to further chords. Points off the cycle are taken on either side.
  bool inner_third(int a, int b, int x) const {
    const int pa = cycle_pos[a], pb = cycle_pos[b], px = cycle_pos[x];
    if (px < 0 || pa < 0 || pb < 0) return true;
    return std::min(pa, pb) < px && px < std::max(pa, pb);
  }
  bool cycle_ccw = true;  // polygon_boundary runs counter-clockwise
  // The side of a -> b (0 left, 1 right) that holds the chord's inner side: the sub-polygon
  // p_s, ..., p_t (s < t), closed by p_t -> p_s, turns like the cycle, so it lies right of
  // p_s -> p_t on a counter-clockwise cycle. -1 when an end is off the cycle.
  int inner_side(int a, int b) const {
    const int pa = cycle_pos[a], pb = cycle_pos[b];
    if (pa < 0 || pb < 0) return -1;
    return cycle_ccw == (pa < pb) ? 1 : 0;
  }
  // The segment from vertex v toward w leaves v strictly into the polygon's interior (the open
  // cone of its interior angle; O'Rourke's InCone). Every diagonal vw does, so this exact test
  // only rejects segments that are not diagonals before the caller's test is asked.
  bool in_cone(int v, int w) const {
    const auto [p, q] = ring[v];
    if (p < 0) return true;  // not a boundary vertex: no cone
    if (convex[v]) return I.orient(v, w, p) > 0 && I.orient(w, v, q) > 0;
    return !(I.orient(v, w, q) >= 0 && I.orient(w, v, p) >= 0);
  }
  // (a, b) is a boundary edge (then inside_pair takes it only when it is the root edge).
  bool boundary_pair(int a, int b) const { return ring[a][0] == b || ring[a][1] == b; }
  bool is_root(int a, int b) const {
    return std::min(a, b) == root[0] && std::max(a, b) == root[1];
  }
  // (a, b) may be the root edge or a diagonal (the cheap exact necessary conditions).
  bool maybe_inside(int a, int b) const {
    if (boundary_pair(a, b)) return is_root(a, b);
    return in_cone(a, b) && in_cone(b, a);
  }
  // (a, b) (internal indices) is the root edge or a diagonal of the polygon.
  bool inside_pair(int a, int b) const {
    if (boundary_pair(a, b)) return is_root(a, b);
    if (!in_cone(a, b) || !in_cone(b, a)) return false;
    return is_diagonal(I.to_input[a], I.to_input[b]);
  }
};

}  // namespace hodt::detail
