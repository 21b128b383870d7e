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
// each by the graph search: see "Restricted build" below for why that is complete
// for the polygon solvers and independent of the thread count.
//
// Exactness. s is computed in double together with an error bound; whenever two intervals
// overlap or an orientation is uncertain, CGAL's exact filtered predicates decide. No epsilon
// decides anything.
#include "hodt/order_k.hpp"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/algorithm.h>
#include <sys/mman.h>
#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
#include <tbb/parallel_reduce.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <new>
#include <numeric>
#include <string>
#include <type_traits>

#include "hodt/error.hpp"
#include "order_k/phases.hpp"

namespace hodt {

using namespace detail;  // the phase counters' names (order_k/phases.hpp)

namespace {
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

inline double abs_(double v) { return std::fabs(v); }
// The floating-point filters bound the rounding error of products relative to their size;
// a product that underflows (subnormal or zero) has an absolute error of up to 2^-1075 instead.
// Every filter adds this much to its bound, far above those errors and far below any nonzero
// product of normal-scale coordinates (the build scales the points to unit size by a power of
// two when that is exact: see Impl::build), so that only such products go to the exact
// predicates.
constexpr double kUnderflow = 1e-300;

class Evaluator;  // evaluates the pencils of one point after another (below)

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

// The threads of an arena for `threads`: more than the process may use would only make oneTBB
// warn.
int arena_threads(unsigned threads) {
  const auto limit =
      tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
  return static_cast<int>(std::min<std::size_t>(threads, std::max<std::size_t>(limit, 1)));
}

// CGAL::hilbert_sort's order (median policy: its shuffle, then the same median splits with
// std::nth_element), on (point, index) records instead of indices into the points, so that a
// comparison reads no other array, and with the quarters of a large range sorted in parallel.
// The splits depend on the comparisons only, so the order is CGAL's for every thread count.
struct HilbertItem {
  double x, y;
  int i;
};
template <int X, bool Up>
struct HilbertLess {  // CGAL's Hilbert_cmp_2<K, X, Up>
  bool operator()(const HilbertItem& p, const HilbertItem& q) const {
    const double a = X == 0 ? p.x : p.y, b = X == 0 ? q.x : q.y;
    return Up ? b < a : a < b;
  }
};
template <int X, bool Up>
HilbertItem* hilbert_split(HilbertItem* begin, HilbertItem* end) {
  HilbertItem* middle = begin + (end - begin) / 2;
  std::nth_element(begin, middle, end, HilbertLess<X, Up>());
  return middle;
}
template <int X, bool UpX, bool UpY>
void hilbert_recurse(HilbertItem* m0, HilbertItem* m4) {
  constexpr int Y = 1 - X;
  if (m4 - m0 <= 1) return;
  HilbertItem* const m2 = hilbert_split<X, UpX>(m0, m4);
  HilbertItem *m1, *m3;
  if (m4 - m0 > 8192) {  // below, tasks cost more than they save
    tbb::parallel_invoke([&] { m1 = hilbert_split<Y, UpY>(m0, m2); },
                         [&] { m3 = hilbert_split<Y, !UpY>(m2, m4); });
    tbb::parallel_invoke([&] { hilbert_recurse<Y, UpY, UpX>(m0, m1); },
                         [&] { hilbert_recurse<X, UpX, UpY>(m1, m2); },
                         [&] { hilbert_recurse<X, UpX, UpY>(m2, m3); },
                         [&] { hilbert_recurse<Y, !UpY, !UpX>(m3, m4); });
    return;
  }
  m1 = hilbert_split<Y, UpY>(m0, m2);
  m3 = hilbert_split<Y, !UpY>(m2, m4);
  hilbert_recurse<Y, UpY, UpX>(m0, m1);
  hilbert_recurse<X, UpX, UpY>(m1, m2);
  hilbert_recurse<X, UpX, UpY>(m2, m3);
  hilbert_recurse<Y, !UpY, !UpX>(m3, m4);
}
void hilbert_sort(std::vector<HilbertItem>& items) {
  CGAL::cpp98::random_shuffle(items.begin(), items.end());  // CGAL::hilbert_sort's first step
  hilbert_recurse<0, false, false>(items.data(), items.data() + items.size());
}

// A power of two that brings the largest coordinate to [1, 2), or 1 when that would not be
// exact for every coordinate (one would become subnormal). Orientation and circle tests are
// invariant under such a scaling, so the build decides everything on the scaled points (P, CP)
// and gets the same answers; the floating-point filters then meet no underflow or overflow on
// inputs of extreme scale (1e-160, 1e200), which would send nearly every decision to the exact
// predicates.
double unit_scale(const std::vector<Point2>& points) {
  double m = 0;
  for (const Point2& p : points) m = std::max({m, std::fabs(p.x), std::fabs(p.y)});
  if (!(m > 0) || !std::isfinite(m)) return 1.0;
  const int e = std::clamp(-std::ilogb(m), -1000, 1000);
  if (e == 0) return 1.0;
  const double s = std::ldexp(1.0, e), inv = std::ldexp(1.0, -e);
  for (const Point2& p : points)
    if ((p.x * s) * inv != p.x || (p.y * s) * inv != p.y) return 1.0;
  return s;
}

}  // namespace

struct OrderK::Impl {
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
  Array<Order> useful;  // useful order, kNone when > K
  std::vector<Order> cross;   // least useful order of a crossing edge, kNone when none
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

  // Restricted build (a simple polygon's pairs only; see build_restricted). During the build:
  // the two cycle neighbours of each input point (-1: none), the diagonal test, and (internal
  // indices) each vertex's neighbours along the cycle counter-clockwise: ring[v] = {previous,
  // next}, {-1, -1} off the cycle; convex[v]: orient(previous, v, next) >= 0 (InCone's case);
  // root: the root edge (polygon_boundary's last and first vertex), lower index first.
  bool restricted = false;
  std::vector<int> polygon_boundary;  // restricted: the cycle it was built for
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
    if (convex[v]) return orient(v, w, p) > 0 && orient(w, v, q) > 0;
    return !(orient(v, w, q) >= 0 && orient(w, v, p) >= 0);
  }
  // (a, b) is a boundary edge (then inside_pair takes it only when it is the root edge).
  bool boundary_pair(int a, int b) const { return ring[a][0] == b || ring[a][1] == b; }
  bool is_root(int a, int b) const { return std::min(a, b) == root[0] && std::max(a, b) == root[1]; }
  // (a, b) may be the root edge or a diagonal (the cheap exact necessary conditions).
  bool maybe_inside(int a, int b) const {
    if (boundary_pair(a, b)) return is_root(a, b);
    return in_cone(a, b) && in_cone(b, a);
  }
  // (a, b) (internal indices) is the root edge or a diagonal of the polygon.
  bool inside_pair(int a, int b) const {
    if (boundary_pair(a, b)) return is_root(a, b);
    if (!in_cone(a, b) || !in_cone(b, a)) return false;
    return is_diagonal(to_input[a], to_input[b]);
  }

  // ---- exact predicates on internal indices ----
  int orient_exact(int i, int j, int l) const {
    return static_cast<int>(CGAL::orientation(CP[i], CP[j], CP[l]));
  }
  // Sign of w against the circle through a, b, x (x off line ab): +1 strictly inside.
  int inside_exact(int a, int b, int x, int w) const {
    const int o = orient_exact(a, b, x);
    return o * static_cast<int>(CGAL::side_of_oriented_circle(CP[a], CP[b], CP[x], CP[w]));
  }
  // Orientation with a floating-point filter first.
  [[gnu::noinline]] int orient_exact_cold(int i, int j, int l) const { return orient_exact(i, j, l); }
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
  void store_point(int a, const Evaluator& ev);  // a's results, appended to the global arrays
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

namespace {

// One side of a pencil: the points whose key (s on the left, -s on the right) is among the
// K + 1 smallest, together with every point that may tie with them, sorted by key. A point w
// of this side is strictly inside C(a, b, x) iff key(w) < key(x) for x on this side, and iff
// key(w) < -key(x) for x on the other side.
struct Side {
  std::vector<PencilPoint> near;  // the K + 1 smallest keys and possible ties, sorted
  std::size_t total = 0;          // number of points on this side (with uncertain ones)
  std::vector<PencilPoint> uncertain;  // s unknown (nearly on the line ab): always exact
};

// The pencil of (a, b): the two sides, and every point met while evaluating it.
struct Pencil {
  Side side[2];  // 0 = left of a->b, 1 = right
  const std::vector<PencilPoint>* frontier[2] = {nullptr, nullptr};  // met, not expanded
};


}  // namespace

// Evaluates the pencil of (a, b) by a best-first search over the Delaunay triangulation: on
// each side, points are expanded in increasing key until K + 1 of them (and every point that
// may tie with the last) are expanded. Every point of a closed disk of the pencil holding at
// most K points has a key among those, and the disk's points induce a connected subgraph of
// the Delaunay triangulation containing a and b; so the search meets all of them, and a count
// over the expanded points that is <= K is exact (see PencilCounter). Points nearly on the
// line ab (key unknown) and points on the open segment (inside every circle) are always
// expanded. Returns the number of points on the open segment ab.
struct Search {
  std::vector<int> mark;  // mark[w] == stamp: met in the current pencil
  int stamp = 0;
  std::vector<PencilPoint> heap[2];
  std::vector<double> hi[2];  // s + err of the expanded points, sorted
  std::vector<int> stack;     // points to expand
};

//
// With only = 0 or 1, only the third points of side `only` are wanted (the restricted build:
// a chord's inner side): the other side is expanded only as far as the counts of side
// `only`'s points need, i.e. up to key -(s - err) of side `only`'s expanded point of least
// s - err (a point x of side `only` has at most the other side's points of key < -s(x) inside
// C(a, b, x)), or K + 1 points, whichever comes first; without that bound (side `only` has no
// expanded point, or has uncertain ones) as far as usual. Side `only` holds the same points
// as with only = -1 (possibly in another order among equal keys: the caller redoes a pencil
// whose third points tie), and the counts of its points are the same: every other-side point
// of key <= -s(x) is connected to a and b inside the closed disk of C(a, b, x), through points
// expanded on either side, so it is met and expanded before that side stops.
static int search_pencil(const OrderK::Impl& I, int a, int b, int K, Search& S, Pencil& pen,
                         int only = -1) {
  HODT_PHASE(kPhaseSearch);
  const std::size_t keep = static_cast<std::size_t>(K) + 1;
  const Point2 &pa = I.P[a], &pb = I.P[b];
  const double bx = pb.x - pa.x, by = pb.y - pa.y;
  const double inf = std::numeric_limits<double>::infinity();
  int on_segment = 0;
  if (++S.stamp == std::numeric_limits<int>::max()) {
    std::fill(S.mark.begin(), S.mark.end(), 0);
    S.stamp = 1;
  }
  const int stamp = S.stamp;
  for (int s = 0; s < 2; ++s) {
    pen.side[s].near.clear();
    pen.side[s].uncertain.clear();
    S.heap[s].clear();
  }
  S.stack.clear();
  S.mark[a] = S.mark[b] = stamp;
  // The heaps are ordered by s - err; a side stops once its next point's s - err exceeds the
  // (K + 1)-th smallest s + err expanded on it (so every possible tie is expanded too).
  auto heap_greater = [](const PencilPoint& p, const PencilPoint& q) {
    return p.s - p.err > q.s - q.err;
  };
  for (int s = 0; s < 2; ++s) S.hi[s].clear();
  auto meet = [&](int w) {
    if (S.mark[w] == stamp) return;
    S.mark[w] = stamp;
    const Point2& pw = I.P[w];
    const double wx = pw.x - pa.x, wy = pw.y - pa.y;
    const double t1 = bx * wy, t2 = by * wx;
    const double D = t1 - t2;
    const double eD = 6e-16 * (abs_(t1) + abs_(t2)) + kUnderflow;
    const double aD = abs_(D);
    if (aD > 2 * eD) {
      const double ux = pw.x - pb.x, uy = pw.y - pb.y;
      const double n1 = wx * ux, n2 = wy * uy;
      const double N = n1 + n2;
      const double eN = 6e-16 * (abs_(n1) + abs_(n2)) + kUnderflow;
      const double inv = 1.0 / aD;
      const double v = N * inv;
      // |v - exact| <= (eN + |v| eD) / (aD - eD) + rounding, with aD - eD >= aD / 2; doubled.
      const double e = 4 * (eN + abs_(v) * eD) * inv + 1e-15 * abs_(v) + 1e-300;
      // (An infinite one: the products overflowed, at mixed extreme scales that no scaling
      // brings to unit size, see unit_scale; decided exactly below.)
      if (e < inf) {
        const int s = D > 0 ? 0 : 1;
        // Once K + 1 points are expanded on this side, their (K + 1)-th smallest s + err only
        // decreases: a point above it is never expanded.
        if (S.hi[s].size() >= keep && v - e > S.hi[s][keep - 1]) return;
        S.heap[s].push_back({v, e, w});
        std::push_heap(S.heap[s].begin(), S.heap[s].end(), heap_greater);
        return;
      }
    }
    const int o = I.orient_exact(a, b, w);
    if (o == 0) {
      // On the line ab: inside every circle of the pencil when strictly between a and b,
      // else in none of them.
      const bool between = (pa.x != pb.x) ? ((pw.x > pa.x) != (pw.x > pb.x))
                                          : ((pw.y > pa.y) != (pw.y > pb.y));
      if (between) {
        ++on_segment;
        S.stack.push_back(w);
      }
      return;
    }
    pen.side[o > 0 ? 0 : 1].uncertain.push_back({0, inf, w});
    S.stack.push_back(w);
  };
  auto expand = [&](int v) {
    for (int q = I.adj_begin[v]; q < I.adj_begin[v + 1]; ++q) meet(I.adj[q]);
  };
  expand(a);
  expand(b);
  for (bool progress = true; progress;) {
    progress = false;
    while (!S.stack.empty()) {
      const int v = S.stack.back();
      S.stack.pop_back();
      expand(v);
      progress = true;
    }
    for (int j = 0; j < 2; ++j) {
      const int s = only < 0 ? j : (j == 0 ? only : 1 - only);
      Side& sd = pen.side[s];
      auto& h = S.heap[s];
      // The other side's bound (see above); +infinity: none.
      double bound = inf;
      if (j == 1 && only >= 0 && !pen.side[only].near.empty() && pen.side[only].uncertain.empty()) {
        double lo = inf;
        for (const auto& p : pen.side[only].near) lo = std::min(lo, p.s - p.err);
        bound = -lo;
      }
      while (!h.empty()) {
        const PencilPoint top = h.front();
        auto& hi = S.hi[s];
        if (hi.size() >= keep && top.s - top.err > hi[keep - 1]) break;
        if (top.s - top.err > bound) break;
        std::pop_heap(h.begin(), h.end(), heap_greater);
        h.pop_back();
        hi.push_back(top.s + top.err);
        for (std::size_t j = hi.size() - 1; j > 0 && hi[j] < hi[j - 1]; --j)
          std::swap(hi[j], hi[j - 1]);
        // insert into `near`, sorted by key
        sd.near.push_back(top);
        for (std::size_t j = sd.near.size() - 1; j > 0 && sd.near[j].s < sd.near[j - 1].s; --j)
          std::swap(sd.near[j], sd.near[j - 1]);
        expand(top.w);
        progress = true;
        if (!S.stack.empty()) break;  // uncertain or on-segment points first
      }
    }
  }
  for (int s = 0; s < 2; ++s) {
    Side& sd = pen.side[s];
    pen.frontier[s] = &S.heap[s];
    // Every point of a side is met when it has at most K of them; otherwise "many".
    sd.total = sd.near.size() < keep && S.heap[s].empty()
                   ? sd.near.size() + sd.uncertain.size()
                   : std::max(keep, sd.near.size() + sd.uncertain.size());
  }
  return on_segment;
}

// The neighbourhood of a point a: every point within h Delaunay hops of a (breadth-first, so
// local index 0 is a and the points of hop h come last), with the coordinates the pencils of
// a use. All pencils (a, b) of a are evaluated on these arrays instead of by a graph search
// (see evaluate_local).
struct Local {
  int a = -1;
  int h = 0;                             // hops gathered
  std::vector<int> id;                   // internal index of each local point
  std::vector<double> X, Y;              // P[w] - P[a], rounded (as search_pencil computes it)
  std::vector<double> PX, PY;            // P[w]
  std::vector<int> layer_end;            // points of hop d: [layer_end[d-1], layer_end[d])
  // stamp[w] == tag: w is local, at index[w]. A fresh tag per start, not a + 1: a point's
  // neighbourhood may be gathered again (the repair pass of a parallel build).
  std::vector<int> stamp, index;
  int tag = 0;
  // per-pencil scratch
  std::vector<double> v, e;   // key and error of each local point
  std::vector<int> cand[2];   // candidates for the near list of each side (see scan_layer)
  void reserve_scratch() {
    const std::size_t need = id.size() + 2;
    if (v.size() >= need) return;
    const std::size_t sz = std::max<std::size_t>(64, 2 * need);
    v.resize(sz);
    e.resize(sz);
    for (int s = 0; s < 2; ++s) cand[s].resize(sz);
  }
  std::vector<PencilPoint> empty;        // frontier of a local evaluation (none needed)

