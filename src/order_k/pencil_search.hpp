// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// One pencil (a, b), Lemmas 1-2: its two sides, the graph search that evaluates it
// (search_pencil) and the exact counts over it (PencilCounter). Internal to src/order_k/.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "impl.hpp"

namespace hodt::detail {
namespace {

// One side of a pencil: the points whose key (s on the left, -s on the right) is among the
// K + 1 smallest, together with every point that may tie with them, sorted by key. A point w
// of this side is strictly inside C(a, b, x) iff key(w) < key(x) for x on this side, and iff
// key(w) < -key(x) for x on the other side.
struct Side {
  std::vector<PencilPoint> near;       // the K + 1 smallest keys and possible ties, sorted
  std::size_t total = 0;               // number of points on this side (with uncertain ones)
  std::vector<PencilPoint> uncertain;  // s unknown (nearly on the line ab): always exact
};

// The pencil of (a, b): the two sides, and every point met while evaluating it.
struct Pencil {
  Side side[2];                                                      // 0 = left of a->b, 1 = right
  const std::vector<PencilPoint>* frontier[2] = {nullptr, nullptr};  // met, not expanded
};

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
int search_pencil(const OrderKImpl& I, int a, int b, int K, Search& S, Pencil& pen, int only = -1) {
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
      const bool between =
          (pa.x != pb.x) ? ((pw.x > pa.x) != (pw.x > pb.x)) : ((pw.y > pa.y) != (pw.y > pb.y));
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

// Exact counts over a classified pencil.
struct PencilCounter {
  const OrderKImpl& I;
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
}  // namespace hodt::detail
