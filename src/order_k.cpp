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
// Locality (what makes it near-linear). order(a, w) is the least count(s) over the pencil of
// (a, w); Z(a) = {w : order(a, w) <= K}.
//  (i) If order(a, b) <= K then b is a Delaunay neighbour of a or of some z in Z(a): the points
//      of the closed disk induce a connected subgraph of the Delaunay triangulation, and every
//      point z of that disk has order(a, z) <= K (the circle through z tangent to the disk at a
//      lies inside it and has z on it).
// (ii) Counting over any local set L that contains Z(a) is exact whenever the local count is
//      <= K: a missing inside point w of least tangent circle at a would have order(a, w) <=
//      (local count) <= K, so w would be in Z(a), hence in L.
// So for each a we grow L(a) = N[{a} u Z(a)] by a fixpoint, using lower bounds of order(a, z)
// computed over the current L (a lower bound only makes L larger: safe), and then evaluate each
// pair (a, b), b > a, exactly over L(a).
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

constexpr std::uint8_t kNone = 255;  // "no useful order <= K" / "crossed by nothing"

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
  std::vector<std::uint8_t> useful;  // useful order, kNone when > K
  std::vector<std::uint8_t> cross;   // least useful order of a crossing edge, kNone when none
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
  std::size_t certain = 0;        // number of points on this side with a known key
  double E = 0;                   // largest key error on this side
  std::vector<PencilPoint> uncertain;  // s unknown (nearly on the line ab): always exact
};

// The pencil of (a, b) over a local set: every local point's key, error and side.
struct Pencil {
  Side side[2];  // 0 = left of a->b, 1 = right
  std::vector<double> key, err;
  std::vector<std::uint8_t> flag;  // 0 left, 1 right, 2 decide exactly
};

// The local set of a point a, as coordinates for fast evaluation.
struct LocalSet {
  std::vector<int> w;
  std::vector<double> x, y;
  void clear() {
    w.clear();
    x.clear();
    y.clear();
  }
  void push(int i, const Point2& p) {
    w.push_back(i);
    x.push_back(p.x);
    y.push_back(p.y);
  }
  std::size_t size() const { return w.size(); }
};

inline bool key_less(const PencilPoint& p, const PencilPoint& q) { return p.s < q.s; }

}  // namespace