  explicit Local(int n) : stamp(n, 0), index(n, 0) {}

  void add(const OrderK::Impl& I, int w) {
    stamp[w] = tag;
    index[w] = static_cast<int>(id.size());
    const std::size_t j = id.size();
    id.push_back(w);
    const Point2 &p = I.P[w], &pa = I.P[a];
    if (X.size() < j + 2) {  // one spare entry: the keys are computed two at a time
      const std::size_t sz = std::max<std::size_t>(64, 2 * (j + 2));
      X.resize(sz);
      Y.resize(sz);
      PX.resize(sz);
      PY.resize(sz);
    }
    X[j] = p.x - pa.x;
    Y[j] = p.y - pa.y;
    PX[j] = p.x;
    PY[j] = p.y;
  }
  void start(const OrderK::Impl& I, int a_) {
    HODT_PHASE(kPhaseGather);
    a = a_;
    if (++tag == std::numeric_limits<int>::max()) {
      std::fill(stamp.begin(), stamp.end(), 0);
      tag = 1;
    }
    h = 0;
    id.clear();
    layer_end.assign(1, 1);
    add(I, a);
  }
  // Adds hop h + 1, unless that would exceed `cap` points; false then (nothing added).
  bool grow(const OrderK::Impl& I, std::size_t cap) {
    HODT_PHASE(kPhaseGather);
    HODT_EVENT(kEventGrow, 1);
    const int lo = h == 0 ? 0 : layer_end[h - 1], hi = layer_end[h];
    std::size_t extra = 0;
    for (int j = lo; j < hi; ++j) {
      const int w = id[j];
      extra += static_cast<std::size_t>(I.adj_begin[w + 1] - I.adj_begin[w]);
    }
    if (id.size() + extra > cap) {
      // exact check: count the new points
      std::size_t fresh = 0;
      std::vector<int> seen_now;
      for (int j = lo; j < hi; ++j)
        for (int q = I.adj_begin[id[j]]; q < I.adj_begin[id[j] + 1]; ++q) {
          const int u = I.adj[q];
          if (stamp[u] != tag && stamp[u] != -tag) {
            stamp[u] = -tag;
            seen_now.push_back(u);
            ++fresh;
          }
        }
      for (int u : seen_now) stamp[u] = 0;
      if (id.size() + fresh > cap) return false;
    }
    for (int j = lo; j < hi; ++j)
      for (int q = I.adj_begin[id[j]]; q < I.adj_begin[id[j] + 1]; ++q) {
        const int u = I.adj[q];
        if (stamp[u] != tag) add(I, u);
      }
    HODT_EVENT(kEventGathered, id.size() - static_cast<std::size_t>(layer_end.back()));
    layer_end.push_back(static_cast<int>(id.size()));
    ++h;
    return true;
  }
  bool contains(int w) const { return stamp[w] == tag; }
  // Hop of local index j.
  int hop(int j) const {
    int d = 0;
    while (j >= layer_end[d]) ++d;
    return d;
  }
};

// Local outcome of a pencil evaluation.
enum class LocalResult { ok, fail };

// Evaluates the pencil of (a, b) on the neighbourhood L of a (b in L, hop(b) < h), giving the
// same information as search_pencil:
//  - near[s]: every local point of side s with a known key and key - err <= T_s, sorted by key,
//    where T_s is the (K + 1)-th smallest key + err of side s (+infinity with fewer points);
//  - uncertain[s]: the local points of side s whose key is unknown (nearly on the line ab);
//  - the number of points on the open segment ab.
// The keys and errors are computed by the very same floating-point operations as in
// search_pencil. This is complete when no point of the last hop h lies in the closed region
// R_s of side s: the closed disk C(T_s) of the pencil (the side-s half-plane and the closed
// segment when T_s is infinite). R_s holds every side-s point of key <= T_s and every point of
// the open segment; its points induce a connected subgraph of the Delaunay triangulation that
// contains a, so a point of R_s outside L would be reached by a path in R_s leaving L through
// a point of hop h. A point of hop h is outside R_s when it is on side s with key - err > T_s,
// on the other side with key - err > -T_s, or on the line ab outside the closed segment; b
// itself (in every R_s) must have hop < h. When this certificate fails the caller evaluates
// the pencil by the graph search instead.
// Then every side-s point that is not in near[s] or uncertain[s] has key > T_s, which is all
// that the exact counts (PencilCounter) and the visit of the candidates rely on: a point of
// key > T_s is inside a circle only when K + 1 points of near[s] are.
// Two doubles at a time (SSE2 on x86-64), by GCC vector extensions.
using V2d = double __attribute__((vector_size(16)));
using V2i = long long __attribute__((vector_size(16)));
static inline V2d load2(const double* p) {
  V2d v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}
static inline void store2(double* p, V2d v) { __builtin_memcpy(p, &v, sizeof v); }
static inline V2d vabs(V2d x) {
  const V2i mask = {0x7fffffffffffffffLL, 0x7fffffffffffffffLL};
  return reinterpret_cast<V2d>(reinterpret_cast<V2i>(x) & mask);
}
// Inserts h into the sorted k smallest values t[0..k) (t[k-1] = the k-th smallest so far).
static inline void keep_smallest(double* t, std::size_t k, double h) {
  std::size_t i = k - 1;
  while (i > 0 && t[i - 1] > h) {
    t[i] = t[i - 1];
    --i;
  }
  t[i] = h;
}

// One pass of a pencil (a, b) over a layer: the keys of the local points [lo, hi) by the
// operations of search_pencil's `meet`, two points at a time (IEEE double operations, so the
// values are the same), stored in L.v, L.e; and, in the same pass, what the certificate and the
// near lists need, instead of storing per-side bounds and reading them again:
//  - the K + 1 smallest key + err of each side so far (t[s][0..keep), thr[s] = t[s][keep - 1]);
//  - the least key - err of each side in the layer (min_lo) and whether the side has a point;
//  - the candidates of each side: the points whose key - err was <= thr[s] when met. thr[s]
//    only decreases, so every point of key - err <= the final T_s is a candidate, in index
//    order: filtering them by key - err <= T_s gives the same near list as all points would.
//  - whether some point has an unknown side (the caller classifies those exactly; b itself is
//    one, its D being exactly 0).
struct LayerScan {
  double min_lo[2];
  bool has[2];
  bool unsure;
};
[[gnu::always_inline]] static inline LayerScan scan_layer(Local& L, int lo, int hi, double bx,
                                                          double by, double pbx, double pby,
                                                          double* const t[2], std::size_t keep,
                                                          int n_cand[2]) {
  const double* X = L.X.data();
  const double* Y = L.Y.data();
  const double* PX = L.PX.data();
  const double* PY = L.PY.data();
  double* V = L.v.data();
  double* E = L.e.data();
  int* C0 = L.cand[0].data();
  int* C1 = L.cand[1].data();
  int m0 = n_cand[0], m1 = n_cand[1];  // candidates so far
  constexpr double inf = std::numeric_limits<double>::infinity();
  const V2d vbx = {bx, bx}, vby = {by, by}, vpbx = {pbx, pbx}, vpby = {pby, pby};
  const V2d c6 = {6e-16, 6e-16}, c4 = {4.0, 4.0}, c15 = {1e-15, 1e-15}, c300 = {1e-300, 1e-300};
  const V2d cuf = {kUnderflow, kUnderflow};
  const V2d one = {1.0, 1.0}, two = {2.0, 2.0}, zero = {0.0, 0.0}, vinf = {inf, inf};
  const V2i vinfi = reinterpret_cast<V2i>(vinf);
  V2d thr0 = {t[0][keep - 1], t[0][keep - 1]}, thr1 = {t[1][keep - 1], t[1][keep - 1]};
  V2d min0 = vinf, min1 = vinf;
  V2i any0 = {0, 0}, any1 = {0, 0}, unsure = {0, 0};
  // `valid`: the lanes inside [lo, hi) (the second lane of an odd tail is the next point, or
  // the spare entry: its key is computed, and recomputed with its layer, but not used here).
  auto pair = [&](int j, V2i valid) __attribute__((always_inline)) {
    const V2d wx = load2(X + j), wy = load2(Y + j);
    const V2d t1 = vbx * wy, t2 = vby * wx;
    const V2d D = t1 - t2;
    const V2d eD = c6 * (vabs(t1) + vabs(t2)) + cuf;
    const V2d aD = vabs(D);
    const V2d ux = load2(PX + j) - vpbx, uy = load2(PY + j) - vpby;
    const V2d n1 = wx * ux, n2 = wy * uy;
    const V2d N = n1 + n2;
    const V2d eN = c6 * (vabs(n1) + vabs(n2)) + cuf;
    const V2d inv = one / aD;
    const V2d v = N * inv;
    const V2d av = vabs(v);
    const V2d e = c4 * (eN + av * eD) * inv + c15 * av + c300;
    store2(V + j, v);
    store2(E + j, e);
    // A finite error is needed too: products of far-apart and nearly equal coordinates may
    // overflow when no scaling brings them to unit size (Impl::build).
    const V2i sure = (aD > two * eD) & (e < vinf) & valid, left = D > zero;
    const V2i is0 = sure & left, is1 = sure & ~left;
    unsure |= ~sure & valid;
    any0 |= is0;
    any1 |= is1;
    const V2d l = v - e, h = v + e;
    const V2i li = reinterpret_cast<V2i>(l);
    const V2d lo0 = reinterpret_cast<V2d>((li & is0) | (vinfi & ~is0));
    const V2d lo1 = reinterpret_cast<V2d>((li & is1) | (vinfi & ~is1));
    min0 = lo0 < min0 ? lo0 : min0;
    min1 = lo1 < min1 ? lo1 : min1;
    const V2i k0 = is0 & (l <= thr0), k1 = is1 & (l <= thr1);
    C0[m0] = j;
    m0 -= static_cast<int>(k0[0]);
    C0[m0] = j + 1;
    m0 -= static_cast<int>(k0[1]);
    C1[m1] = j;
    m1 -= static_cast<int>(k1[0]);
    C1[m1] = j + 1;
    m1 -= static_cast<int>(k1[1]);
    // A key + err below the threshold (its key - err is then a candidate too): insert it.
    const V2i ins = (is0 & (h < thr0)) | (is1 & (h < thr1));
    if ((ins[0] | ins[1]) != 0) [[unlikely]] {
      for (int q = 0; q < 2; ++q) {
        if (ins[q] == 0) continue;
        const int s = left[q] ? 0 : 1;
        double* ts = t[s];
        if (h[q] < ts[keep - 1]) keep_smallest(ts, keep, h[q]);
      }
      thr0 = V2d{t[0][keep - 1], t[0][keep - 1]};
      thr1 = V2d{t[1][keep - 1], t[1][keep - 1]};
    }
  };
  const V2i all = {-1, -1}, first = {-1, 0};
  int j = lo;
  for (; j + 2 <= hi; j += 2) pair(j, all);
  if (j < hi) pair(j, first);
  n_cand[0] = m0;
  n_cand[1] = m1;
  LayerScan r;
  r.min_lo[0] = min0[1] < min0[0] ? min0[1] : min0[0];
  r.min_lo[1] = min1[1] < min1[0] ? min1[1] : min1[0];
  r.has[0] = (any0[0] | any0[1]) != 0;
  r.has[1] = (any1[0] | any1[1]) != 0;
  r.unsure = (unsure[0] | unsure[1]) != 0;
  return r;
}

static LocalResult evaluate_local(const OrderK::Impl& I, Local& L, int jb, int K, Pencil& pen,
                                  int& on_segment, std::size_t cap, int max_hops) {
  HODT_PHASE(kPhaseCertificate);
  const std::size_t keep = static_cast<std::size_t>(K) + 1;
  const int a = L.a, b = L.id[jb];
  const double bx = L.X[jb], by = L.Y[jb];
  const double pbx = L.PX[jb], pby = L.PY[jb];
  constexpr double inf = std::numeric_limits<double>::infinity();
  double top[2][64];
  double* tp[2] = {top[0], top[1]};
  std::vector<double> big[2];
  if (keep > 64) {
    big[0].resize(keep);
    big[1].resize(keep);
    tp[0] = big[0].data();
    tp[1] = big[1].data();
  }
  for (int s = 0; s < 2; ++s) std::fill(tp[s], tp[s] + keep, inf);
  on_segment = 0;
  for (int s = 0; s < 2; ++s) pen.side[s].uncertain.clear();
  int n_cand[2] = {0, 0};
  const Point2 &pa = I.P[a], &pb = I.P[b];
  const int d0 = std::max(2, L.hop(jb) + 1);
  int d = 0;  // hops processed
  for (;;) {
    if (d == L.h && (d >= max_hops || !L.grow(I, cap))) return LocalResult::fail;
    ++d;
    const int lo = L.layer_end[d - 1], hi = L.layer_end[d];
    L.reserve_scratch();
    HODT_EVENT(kEventLayers, 1);
    HODT_EVENT(kEventKeys, hi - lo);
    const LayerScan ls = [&] {
      HODT_PHASE(kPhaseKeyScan);
      return scan_layer(L, lo, hi, bx, by, pbx, pby, tp, keep, n_cand);
    }();
    bool badB = false;  // a point of hop d on the segment or of unknown side
    if (ls.unsure) [[unlikely]] {
      // The points of unknown side, exactly, as scan_layer classified them (same operations).
      for (int j = lo; j < hi; ++j) {
        if (j == jb) continue;
        const double wx = L.X[j], wy = L.Y[j];
        const double t1 = bx * wy, t2 = by * wx;
        const double D = t1 - t2;
        const double eD = 6e-16 * (abs_(t1) + abs_(t2)) + kUnderflow;
        if (abs_(D) > 2.0 * eD && L.e[j] < inf) continue;  // e: as scan_layer stored it
        const int w = L.id[j];
        const int o = I.orient_exact(a, b, w);
        if (o == 0) {
          const Point2& pw = I.P[w];
          const bool between = (pa.x != pb.x) ? ((pw.x > pa.x) != (pw.x > pb.x))
                                              : ((pw.y > pa.y) != (pw.y > pb.y));
          if (between) {
            badB = true;
            ++on_segment;
          }
          continue;
        }
        badB = true;
        pen.side[o > 0 ? 0 : 1].uncertain.push_back({0, inf, w});
      }
    }
    if (d < d0 || badB) continue;
    double T[2];
    for (int s = 0; s < 2; ++s) T[s] = tp[s][keep - 1];  // infinite with fewer than K + 1
    bool ok = true;
    for (int s = 0; s < 2 && ok; ++s) {
      const int o = 1 - s;
      // R_s holds side-s points of key <= T_s and other-side points of key <= -T_s.
      if (ls.has[s] && !(ls.min_lo[s] > T[s])) ok = false;
      if (ls.has[o] && !(ls.min_lo[o] > -T[s])) ok = false;
    }
    if (!ok) continue;
    const double* V = L.v.data();
    const double* E = L.e.data();
    for (int s = 0; s < 2; ++s) {
      Side& sd = pen.side[s];
      auto& nr = sd.near;
      nr.clear();
      const int* cand = L.cand[s].data();
      // (an infinite T_s takes every side-s point)
      const double t = T[s] < inf ? T[s] : std::numeric_limits<double>::max();
      for (int c = 0; c < n_cand[s]; ++c) {
        const int j = cand[c];
        if (!(V[j] - E[j] <= t)) continue;
        nr.push_back({V[j], E[j], L.id[j]});
        for (std::size_t q = nr.size() - 1; q > 0 && nr[q].s < nr[q - 1].s; --q)
          std::swap(nr[q], nr[q - 1]);
      }
      sd.total = sd.near.size() + sd.uncertain.size();
      pen.frontier[s] = &L.empty;
    }
    return LocalResult::ok;
  }
}

namespace {

// Exact counts over a classified pencil.
struct PencilCounter {
  const OrderK::Impl& I;
  const Pencil& pen;
  int a, b;

