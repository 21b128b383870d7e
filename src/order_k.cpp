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
// Exactness. s is computed in double together with an error bound; whenever two intervals
// overlap or an orientation is uncertain, CGAL's exact filtered predicates decide. No epsilon
// decides anything.
#include "hodt/order_k.hpp"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/hilbert_sort.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>

#include "hodt/error.hpp"

namespace hodt {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using CPoint = Kernel::Point_2;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, Kernel>;
using Tds = CGAL::Triangulation_data_structure_2<Vb>;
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

}  // namespace

struct OrderK::Impl {
  int n = 0;
  int max_k = 0;
  std::vector<Point2> input_points;  // input order
  std::vector<Point2> P;             // internal (Hilbert) order
  std::vector<CPoint> CP;            // the same, as CGAL points
  std::vector<int> to_input;         // internal -> input index
  std::vector<int> to_internal;      // input -> internal index

  // Delaunay adjacency (internal indices), CSR.
  std::vector<int> adj_begin, adj;

  // Edges, CSR by lower internal endpoint; edge e = (from[e], to[e]), from < to internally.
  std::vector<std::size_t> edge_begin;  // size n + 1
  std::vector<int> from, to;
  std::vector<Order> useful;  // useful order, kNone when > K
  std::vector<Order> cross;   // least useful order of a crossing edge, kNone when none
  std::vector<std::uint8_t> is_dt;
  // Third points: entries [tri_begin[2e], tri_begin[2e+1]) left of from->to,
  // [tri_begin[2e+1], tri_begin[2e+2]) right of it. Third point indices are INPUT indices.
  std::vector<std::size_t> tri_begin;
  std::vector<ThirdPoint> third;

  OrderKStats stats;
  DelaunayTriangulation delaunay_out;  // the Delaunay triangulation built, in input indices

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
    const double d = t1 - t2, e = 4e-16 * (abs_(t1) + abs_(t2));
    if (d > e) return 1;
    if (d < -e) return -1;
    return orient_exact_cold(i, j, l);
  }

  void build(const std::vector<Point2>& points, int K);
  void build_delaunay(DT& dt, std::vector<DT::Vertex_handle>& vh);
  void mark_crossings(const DT& dt, const std::vector<DT::Vertex_handle>& vh);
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

