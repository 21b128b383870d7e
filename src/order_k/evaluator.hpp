// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The Evaluator: the pencils of one point after another, with their counts, empty triangles,
// sweep order and partners (the closure). Internal to src/order_k/; the hot path.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "pencil_local.hpp"
#include "pencil_search.hpp"

namespace hodt::detail {
namespace {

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
  Evaluator(const OrderKImpl& I, int K)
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
    if (I_.poly->inside_pair(a_, b)) {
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
  const OrderKImpl& I_;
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
  const OrderKImpl& I = I_;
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
    const int only = I.restricted ? I.poly->inner_side(a, b) : -1;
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
        if (!I.poly->inner_third(a, b, x)) continue;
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

}  // namespace
}  // namespace hodt::detail