  // Points of side s strictly inside C(a, b, x), where t is the threshold key (key(x) when x is
  // on side s, -key(x) otherwise) and et the error of key(x) (infinite: unknown). Exact when
  // <= K; a larger value means "more than K". Inside points are appended to `want`.
  int count(int s, const PencilPoint& x, double t, double et, std::vector<int>* want) const {
    const Side& sd = pen.side[s];
    int c = 0;
    auto take = [&](int w) {
      ++c;
      if (want) want->push_back(w);
    };
    if (std::isinf(et)) {
      // Points never pushed lie above the (K + 1)-th smallest s + err of `near`: as below,
      // they matter only when the count exceeds K anyway.
      for (const auto& p : sd.near)
        if (p.w != x.w && I.inside_exact(a, b, x.w, p.w) > 0) take(p.w);
      for (const auto& p : *pen.frontier[s])
        if (p.w != x.w && I.inside_exact(a, b, x.w, p.w) > 0) take(p.w);
    } else {
      for (const auto& p : sd.near) {
        if (p.w == x.w) continue;
        if (p.s + p.err < t - et)
          take(p.w);
        else if (p.s - p.err > t + et)
          continue;
        else if (I.inside_exact(a, b, x.w, p.w) > 0)
          take(p.w);
      }
      // A point beyond `near` has s - err above the (K + 1)-th smallest s + err of `near`: it
      // can be inside only when K + 1 points of `near` are, so a count <= K over `near` is
      // exact and a larger one means "more than K".
    }
    for (const auto& u : sd.uncertain)
      if (u.w != x.w && I.inside_exact(a, b, x.w, u.w) > 0) take(u.w);
    return c;
  }
};

// A third point met by a pencil's visit, with the order of its triangle.
struct SideTri {
  PencilPoint x;
  int order;
};

// The outcome of the pencil of (a, b), kept when the edge is useful or bounds a triangle.
struct PairResult {
  int b;
  Order useful;
  std::size_t left_begin, left_end, right_end;  // into Evaluator::pair_third
};

// What one thread needs to evaluate the pencils of its points: the partner list of the current
// point, the graph search, the neighbourhood and their scratch. The arrays of size n are per
// evaluator, so that threads share only the read-only points and triangulation.
class Evaluator {
 public:
  Evaluator(const OrderK::Impl& I, int K)
      : I_(I),
        K_(K),
        local_hops_(I.restricted ? 0 : K + 4),
        local_cap_(64 + 24 * static_cast<std::size_t>(K + 2) * (K + 2)),
        L_(I.n),
        seen_(I.n, 0) {
    S_.mark.assign(I.n, 0);
  }

  // Starts point a, with no partner yet. Each start has its own stamp (not a itself): a point
  // may be started several times by one evaluator (the rounds of a restricted build).
  void begin(int a) {
    a_ = a;
    if (++run_ == std::numeric_limits<int>::max()) {
      std::fill(seen_.begin(), seen_.end(), 0);
      run_ = 1;
    }
    partners_.clear();
    seen_[a] = run_;
    results.clear();
    pair_third.clear();
    dropped.clear();
  }
  // b > a becomes a partner of a (once).
  void add_partner(int b) {
    if (seen_[b] != run_) {
      seen_[b] = run_;
      partners_.push_back(b);
    }
  }
  // Restricted build: b > a becomes a partner of a (once) when (a, b) is a boundary edge or a
  // diagonal of the polygon; the test is made once per b and start.
  void offer(int b) {
    if (seen_[b] == run_ || seen_[b] == -run_) return;
    if (I_.inside_pair(a_, b)) {
      seen_[b] = run_;
      partners_.push_back(b);
    } else {
      seen_[b] = -run_;
    }
  }
  // b was evaluated for a by an earlier run: add_partner(b) is then a no-op.
  void skip_partner(int b) { seen_[b] = run_; }
  bool has_partners() const { return !partners_.empty(); }
  // The partners evaluated by the last run (kept or not), in evaluation order.
  const std::vector<int>& partners() const { return partners_; }

  // Evaluates the pencils of a's partners, to closure: each circle through a, b, x holding at
  // most K points makes x > a a partner of a, and (min(b, x), max(b, x)) a pair of a later
  // point, handed to `pending(u, v)`. Fills `results` (sorted by b) and `pair_third`; with
  // `keep_dropped`, `dropped` lists the partners evaluated but not kept.
  template <class Pending>
  void run(Pending&& pending, bool keep_dropped);

  std::vector<PairResult> results;
  std::vector<ThirdPoint> pair_third;
  std::vector<int> dropped;

