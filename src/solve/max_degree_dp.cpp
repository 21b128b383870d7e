// SPDX-License-Identifier: GPL-3.0-or-later
// Max degree (Theorem 2): binary search on the bound D; per chord the Pareto-minimal pairs
// (degree of p_s inside, degree of p_t inside) with every inner vertex of degree <= D. A split
// pairs left entries (a1, b1) and right entries (a2, b2) with b1 + a2 + 2 <= D (the degree of
// p_q) into (a1 + 1, b2 + 1); for each left entry the best right one is found by a monotone
// pointer (left entries by a1 ascending have b1 descending), so a split costs O(D).
// Over the chord graph (chord_graph.hpp; the conventions in polygon_dp.hpp).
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

#include "../detail/check_input.hpp"
#include "chord_graph.hpp"
#include "hodt/error.hpp"
#include "hodt/nondecomposable.hpp"
#include "polygon_dp.hpp"
#include "walk_dp.hpp"

namespace hodt {

// ---------------------------------------------------------------------------------------------
// Max degree (Theorem 2)

namespace {

struct DegEntry {
  int di, dj;           // degrees of p_s and p_t inside the sub-polygon
  std::uint32_t split;  // the split that gives it
  int li, ri;           // entries of the children (-1: polygon edge)
};

/// Pareto frontiers of every chord for degree bound D; returns the root entry that fits, or -1.
int degree_frontiers(const detail::ChordGraph& g, int D, std::vector<DegEntry>& ent,
                     std::vector<std::uint32_t>& begin, const std::vector<int>* extra = nullptr,
                     const std::vector<int>* cap = nullptr) {
  // The bound of position p: D (plus extra[p]), and at most cap[p].
  const auto B = [&](int p) {
    const std::size_t i = static_cast<std::size_t>(p);
    const int b = extra ? D + (*extra)[i] : D;
    return cap ? std::min(b, (*cap)[i]) : b;
  };
  ent.clear();
  begin.assign(g.chords.size() + 1, 0);
  std::vector<DegEntry> cand;
  static const DegEntry kEdgeEntry{0, 0, 0, -1, -1};
  for (std::size_t c = 0; c < g.chords.size(); ++c) {
    const detail::Chord& ch = g.chords[c];
    cand.clear();
    const int Ds = B(ch.s), Dt = B(ch.t);
    for (std::uint32_t i = ch.split_begin; i < ch.split_end; ++i) {
      const detail::Split& sp = g.splits[i];
      const int Dq = B(sp.q);
      const DegEntry* L = &kEdgeEntry;
      std::size_t nl = 1;
      int lbase = -1;
      if (sp.left >= 0) {
        lbase = static_cast<int>(begin[static_cast<std::size_t>(sp.left)]);
        L = ent.data() + lbase;
        nl =
            begin[static_cast<std::size_t>(sp.left) + 1] - begin[static_cast<std::size_t>(sp.left)];
      }
      const DegEntry* R = &kEdgeEntry;
      std::size_t nr = 1;
      int rbase = -1;
      if (sp.right >= 0) {
        rbase = static_cast<int>(begin[static_cast<std::size_t>(sp.right)]);
        R = ent.data() + rbase;
        nr = begin[static_cast<std::size_t>(sp.right) + 1] -
             begin[static_cast<std::size_t>(sp.right)];
      }
      long j = -1;  // last right entry with di <= limit
      for (std::size_t x = 0; x < nl; ++x) {
        if (L[x].di + 1 > Ds) break;
        const int limit = Dq - 2 - L[x].dj;
        while (j + 1 < static_cast<long>(nr) && R[j + 1].di <= limit) ++j;
        if (j < 0) continue;
        const DegEntry& y = R[j];
        if (y.dj + 1 > Dt) continue;
        cand.push_back({L[x].di + 1, y.dj + 1, i, lbase < 0 ? -1 : lbase + static_cast<int>(x),
                        rbase < 0 ? -1 : rbase + static_cast<int>(j)});
      }
    }
    // Pareto-minimal entries, di ascending (dj then descending); first candidate on ties.
    std::stable_sort(cand.begin(), cand.end(), [](const DegEntry& p, const DegEntry& q) {
      return p.di != q.di ? p.di < q.di : p.dj < q.dj;
    });
    int min_dj = INT_MAX;
    for (const DegEntry& e : cand)
      if (e.dj < min_dj) {
        ent.push_back(e);
        min_dj = e.dj;
      }
    begin[c + 1] = static_cast<std::uint32_t>(ent.size());
  }
  const std::size_t root = static_cast<std::size_t>(g.root());
  for (std::uint32_t e = begin[root]; e < begin[root + 1]; ++e)
    if (ent[e].di + 1 <= B(0) && ent[e].dj + 1 <= B(g.n - 1)) return static_cast<int>(e);
  return -1;
}

}  // namespace

namespace detail {

namespace {
// A spike tip (the walk leaves it back to where it came from) has its one edge counted twice
// by the occurrence degree: one more is allowed there. Empty when the walk has none.
std::vector<int> spike_extra(const std::vector<int>& walk) {
  std::vector<int> extra(walk.size(), 0);
  bool any_spike = false;
  for (std::size_t p = 0; p < walk.size(); ++p) {
    const std::size_t m = walk.size();
    extra[p] = walk[(p + m - 1) % m] == walk[(p + 1) % m];
    any_spike = any_spike || extra[p];
  }
  if (!any_spike) extra.clear();
  return extra;
}
}  // namespace

bool degree_feasible(const std::vector<int>& walk, const ChordGraph& g, int D,
                     const std::vector<int>* cap) {
  if (!g.feasible()) return false;
  const std::vector<int> extra = spike_extra(walk);
  std::vector<DegEntry> ent;
  std::vector<std::uint32_t> begin;
  return degree_frontiers(g, D, ent, begin, extra.empty() ? nullptr : &extra, cap) >= 0;
}

WalkNdResult max_degree_on_walk(const std::vector<int>& walk, const ChordGraph& g, int hi,
                                const std::vector<int>* cap) {
  WalkNdResult res;
  if (!g.feasible()) return res;
  const std::vector<int> extra = spike_extra(walk);
  const std::vector<int>* ex = extra.empty() ? nullptr : &extra;
  int lo = 2;
  hi = std::max(hi, lo);
  std::vector<DegEntry> ent;
  std::vector<std::uint32_t> begin;
  if (cap && degree_frontiers(g, hi, ent, begin, ex, cap) < 0) return res;  // caps too tight
  while (lo < hi) {
    const int mid = lo + (hi - lo) / 2;
    if (degree_frontiers(g, mid, ent, begin, ex, cap) >= 0)
      hi = mid;
    else
      lo = mid + 1;
  }
  const int root_entry = degree_frontiers(g, hi, ent, begin, ex, cap);
  HODT_ASSERT(root_entry >= 0);
  res.triangulation = reconstruct(walk, g, root_entry, [&](int, int e) {
    const DegEntry& d = ent[static_cast<std::size_t>(e)];
    return Pick{d.split, d.li, d.ri};
  });
  res.found = true;
  res.value = hi;
  return res;
}

std::vector<int> min_chords_at(const ChordGraph& g, const std::vector<int>& positions) {
  std::vector<int> out;
  if (!g.feasible()) return out;
  constexpr int kInf = INT_MAX / 4;
  std::vector<int> F(g.chords.size());
  for (const int p : positions) {
    // F[c]: fewest chords at position p inside chord c's sub-polygon, its sides included.
    for (std::size_t c = 0; c < g.chords.size(); ++c) {
      const Chord& ch = g.chords[c];
      int best = kInf;
      for (std::uint32_t i = ch.split_begin; i < ch.split_end; ++i) {
        const Split& sp = g.splits[i];
        int v = 0;
        if (sp.left >= 0) v += F[static_cast<std::size_t>(sp.left)] + (ch.s == p || sp.q == p);
        if (sp.right >= 0) v += F[static_cast<std::size_t>(sp.right)] + (sp.q == p || ch.t == p);
        best = std::min(best, v);
      }
      F[c] = best;
    }
    out.push_back(F[static_cast<std::size_t>(g.root())]);
  }
  return out;
}

}  // namespace detail

SolveResult solve_polygon_max_degree(const Domain& polygon, const OrderK& ok, int k,
                                     bool find_lowest_order) {
  detail::check_solver_input(polygon, ok, k, "min-max-degree", false);
  const detail::ChordGraph g = detail::graph_for(polygon, ok, k);
  SolveResult res;
  if (!g.feasible()) return detail::with_lowest(res, polygon, ok, find_lowest_order);
  // An upper bound: any triangulation of the graph; then the least feasible bound.
  const SolveResult any = detail::solve_on_graph(polygon, g, decomposable_measure("min-max-order"));
  detail::WalkNdResult w = detail::max_degree_on_walk(
      polygon.boundary(), g, max_vertex_degree(polygon, any.triangulation));
  res.triangulation = std::move(w.triangulation);
  res.found = true;
  res.value = max_vertex_degree(polygon, res.triangulation);
  HODT_ASSERT(res.value == w.value);
  return res;
}

}  // namespace hodt