// Classifies the local set against the pencil of (a, b) and keeps, per side, the K + 1 smallest
// keys and possible ties. Returns the number of points on the open segment ab: they are inside
// every circle of the pencil, and no triangulation uses the edge when there are any.
static int classify(const OrderK::Impl& I, int a, int b, const LocalSet& L, Pencil& pen, int K,
                    bool with_ties) {
  int on_segment = 0;
  const std::size_t keep = static_cast<std::size_t>(K) + 1;
  const Point2 &pa = I.P[a], &pb = I.P[b];
  const double bx = pb.x - pa.x, by = pb.y - pa.y;
  const double inf = std::numeric_limits<double>::infinity();
  const std::size_t m = L.size();
  pen.key.resize(m);
  pen.err.resize(m);
  pen.flag.resize(m);
  double* key = pen.key.data();
  double* err = pen.err.data();
  std::uint8_t* flag = pen.flag.data();
  const double* X = L.x.data();
  const double* Y = L.y.data();
  // key = ((w - a) . (w - b)) / |cross(b - a, w - a)|, i.e. s on the left and -s on the right.
  for (std::size_t i = 0; i < m; ++i) {
    const double wx = X[i] - pa.x, wy = Y[i] - pa.y;
    const double t1 = bx * wy, t2 = by * wx;
    const double D = t1 - t2;
    const double eD = 6e-16 * (abs_(t1) + abs_(t2));
    const double ux = X[i] - pb.x, uy = Y[i] - pb.y;
    const double n1 = wx * ux, n2 = wy * uy;
    const double N = n1 + n2;
    const double eN = 6e-16 * (abs_(n1) + abs_(n2));
    const double aD = abs_(D);
    const double v = N / aD;
    key[i] = v;
    err[i] = 2 * ((eN + abs_(v) * eD) / (aD - eD) + 4e-16 * abs_(v)) + 1e-300;
    flag[i] = aD > 2 * eD ? (D > 0 ? 0 : 1) : 2;
  }
  for (int s = 0; s < 2; ++s) {
    Side& sd = pen.side[s];
    sd.near.clear();
    sd.uncertain.clear();
    sd.E = 0;
    sd.certain = 0;
  }
  double thr[2] = {inf, inf};  // a key must be below this to enter `near` (once it is full)
  double last_rejected[2] = {inf, inf};
  for (std::size_t i = 0; i < m; ++i) {
    const int w = L.w[i];
    if (w == b) continue;
    const int s = flag[i];
    if (s == 2) {
      const int o = I.orient_exact(a, b, w);
      if (o == 0) {
        // On the line ab: inside every circle of the pencil when strictly between a and b.
        const Point2& pw = I.P[w];
        const bool between = (pa.x != pb.x) ? ((pw.x > pa.x) != (pw.x > pb.x))
                                            : ((pw.y > pa.y) != (pw.y > pb.y));
        on_segment += between;
        flag[i] = 3;
        continue;
      }
      flag[i] = 2;
      pen.side[o > 0 ? 0 : 1].uncertain.push_back({0, inf, w});
      continue;
    }
    Side& sd = pen.side[s];
    ++sd.certain;
    sd.E = std::max(sd.E, err[i]);
    const double v = key[i];
    if (v >= thr[s]) {
      last_rejected[s] = std::min(last_rejected[s], v);
      continue;
    }
    auto& nr = sd.near;
    if (nr.size() < keep) {
      nr.push_back({v, err[i], w});
    } else {
      last_rejected[s] = std::min(last_rejected[s], nr.back().s);
      nr.back() = {v, err[i], w};
    }
    for (std::size_t j = nr.size() - 1; j > 0 && nr[j].s < nr[j - 1].s; --j)
      std::swap(nr[j], nr[j - 1]);
    if (nr.size() == keep) thr[s] = nr.back().s;
  }
  for (int s = 0; s < 2; ++s) {
    Side& sd = pen.side[s];
    sd.total = sd.certain + sd.uncertain.size();
    if (!with_ties || sd.near.size() < keep) continue;
    // Points that may tie with the last kept one (within the error) are kept too.
    const double last = sd.near.back().s, T = last + 2 * sd.E;
    if (last_rejected[s] > T) continue;
    const std::size_t before = sd.near.size();
    for (std::size_t i = 0; i < m; ++i) {
      if (flag[i] != s || L.w[i] == b || key[i] > T || key[i] < last) continue;
      const int w = L.w[i];
      if (std::none_of(sd.near.begin(), sd.near.begin() + static_cast<std::ptrdiff_t>(before),
                       [&](const PencilPoint& q) { return q.w == w; }))
        sd.near.push_back({key[i], err[i], w});
    }
    std::sort(sd.near.begin(), sd.near.end(), key_less);
  }
  return on_segment;
}

// A lower bound of order(a, b) = min over the pencil of count(s), counting only points
// certainly inside; any value > K means "more than K".
static int order_lower_bound(const Pencil& pen, int K) {
  int best = static_cast<int>(std::min(pen.side[0].total, pen.side[1].total));  // s -> +-inf
  if (best == 0) return 0;
  for (int s = 0; s < 2; ++s) {
    const Side& me = pen.side[s];
    const Side& ot = pen.side[1 - s];
    const double E = me.E, Eo = ot.E + me.E;
    for (std::size_t i = 0; i < me.near.size(); ++i) {
      const double t = me.near[i].s;
      // same side: certainly inside when key < t - 2E (a prefix of `near`)
      const int ns = static_cast<int>(
          std::lower_bound(me.near.begin(), me.near.end(), t - 2 * E,
                           [](const PencilPoint& p, double v) { return p.s < v; }) -
          me.near.begin());
      if (ns > K || ns >= best) break;
      const int no = static_cast<int>(
          std::lower_bound(ot.near.begin(), ot.near.end(), -t - 2 * Eo,
                           [](const PencilPoint& p, double v) { return p.s < v; }) -
          ot.near.begin());
      best = std::min(best, ns + no);
    }
  }
  return best;
}