 private:
  const OrderK::Impl& I_;
  const int K_;
  // Neighbourhoods: at most K + 4 hops, gathered on demand, and at most local_cap points (a
  // point of huge degree, e.g. the centre of many cocircular points, leaves it to the search);
  // none in a restricted build (see "Restricted build").
  const int local_hops_;
  const std::size_t local_cap_;
  int a_ = -1;
  int run_ = 0;  // stamp of the current start (seen_)
  Search S_;
  Local L_;
  Pencil pen_;
  // seen_[b] == run_: b already a partner of the current point (or skipped); == -run_: (a, b)
  // tested and not in the polygon (restricted build).
  std::vector<int> seen_;
  std::vector<int> partners_;
  std::vector<SideTri> side_tris_;
  std::vector<int> tri_w_;  // third points (internal) of the current pencil's stored triangles
  std::vector<int> inside_, breaks_;
  std::vector<double> pre_hi_[2], suf_lo_[2];  // per side, along near (see run)
};

template <class Pending>
void Evaluator::run(Pending&& pending, bool keep_dropped) {
  HODT_PHASE(kPhasePost);
  HODT_EVENT(kEventPoints, 1);
  const OrderK::Impl& I = I_;
  const int K = K_, a = a_;
  const int local_hops = local_hops_;
  const std::size_t local_cap = local_cap_;
  Search& S = S_;
  Local& L = L_;
  Pencil& pen = pen_;
  auto& partners = partners_;
  auto& side_tris = side_tris_;
  auto& inside = inside_;
  auto& breaks = breaks_;
  auto &pre_hi = pre_hi_, &suf_lo = suf_lo_;

  // The neighbourhood of a, gathered once for all its pencils (grown on demand).
  bool local_ok = local_hops > 0;
  if (local_ok) {
    L.start(I, a);
    local_ok = L.grow(I, local_cap);
  }

  for (std::size_t pi = 0; pi < partners.size(); ++pi) {
    const int b = partners[pi];
    // Points on the open segment ab are inside every circle through a and b; the edge is
    // then in no triangulation, but its circles still lead to other partners.
    // First on the neighbourhood of a; by the graph search when its certificate fails (see
    // evaluate_local) or when the sweep order has ties (the order among tied third points
    // is the search's).
    bool local = false;
    int c0 = 0;
    // Restricted build: the third points of the chord's inner side only (the only ones a
    // solver reads; see "Restricted build"); its useful order is not computed.
    // The other side is then searched only as far as the inner side's counts need, except
    // when the inner side's third points have a tie: their order is the unbounded search's.
    const int only = I.restricted ? I.inner_side(a, b) : -1;
    bool bounded = only >= 0;
    HODT_ASSERT(only < 0 || !local_ok);  // the local evaluation gives both sides
    HODT_EVENT(kEventPencils, 1);
    if (local_ok && L.contains(b)) {
      local =
          evaluate_local(I, L, L.index[b], K, pen, c0, local_cap, local_hops) == LocalResult::ok;
      HODT_EVENT(local ? kEventLocal : kEventLocalFail, 1);
    }
    if (!local) c0 = search_pencil(I, a, b, K, S, pen, only);
  evaluate:
    tri_w_.clear();
    const PencilCounter pc{I, pen, a, b};
    int side_useful[2] = {0, 0};
    breaks.clear();
    PairResult r{b, kNone, pair_third.size(), 0, 0};
    bool tie = false;
    // Prefix maxima of s + err and suffix minima of s - err along each side's near list (the
    // fast path of the counts), once per side: each side is both `sd` and `ot` below.
    for (int s = 0; s < 2; ++s) {
      const auto& nr = pen.side[s].near;
      const std::size_t nn = nr.size();
      auto &ph = pre_hi[s], &sl = suf_lo[s];
      if (ph.size() < nn + 1) {
        ph.resize(2 * nn + 2);
        sl.resize(2 * nn + 2);
      }
      ph[0] = -std::numeric_limits<double>::infinity();
      for (std::size_t j = 0; j < nn; ++j) ph[j + 1] = std::max(ph[j], nr[j].s + nr[j].err);
      sl[nn] = std::numeric_limits<double>::infinity();
      for (std::size_t j = nn; j > 0; --j) sl[j - 1] = std::min(sl[j], nr[j - 1].s - nr[j - 1].err);
    }
    for (int s = 0; s < 2 && !tie; ++s) {
      if (only >= 0 && s != only) {
        if (s == 0) r.left_end = pair_third.size();
        continue;
      }
      const Side& sd = pen.side[s];
      int first_count = -1;  // count at the side's first touching point (Lemma 1)
      const Side& ot = pen.side[1 - s];
      const bool fast = sd.uncertain.empty() && ot.uncertain.empty();
      const double* pre = pre_hi[s].data();
      const double* suf = suf_lo[s].data();
      const double* opre = pre_hi[1 - s].data();
      const double* osuf = suf_lo[1 - s].data();
      const std::size_t on = ot.near.size();
      std::size_t idx = 0;  // position of x in sd.near (fast path)
      auto visit = [&](const PencilPoint& x) {
        int ns = -1, no = -1;
        bool listed = false;  // the points inside are sd.near[0, ns) (else in `inside`)
        if (fast) {
          // Keys well apart from x's: the counts are read off the sorted lists (a point of
          // sd.near before idx with s + err < s(x) - err(x) is strictly inside, one after it
          // with s - err > s(x) + err(x) is not; likewise on the other side against -s(x)).
          const std::size_t i = idx;
          if (pre[i] < x.s - x.err && suf[i + 1] > x.s + x.err) {
            ns = static_cast<int>(i);
            listed = true;
            if (ns + c0 > K) return;
          }
        }
        if (ns < 0) {
          inside.clear();
          ns = pc.count(s, x, x.s, x.err, &inside);
          if (ns + c0 > K) return;
        }
        if (fast) {
          const double t = -x.s;
          const auto& onr = ot.near;
          // j = number of other-side keys below t (by the approximate keys, which are sorted)
          std::size_t j = 0;
          while (j < on && onr[j].s < t) ++j;
          if (opre[j] < t - x.err && osuf[j] > t + x.err) no = static_cast<int>(j);
        }
        if (no < 0) no = pc.count(1 - s, x, -x.s, x.err, nullptr);
        const int order = ns + no + c0;
        if (ns == 0 && first_count < 0) first_count = order;
        if (order > K) return;
        breaks.push_back(x.w);  // the circle through a, b, x holds at most K points
        if (c0 > 0) return;
        // Empty: no same-side point inside the circle lies in the closed triangle.
        auto in_triangle = [&](int w) {
          return s == 0 ? (I.orient(b, x.w, w) >= 0 && I.orient(x.w, a, w) >= 0)
                        : (I.orient(a, x.w, w) >= 0 && I.orient(x.w, b, w) >= 0);
        };
        if (listed) {
          for (int q = 0; q < ns; ++q)
            if (in_triangle(sd.near[q].w)) return;
        } else {
          for (int w : inside)
            if (in_triangle(w)) return;
        }
        side_tris.push_back({x, order});
      };
      side_tris.clear();
      for (idx = 0; idx < sd.near.size(); ++idx) visit(sd.near[idx]);
      for (const auto& u : sd.uncertain) visit(u);
      // Sweep order, exactly: p before q when p is strictly inside C(a, b, q).
      auto before = [&](const SideTri& p, const SideTri& q) {
        const PencilPoint &x = p.x, &y = q.x;
        if (!std::isinf(x.err) && !std::isinf(y.err) && abs_(x.s - y.s) > x.err + y.err)
          return x.s < y.s;
        return I.inside_exact(a, b, y.w, x.w) > 0;
      };
      std::sort(side_tris.begin(), side_tris.end(), before);
      if (local || bounded)
        for (std::size_t j = 1; j < side_tris.size() && !tie; ++j)
          tie = !before(side_tris[j - 1], side_tris[j]);
      for (const auto& t : side_tris) {
        pair_third.push_back({I.to_input[t.x.w], t.order});
        tri_w_.push_back(t.x.w);
      }
      side_useful[s] = sd.total == 0 ? 0 : (first_count < 0 ? K + 1 : first_count);
      if (s == 0) r.left_end = pair_third.size();
    }
    if (tie) {
      // Third points on one circle: their order is the one the graph search gives.
      HODT_EVENT(kEventTie, 1);
      pair_third.resize(r.left_begin);
      local = false;
      bounded = false;
      c0 = search_pencil(I, a, b, K, S, pen);
      goto evaluate;
    }
    r.right_end = pair_third.size();
    HODT_EVENT(kEventThird, r.right_end - r.left_begin);
    HODT_PHASE(kPhaseClosure);
    if (I.restricted) {
      // Restricted build: the sides (a, x) and (b, x) of every empty order-<=K triangle
      // (a, b, x) inside the chord's sub-polygon, for any point (earlier ones too); the
      // receiver tests them (offer).
      for (int x : tri_w_) {
        if (!I.inner_third(a, b, x)) continue;
        if (x > a)
          offer(x);
        else
          pending(x, a);
        pending(std::min(b, x), std::max(b, x));
      }
    } else {
      for (int x : breaks) {
        if (x > a) add_partner(x);
        const int u = std::min(b, x), v = std::max(b, x);
        if (u > a) pending(u, v);
      }
    }
    const int uo = c0 > 0 || only >= 0 ? K + 1 : std::max(side_useful[0], side_useful[1]);
    if (uo <= K) r.useful = static_cast<Order>(uo);
    if (uo > K && r.right_end == r.left_begin) {  // no use for this edge
      if (keep_dropped) dropped.push_back(b);
      continue;
    }
    results.push_back(r);
  }
  std::sort(results.begin(), results.end(),
            [](const PairResult& p, const PairResult& q) { return p.b < q.b; });
}

// A growable array of trivially copyable elements in blocks of 1 MB mapped from the system:
// appending never moves what is stored, and one front-to-back read (take) returns each block
// to the system once read past, so that moving a worker's results into the global arrays never
// holds two copies of them (a block freed to malloc would stay resident).
template <class T>
class Blocks {
  static_assert(std::is_trivially_copyable_v<T>);

 public:
  Blocks() = default;
  Blocks(const Blocks&) = delete;
  Blocks& operator=(const Blocks&) = delete;
  ~Blocks() { release(); }

  void push_back(const T& v) {
    if (size_ % kPer == 0) {
      void* m = mmap(nullptr, kBytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
      if (m == MAP_FAILED) throw std::bad_alloc();
      blocks_.push_back(static_cast<T*>(m));
    }
    blocks_.back()[size_ % kPer] = v;
    ++size_;
  }
  std::size_t size() const { return size_; }
  const T& operator[](std::size_t i) const { return blocks_[i / kPer][i % kPer]; }
  // The next unread element.
  T take() {
    T v;
    take(&v, 1);
    return v;
  }
  // Copies the next `count` unread elements to `out`; the blocks read to their end go.
  void take(T* out, std::size_t count) {
    copy(read_, out, count);
    const std::size_t end = read_ + count;
    for (std::size_t b = read_ / kPer; b < end / kPer; ++b) unmap(b);
    read_ = end;
  }
  void release() {
    for (std::size_t b = 0; b < blocks_.size(); ++b) unmap(b);
    blocks_.clear();
    released_.reset();
    size_ = read_ = 0;
  }
  // Reading from several threads instead of take(): after start_reads(), copy() ranges, and
  // done() each range once read; a block is returned to the system when all of it is done.
  void start_reads() {
    released_ = std::make_unique<std::atomic<std::size_t>[]>(blocks_.size());
  }
  void copy(std::size_t i, T* out, std::size_t count) const {
    while (count > 0) {
      const std::size_t b = i / kPer, j = i % kPer, m = std::min(count, kPer - j);
      std::memcpy(out, blocks_[b] + j, m * sizeof(T));
      out += m;
      count -= m;
      i += m;
    }
  }
  void done(std::size_t i, std::size_t count) {
    while (count > 0) {
      const std::size_t b = i / kPer, j = i % kPer, m = std::min(count, kPer - j);
      const std::size_t whole = std::min(kPer, size_ - b * kPer);
      if (released_[b].fetch_add(m, std::memory_order_acq_rel) + m == whole) unmap(b);
      count -= m;
      i += m;
    }
  }

 private:
  static constexpr std::size_t kBytes = std::size_t{1} << 20, kPer = kBytes / sizeof(T);
  void unmap(std::size_t b) {
    if (blocks_[b]) munmap(blocks_[b], kBytes);
    blocks_[b] = nullptr;
  }
  std::vector<T*> blocks_;
  std::size_t size_ = 0, read_ = 0;
  std::unique_ptr<std::atomic<std::size_t>[]> released_;  // per block, elements done()
};

// chunk but the first, which is written to the global arrays directly).
struct ChunkOut {
  int lo = 0, hi = 0;
  std::vector<std::size_t> edge_end;  // edges stored for the points lo..a, at a - lo
  Blocks<int> to;
  Blocks<Order> useful;
  Blocks<std::array<std::uint32_t, 2>> sides;  // numbers of third points left and right
  Blocks<ThirdPoint> third;
  // Partners evaluated and not stored (no use): dropped[dropped_end[a - lo - 1], ...).
  std::vector<std::size_t> dropped_end;
  std::vector<int> dropped;

