// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The fast path of a pencil: a point's neighbourhood gathered once (Local) and each pencil's
// keys computed there two at a time (scan_layer, GCC vector extensions) with a certificate of
// completeness (evaluate_local). Internal to src/order_k/; the hot path, included by the
// files that run the Evaluator.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "pencil_search.hpp"

namespace hodt::detail {
namespace {

// The neighbourhood of a point a: every point within h Delaunay hops of a (breadth-first, so
// local index 0 is a and the points of hop h come last), with the coordinates the pencils of
// a use. All pencils (a, b) of a are evaluated on these arrays instead of by a graph search
// (see evaluate_local).
struct Local {
  int a = -1;
  int h = 0;                   // hops gathered
  std::vector<int> id;         // internal index of each local point
  std::vector<double> X, Y;    // P[w] - P[a], rounded (as search_pencil computes it)
  std::vector<double> PX, PY;  // P[w]
  std::vector<int> layer_end;  // points of hop d: [layer_end[d-1], layer_end[d])
  // stamp[w] == tag: w is local, at index[w]. A fresh tag per start, not a + 1: a point's
  // neighbourhood may be gathered again (the repair pass of a parallel build).
  std::vector<int> stamp, index;
  int tag = 0;
  // per-pencil scratch
  std::vector<double> v, e;  // key and error of each local point
  std::vector<int> cand[2];  // candidates for the near list of each side (see scan_layer)
  void reserve_scratch() {
    const std::size_t need = id.size() + 2;
    if (v.size() >= need) return;
    const std::size_t sz = std::max<std::size_t>(64, 2 * need);
    v.resize(sz);
    e.resize(sz);
    for (int s = 0; s < 2; ++s) cand[s].resize(sz);
  }
  std::vector<PencilPoint> empty;  // frontier of a local evaluation (none needed)

  explicit Local(int n) : stamp(n, 0), index(n, 0) {}

  void add(const OrderKImpl& I, int w) {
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
  void start(const OrderKImpl& I, int a_) {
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
  bool grow(const OrderKImpl& I, std::size_t cap) {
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
static inline void store2(double* p, V2d v) {
  __builtin_memcpy(p, &v, sizeof v);
}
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
    // overflow when no scaling brings them to unit size (OrderKImpl::build).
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

LocalResult evaluate_local(const OrderKImpl& I, Local& L, int jb, int K, Pencil& pen,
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
          const bool between =
              (pa.x != pb.x) ? ((pw.x > pa.x) != (pw.x > pb.x)) : ((pw.y > pa.y) != (pw.y > pb.y));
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

}  // namespace
}  // namespace hodt::detail