namespace {

// Exact counts over a classified pencil.
struct PencilCounter {
  const OrderK::Impl& I;
  const Pencil& pen;
  const LocalSet* L;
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
      for (std::size_t i = 0; i < pen.flag.size(); ++i)
        if (pen.flag[i] == s && (*L).w[i] != x.w && (*L).w[i] != b &&
            I.inside_exact(a, b, x.w, (*L).w[i]) > 0)
          take((*L).w[i]);
    } else {
      const double E = sd.E + et;
      for (const auto& p : sd.near) {
        if (p.w == x.w) continue;
        if (p.s < t - E)
          take(p.w);
        else if (p.s > t + E)
          break;
        else if (I.inside_exact(a, b, x.w, p.w) > 0)
          take(p.w);
      }
      // Points beyond `near` can be inside only when the K + 1 smallest keys all are, so a
      // count <= K over `near` is exact and a larger one means "more than K".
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
    const std::uint8_t uo = useful[e];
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
  HODT_ASSERT(max_k < 255);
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

  // Exact orders of the pairs (z, a), z < a, found while processing z: a singly linked pool
  // per a, consumed when a is processed.
  struct Known {
    int z, order, next;
  };
  std::vector<Known> pool;
  std::vector<int> pool_head(n, -1);
  std::vector<int> known_stamp(n, -1), known_order(n, 0);

  std::vector<int> stamp(n, -1);  // stamp[w] == a  <=>  w already met while processing a
  LocalSet core;                  // members of order (or lower bound) <= K
  std::vector<int> frontier, next_frontier, newcomers, pairs, inside;
  Pencil pen;
  struct SideTri {
    PencilPoint x;
    int order;
  };
  std::vector<SideTri> side_tris;
  edge_begin.assign(n + 1, 0);
  tri_begin.assign(1, 0);

  for (int a = 0; a < n; ++a) {
    for (int q = pool_head[a]; q >= 0; q = pool[q].next) {
      known_stamp[pool[q].z] = a;
      known_order[pool[q].z] = pool[q].order;
    }
    // ---- grow the core Z(a) (a superset of {w : order(a, w) <= K}) by a fixpoint ----
    core.clear();
    stamp[a] = a;
    frontier.clear();
    for (int q = adj_begin[a]; q < adj_begin[a + 1]; ++q) {  // Delaunay neighbours: order 0
      const int w = adj[q];
      stamp[w] = a;
      core.push(w, P[w]);
      frontier.push_back(w);
    }
    while (!frontier.empty()) {
      newcomers.clear();
      for (int v : frontier)
        for (int q = adj_begin[v]; q < adj_begin[v + 1]; ++q) {
          const int w = adj[q];
          if (stamp[w] == a) continue;
          stamp[w] = a;
          newcomers.push_back(w);
        }
      next_frontier.clear();
      // Known exact orders first (they enlarge the set the bounds are computed over).
      for (int w : newcomers)
        if (w < a && known_stamp[w] == a && known_order[w] <= K) {
          core.push(w, P[w]);
          next_frontier.push_back(w);
        }
      for (int w : newcomers) {
        if (w < a) continue;  // not known: order(w, a) > K
        const int c0 = classify(*this, a, w, core, pen, K, /*with_ties=*/false);
        if (c0 + order_lower_bound(pen, K) <= K) next_frontier.push_back(w);
      }
      for (std::size_t i = 0; i < next_frontier.size(); ++i) {
        const int w = next_frontier[i];
        if (w > a) core.push(w, P[w]);
      }
      frontier.swap(next_frontier);
    }

    // ---- exact evaluation of each pair (a, b), b > a, over the core ----
    pairs.clear();
    for (int w : core.w)
      if (w > a) pairs.push_back(w);
    std::sort(pairs.begin(), pairs.end());
    for (int b : pairs) {
      // Points on the open segment ab are inside every circle through a and b; the edge is
      // then in no triangulation, but its order still decides membership in b's core.
      const int c0 = classify(*this, a, b, core, pen, K, /*with_ties=*/true);
      const PencilCounter pc{*this, pen, &core, a, b};
      int side_useful[2] = {0, 0};
      int edge_order = c0 + static_cast<int>(std::min(pen.side[0].total, pen.side[1].total));
      std::size_t left_end = 0;
      for (int s = 0; s < 2; ++s) {
        const Side& sd = pen.side[s];
        int first_count = -1;  // count at the side's first touching point (Lemma 1)
        auto visit = [&](const PencilPoint& x) {
          inside.clear();
          const int ns = pc.count(s, x, x.s, x.err, &inside);
          if (ns > K) return;
          const int no = pc.count(1 - s, x, -x.s, x.err, nullptr);
          const int order = ns + no;
          if (ns == 0 && first_count < 0) first_count = order;
          edge_order = std::min(edge_order, order + c0);
          if (order > K || c0 > 0) return;
          // Empty: no same-side point inside the circle lies in the closed triangle.
          for (int w : inside)
            if (s == 0 ? (orient(b, x.w, w) >= 0 && orient(x.w, a, w) >= 0)
                       : (orient(a, x.w, w) >= 0 && orient(x.w, b, w) >= 0))
              return;
          side_tris.push_back({x, order});
        };
        side_tris.clear();
        for (const auto& x : sd.near) visit(x);
        for (const auto& u : sd.uncertain) visit(u);
        // Sweep order, exactly: p before q when p is strictly inside C(a, b, q).
        std::sort(side_tris.begin(), side_tris.end(), [&](const SideTri& p, const SideTri& q) {
          const PencilPoint &x = p.x, &y = q.x;
          if (!std::isinf(x.err) && !std::isinf(y.err) && abs_(x.s - y.s) > x.err + y.err)
            return x.s < y.s;
          return inside_exact(a, b, y.w, x.w) > 0;
        });
        for (const auto& t : side_tris) third.push_back({to_input[t.x.w], t.order});
        side_useful[s] = sd.total == 0 ? 0 : (first_count < 0 ? K + 1 : first_count);
        if (s == 0) left_end = third.size();
      }
      if (edge_order <= K) {
        pool.push_back({a, edge_order, pool_head[b]});
        pool_head[b] = static_cast<int>(pool.size()) - 1;
      }
      const int uo = c0 > 0 ? K + 1 : std::max(side_useful[0], side_useful[1]);
      if (uo > K && third.size() == tri_begin.back()) continue;  // no use for this edge
      from.push_back(a);
      to.push_back(b);
      useful.push_back(uo > K ? kNone : static_cast<std::uint8_t>(uo));
      tri_begin.push_back(left_end);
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
  stats.bytes = input_points.capacity() * sizeof(Point2) + P.capacity() * sizeof(Point2) +
                CP.capacity() * sizeof(CPoint) +
                (to_input.capacity() + to_internal.capacity()) * sizeof(int) +
                (adj_begin.capacity() + adj.capacity()) * sizeof(int) +
                edge_begin.capacity() * sizeof(std::size_t) +
                (from.capacity() + to.capacity()) * sizeof(int) +
                (useful.capacity() + cross.capacity() + is_dt.capacity()) +
                tri_begin.capacity() * sizeof(std::size_t) + third.capacity() * sizeof(ThirdPoint);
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