  void release() {
    std::vector<std::size_t>().swap(edge_end);
    to.release();
    useful.release();
    sides.release();
    third.release();
    std::vector<std::size_t>().swap(dropped_end);
    std::vector<int>().swap(dropped);
  }
};

// Runs the sequential per-point loop over the chunk [lo, hi): the partners of a are its
// Delaunay neighbours > a, the pairs (a, v) reported by earlier points of the chunk, and those
// its own pencils find. A pair (u, v) whose u lies beyond the chunk goes to `cross` (the repair
// pass of a parallel build evaluates it). `store(a)` takes the evaluator's results of a.
template <class Store>
void run_chunk(const OrderK::Impl& I, Evaluator& ev, int lo, int hi, bool keep_dropped,
               std::vector<std::array<int, 2>>& cross, Store&& store) {
  // Partners of a (points b > a with order(a, b) <= K) met before a is processed: every
  // evaluated pencil reports the circles through it holding at most K points, and each such
  // circle through u, v makes v a partner of u. Seen from a, the circles through a holding at
  // most K points are connected by moves along pencils (a, c) (in the plane inverted at a they
  // are the lines of the <= K levels, and a level is a connected chain), so evaluating the
  // pencils of a's partners, starting from its Delaunay neighbours, meets all of them.
  std::vector<std::vector<int>> pending(static_cast<std::size_t>(hi - lo));
  auto add_pending = [&](int u, int v) {  // v becomes a partner of u (a < u < v)
    HODT_EVENT(kEventPending, 1);
    if (u >= hi) {
      cross.push_back({u, v});
      return;
    }
    auto& p = pending[u - lo];
    if (std::find(p.begin(), p.end(), v) == p.end()) p.push_back(v);
  };
  for (int a = lo; a < hi; ++a) {
    {
      HODT_PHASE(kPhaseClosure);
      ev.begin(a);
      for (int q = I.adj_begin[a]; q < I.adj_begin[a + 1]; ++q)
        if (I.adj[q] > a) ev.add_partner(I.adj[q]);
      for (int b : pending[a - lo]) ev.add_partner(b);
      std::vector<int>().swap(pending[a - lo]);
    }
    ev.run(add_pending, keep_dropped);
    HODT_PHASE(kPhaseStore);
    store(a);
  }
}

}  // namespace

void OrderK::Impl::build_delaunay(DT& dt, std::vector<DT::Vertex_handle>& vh,
                                  std::vector<DT::Face_handle>& faces, tbb::task_arena& arena) {
  vh.assign(n, {});
  {
    HODT_PHASE(kPhaseInsertion);
    DT::Face_handle hint;
    for (int i = 0; i < n; ++i) {
      vh[i] = dt.insert(CP[i], hint);
      vh[i]->info() = i;
      hint = vh[i]->face();
    }
  }
  HODT_PHASE(kPhaseDelaunayArrays);
  HODT_ASSERT(static_cast<int>(dt.number_of_vertices()) == n);
  // The arrays below are read from the finished triangulation in parallel (circulations only
  // read it). The adjacency: each block of vertices into its own buffer, then into place.
  constexpr int kBlock = 1 << 14;
  const int blocks = (n + kBlock - 1) / kBlock;
  adj_begin.assign(n + 1, 0);
  std::vector<std::vector<int>> block_adj(static_cast<std::size_t>(blocks));
  arena.execute([&] {
    tbb::parallel_for(0, blocks, [&](int b) {
      std::vector<int>& out = block_adj[b];
      out.reserve(6 * kBlock);
      for (int i = b * kBlock; i < std::min(n, (b + 1) * kBlock); ++i) {
        auto c = dt.incident_vertices(vh[i]), done = c;
        const std::size_t before = out.size();
        do {
          if (!dt.is_infinite(c)) out.push_back(c->info());
        } while (++c != done);
        adj_begin[i + 1] = static_cast<int>(out.size() - before);
      }
    });
  });
  std::partial_sum(adj_begin.begin(), adj_begin.end(), adj_begin.begin());
  adj.resize(static_cast<std::size_t>(adj_begin[n]));
  arena.execute([&] {
    tbb::parallel_for(0, blocks, [&](int b) {
      std::copy(block_adj[b].begin(), block_adj[b].end(), adj.begin() + adj_begin[b * kBlock]);
      std::vector<int>().swap(block_adj[b]);
    });
  });
  // The same triangulation for users, in input indices (hodt::delaunay's layout); the faces in
  // the triangulation's order, which only a sequential iteration gives.
  DelaunayTriangulation& D = delaunay_out;
  faces.clear();
  faces.reserve(dt.number_of_faces());
  for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f) {
    f->info() = static_cast<int>(faces.size());
    faces.push_back(f);
  }
  D.triangles.resize(faces.size());
  D.adjacency_begin.assign(n + 1, 0);
  for (int i = 0; i < n; ++i) {
    const int v = to_internal[i];
    D.adjacency_begin[i + 1] = D.adjacency_begin[i] + (adj_begin[v + 1] - adj_begin[v]);
  }
  D.adjacency.resize(adj.size());
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, faces.size(), 1 << 14),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t t = r.begin(); t != r.end(); ++t) {
                          const DT::Face_handle f = faces[t];
                          D.triangles[t] = {to_input[f->vertex(0)->info()],
                                            to_input[f->vertex(1)->info()],
                                            to_input[f->vertex(2)->info()]};
                        }
                      });
    tbb::parallel_for(tbb::blocked_range<int>(0, n, 1 << 14), [&](const tbb::blocked_range<int>& r) {
      for (int i = r.begin(); i != r.end(); ++i) {
        const int v = to_internal[i];
        std::transform(adj.begin() + adj_begin[v], adj.begin() + adj_begin[v + 1],
                       D.adjacency.begin() + D.adjacency_begin[i],
                       [&](int w) { return to_input[w]; });
      }
    });
  });
  D.hull.clear();
  auto c = dt.incident_vertices(dt.infinite_vertex()), done = c;
  do {
    D.hull.push_back(to_input[c->info()]);
  } while (++c != done);
  // incident_vertices of the infinite vertex turns clockwise as seen from the hull's inside.
  std::reverse(D.hull.begin(), D.hull.end());
}

// The Delaunay edges: is_dt, and the half-edge arrays dt_twin and dt_edge, each triangle's
// sides in parallel (an edge is looked up from its first half-edge, which sets both).
void OrderK::Impl::mark_delaunay_edges(const DT& dt, const std::vector<DT::Face_handle>& faces,
                                       tbb::task_arena& arena) {
  HODT_PHASE(kPhaseDelaunayMarks);
  is_dt.assign(from.size(), 0);
  const std::size_t H = 3 * faces.size();
  dt_twin.resize(H);
  dt_edge.resize(H);
  HODT_ASSERT(from.size() <= UINT32_MAX);
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, faces.size(), 1 << 12),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t t = r.begin(); t != r.end(); ++t)
                          for (int i = 0; i < 3; ++i) {
                            // The side triangles[t][i] -> [i + 1] is opposite vertex i + 2.
                            const DT::Face_handle f = faces[t], g = f->neighbor((i + 2) % 3);
                            dt_twin[3 * t + i] =
                                dt.is_infinite(g) ? -1 : 3 * g->info() + (g->index(f) + 1) % 3;
                          }
                      });
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, faces.size(), 1 << 12),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t t = r.begin(); t != r.end(); ++t)
                          for (int i = 0; i < 3; ++i) {
                            const std::size_t h = 3 * t + i;
                            const int g = dt_twin[h];
                            if (g >= 0 && static_cast<std::size_t>(g) < h) continue;
                            const auto e = find_internal(faces[t]->vertex(i)->info(),
                                                         faces[t]->vertex((i + 1) % 3)->info());
                            HODT_ASSERT(e.has_value());
                            HODT_ASSERT(useful[*e] == 0);
                            is_dt[*e] = 1;
                            dt_edge[h] = static_cast<std::uint32_t>(*e);
                            if (g >= 0) dt_edge[g] = static_cast<std::uint32_t>(*e);
                          }
                      });
  });
}

std::optional<std::size_t> OrderK::Impl::find_internal(int a, int b) const {
  if (a > b) std::swap(a, b);
  auto first = to.begin() + static_cast<std::ptrdiff_t>(edge_begin[a]);
  auto last = to.begin() + static_cast<std::ptrdiff_t>(edge_begin[a + 1]);
  auto it = std::lower_bound(first, last, b);
  if (it == last || *it != b) return std::nullopt;
  return static_cast<std::size_t>(it - to.begin());
}

// The walks run in parallel: each only lowers entries of `cross` to its useful order, an atomic
// minimum, so the result does not depend on their order.
void OrderK::Impl::mark_crossings(const DT& dt, const std::vector<DT::Vertex_handle>& vh,
                                  tbb::task_arena& arena) {
  HODT_PHASE(kPhaseCrossings);
  cross.resize(from.size());
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, from.size(), 1 << 14),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        // A non-Delaunay edge is crossed by a Delaunay edge.
                        for (std::size_t e = r.begin(); e != r.end(); ++e)
                          cross[e] = is_dt[e] ? kNone : 0;
                      });
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, from.size(), 1 << 12),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t e = r.begin(); e != r.end(); ++e)
                          if (!is_dt[e] && useful[e] != kNone) walk_crossings(dt, vh, e);
                      });
  });
}

// Walks the Delaunay triangulation along the useful non-Delaunay edge e and lowers the `cross`
// of every Delaunay edge it crosses to e's useful order (dt_edge names them: after
// mark_delaunay_edges).
void OrderK::Impl::walk_crossings(const DT& dt, const std::vector<DT::Vertex_handle>& vh,
                                  std::size_t e) {
  const int a = from[e], b = to[e];
  const Order uo = useful[e];
  // The face around a whose angle at a contains the direction to b.
  auto fc = dt.incident_faces(vh[a]), done = fc;
  DT::Face_handle f;
  int u = -1, w = -1;
  do {
    if (!dt.is_infinite(fc)) {
      const int i = fc->index(vh[a]);
      const int fu = fc->vertex(DT::ccw(i))->info(), fw = fc->vertex(DT::cw(i))->info();
      if (orient(a, fu, b) > 0 && orient(a, fw, b) < 0) {
        f = fc;
        u = fu;
        w = fw;
        break;
      }
    }
  } while (++fc != done);
  HODT_ASSERT(u >= 0);
  // Walk: the segment a->b crosses edge (u, w), u right of a->b, w left: the side of f
  // opposite its vertex j, f's half-edge (j + 1) % 3 (whose edge dt_edge has), g beyond it.
  int j = f->index(vh[a]);
  DT::Face_handle g = f->neighbor(j);
  for (int guard = 0;; ++guard) {
    HODT_ASSERT(guard <= n);
    const std::uint32_t ce = dt_edge[3 * static_cast<std::size_t>(f->info()) + (j + 1) % 3];
    HODT_ASSERT(find_internal(u, w) == ce);
    std::atomic_ref<Order> c(cross[ce]);
    Order cur = c.load(std::memory_order_relaxed);
    while (uo < cur && !c.compare_exchange_weak(cur, uo, std::memory_order_relaxed)) {
    }
    const int z = g->vertex(g->index(f))->info();
    if (z == b) break;
    const int oz = orient(a, b, z);
    HODT_ASSERT(oz != 0);
    if (oz > 0) {  // crosses (u, z) next
      j = g->index(vh[w]);
      w = z;
    } else {  // crosses (z, w) next
      j = g->index(vh[u]);
      u = z;
    }
    f = g;
    g = f->neighbor(j);
  }
}

// Appends a's results to the global arrays (the points come in increasing order).
void OrderK::Impl::store_point(int a, const Evaluator& ev) {
  for (const auto& r : ev.results) {
    from.push_back(a);
    to.push_back(r.b);
    useful.push_back(r.useful);
    third.insert(third.end(), ev.pair_third.begin() + static_cast<std::ptrdiff_t>(r.left_begin),
                 ev.pair_third.begin() + static_cast<std::ptrdiff_t>(r.right_end));
    tri_begin.push_back(third.size() - (r.right_end - r.left_end));
    tri_begin.push_back(third.size());
  }
  edge_begin[a + 1] = from.size();
}

void OrderK::Impl::build(const std::vector<Point2>& points, int K, unsigned threads,
                         bool restricted_build) {
  HODT_PHASE(kPhaseOther);
  const auto t0 = std::chrono::steady_clock::now();
  n = static_cast<int>(points.size());
  HODT_ASSERT(n >= 3);
  max_k = std::clamp(K, 0, std::max(0, n - 3));
  K = max_k;
  input_points = points;

  const unsigned T =
      threads == 0 ? static_cast<unsigned>(std::max(1, tbb::info::default_concurrency())) : threads;
  tbb::task_arena arena(arena_threads(T));

  // Renumber along a Hilbert curve for locality.
  to_input.resize(n);
  {
    HODT_PHASE(kPhaseHilbert);
    std::vector<HilbertItem> items(n);
    for (int i = 0; i < n; ++i) items[i] = {points[i].x, points[i].y, i};
    arena.execute([&] { hilbert_sort(items); });
    to_internal.resize(n);
    P.resize(n);
    CP.resize(n);
    const double s = unit_scale(points);
    for (int i = 0; i < n; ++i) {
      to_input[i] = items[i].i;
      to_internal[items[i].i] = i;
      P[i] = {items[i].x * s, items[i].y * s};
      CP[i] = CPoint(P[i].x, P[i].y);
    }
  }

  DT dt;
  std::vector<DT::Vertex_handle> vh;
  std::vector<DT::Face_handle> faces;
  build_delaunay(dt, vh, faces, arena);
  const auto t1 = std::chrono::steady_clock::now();
  stats.delaunay_seconds = std::chrono::duration<double>(t1 - t0).count();

  edge_begin.assign(n + 1, 0);
  tri_begin.assign(1, 0);
  if (restricted_build) {
    // No crossings to walk: the CGAL triangulation is not needed any more (the evaluations
    // use the adjacency arrays).
    dt.clear();
    std::vector<DT::Vertex_handle>().swap(vh);
    std::vector<DT::Face_handle>().swap(faces);
    if (on_delaunay) on_delaunay(delaunay_out);
    HODT_PHASE(kPhaseRestricted);
    build_restricted(K, T);
  } else {
    // Typical sizes on random points (bench/RESULTS.md), so that the arrays grow in place
    // instead of being copied; beyond K = 16 let them grow.
    const std::size_t k = static_cast<std::size_t>(std::min(K, 16));
    const std::size_t ne = static_cast<std::size_t>(n) * (3 + 2 * k);
    from.reserve(ne);
    to.reserve(ne);
    useful.reserve(ne);
    tri_begin.reserve(2 * ne + 1);
    third.reserve(static_cast<std::size_t>(n) * (6 + 11 * k));

    const int chunks = static_cast<int>(std::min<unsigned>(T, static_cast<unsigned>(n)));
    if (chunks <= 1) {
      Evaluator ev(*this, K);
      std::vector<std::array<int, 2>> cross;  // stays empty: the chunk is every point
      run_chunk(*this, ev, 0, n, false, cross, [&](int a) { store_point(a, ev); });
    } else {
      build_parallel(K, T, chunks);
    }

    mark_delaunay_edges(dt, faces, arena);
    mark_crossings(dt, vh, arena);
  }

  const auto t2 = std::chrono::steady_clock::now();
  stats.points = static_cast<std::size_t>(n);
  stats.candidate_edges = from.size();
  // What only the build reads goes (the queries read none of it): 69 MB at 10^6 points.
  HODT_PHASE(kPhaseFree);
  std::vector<std::uint8_t>().swap(is_dt);
  std::vector<int>().swap(adj_begin);
  std::vector<int>().swap(adj);
  std::vector<CPoint>().swap(CP);
  std::vector<Point2>().swap(P);
  // Memory in use (reserved but untouched capacity is not resident, so sizes, not capacities).
  stats.bytes = input_points.size() * sizeof(Point2) + P.size() * sizeof(Point2) +
                CP.size() * sizeof(CPoint) +
                (to_input.size() + to_internal.size()) * sizeof(int) +
                (adj_begin.size() + adj.size()) * sizeof(int) +
                edge_begin.size() * sizeof(std::size_t) + (from.size() + to.size()) * sizeof(int) +
                (useful.size() + cross.size()) * sizeof(Order) + is_dt.size() +
                tri_begin.size() * sizeof(std::size_t) + third.size() * sizeof(ThirdPoint) +
                delaunay_out.triangles.size() * sizeof(std::array<int, 3>) +
                (delaunay_out.adjacency_begin.size() + delaunay_out.adjacency.size() +
                 delaunay_out.hull.size()) * sizeof(int) +
                dt_twin.size() * sizeof(int) + dt_edge.size() * sizeof(std::uint32_t);
  stats.build_seconds = std::chrono::duration<double>(t2 - t0).count();
  // CGAL's triangulation last (as its destructor would, but within the phase).
  dt.clear();
}

