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

inline double abs_(double v) { return v < 0 ? -v : v; }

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
  int orient(int i, int j, int l) const {
    const Point2 &p = P[i], &q = P[j], &r = P[l];
    const double t1 = (q.x - p.x) * (r.y - p.y), t2 = (q.y - p.y) * (r.x - p.x);
    const double d = t1 - t2, e = 4e-16 * (abs_(t1) + abs_(t2));
    if (d > e) return 1;
    if (d < -e) return -1;
    return orient_exact(i, j, l);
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
  std::vector<double> pre_hi, suf_lo;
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

    for (std::size_t pi = 0; pi < partners.size(); ++pi) {
      const int b = partners[pi];
      // Points on the open segment ab are inside every circle through a and b; the edge is
      // then in no triangulation, but its circles still lead to other partners.
      const int c0 = search_pencil(*this, a, b, K, S, pen);
      const PencilCounter pc{*this, pen, a, b};
      int side_useful[2] = {0, 0};
      breaks.clear();
      PairResult r{b, kNone, pair_third.size(), 0, 0};
      for (int s = 0; s < 2; ++s) {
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
        std::size_t idx = 0;  // position of x in sd.near (fast path)
        auto visit = [&](const PencilPoint& x) {
          inside.clear();
          int ns = -1, no = -1;
          if (fast) {
            // Keys well apart from x's: the counts are read off the sorted lists.
            const auto& nr = sd.near;
            const std::size_t i = idx;
            if (pre_hi[i] < x.s - x.err && suf_lo[i + 1] > x.s + x.err) {
              ns = static_cast<int>(i);
              for (std::size_t j = 0; j < i; ++j) inside.push_back(nr[j].w);
            }
            const double t = -x.s;
            int certain_in = 0;
            bool unsure = false;
            for (const auto& p : ot.near) {
              if (p.s + p.err < t - x.err)
                ++certain_in;
              else if (p.s - p.err <= t + x.err)
                unsure = true;
            }
            if (!unsure) no = certain_in;
          }
          if (ns < 0) {
            inside.clear();
            ns = pc.count(s, x, x.s, x.err, &inside);
          }
          if (ns + c0 > K) return;
          if (no < 0) no = pc.count(1 - s, x, -x.s, x.err, nullptr);
          const int order = ns + no + c0;
          if (ns == 0 && first_count < 0) first_count = order;
          if (order > K) return;
          breaks.push_back(x.w);  // the circle through a, b, x holds at most K points
          if (c0 > 0) return;
          // Empty: no same-side point inside the circle lies in the closed triangle.
          for (int w : inside)
            if (s == 0 ? (orient(b, x.w, w) >= 0 && orient(x.w, a, w) >= 0)
                       : (orient(a, x.w, w) >= 0 && orient(x.w, b, w) >= 0))
              return;
          side_tris.push_back({x, order});
        };
        side_tris.clear();
        for (idx = 0; idx < sd.near.size(); ++idx) visit(sd.near[idx]);
        for (const auto& u : sd.uncertain) visit(u);
        // Sweep order, exactly: p before q when p is strictly inside C(a, b, q).
        std::sort(side_tris.begin(), side_tris.end(), [&](const SideTri& p, const SideTri& q) {
          const PencilPoint &x = p.x, &y = q.x;
          if (!std::isinf(x.err) && !std::isinf(y.err) && abs_(x.s - y.s) > x.err + y.err)
            return x.s < y.s;
          return inside_exact(a, b, y.w, x.w) > 0;
        });
        for (const auto& t : side_tris) pair_third.push_back({to_input[t.x.w], t.order});
        side_useful[s] = sd.total == 0 ? 0 : (first_count < 0 ? K + 1 : first_count);
        if (s == 0) r.left_end = pair_third.size();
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
                tri_begin.size() * sizeof(std::size_t) + third.size() * sizeof(ThirdPoint);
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