static int search_pencil(const OrderK::Impl& I, int a, int b, int K, Search& S, Pencil& pen) {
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
    const double eD = 6e-16 * (abs_(t1) + abs_(t2));
    const double aD = abs_(D);
    if (aD > 2 * eD) {
      const double ux = pw.x - pb.x, uy = pw.y - pb.y;
      const double n1 = wx * ux, n2 = wy * uy;
      const double N = n1 + n2;
      const double eN = 6e-16 * (abs_(n1) + abs_(n2));
      const double inv = 1.0 / aD;
      const double v = N * inv;
      // |v - exact| <= (eN + |v| eD) / (aD - eD) + rounding, with aD - eD >= aD / 2; doubled.
      const double e = 4 * (eN + abs_(v) * eD) * inv + 1e-15 * abs_(v) + 1e-300;
      const int s = D > 0 ? 0 : 1;
      // Once K + 1 points are expanded on this side, their (K + 1)-th smallest s + err only
      // decreases: a point above it is never expanded.
      if (S.hi[s].size() >= keep && v - e > S.hi[s][keep - 1]) return;
      S.heap[s].push_back({v, e, w});
      std::push_heap(S.heap[s].begin(), S.heap[s].end(), heap_greater);
      return;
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
    for (int s = 0; s < 2; ++s) {
      Side& sd = pen.side[s];
      auto& h = S.heap[s];
      while (!h.empty()) {
        const PencilPoint top = h.front();
        auto& hi = S.hi[s];
        if (hi.size() >= keep && top.s - top.err > hi[keep - 1]) break;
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
  std::vector<int> stamp, index;         // stamp[w] == a + 1: w is local, at index[w]
  // per-pencil scratch
  std::vector<double> v, e;
  std::vector<double> dcls;              // 0 left, 1 right, 2 unknown side, 3 b
  std::vector<double> lo[2], hi[2];      // key -/+ err on side s, +infinity off side s
  void reserve_scratch() {
    const std::size_t need = id.size() + 2;
    if (v.size() >= need) return;
    const std::size_t sz = std::max<std::size_t>(64, 2 * need);
    v.resize(sz);
    e.resize(sz);
    dcls.resize(sz);
    for (int s = 0; s < 2; ++s) {
      lo[s].resize(sz);
      hi[s].resize(sz);
    }
  }
  std::vector<PencilPoint> empty;        // frontier of a local evaluation (none needed)

  explicit Local(int n) : stamp(n, 0), index(n, 0) {}

  void add(const OrderK::Impl& I, int w) {
    stamp[w] = a + 1;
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
    a = a_;
    h = 0;
    id.clear();
    layer_end.assign(1, 1);
    add(I, a);
  }
  // Adds hop h + 1, unless that would exceed `cap` points; false then (nothing added).
  bool grow(const OrderK::Impl& I, std::size_t cap) {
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
          if (stamp[u] != a + 1 && stamp[u] != -(a + 1)) {
            stamp[u] = -(a + 1);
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
        if (stamp[u] != a + 1) add(I, u);
      }
    layer_end.push_back(static_cast<int>(id.size()));
    ++h;
    return true;
  }
  bool contains(int w) const { return stamp[w] == a + 1; }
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
// Keys of the local points [lo, hi) for the pencil (a, b), by the operations of search_pencil;
// cls 2 when the side is uncertain.
// Keys of the local points [lo, hi) for the pencil (a, b): the operations of search_pencil's
// `meet`, two points at a time (IEEE double operations, so the values are the same); cls 2 when
// the side is uncertain. The arrays are padded to an even length.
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
static void local_keys(Local& L, int lo, int hi, double bx, double by, double pbx, double pby) {
  const double* X = L.X.data();
  const double* Y = L.Y.data();
  const double* PX = L.PX.data();
  const double* PY = L.PY.data();
  double* V = L.v.data();
  double* E = L.e.data();
  double* C = L.dcls.data();
  double* LO0 = L.lo[0].data();
  double* LO1 = L.lo[1].data();
  double* HI0 = L.hi[0].data();
  double* HI1 = L.hi[1].data();
  constexpr double inf = std::numeric_limits<double>::infinity();
  const V2d vbx = {bx, bx}, vby = {by, by}, vpbx = {pbx, pbx}, vpby = {pby, pby};
  const V2d c6 = {6e-16, 6e-16}, c4 = {4.0, 4.0}, c15 = {1e-15, 1e-15}, c300 = {1e-300, 1e-300};
  const V2d one = {1.0, 1.0}, two = {2.0, 2.0}, zero = {0.0, 0.0}, vinf = {inf, inf};
  const V2i vinfi = reinterpret_cast<V2i>(vinf);
  for (int j = lo & ~1; j < hi; j += 2) {
    const V2d wx = load2(X + j), wy = load2(Y + j);
    const V2d t1 = vbx * wy, t2 = vby * wx;
    const V2d D = t1 - t2;
    const V2d eD = c6 * (vabs(t1) + vabs(t2));
    const V2d aD = vabs(D);
    const V2d ux = load2(PX + j) - vpbx, uy = load2(PY + j) - vpby;
    const V2d n1 = wx * ux, n2 = wy * uy;
    const V2d N = n1 + n2;
    const V2d eN = c6 * (vabs(n1) + vabs(n2));
    const V2d inv = one / aD;
    const V2d v = N * inv;
    const V2d av = vabs(v);
    const V2d e = c4 * (eN + av * eD) * inv + c15 * av + c300;
    store2(V + j, v);
    store2(E + j, e);
    const V2i sure = aD > two * eD, left = D > zero;
    const V2i is0 = sure & left, is1 = sure & ~left;
    const V2i side = (reinterpret_cast<V2i>(one) & ~left) | (reinterpret_cast<V2i>(zero) & left);
    store2(C + j, reinterpret_cast<V2d>((side & sure) | (reinterpret_cast<V2i>(two) & ~sure)));
    const V2i l = reinterpret_cast<V2i>(v - e), h = reinterpret_cast<V2i>(v + e);
    store2(LO0 + j, reinterpret_cast<V2d>((l & is0) | (vinfi & ~is0)));
    store2(LO1 + j, reinterpret_cast<V2d>((l & is1) | (vinfi & ~is1)));
    store2(HI0 + j, reinterpret_cast<V2d>((h & is0) | (vinfi & ~is0)));
    store2(HI1 + j, reinterpret_cast<V2d>((h & is1) | (vinfi & ~is1)));
  }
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

static LocalResult evaluate_local(const OrderK::Impl& I, Local& L, int jb, int K, Pencil& pen,
                                  int& on_segment, std::size_t cap, int max_hops) {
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
  const Point2 &pa = I.P[a], &pb = I.P[b];
  const int d0 = std::max(2, L.hop(jb) + 1);
  int d = 0;  // hops processed
  for (;;) {
    if (d == L.h && (d >= max_hops || !L.grow(I, cap))) return LocalResult::fail;
    ++d;
    const int lo = L.layer_end[d - 1], hi = L.layer_end[d];
    L.reserve_scratch();
    local_keys(L, lo, hi, bx, by, pbx, pby);
    L.dcls[jb] = 3;  // b itself
    L.lo[0][jb] = L.lo[1][jb] = L.hi[0][jb] = L.hi[1][jb] = inf;
    bool badB = false;  // a point of hop d on the segment or of unknown side
    const double* C = L.dcls.data();
    double minB[2] = {inf, inf};
    bool hasB[2] = {false, false};
    for (int s = 0; s < 2; ++s) {
      const double* H = L.hi[s].data();
      const double* LO = L.lo[s].data();
      double* t = tp[s];
      double thr = t[keep - 1], m = inf;
      for (int j = lo; j < hi; ++j) {
        if (H[j] < thr) [[unlikely]] {
          keep_smallest(t, keep, H[j]);
          thr = t[keep - 1];
        }
        m = LO[j] < m ? LO[j] : m;
      }
      minB[s] = m;
    }
    int sides[2] = {0, 0};
    for (int j = lo; j < hi; ++j) {
      const double cd = C[j];
      sides[0] += cd == 0;
      sides[1] += cd == 1;
      if (cd == 2) [[unlikely]] {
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
    hasB[0] = sides[0] > 0;
    hasB[1] = sides[1] > 0;
    if (d < d0 || badB) continue;
    double T[2];
    for (int s = 0; s < 2; ++s) T[s] = tp[s][keep - 1];  // infinite with fewer than K + 1
    bool ok = true;
    for (int s = 0; s < 2 && ok; ++s) {
      const int o = 1 - s;
      // R_s holds side-s points of key <= T_s and other-side points of key <= -T_s.
      if (hasB[s] && !(minB[s] > T[s])) ok = false;
      if (hasB[o] && !(minB[o] > -T[s])) ok = false;
    }
    if (!ok) continue;
    const int end = hi;
    const double* V = L.v.data();
    const double* E = L.e.data();
    for (int s = 0; s < 2; ++s) {
      Side& sd = pen.side[s];
      auto& nr = sd.near;
      nr.clear();
      const double* LO = L.lo[s].data();
      // (off-side entries are +infinity; an infinite T_s takes every side-s point)
      const double t = T[s] < inf ? T[s] : std::numeric_limits<double>::max();
      for (int j = 1; j < end; ++j) {
        if (!(LO[j] <= t)) continue;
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

}  // namespace

void OrderK::Impl::build_delaunay(DT& dt, std::vector<DT::Vertex_handle>& vh) {
  vh.assign(n, {});
  DT::Face_handle hint;
  for (int i = 0; i < n; ++i) {
    vh[i] = dt.insert(CP[i], hint);
    vh[i]->info() = i;
    hint = vh[i]->face();
  }
  HODT_ASSERT(static_cast<int>(dt.number_of_vertices()) == n);
  adj_begin.assign(n + 1, 0);
  adj.clear();
  adj.reserve(6 * static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    auto c = dt.incident_vertices(vh[i]), done = c;
    do {
      if (!dt.is_infinite(c)) adj.push_back(c->info());
    } while (++c != done);
    adj_begin[i + 1] = static_cast<int>(adj.size());
  }
  // The same triangulation for users, in input indices (hodt::delaunay's layout).
  DelaunayTriangulation& D = delaunay_out;
  D.triangles.clear();
  D.triangles.reserve(dt.number_of_faces());
  for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f)
    D.triangles.push_back({to_input[f->vertex(0)->info()], to_input[f->vertex(1)->info()],
                           to_input[f->vertex(2)->info()]});
  D.adjacency_begin.assign(n + 1, 0);
  for (int i = 0; i < n; ++i) {
    const int v = to_internal[i];
    D.adjacency_begin[i + 1] = D.adjacency_begin[i] + (adj_begin[v + 1] - adj_begin[v]);
  }
  D.adjacency.resize(adj.size());
  for (int i = 0; i < n; ++i) {
    const int v = to_internal[i];
    std::transform(adj.begin() + adj_begin[v], adj.begin() + adj_begin[v + 1],
                   D.adjacency.begin() + D.adjacency_begin[i], [&](int w) { return to_input[w]; });
  }
  D.hull.clear();
  auto c = dt.incident_vertices(dt.infinite_vertex()), done = c;
  do {
    D.hull.push_back(to_input[c->info()]);
  } while (++c != done);
  // incident_vertices of the infinite vertex turns clockwise as seen from the hull's inside.
  std::reverse(D.hull.begin(), D.hull.end());
}

std::optional<std::size_t> OrderK::Impl::find_internal(int a, int b) const {
  if (a > b) std::swap(a, b);
  auto first = to.begin() + static_cast<std::ptrdiff_t>(edge_begin[a]);
  auto last = to.begin() + static_cast<std::ptrdiff_t>(edge_begin[a + 1]);
  auto it = std::lower_bound(first, last, b);
  if (it == last || *it != b) return std::nullopt;
  return static_cast<std::size_t>(it - to.begin());
}

void OrderK::Impl::mark_crossings(const DT& dt, const std::vector<DT::Vertex_handle>& vh) {
  cross.assign(from.size(), kNone);
  for (std::size_t e = 0; e < from.size(); ++e)
    if (!is_dt[e]) cross[e] = 0;  // a non-Delaunay edge is crossed by a Delaunay edge
  for (std::size_t e = 0; e < from.size(); ++e) {
    if (is_dt[e] || useful[e] == kNone) continue;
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
    // Walk: the segment a->b crosses edge (u, w), u right of a->b, w left.
    DT::Face_handle g = f->neighbor(f->index(vh[a]));
    for (int guard = 0;; ++guard) {
      HODT_ASSERT(guard <= n);
      const auto ce = find_internal(u, w);
      HODT_ASSERT(ce.has_value());
      cross[*ce] = std::min(cross[*ce], uo);
      const int j = g->index(f);
      const int z = g->vertex(j)->info();
      if (z == b) break;
      const int oz = orient(a, b, z);
      HODT_ASSERT(oz != 0);
      DT::Face_handle next;
      if (oz > 0) {  // crosses (u, z) next
        next = g->neighbor(g->index(vh[w]));
        w = z;
      } else {  // crosses (z, w) next
        next = g->neighbor(g->index(vh[u]));
        u = z;
      }
      f = g;
      g = next;
    }
  }
}

void OrderK::Impl::build(const std::vector<Point2>& points, int K) {
  const auto t0 = std::chrono::steady_clock::now();
  n = static_cast<int>(points.size());
  HODT_ASSERT(n >= 3);
  max_k = std::clamp(K, 0, std::max(0, n - 3));
  K = max_k;
  input_points = points;

  // Renumber along a Hilbert curve for locality.
  to_input.resize(n);
  {
    std::vector<CPoint> cp(n);
    for (int i = 0; i < n; ++i) cp[i] = CPoint(points[i].x, points[i].y);
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t{0});
    using Map = decltype(CGAL::make_property_map(cp));
    using Traits = CGAL::Spatial_sort_traits_adapter_2<Kernel, Map>;
    CGAL::hilbert_sort(order.begin(), order.end(), Traits(CGAL::make_property_map(cp)));
    for (int i = 0; i < n; ++i) to_input[i] = static_cast<int>(order[i]);
  }
  to_internal.resize(n);
  P.resize(n);
  CP.resize(n);
  for (int i = 0; i < n; ++i) {
    to_internal[to_input[i]] = i;
    P[i] = points[to_input[i]];
    CP[i] = CPoint(P[i].x, P[i].y);
  }

  DT dt;
  std::vector<DT::Vertex_handle> vh;
  build_delaunay(dt, vh);
  const auto t1 = std::chrono::steady_clock::now();
  stats.delaunay_seconds = std::chrono::duration<double>(t1 - t0).count();

  // Partners of a (points b > a with order(a, b) <= K) met before a is processed: every
  // evaluated pencil reports the circles through it holding at most K points, and each such
  // circle through u, v makes v a partner of u. Seen from a, the circles through a holding at
  // most K points are connected by moves along pencils (a, c) (in the plane inverted at a they
  // are the lines of the <= K levels, and a level is a connected chain), so evaluating the
  // pencils of a's partners, starting from its Delaunay neighbours, meets all of them.
  std::vector<std::vector<int>> pending(n);
  std::vector<int> seen(n, -1);  // seen[b] == a: b already a partner of a
  std::vector<int> partners;
  Search S;
  S.mark.assign(n, 0);
  Pencil pen;
  struct SideTri {
    PencilPoint x;
    int order;
  };
  std::vector<SideTri> side_tris;
  std::vector<int> inside, breaks;
  std::vector<double> pre_hi, suf_lo, opre_hi, osuf_lo;
  // Results of a's pencils, buffered to be stored sorted by b.
  struct PairResult {
    int b;
    Order useful;
    std::size_t left_begin, left_end, right_end;  // into pair_third
  };
  std::vector<PairResult> results;
  std::vector<ThirdPoint> pair_third;
  edge_begin.assign(n + 1, 0);
  tri_begin.assign(1, 0);
  {
    // Typical sizes on random points (bench/RESULTS.md), so that the arrays grow in place
    // instead of being copied; beyond K = 16 let them grow.
    const std::size_t k = static_cast<std::size_t>(std::min(K, 16));
    const std::size_t ne = static_cast<std::size_t>(n) * (3 + 2 * k);
    from.reserve(ne);
    to.reserve(ne);
    useful.reserve(ne);
    tri_begin.reserve(2 * ne + 1);
    third.reserve(static_cast<std::size_t>(n) * (6 + 11 * k));
  }

  // Neighbourhoods: at most K + 4 hops, gathered on demand, and at most local_cap points
  // (a point of huge degree, e.g. the centre of many cocircular points, leaves it to the search).
  const int local_hops = K + 4;
  const std::size_t local_cap = 64 + 24 * static_cast<std::size_t>(K + 2) * (K + 2);
  Local L(n);

  auto add_pending = [&](int u, int v) {  // v becomes a partner of u (u < v)
    auto& p = pending[u];
    if (std::find(p.begin(), p.end(), v) == p.end()) p.push_back(v);
  };

  for (int a = 0; a < n; ++a) {
    partners.clear();
    seen[a] = a;
    auto add_partner = [&](int b) {
      if (seen[b] != a) {
        seen[b] = a;
        partners.push_back(b);
      }
    };
    for (int q = adj_begin[a]; q < adj_begin[a + 1]; ++q)
      if (adj[q] > a) add_partner(adj[q]);
    for (int b : pending[a]) add_partner(b);
    std::vector<int>().swap(pending[a]);
    results.clear();
    pair_third.clear();

    // The neighbourhood of a, gathered once for all its pencils (grown on demand).
    bool local_ok = local_hops > 0;
    if (local_ok) {
      L.start(*this, a);
      local_ok = L.grow(*this, local_cap);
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
      if (local_ok && L.contains(b))
        local = evaluate_local(*this, L, L.index[b], K, pen, c0, local_cap, local_hops) ==
                LocalResult::ok;
      if (!local) c0 = search_pencil(*this, a, b, K, S, pen);
    evaluate:
      const PencilCounter pc{*this, pen, a, b};
      int side_useful[2] = {0, 0};
      breaks.clear();
      PairResult r{b, kNone, pair_third.size(), 0, 0};
      bool tie = false;
      for (int s = 0; s < 2 && !tie; ++s) {
        const Side& sd = pen.side[s];
        int first_count = -1;  // count at the side's first touching point (Lemma 1)
        const Side& ot = pen.side[1 - s];
        const bool fast = sd.uncertain.empty() && ot.uncertain.empty();
        // prefix maxima of s + err and suffix minima of s - err along sd.near (fast path)
        const std::size_t nn = sd.near.size();
        pre_hi.resize(nn + 1);
        suf_lo.resize(nn + 1);
        pre_hi[0] = -std::numeric_limits<double>::infinity();
        for (std::size_t j = 0; j < nn; ++j)
          pre_hi[j + 1] = std::max(pre_hi[j], sd.near[j].s + sd.near[j].err);
        suf_lo[nn] = std::numeric_limits<double>::infinity();
        for (std::size_t j = nn; j > 0; --j)
          suf_lo[j - 1] = std::min(suf_lo[j], sd.near[j - 1].s - sd.near[j - 1].err);
        // the same along ot.near
        const std::size_t on = ot.near.size();
        opre_hi.resize(on + 1);
        osuf_lo.resize(on + 1);
        opre_hi[0] = -std::numeric_limits<double>::infinity();
        for (std::size_t j = 0; j < on; ++j)
          opre_hi[j + 1] = std::max(opre_hi[j], ot.near[j].s + ot.near[j].err);
        osuf_lo[on] = std::numeric_limits<double>::infinity();
        for (std::size_t j = on; j > 0; --j)
          osuf_lo[j - 1] = std::min(osuf_lo[j], ot.near[j - 1].s - ot.near[j - 1].err);
        std::size_t idx = 0;  // position of x in sd.near (fast path)
        auto visit = [&](const PencilPoint& x) {
          int ns = -1, no = -1;
          bool listed = false;  // the points inside are sd.near[0, ns) (else in `inside`)
          if (fast) {
            // Keys well apart from x's: the counts are read off the sorted lists (a point of
            // sd.near before idx with s + err < s(x) - err(x) is strictly inside, one after it
            // with s - err > s(x) + err(x) is not; likewise on the other side against -s(x)).
            const std::size_t i = idx;
            if (pre_hi[i] < x.s - x.err && suf_lo[i + 1] > x.s + x.err) {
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
            if (opre_hi[j] < t - x.err && osuf_lo[j] > t + x.err) no = static_cast<int>(j);
          }
          if (no < 0) no = pc.count(1 - s, x, -x.s, x.err, nullptr);
          const int order = ns + no + c0;
          if (ns == 0 && first_count < 0) first_count = order;
          if (order > K) return;
          breaks.push_back(x.w);  // the circle through a, b, x holds at most K points
          if (c0 > 0) return;
          // Empty: no same-side point inside the circle lies in the closed triangle.
          auto in_triangle = [&](int w) {
            return s == 0 ? (orient(b, x.w, w) >= 0 && orient(x.w, a, w) >= 0)
                          : (orient(a, x.w, w) >= 0 && orient(x.w, b, w) >= 0);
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
          return inside_exact(a, b, y.w, x.w) > 0;
        };
        std::sort(side_tris.begin(), side_tris.end(), before);
        if (local)
          for (std::size_t j = 1; j < side_tris.size() && !tie; ++j)
            tie = !before(side_tris[j - 1], side_tris[j]);
        for (const auto& t : side_tris) pair_third.push_back({to_input[t.x.w], t.order});
        side_useful[s] = sd.total == 0 ? 0 : (first_count < 0 ? K + 1 : first_count);
        if (s == 0) r.left_end = pair_third.size();
      }
      if (tie) {
        // Third points on one circle: their order is the one the graph search gives.
        pair_third.resize(r.left_begin);
        local = false;
        c0 = search_pencil(*this, a, b, K, S, pen);
        goto evaluate;
      }
      r.right_end = pair_third.size();
      for (int x : breaks) {
        if (x > a) add_partner(x);
        const int u = std::min(b, x), v = std::max(b, x);
        if (u > a) add_pending(u, v);
      }
      const int uo = c0 > 0 ? K + 1 : std::max(side_useful[0], side_useful[1]);
      if (uo <= K) r.useful = static_cast<Order>(uo);
      if (uo > K && r.right_end == r.left_begin) continue;  // no use for this edge
      results.push_back(r);
    }
    std::sort(results.begin(), results.end(),
              [](const PairResult& p, const PairResult& q) { return p.b < q.b; });
    for (const auto& r : results) {
      from.push_back(a);
      to.push_back(r.b);
      useful.push_back(r.useful);
      third.insert(third.end(), pair_third.begin() + static_cast<std::ptrdiff_t>(r.left_begin),
                   pair_third.begin() + static_cast<std::ptrdiff_t>(r.right_end));
      tri_begin.push_back(third.size() - (r.right_end - r.left_end));
      tri_begin.push_back(third.size());
    }
    edge_begin[a + 1] = from.size();
  }

  // Delaunay edges.
  is_dt.assign(from.size(), 0);
  for (int a = 0; a < n; ++a)
    for (int q = adj_begin[a]; q < adj_begin[a + 1]; ++q)
      if (adj[q] > a) {
        const auto e = find_internal(a, adj[q]);
        HODT_ASSERT(e.has_value());
        is_dt[*e] = 1;
        HODT_ASSERT(useful[*e] == 0);
      }
  mark_crossings(dt, vh);

  const auto t2 = std::chrono::steady_clock::now();
  stats.points = static_cast<std::size_t>(n);
  stats.candidate_edges = from.size();
  std::size_t tris = 0;
  for (std::size_t e = 0; e < from.size(); ++e)
    for (std::size_t t = tri_begin[2 * e]; t < tri_begin[2 * e + 2]; ++t)
      if (to_internal[third[t].c] > to[e]) ++tris;
  stats.triangles = tris;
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
                 delaunay_out.hull.size()) * sizeof(int);
  stats.build_seconds = std::chrono::duration<double>(t2 - t0).count();
}

// ---------------------------------------------------------------------------------------------

OrderK::OrderK(const std::vector<Point2>& points, int max_k) : impl_(std::make_unique<Impl>()) {
  impl_->build(points, max_k);
}
OrderK::~OrderK() = default;
OrderK::OrderK(OrderK&&) noexcept = default;
OrderK& OrderK::operator=(OrderK&&) noexcept = default;

int OrderK::max_k() const noexcept { return impl_->max_k; }
std::size_t OrderK::size() const noexcept { return static_cast<std::size_t>(impl_->n); }
const std::vector<Point2>& OrderK::points() const noexcept { return impl_->input_points; }
std::size_t OrderK::edge_count() const noexcept { return impl_->from.size(); }
const OrderKStats& OrderK::stats() const noexcept { return impl_->stats; }
const DelaunayTriangulation& OrderK::delaunay() const noexcept { return impl_->delaunay_out; }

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
  const auto u = impl_->useful[e];
  return u == kNone ? kNotUseful : u;
}

bool OrderK::is_fixed(std::size_t e, int k) const {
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
  std::vector<std::array<int, 2>> out;
  for (std::size_t e = 0; e < edge_count(); ++e)
    if (useful_order(e) <= k) out.push_back(edge(e));
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::array<int, 2>> OrderK::fixed_edges(int k) const {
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
      if (tp.order > k || I.to_internal[tp.c] < I.to[e]) continue;  // once, from (min, mid)
      std::array<int, 3> v{I.to_input[I.from[e]], I.to_input[I.to[e]], tp.c};
      std::sort(v.begin(), v.end());
      out.push_back({v[0], v[1], v[2], tp.order});
    }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<OrderKTriangle> OrderK::useful_triangles(int k) const {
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
  const auto e = find_edge(a, b);
  if (!e) return std::nullopt;
  for (int side = 0; side < 2; ++side)
    for (const ThirdPoint& tp : third_points(*e, side))
      if (tp.c == c) return tp.order;
  return std::nullopt;
}

}  // namespace hodt