// Not part of the build (a restricted structure needs two edge searches per third point for it,
// and no solver reads it): stats() counts them once, when first asked.
std::size_t OrderK::Impl::count_triangles() const {
  const auto reported = [&] {
    std::size_t tris = 0;
    for (std::size_t e = 0; e < from.size(); ++e)
      for (std::size_t t = tri_begin[2 * e]; t < tri_begin[2 * e + 2]; ++t)
        if (reports_triangle(e, to_internal[third[t].c])) ++tris;
    return tris;
  };
  // A full build lists every empty order-<=K triangle on each of its three sides: they have no
  // point on them (the triangle is closed-empty) and a circle through their ends holding at
  // most K points, so each is a stored edge whose pencil meets the triangle.
  HODT_ASSERT(restricted || 3 * reported() == third.size());
  return restricted ? reported() : third.size() / 3;
}

// The pair evaluations on `threads` threads (see the header comment, "Parallel build"):
// contiguous chunks of the Hilbert order run the sequential loop independently, then a
// sequential repair pass evaluates the pairs that crossed chunks, then the results are merged
// into the global arrays in point order.
void OrderK::Impl::build_parallel(int K, unsigned threads, int chunks) {
  std::vector<int> chunk_lo(static_cast<std::size_t>(chunks) + 1);
  for (int c = 0; c <= chunks; ++c)
    chunk_lo[c] = static_cast<int>(static_cast<long long>(n) * c / chunks);
  std::vector<ChunkOut> outs(static_cast<std::size_t>(chunks));
  std::vector<std::vector<std::array<int, 2>>> cross(static_cast<std::size_t>(chunks));
  // The extra chunks of more threads than the process may use run one after another.
  tbb::task_arena arena(arena_threads(threads));
  arena.execute([&] {
    tbb::parallel_for(
        tbb::blocked_range<int>(0, chunks, 1),
        [&](const tbb::blocked_range<int>& range) {
          for (int c = range.begin(); c != range.end(); ++c) {
            Evaluator ev(*this, K);
            const int lo = chunk_lo[c], hi = chunk_lo[c + 1];
            if (c == 0) {
              // The first chunk's points get no pair from elsewhere: final, stored in place.
              run_chunk(*this, ev, lo, hi, false, cross[c], [&](int a) { store_point(a, ev); });
              continue;
            }
            ChunkOut& out = outs[c];
            out.lo = lo;
            out.hi = hi;
            out.edge_end.resize(static_cast<std::size_t>(hi - lo));
            out.dropped_end.resize(static_cast<std::size_t>(hi - lo));
            run_chunk(*this, ev, lo, hi, true, cross[c], [&](int a) {
              for (const auto& r : ev.results) {
                out.to.push_back(r.b);
                out.useful.push_back(r.useful);
                out.sides.push_back({static_cast<std::uint32_t>(r.left_end - r.left_begin),
                                     static_cast<std::uint32_t>(r.right_end - r.left_end)});
                for (std::size_t t = r.left_begin; t < r.right_end; ++t)
                  out.third.push_back(ev.pair_third[t]);
              }
              out.edge_end[a - lo] = out.to.size();
              out.dropped.insert(out.dropped.end(), ev.dropped.begin(), ev.dropped.end());
              out.dropped_end[a - lo] = out.dropped.size();
            });
          }
        },
        tbb::simple_partitioner());
  });

  // Repair, in increasing point order: the pairs (a, v) reported from earlier chunks that a's
  // worker did not evaluate, with the partners and pairs their pencils lead to. A repaired
  // pencil of a reports pairs of later points only, all of them evaluated by their workers
  // already, so they are repaired in turn; the partner set of every point ends as the
  // sequential build's (the same closure of the same seeds).
  std::map<int, std::vector<int>> todo;
  for (const auto& cr : cross)
    for (const auto& [u, v] : cr) todo[u].push_back(v);
  std::vector<std::vector<std::array<int, 2>>>().swap(cross);
  struct Repaired {
    int a;
    std::vector<PairResult> results;
    std::vector<ThirdPoint> third;
  };
  std::vector<Repaired> repaired;  // increasing a
  if (!todo.empty()) {
    HODT_PHASE(kPhaseRepair);
    Evaluator ev(*this, K);
    while (!todo.empty()) {
      const auto it = todo.begin();
      const int a = it->first;
      const std::vector<int> wanted = std::move(it->second);
      todo.erase(it);
      const auto up = std::upper_bound(chunk_lo.begin(), chunk_lo.end(), a);
      const int c = static_cast<int>(up - chunk_lo.begin()) - 1;  // a's chunk
      HODT_ASSERT(c >= 1);
      const ChunkOut& out = outs[c];
      const std::size_t i = static_cast<std::size_t>(a - out.lo);
      ev.begin(a);
      for (std::size_t e = i ? out.edge_end[i - 1] : 0; e < out.edge_end[i]; ++e)
        ev.skip_partner(out.to[e]);
      for (std::size_t e = i ? out.dropped_end[i - 1] : 0; e < out.dropped_end[i]; ++e)
        ev.skip_partner(out.dropped[e]);
      for (int v : wanted) ev.add_partner(v);
      if (!ev.has_partners()) continue;
      ev.run([&](int u, int v) { todo[u].push_back(v); }, false);
      if (!ev.results.empty()) repaired.push_back({a, ev.results, ev.pair_third});
    }
  }

  // Merge: the points of the chunks after the first, in pieces of consecutive points, each
  // piece in parallel into its own range of the global arrays: its points' worker edges and
  // repaired edges by increasing b. A first parallel pass counts each piece's third points.
  HODT_PHASE(kPhaseMerge);
  for (int c = 1; c < chunks; ++c) {
    std::vector<std::size_t>().swap(outs[c].dropped_end);
    std::vector<int>().swap(outs[c].dropped);
  }
  struct Piece {
    int c, lo, hi;
    std::size_t we, we_end;  // worker edges (ChunkOut::to)
    std::size_t rp, rp_end;  // repaired points
    std::size_t worker_thirds = 0, wt = 0;  // worker third points: count, first (ChunkOut::third)
    std::size_t edges = 0, thirds = 0, e = 0, h = 0;  // sizes, then first global positions
  };
  constexpr int kPiece = 1 << 12;
  std::vector<Piece> pieces;
  for (int c = 1; c < chunks; ++c) {
    const ChunkOut& out = outs[c];
    for (int lo = out.lo; lo < out.hi; lo += kPiece) {
      const int hi = std::min(out.hi, lo + kPiece);
      const auto first_repaired = [&](int a) {
        return static_cast<std::size_t>(
            std::lower_bound(repaired.begin(), repaired.end(), a,
                             [](const Repaired& r, int v) { return r.a < v; }) -
            repaired.begin());
      };
      pieces.push_back({c, lo, hi, lo > out.lo ? out.edge_end[lo - out.lo - 1] : 0,
                        out.edge_end[hi - out.lo - 1], first_repaired(lo), first_repaired(hi)});
    }
  }
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, pieces.size(), [&](std::size_t i) {
      Piece& p = pieces[i];
      const ChunkOut& out = outs[p.c];
      p.edges = p.we_end - p.we;
      for (std::size_t we = p.we; we < p.we_end; ++we) {
        const auto sd = out.sides[we];
        p.worker_thirds += sd[0] + sd[1];
      }
      p.thirds = p.worker_thirds;
      for (std::size_t r = p.rp; r < p.rp_end; ++r) {
        p.edges += repaired[r].results.size();
        p.thirds += repaired[r].third.size();
      }
    });
  });
  std::size_t ne = from.size(), nt = third.size(), wt = 0;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    Piece& p = pieces[i];
    if (i == 0 || pieces[i - 1].c != p.c) wt = 0;
    p.wt = wt;
    wt += p.worker_thirds;
    p.e = ne;
    p.h = nt;
    ne += p.edges;
    nt += p.thirds;
  }
  from.resize(ne);
  to.resize(ne);
  useful.resize(ne);
  tri_begin.resize(2 * ne + 1);
  third.resize(nt);
  for (int c = 1; c < chunks; ++c) {
    outs[c].to.start_reads();
    outs[c].useful.start_reads();
    outs[c].sides.start_reads();
    outs[c].third.start_reads();
  }
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, pieces.size(), [&](std::size_t i) {
      const Piece& p = pieces[i];
      ChunkOut& out = outs[p.c];
      std::size_t e = p.e, h = p.h, we = p.we, wt = p.wt, next = p.rp;
      for (int a = p.lo; a < p.hi; ++a) {
        const std::size_t end = out.edge_end[a - out.lo];
        const Repaired* rp = next < p.rp_end && repaired[next].a == a ? &repaired[next++] : nullptr;
        const std::size_t nr = rp ? rp->results.size() : 0;
        for (std::size_t j = 0; we < end || j < nr; ++e) {
          from[e] = a;
          if (j == nr || (we < end && out.to[we] < rp->results[j].b)) {
            to[e] = out.to[we];
            useful[e] = out.useful[we];
            const auto sd = out.sides[we];
            out.third.copy(wt, third.data() + h, sd[0] + sd[1]);
            wt += sd[0] + sd[1];
            tri_begin[2 * e + 1] = h + sd[0];
            h += sd[0] + sd[1];
            ++we;
          } else {
            const PairResult& r = rp->results[j++];
            to[e] = r.b;
            useful[e] = r.useful;
            std::copy(rp->third.begin() + static_cast<std::ptrdiff_t>(r.left_begin),
                      rp->third.begin() + static_cast<std::ptrdiff_t>(r.right_end),
                      third.begin() + static_cast<std::ptrdiff_t>(h));
            tri_begin[2 * e + 1] = h + (r.left_end - r.left_begin);
            h += r.right_end - r.left_begin;
          }
          tri_begin[2 * e + 2] = h;
        }
        edge_begin[a + 1] = e;
      }
      HODT_ASSERT(e == p.e + p.edges && h == p.h + p.thirds && we == p.we_end &&
                  wt == p.wt + p.worker_thirds);
      out.to.done(p.we, p.we_end - p.we);
      out.useful.done(p.we, p.we_end - p.we);
      out.sides.done(p.we, p.we_end - p.we);
      out.third.done(p.wt, p.worker_thirds);
    });
  });
  for (int c = 1; c < chunks; ++c) outs[c].release();
}

