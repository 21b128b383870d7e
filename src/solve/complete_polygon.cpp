// SPDX-License-Identifier: GPL-3.0-or-later
// The lowest-order completion of a set of diagonals (hodt complete, Section 4): a triangulation of
// a polygon contains a diagonal iff none of its edges crosses it (a triangulation is a maximal set
// of non-crossing diagonals). Diagonals of a simple polygon cross iff their end positions along the
// boundary interleave, so the DP excludes chords that interleave a given diagonal, counted by a
// merge-sort tree in O(log^2 m).
#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <numeric>
#include <span>
#include <utility>
#include <vector>

#include "chord_graph.hpp"
#include "hodt/error.hpp"
#include "hodt/nondecomposable.hpp"
#include "polygon_dp.hpp"

namespace hodt {

// ---------------------------------------------------------------------------------------------
// Lowest-order completion

namespace {

/// Counts points (u, v) with lo_u < u < hi_u and lo_v < v < hi_v: a merge-sort tree over the
/// points sorted by u. O(m log m) memory, O(log^2 m) per query.
class RangeCounter {
 public:
  explicit RangeCounter(std::vector<std::array<int, 2>> pts) : m_(pts.size()) {
    std::sort(pts.begin(), pts.end());
    us_.reserve(m_);
    for (const auto& p : pts) us_.push_back(p[0]);
    size_ = 1;
    while (size_ < m_) size_ *= 2;
    tree_.assign(2 * size_, {});
    for (std::size_t i = 0; i < m_; ++i) tree_[size_ + i] = {pts[i][1]};
    for (std::size_t i = size_ - 1; i >= 1; --i) {
      auto& t = tree_[i];
      const auto &a = tree_[2 * i], &b = tree_[2 * i + 1];
      t.resize(a.size() + b.size());
      std::merge(a.begin(), a.end(), b.begin(), b.end(), t.begin());
    }
  }
  std::size_t count(int lo_u, int hi_u, int lo_v, int hi_v) const {
    if (m_ == 0 || lo_u + 1 >= hi_u || lo_v + 1 >= hi_v) return 0;
    std::size_t l =
        static_cast<std::size_t>(std::upper_bound(us_.begin(), us_.end(), lo_u) - us_.begin());
    std::size_t r =
        static_cast<std::size_t>(std::lower_bound(us_.begin(), us_.end(), hi_u) - us_.begin());
    std::size_t c = 0;
    const auto in = [&](const std::vector<int>& v) {
      return static_cast<std::size_t>(std::lower_bound(v.begin(), v.end(), hi_v) -
                                      std::upper_bound(v.begin(), v.end(), lo_v));
    };
    for (l += size_, r += size_; l < r; l /= 2, r /= 2) {
      if (l & 1) c += in(tree_[l++]);
      if (r & 1) c += in(tree_[--r]);
    }
    return c;
  }

 private:
  std::size_t m_, size_ = 1;
  std::vector<int> us_;
  std::vector<std::vector<int>> tree_;
};

}  // namespace

CompletionResult complete_polygon(const Domain& polygon,
                                  const std::vector<std::array<int, 2>>& diagonals) {
  if (!polygon.is_simple_polygon())
    throw InputError("complete: the domain is not a simple polygon without inner points");
  const std::vector<int>& bnd = polygon.boundary();
  const int n = static_cast<int>(bnd.size());
  std::vector<int> pos(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) pos[static_cast<std::size_t>(bnd[static_cast<std::size_t>(i)])] = i;
  // Positions (u < v) of each diagonal, with checks.
  struct D {
    int u, v, index;
  };
  std::vector<D> ds;
  ds.reserve(diagonals.size());
  for (std::size_t i = 0; i < diagonals.size(); ++i) {
    const auto [a, b] = diagonals[i];
    const std::string what =
        "diagonal " + std::to_string(i) + " (" + std::to_string(a) + ", " + std::to_string(b) + ")";
    if (a < 0 || b < 0 || a >= n || b >= n)
      throw InputError(what + ": vertex index out of range 0.." + std::to_string(n - 1));
    if (a == b) throw InputError(what + ": both ends are the same vertex");
    int u = pos[static_cast<std::size_t>(a)], v = pos[static_cast<std::size_t>(b)];
    if (u > v) std::swap(u, v);
    if (v == u + 1 || (u == 0 && v == n - 1)) throw InputError(what + " is a polygon edge");
    ds.push_back({u, v, static_cast<int>(i)});
  }
  std::sort(ds.begin(), ds.end(), [](const D& p, const D& q) {
    return p.u != q.u ? p.u < q.u : p.v != q.v ? p.v > q.v : p.index < q.index;
  });
  for (std::size_t i = 1; i < ds.size(); ++i)
    if (ds[i].u == ds[i - 1].u && ds[i].v == ds[i - 1].v)
      throw InputError("diagonal " + std::to_string(ds[i].index) + " repeats diagonal " +
                       std::to_string(ds[i - 1].index));
  CompletionResult res;
  const detail::DiagonalOracle oracle(polygon.points(), bnd);
  {
    std::vector<const D*> by_index(ds.size());
    for (const D& d : ds) by_index[static_cast<std::size_t>(d.index)] = &d;
    for (const D* d : by_index)
      if (!oracle.is_diagonal(bnd[static_cast<std::size_t>(d->u)],
                              bnd[static_cast<std::size_t>(d->v)])) {
        res.status = CompletionResult::Status::NotDiagonal;
        res.culprit = {d->index, -1};
        return res;
      }
  }
  // Both diagonals: they cross iff their ends interleave along the boundary.
  // Crossing pairs: intervals sorted by u ascending, v descending must nest (laminar).
  {
    std::vector<const D*> st;
    for (const D& d : ds) {
      while (!st.empty() && st.back()->v <= d.u) st.pop_back();
      if (!st.empty() && d.v > st.back()->v) {
        res.status = CompletionResult::Status::Crossing;
        res.culprit = {std::min(st.back()->index, d.index), std::max(st.back()->index, d.index)};
        return res;
      }
      st.push_back(&d);
    }
  }
  std::vector<std::array<int, 2>> uv;
  uv.reserve(ds.size());
  for (const D& d : ds) uv.push_back({d.u, d.v});
  const RangeCounter rc(uv);
  // Chord (s, t) crosses (u, v) iff s < u < t < v or u < s < v < t.
  const detail::ChordFilter allowed = [&](int s, int t) {
    return rc.count(s, t, t, n) == 0 && rc.count(-1, s, s, t) == 0;
  };
  const Measure& mo = decomposable_measure("min-max-order");
  const int top = std::max(0, n - 3);
  for (int K = std::min(top, 4);; K = std::min(top, 2 * K)) {
    const OrderK ok(polygon.points(), K);
    const detail::ChordGraph g = detail::build_chord_graph(polygon, ok, K, oracle, allowed);
    SolveResult r = detail::solve_on_graph(polygon, g, mo);
    if (r.found) {
      res.triangulation = std::move(r.triangulation);
      res.order = res.triangulation.max_order;
      return res;
    }
    if (K >= top) throw InternalError("complete: no completion at k = n - 3");
  }
}

}  // namespace hodt