// ---------------------------------------------------------------------------------------------
// Restricted build for a simple polygon (OrderK::for_polygon).
//
// What is evaluated. The polygon solvers (Equation (1) and the DPs of Section 4, all through
// build_chord_graph) start at the root edge (p_0, p_{n-1}) of the polygon's boundary and read, for
// each chord they reach, the empty order-<=k triangles on its inner side; of such a triangle (p_s,
// p_q, p_t) they look up the sides that are not boundary edges (diagonals, the chords they read
// next), and use the triangle only when both are stored. They never look up a boundary edge but the
// root. The restricted build evaluates the closure of that rule: the seeds are the root edge and
// the Delaunay edges of the points that are diagonals (any diagonals would do; these make the
// closure grow from everywhere at once, so that the sweeps below rarely meet a pair for a point
// already swept); evaluating a pair (a, b) gives its empty order-<=K triangles (a, b, x) on its
// inner side (the side away from the root edge, Impl::inner_side: the only side a solver reads),
// exactly as the full build (the same Evaluator: same third points, orders and sweep order; the
// other side is searched only as far as their counts need, see search_pencil), and each with x
// strictly between a and b along the cycle (Impl::inner_third; the others are outside the polygon)
// makes (a, x) and (b, x) candidate pairs, kept when the segment is the root edge or a diagonal
// (the caller's exact test). A pair is stored when it has such a triangle. So every chord a solver
// reads from this root is in the closure (by induction from the root: each is a side of a triangle
// found on the chord before), stored with the full build's third points of its inner side, and
// every diagonal it looks up on the way is stored iff the full build's structure has a triangle on
// its inner side (else the solver cannot use it); the solvers' chord graph is the same as on the
// full build, and so are their answers. A solver given the polygon with another root edge (the
// cycle rotated) rebuilds the structure for it (build_chord_graph). Pairs outside the polygon,
// boundary edges other than the root (a quarter of the polygon pairs at k = 3, read by no solver)
// and diagonals met only from the far side of a chord are never evaluated. The pencils are
// evaluated by the graph search (search_pencil) alone: a polygon point has about two pairs, too few
// to pay for gathering its neighbourhood (evaluate_local), measured 12.9 -> 11.2 ms per build
// at n = 2000, k = 3. The closure is the least set closed under the rule, so it does not depend on
// the order in which pairs are taken: each pair of it is evaluated exactly once (by the one task
// owning its smaller point in that round, which skips the partners evaluated before), and the
// results are merged sorted by (a, b), so the structure is identical for every processing order and
// thread count.
//
// Worklist. Unlike the full build (where a point's pairs are all met from its Delaunay edges by
// the time it is processed, see run_chunk), a pair may be discovered for a point already
// processed, so the build runs in rounds. Round 1 cuts the Hilbert order into one chunk per
// thread; each chunk sweeps its points in order (a pair for a later point of the chunk joins
// that point's list), then sweeps its backlog (pairs for points of the chunk already swept,
// grouped by point) again and again until nothing of the chunk is left. Pairs for points of
// other chunks are late: the next round groups them by their smaller point, cuts the points
// with pairs into at most one group per thread (each group owning a range of points, so a
// pair for any point of its range stays in the group), and so on until no pair is left. A
// round's overhead is a sort of its late pairs and the walk of its points' earlier results
// (their evaluated partners, skipped): proportional to its work, not to n. With one thread,
// round 1 is the only round. A point's results may then come in several batches (one per
// sweep that evaluated something new for it); the merge sorts them by partner.
namespace {

struct RRes {  // one stored pair of a batch
  int b;
  Order useful;
  std::uint32_t nl, nr;  // numbers of third points left and right
};
struct REntry {  // one batch: the results of one run of the Evaluator for point a
  int a;
  std::int64_t prev;  // the previous batch of a (global id), -1: none
  std::size_t res_begin, res_end;    // into RoundOut::res
  std::size_t part_begin, part_end;  // into RoundOut::partners: every partner evaluated
  std::size_t third_begin;           // into RoundOut::third: the first result's
};
struct RoundOut {  // what one chunk of one round produced
  std::vector<REntry> entries;
  std::vector<RRes> res;
  // Third points in blocks: the merge reads those of a round-1 chunk's first sweep (in point
  // order: [0, main_end)) front to back, returning each block to the system once read, so
  // that the merge never holds two copies of them; the others it reads in place.
  Blocks<ThirdPoint> third;
  std::size_t main_end = 0;
  std::vector<int> partners;
  std::vector<std::array<int, 2>> late;  // pairs (u, v), u outside the chunk's range
};
// The candidate partners of the points of one sweep (j: the sweep's j-th point), in the order
// they came, repeats included (Evaluator::offer tests each partner once): lists in one pool,
// so that no point allocates its own, and a point's nodes are reused once it is swept.
struct CandLists {
  std::vector<int> head, tail;           // per point: first and last node, -1 when none
  std::vector<std::array<int, 2>> node;  // {partner, next node or -1}
  int free = -1;                         // released nodes, linked
  explicit CandLists(std::size_t points) : head(points, -1), tail(points, -1) {}
  bool empty(std::size_t j) const { return head[j] < 0; }
  // v becomes a candidate of point j.
  void append(std::size_t j, int v) {
    int x = free;
    if (x >= 0) {
      free = node[static_cast<std::size_t>(x)][1];
      node[static_cast<std::size_t>(x)] = {v, -1};
    } else {
      x = static_cast<int>(node.size());
      node.push_back({v, -1});
    }
    if (tail[j] < 0)
      head[j] = x;
    else
      node[static_cast<std::size_t>(tail[j])][1] = x;
    tail[j] = x;
  }
  // Calls f on the candidates of point j, then forgets them.
  template <class F>
  void take(std::size_t j, F&& f) {
    if (head[j] < 0) return;
    for (int x = head[j]; x >= 0; x = node[static_cast<std::size_t>(x)][1])
      f(node[static_cast<std::size_t>(x)][0]);
    node[static_cast<std::size_t>(tail[j])][1] = free;
    free = head[j];
    head[j] = tail[j] = -1;
  }
};
constexpr int kOutShift = 32;
constexpr std::int64_t kEntryMask = (std::int64_t{1} << kOutShift) - 1;

}  // namespace

void OrderK::Impl::build_restricted(int K, unsigned threads) {
  // The cycle's neighbours in internal indices, turned counter-clockwise: the cycle is
  // counter-clockwise iff it turns left at its lexicographically smallest vertex (an extreme
  // vertex of a simple polygon: never collinear with its two neighbours).
  ring.assign(static_cast<std::size_t>(n), {-1, -1});
  cycle_pos.assign(static_cast<std::size_t>(n), -1);
  for (std::size_t i = 0; i < polygon_boundary.size(); ++i)
    cycle_pos[to_internal[polygon_boundary[i]]] = static_cast<int>(i);
  int low = -1;
  for (int v = 0; v < n; ++v) {
    const int iv = to_input[v];
    if (cycle_nb[2 * static_cast<std::size_t>(iv)] < 0) continue;
    ring[v] = {to_internal[cycle_nb[2 * static_cast<std::size_t>(iv)]],
               to_internal[cycle_nb[2 * static_cast<std::size_t>(iv) + 1]]};
    if (low < 0 || P[v].x < P[low].x || (P[v].x == P[low].x && P[v].y < P[low].y)) low = v;
  }
  HODT_ASSERT(low >= 0);
  const int turn = orient(ring[low][0], low, ring[low][1]);
  if (turn == 0) throw InputError("OrderK::for_polygon: the boundary is not a simple polygon");
  cycle_ccw = turn > 0;
  if (turn < 0)
    for (auto& r : ring) std::swap(r[0], r[1]);
  {
    const int r0 = to_internal[polygon_boundary.front()], r1 = to_internal[polygon_boundary.back()];
    root = {std::min(r0, r1), std::max(r0, r1)};
  }
  convex.assign(static_cast<std::size_t>(n), 0);
  for (int v = 0; v < n; ++v)
    if (ring[v][0] >= 0) convex[v] = orient(ring[v][0], v, ring[v][1]) >= 0;
  std::vector<std::int64_t> head(static_cast<std::size_t>(n), -1);  // last batch of each point
  std::vector<std::unique_ptr<RoundOut>> outs;
  std::vector<std::unique_ptr<Evaluator>> pool(std::max(1u, threads));  // one per chunk slot
  const auto entry_of = [&](std::int64_t id) -> std::pair<const RoundOut*, const REntry*> {
    const RoundOut* o = outs[static_cast<std::size_t>(id >> kOutShift)].get();
    return {o, &o->entries[static_cast<std::size_t>(id & kEntryMask)]};
  };

  // One chunk of a round: the points `pts` (sorted, distinct; dense: every point of [lo, hi))
  // with their candidate partners `cand`, to closure within [lo, hi).
  const auto process = [&](Evaluator& ev, std::size_t out_index, int lo, int hi,
                           std::vector<int> pts, CandLists cand, bool dense) {
    RoundOut& out = *outs[out_index];
    std::vector<std::array<int, 2>> backlog;
    for (;;) {
      std::size_t i = 0;
      // (maybe_inside: what offer would reject anyway is not carried; a pair for a listed
      // point is left to offer, which tests each partner once.)
      const auto pend = [&](int u, int v) {
        if (u < lo || u >= hi) {
          if (maybe_inside(u, v)) out.late.push_back({u, v});
          return;
        }
        if (u > pts[i]) {  // later in this sweep, when listed
          std::size_t j;
          if (dense) {
            j = static_cast<std::size_t>(u - lo);
          } else {
            const auto it = std::lower_bound(pts.begin() + static_cast<std::ptrdiff_t>(i) + 1,
                                             pts.end(), u);
            if (it == pts.end() || *it != u) {
              backlog.push_back({u, v});
              return;
            }
            j = static_cast<std::size_t>(it - pts.begin());
          }
          cand.append(j, v);
          return;
        }
        // Most of these were evaluated already (each side of a triangle is reported by the
        // other two): left out here rather than sorted with the backlog.
        for (std::int64_t id = head[u]; id >= 0;) {
          const auto [o, en] = entry_of(id);
          const int* ps = o->partners.data();
          if (std::find(ps + en->part_begin, ps + en->part_end, v) != ps + en->part_end) return;
          id = en->prev;
        }
        if (maybe_inside(u, v)) backlog.push_back({u, v});
      };
      for (; i < pts.size(); ++i) {
        const int u = pts[i];
        if (cand.empty(i)) continue;
        ev.begin(u);
        for (std::int64_t id = head[u]; id >= 0;) {
          const auto [o, en] = entry_of(id);
          for (std::size_t p = en->part_begin; p < en->part_end; ++p)
            ev.skip_partner(o->partners[p]);
          id = en->prev;
        }
        cand.take(i, [&ev](int v) { ev.offer(v); });
        if (!ev.has_partners()) continue;
        ev.run(pend, false);
        REntry en{u, head[u], out.res.size(), 0, out.partners.size(), 0, out.third.size()};
        for (const auto& r : ev.results) {
          out.res.push_back({r.b, r.useful, static_cast<std::uint32_t>(r.left_end - r.left_begin),
                             static_cast<std::uint32_t>(r.right_end - r.left_end)});
          for (std::size_t t = r.left_begin; t < r.right_end; ++t)
            out.third.push_back(ev.pair_third[t]);
        }
        en.res_end = out.res.size();
        out.partners.insert(out.partners.end(), ev.partners().begin(), ev.partners().end());
        en.part_end = out.partners.size();
        head[u] = (static_cast<std::int64_t>(out_index) << kOutShift) |
                  static_cast<std::int64_t>(out.entries.size());
        out.entries.push_back(en);
      }
      if (dense) out.main_end = out.third.size();  // the first sweep of a round-1 chunk
      if (backlog.empty()) break;
      // The backlog, grouped by point, is the next sweep.
      std::sort(backlog.begin(), backlog.end());
      backlog.erase(std::unique(backlog.begin(), backlog.end()), backlog.end());
      pts.clear();
      for (const auto& [u, v] : backlog)
        if (pts.empty() || pts.back() != u) pts.push_back(u);
      cand = CandLists(pts.size());
      for (std::size_t j = 0, q = 0; q < backlog.size(); ++q) {
        if (backlog[q][0] != pts[j]) ++j;
        cand.append(j, backlog[q][1]);
      }
      backlog.clear();
      dense = false;
    }
  };

  const auto limit =
      tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
  tbb::task_arena arena(
      static_cast<int>(std::min<std::size_t>(threads, std::max<std::size_t>(limit, 1))));
  const auto evaluator = [&](std::size_t slot) -> Evaluator& {
    if (!pool[slot]) pool[slot] = std::make_unique<Evaluator>(*this, K);
    return *pool[slot];
  };
  // Runs groups [0, G) of a round, group g on pool slot g.
  std::size_t round_base = 0;  // the outputs of the last round: [round_base, outs.size())
  const auto run_round = [&](std::size_t G, const auto& group) {
    const std::size_t base = outs.size();
    round_base = base;
    for (std::size_t g = 0; g < G; ++g) outs.push_back(std::make_unique<RoundOut>());
    if (G == 1) {
      group(std::size_t{0}, base);
      return;
    }
    arena.execute([&] {
      tbb::parallel_for(
          tbb::blocked_range<std::size_t>(0, G, 1),
          [&](const tbb::blocked_range<std::size_t>& range) {
            for (std::size_t g = range.begin(); g != range.end(); ++g) group(g, base + g);
          },
          tbb::simple_partitioner());
    });
  };

  // Round 1: Hilbert chunks, seeded with the root edge and the Delaunay edges (a, b), a < b
  // internally, that are not boundary edges (offer keeps the diagonals among them).
  const std::size_t G1 = std::min<std::size_t>(std::max(1u, threads), static_cast<std::size_t>(n));
  std::vector<int> lo(G1 + 1);  // chunk g of round 1: points [lo[g], lo[g + 1]), output g
  {
    const std::size_t G = G1;
    for (std::size_t g = 0; g <= G; ++g)
      lo[g] = static_cast<int>(static_cast<long long>(n) * static_cast<long long>(g) /
                               static_cast<long long>(G));
    run_round(G, [&](std::size_t g, std::size_t out_index) {
      const int a0 = lo[g], a1 = lo[g + 1];
      std::vector<int> pts(static_cast<std::size_t>(a1 - a0));
      std::iota(pts.begin(), pts.end(), a0);
      CandLists cand(pts.size());
      for (int a = a0; a < a1; ++a) {
        if (a == root[0]) cand.append(static_cast<std::size_t>(a - a0), root[1]);
        for (int q = adj_begin[a]; q < adj_begin[a + 1]; ++q)
          if (adj[q] > a && !boundary_pair(a, adj[q]))
            cand.append(static_cast<std::size_t>(a - a0), adj[q]);
      }
      process(evaluator(g), out_index, a0, a1, std::move(pts), std::move(cand), true);
    });
  }
  stats.rounds = 1;

  // Later rounds: the late pairs, grouped by point, cut into at most one group per thread.
  for (;;) {
    std::vector<std::array<int, 2>> late;
    for (std::size_t o = round_base; o < outs.size(); ++o) {
      auto& l = outs[o]->late;
      late.insert(late.end(), l.begin(), l.end());
      std::vector<std::array<int, 2>>().swap(l);
    }
    if (late.empty()) break;
    ++stats.rounds;
    std::sort(late.begin(), late.end());
    late.erase(std::unique(late.begin(), late.end()), late.end());
    std::vector<int> pts;
    std::vector<std::size_t> pair_begin;  // pairs of pts[i]: [pair_begin[i], pair_begin[i + 1])
    for (std::size_t j = 0; j < late.size(); ++j)
      if (pts.empty() || pts.back() != late[j][0]) {
        pts.push_back(late[j][0]);
        pair_begin.push_back(j);
      }
    pair_begin.push_back(late.size());
    // Small rounds on one thread (the result is the same either way).
    const std::size_t G =
        late.size() < 64 ? 1 : std::min<std::size_t>(std::max(1u, threads), pts.size());
    std::vector<std::size_t> first(G + 1);
    for (std::size_t g = 0; g <= G; ++g) first[g] = pts.size() * g / G;
    run_round(G, [&](std::size_t g, std::size_t out_index) {
      const int lo = g == 0 ? 0 : pts[first[g]];
      const int hi = g + 1 == G ? n : pts[first[g + 1]];
      std::vector<int> gp(pts.begin() + static_cast<std::ptrdiff_t>(first[g]),
                          pts.begin() + static_cast<std::ptrdiff_t>(first[g + 1]));
      CandLists cand(gp.size());
      for (std::size_t i = 0; i < gp.size(); ++i)
        for (std::size_t j = pair_begin[first[g] + i]; j < pair_begin[first[g] + i + 1]; ++j)
          cand.append(i, late[j][1]);
      process(evaluator(g), out_index, lo, hi, std::move(gp), std::move(cand), false);
    });
  }
  pool.clear();
  for (auto& o : outs) std::vector<int>().swap(o->partners);

  // Merge: every point's batches, its pairs sorted by partner, into the global arrays.
  std::vector<std::size_t> third_base(static_cast<std::size_t>(n) + 1, 0);
  for (int a = 0; a < n; ++a) {
    std::size_t ne = 0, nt = 0;
    for (std::int64_t id = head[a]; id >= 0;) {
      const auto [o, en] = entry_of(id);
      ne += en->res_end - en->res_begin;
      for (std::size_t r = en->res_begin; r < en->res_end; ++r) nt += o->res[r].nl + o->res[r].nr;
      id = en->prev;
    }
    edge_begin[a + 1] = edge_begin[a] + ne;
    third_base[a + 1] = third_base[a] + nt;
  }
  const std::size_t ne = edge_begin[n];
  from.resize(ne);
  to.resize(ne);
  useful.resize(ne);
  tri_begin.resize(2 * ne + 1);
  tri_begin[0] = 0;
  third.resize(third_base[n]);
  struct Src {
    int b;
    const RRes* r;
    const RoundOut* o;
    std::size_t t;  // first third point in o->third
    std::size_t h;  // destination in `third`
  };
  // Round-1 chunk g, with the outputs' third points as described at RoundOut.
  const auto fill = [&](std::size_t g) {
    RoundOut& main = *outs[g];
    std::vector<Src> src;
    for (int a = lo[g]; a < lo[g + 1]; ++a) {
      if (head[a] < 0) continue;  // no pair
      // Most points have one batch: its pairs are in partner order, its third points in one
      // piece (of the first sweep: the next unread part of main.third).
      if (const auto [o, en] = entry_of(head[a]); en->prev < 0) {
        std::size_t e = edge_begin[a], h = third_base[a];
        for (std::size_t r = en->res_begin; r < en->res_end; ++r, ++e) {
          const RRes& x = o->res[r];
          from[e] = a;
          to[e] = x.b;
          useful[e] = x.useful;
          tri_begin[2 * e + 1] = h + x.nl;
          h += x.nl + x.nr;
          tri_begin[2 * e + 2] = h;
        }
        HODT_ASSERT(e == edge_begin[a + 1] && h == third_base[a + 1]);
        const std::size_t m = h - third_base[a];
        if (o == &main && en->third_begin < main.main_end) {
          main.third.take(third.data() + third_base[a], m);
        } else {
          for (std::size_t i = 0; i < m; ++i)
            third[third_base[a] + i] = o->third[en->third_begin + i];
        }
        continue;
      }
      src.clear();
      for (std::int64_t id = head[a]; id >= 0;) {
        const auto [o, en] = entry_of(id);
        std::size_t t = en->third_begin;
        for (std::size_t r = en->res_begin; r < en->res_end; ++r) {
          src.push_back({o->res[r].b, &o->res[r], o, t, 0});
          t += o->res[r].nl + o->res[r].nr;
        }
        id = en->prev;
      }
      std::sort(src.begin(), src.end(), [](const Src& p, const Src& q) { return p.b < q.b; });
      std::size_t e = edge_begin[a], h = third_base[a];
      for (std::size_t j = 0; j < src.size(); ++j, ++e) {
        HODT_ASSERT(j == 0 || src[j - 1].b < src[j].b);  // each pair evaluated once
        const RRes& r = *src[j].r;
        from[e] = a;
        to[e] = r.b;
        useful[e] = r.useful;
        tri_begin[2 * e + 1] = h + r.nl;
        src[j].h = h;
        h += r.nl + r.nr;
        tri_begin[2 * e + 2] = h;
      }
      HODT_ASSERT(e == edge_begin[a + 1] && h == third_base[a + 1]);
      // a's batch of the first sweep (at most one, its pairs in partner order) is the next
      // unread part of main.third.
      for (const Src& x : src) {
        const std::size_t m = x.r->nl + x.r->nr;
        if (x.o == &main && x.t < main.main_end) {
          main.third.take(third.data() + x.h, m);
        } else {
          for (std::size_t i = 0; i < m; ++i) third[x.h + i] = x.o->third[x.t + i];
        }
      }
    }
  };
  if (G1 == 1) {
    fill(0);
  } else {
    arena.execute([&] {
      tbb::parallel_for(
          tbb::blocked_range<std::size_t>(0, G1, 1),
          [&](const tbb::blocked_range<std::size_t>& range) {
            for (std::size_t g = range.begin(); g != range.end(); ++g) fill(g);
          },
          tbb::simple_partitioner());
    });
  }
}

// ---------------------------------------------------------------------------------------------

OrderK::OrderK(const std::vector<Point2>& points, int max_k, unsigned threads)
    : impl_(std::make_unique<Impl>()) {
  impl_->build(points, max_k, threads, false);
}

OrderK::OrderK(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

OrderK OrderK::for_polygon(const std::vector<Point2>& points, const std::vector<int>& boundary,
                           std::function<bool(int, int)> is_diagonal, int max_k,
                           unsigned threads,
                           std::function<void(const DelaunayTriangulation&)> on_delaunay) {
  const std::size_t n = points.size();
  if (n < 3) throw InputError("OrderK::for_polygon: fewer than 3 points");
  if (boundary.size() < 3) throw InputError("OrderK::for_polygon: the boundary has fewer than 3 vertices");
  if (!is_diagonal) throw InputError("OrderK::for_polygon: no diagonal test");
  auto impl = std::make_unique<Impl>();
  impl->cycle_nb.assign(2 * n, -1);
  const std::size_t m = boundary.size();
  for (std::size_t i = 0; i < m; ++i) {
    const int v = boundary[i];
    if (v < 0 || static_cast<std::size_t>(v) >= n)
      throw InputError("OrderK::for_polygon: boundary vertex " + std::to_string(v) +
                       " is not a point index");
    if (impl->cycle_nb[2 * static_cast<std::size_t>(v)] >= 0)
      throw InputError("OrderK::for_polygon: boundary vertex " + std::to_string(v) +
                       " occurs twice");
    impl->cycle_nb[2 * static_cast<std::size_t>(v)] = boundary[(i + m - 1) % m];
    impl->cycle_nb[2 * static_cast<std::size_t>(v) + 1] = boundary[(i + 1) % m];
  }
  impl->restricted = true;
  impl->polygon_boundary = boundary;
  impl->is_diagonal = std::move(is_diagonal);
  impl->on_delaunay = std::move(on_delaunay);
  impl->build(points, max_k, threads, true);
  impl->is_diagonal = nullptr;  // the caller's test may refer to objects that go away
  impl->on_delaunay = nullptr;
  std::vector<int>().swap(impl->cycle_nb);
  std::vector<std::array<int, 2>>().swap(impl->ring);
  std::vector<int>().swap(impl->cycle_pos);
  std::vector<std::uint8_t>().swap(impl->convex);
  return OrderK(std::move(impl));
}

bool OrderK::restricted() const noexcept { return impl_->restricted; }
const std::vector<int>& OrderK::polygon_boundary() const noexcept { return impl_->polygon_boundary; }

namespace {
[[noreturn]] void restricted_error(const char* what) {
  throw InputError(std::string("OrderK::") + what +
                   ": the structure was built for a polygon (OrderK::for_polygon / "
                   "polygon_order_k), which holds only its root edge and diagonals, with the "
                   "triangles on their inner sides; build the full structure");
}
}  // namespace
OrderK::~OrderK() = default;
OrderK::OrderK(OrderK&&) noexcept = default;
OrderK& OrderK::operator=(OrderK&&) noexcept = default;

int OrderK::max_k() const noexcept { return impl_->max_k; }
std::size_t OrderK::size() const noexcept { return static_cast<std::size_t>(impl_->n); }
const std::vector<Point2>& OrderK::points() const noexcept { return impl_->input_points; }
std::size_t OrderK::edge_count() const noexcept { return impl_->from.size(); }
const OrderKStats& OrderK::stats() const noexcept {
  Impl& I = *impl_;
  std::call_once(I.triangles_counted, [&I] { I.stats.triangles = I.count_triangles(); });
  return I.stats;
}
const DelaunayTriangulation& OrderK::delaunay() const noexcept { return impl_->delaunay_out; }
const std::vector<int>& OrderK::delaunay_twins() const noexcept { return impl_->dt_twin; }
const std::vector<std::uint32_t>& OrderK::delaunay_edges() const noexcept {
  return impl_->dt_edge;
}

std::array<int, 2> OrderK::edge(std::size_t e) const {
  const int a = impl_->to_input[impl_->from[e]], b = impl_->to_input[impl_->to[e]];
  return a < b ? std::array<int, 2>{a, b} : std::array<int, 2>{b, a};
}

std::optional<std::size_t> OrderK::find_edge(int a, int b) const {
  const int n = impl_->n;
  if (a < 0 || b < 0 || a >= n || b >= n || a == b) return std::nullopt;
  return impl_->find_internal(impl_->to_internal[a], impl_->to_internal[b]);
}

int OrderK::useful_order(std::size_t e) const {
  if (impl_->restricted) restricted_error("useful_order");
  const auto u = impl_->useful[e];
  return u == kNone ? kNotUseful : u;
}

bool OrderK::is_fixed(std::size_t e, int k) const {
  if (impl_->restricted) return false;  // crossings not computed
  const auto u = impl_->useful[e];
  if (u == kNone || u > k) return false;
  const auto c = impl_->cross[e];
  return c == kNone || c > k;
}

std::span<const ThirdPoint> OrderK::third_points(std::size_t e, int side) const {
  const Impl& I = *impl_;
  // Stored sides are relative to internal from->to; edge(e) is by input index.
  const bool reversed = I.to_input[I.from[e]] > I.to_input[I.to[e]];
  const int s = reversed ? 1 - side : side;
  const std::size_t lo = I.tri_begin[2 * e + s], hi = I.tri_begin[2 * e + s + 1];
  return {I.third.data() + lo, hi - lo};
}

std::vector<std::array<int, 2>> OrderK::useful_edges(int k) const {
  if (impl_->restricted) restricted_error("useful_edges");
  std::vector<std::array<int, 2>> out;
  for (std::size_t e = 0; e < edge_count(); ++e)
    if (useful_order(e) <= k) out.push_back(edge(e));
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::array<int, 2>> OrderK::fixed_edges(int k) const {
  if (impl_->restricted) restricted_error("fixed_edges");
  std::vector<std::array<int, 2>> out;
  for (std::size_t e = 0; e < edge_count(); ++e)
    if (is_fixed(e, k)) out.push_back(edge(e));
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<OrderKTriangle> OrderK::triangles(int k) const {
  const Impl& I = *impl_;
  std::vector<OrderKTriangle> out;
  for (std::size_t e = 0; e < edge_count(); ++e)
    for (std::size_t t = I.tri_begin[2 * e]; t < I.tri_begin[2 * e + 2]; ++t) {
      const ThirdPoint& tp = I.third[t];
      if (tp.order > k || !I.reports_triangle(e, I.to_internal[tp.c])) continue;  // once
      std::array<int, 3> v{I.to_input[I.from[e]], I.to_input[I.to[e]], tp.c};
      std::sort(v.begin(), v.end());
      out.push_back({v[0], v[1], v[2], tp.order});
    }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<OrderKTriangle> OrderK::useful_triangles(int k) const {
  if (impl_->restricted) restricted_error("useful_triangles");
  std::vector<OrderKTriangle> out;
  for (const auto& t : triangles(k)) {
    const auto e1 = find_edge(t.a, t.b), e2 = find_edge(t.b, t.c), e3 = find_edge(t.a, t.c);
    if (e1 && e2 && e3 && useful_order(*e1) <= k && useful_order(*e2) <= k &&
        useful_order(*e3) <= k)
      out.push_back(t);
  }
  return out;
}

std::optional<int> OrderK::triangle_order(int a, int b, int c) const {
  // A full build lists every empty order-<=K triangle on each of its sides; a restricted one
  // on the stored sides whose inner side it is on (see for_polygon), so all three are read.
  const std::array<std::array<int, 3>, 3> sides = {{{a, b, c}, {b, c, a}, {a, c, b}}};
  for (int i = 0; i < (impl_->restricted ? 3 : 1); ++i) {
    const auto e = find_edge(sides[i][0], sides[i][1]);
    if (!e) continue;
    for (int side = 0; side < 2; ++side)
      for (const ThirdPoint& tp : third_points(*e, side))
        if (tp.c == sides[i][2]) return tp.order;
    if (!impl_->restricted) return std::nullopt;  // the side is stored with all its triangles
  }
  return std::nullopt;
}

}  // namespace hodt
