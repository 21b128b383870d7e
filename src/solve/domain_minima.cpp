// SPDX-License-Identifier: GPL-3.0-or-later
// min-local-minima on a domain's regions (domain_regions.hpp: solve_regions_minima; Silveira &
// van Kreveld, Theorem 3 per walk, Section 6 for the regions). A shared vertex is a minimum iff
// it is one in every region around it. The regions that can give it a lower neighbour (an
// OrderK or fixed edge to a vertex at most as high, both in the region) decide it: none, it is
// a minimum in every triangulation (counted in the bound); one, that region counts it alone
// (exactly); several, no region counts it in the lower-bound solve and every one does in the
// upper-bound solve. The upper bound is then improved region by region with the others fixed.
#include <algorithm>

#include "chord_graph.hpp"
#include "domain_regions.hpp"
#include "hodt/error.hpp"
#include "walk_dp.hpp"

namespace hodt::detail {

namespace {

/// The minima walks: the fewest local minima among a walk's counted occurrences (Theorem 3's
/// DP); which occurrences count is what distinguishes the three solves.
class MinimaWalks final : public WalkSolver {
 public:
  enum class Count {
    Lower,  ///< vertices in more than one region (`shared`) and vertices repeated in a walk
            ///< count only where decided: at their one region that can give them a lower
            ///< neighbour (`owner`, -1 for none), at one occurrence
    Upper,  ///< every occurrence counts, except at a shared vertex owned by another region
    Given,  ///< one region re-solved with the rest fixed: an occurrence counts unless its
            ///< vertex already has a neighbour at most as high outside the region (`given`)
  };
  /// \param shared, owner per input vertex; given per input vertex (Count::Given only)
  MinimaWalks(const Context& context, Count count, const std::vector<char>* shared,
              const std::vector<int>* owner, const std::vector<char>* given)
      : WalkSolver(context), count_(count), shared_(shared), owner_(owner), given_(given) {}

  RegionOut solve(const std::vector<int>& walk, int region) const override;

  void merge(RegionOut& best, RegionOut&& o) const override {
    if (!best.found || o.value < best.value) best = std::move(o);
  }

 private:
  Count count_;
  const std::vector<char>* shared_;
  const std::vector<int>* owner_;
  const std::vector<char>* given_;
};

RegionOut MinimaWalks::solve(const std::vector<int>& walk, int region) const {
  RegionOut out;
  const WalkChords chords(cx.pts, walk);
  const ChordGraph g =
      build_walk_graph(cx.ok, cx.k, walk, [&](int s, int t) { return chords(s, t); });
  if (!g.feasible()) return out;
  const auto shared = [&](int v) { return (*shared_)[static_cast<std::size_t>(v)] != 0; };
  std::vector<char> counted(walk.size(), 1);
  const std::size_t L = walk.size();
  const auto Z = [&](std::size_t p) { return cx.z[static_cast<std::size_t>(walk[p])]; };
  // Occurrences that may get a neighbour at most as high: a walk edge or a chord of the
  // graph (every diagonal of a triangulation is one) to such a vertex.
  std::vector<char> killer(L, 0);
  for (std::size_t p = 0; p < L; ++p)
    killer[p] = Z((p + L - 1) % L) <= Z(p) || Z((p + 1) % L) <= Z(p);
  for (const detail::Chord& c : g.chords) {
    const std::size_t a = static_cast<std::size_t>(c.s), b = static_cast<std::size_t>(c.t);
    if (Z(b) <= Z(a)) killer[a] = 1;
    if (Z(a) <= Z(b)) killer[b] = 1;
  }
  if (count_ == Count::Lower) {
    // A vertex is decided at one occurrence when no other occurrence (here, or in another
    // region) can give it a lower neighbour: counted there (its only killer occurrence, or
    // its first), exactly; else nowhere.
    std::vector<std::pair<int, std::size_t>> at;  // (vertex, position), sorted
    for (std::size_t p = 0; p < L; ++p) at.emplace_back(walk[p], p);
    std::sort(at.begin(), at.end());
    for (std::size_t i = 0; i < at.size();) {
      std::size_t j = i, kills = 0, pick = at[i].second;
      const int v = at[i].first;
      for (; j < at.size() && at[j].first == v; ++j)
        if (killer[at[j].second]) ++kills, pick = at[j].second;
      const bool decided =
          kills <= 1 && (!shared(v) || (*owner_)[static_cast<std::size_t>(v)] == region);
      for (std::size_t x = i; x < j; ++x) counted[at[x].second] = decided && at[x].second == pick;
      i = j;
    }
  }
  for (std::size_t p = 0; p < L && count_ != Count::Lower; ++p) {
    const int v = walk[p];
    const int own = (*owner_)[static_cast<std::size_t>(v)];
    if (count_ == Count::Given) {
      counted[p] = !(*given_)[static_cast<std::size_t>(v)];
    } else {
      counted[p] = own < 0 || own == region;
    }
  }
  WalkNdResult w = local_minima_on_walk(cx.z, walk, g, counted);
  out.found = w.found;
  out.value = w.value;
  out.triangles = std::move(w.triangulation.triangles);
  out.orders = std::move(w.triangulation.orders);
  return out;
}

}  // namespace

bool solve_regions_minima(const Domain& domain, const Context& cx,
                          const std::vector<Region>& regions, const std::vector<RegionIn>& in,
                          const std::vector<Edge>& fixed, const std::vector<char>& shared,
                          DomainSolveResult& res, const DomainSolveOptions& options) {
  const std::size_t n = domain.size();
  const OrderK& ok = cx.ok;
  Triangulation t;
  // A shared vertex is a minimum iff it is one in every region around it. The regions that
  // can give it a lower neighbour (an OrderK or fixed edge to a vertex at most as high, both
  // in the region) decide it: none, it is a minimum in every triangulation (counted in the
  // bound); one, that region counts it alone (exactly); several, no region counts it in the
  // lower-bound mode and every one does in the upper-bound mode.
  const std::vector<double>& z = domain.z();
  std::vector<std::vector<int>> low(n);  // neighbours at most as high
  const auto note = [&](int a, int b) {
    if (z[static_cast<std::size_t>(b)] <= z[static_cast<std::size_t>(a)])
      low[static_cast<std::size_t>(a)].push_back(b);
    if (z[static_cast<std::size_t>(a)] <= z[static_cast<std::size_t>(b)])
      low[static_cast<std::size_t>(b)].push_back(a);
  };
  for (std::size_t e = 0; e < ok.edge_count(); ++e) {
    const auto [a, b] = ok.edge(e);
    note(a, b);
  }
  for (const auto& [a, b] : fixed) note(a, b);
  std::vector<int> killers(n, 0), owner(n, -1), stamp(n, -1);
  for (std::size_t i = 0; i < regions.size(); ++i) {
    const Region& r = regions[i];
    std::vector<int> vs = r.boundary;
    for (const auto& c : r.components) vs.insert(vs.end(), c.vertices.begin(), c.vertices.end());
    for (const int v : vs) stamp[static_cast<std::size_t>(v)] = static_cast<int>(i);
    std::sort(vs.begin(), vs.end());
    vs.erase(std::unique(vs.begin(), vs.end()), vs.end());
    for (const int v : vs) {
      if (!shared[static_cast<std::size_t>(v)]) continue;
      const auto& l = low[static_cast<std::size_t>(v)];
      if (std::any_of(l.begin(), l.end(), [&](int u) {
            return stamp[static_cast<std::size_t>(u)] == static_cast<int>(i);
          })) {
        ++killers[static_cast<std::size_t>(v)];
        owner[static_cast<std::size_t>(v)] = static_cast<int>(i);
      }
    }
  }
  double lb = 0;
  for (std::size_t v = 0; v < n; ++v) {
    if (killers[v] != 1) owner[v] = -1;
    lb += shared[v] && killers[v] == 0;
  }
  const MinimaWalks lower(cx, MinimaWalks::Count::Lower, &shared, &owner, nullptr);
  const std::vector<RegionOut> lo = solve_regions(lower, in, options);
  if (!join_regions(lo, t, options)) return false;
  for (const RegionOut& o : lo) lb += o.value;
  res.lower_bound = lb;
  // Upper bound: the better of that triangulation and the upper-bound mode's, then improved
  // region by region: a region around a shared minimum is solved again with the others
  // fixed (its vertices that are killed outside it count nothing) and kept when the total
  // drops. kills[v] counts, over the regions, the edges at v to a vertex at most as high.
  const MinimaWalks upper(cx, MinimaWalks::Count::Upper, &shared, &owner, nullptr);
  std::vector<RegionOut> cur = solve_regions(upper, in, options);
  Triangulation t2;
  if (!join_regions(cur, t2, options) ||
      local_minima(domain, t2).size() >= local_minima(domain, t).size())
    cur = lo;
  const auto region_kills = [&](const RegionOut& o) {
    std::vector<Edge> es;
    for (const auto& tr : o.triangles)
      for (int e = 0; e < 3; ++e)
        es.push_back(sorted_edge(tr[static_cast<std::size_t>(e)],
                                 tr[static_cast<std::size_t>((e + 1) % 3)]));
    std::sort(es.begin(), es.end());
    es.erase(std::unique(es.begin(), es.end()), es.end());
    std::vector<std::pair<int, int>> k;  // (vertex, edges down from it), sorted, with repeats
    for (const auto& [a, b] : es) {
      if (z[static_cast<std::size_t>(b)] <= z[static_cast<std::size_t>(a)]) k.emplace_back(a, 1);
      if (z[static_cast<std::size_t>(a)] <= z[static_cast<std::size_t>(b)]) k.emplace_back(b, 1);
    }
    std::sort(k.begin(), k.end());
    return k;
  };
  std::vector<int> kills(n, 0);
  std::vector<std::vector<int>> verts(regions.size());
  for (std::size_t i = 0; i < regions.size(); ++i) {
    for (const auto& [v, one] : region_kills(cur[i])) kills[static_cast<std::size_t>(v)] += one;
    verts[i] = regions[i].boundary;
    for (const auto& c : regions[i].components)
      verts[i].insert(verts[i].end(), c.vertices.begin(), c.vertices.end());
    std::sort(verts[i].begin(), verts[i].end());
    verts[i].erase(std::unique(verts[i].begin(), verts[i].end()), verts[i].end());
  }
  std::vector<char> given(n, 0);
  const MinimaWalks with_given(cx, MinimaWalks::Count::Given, &shared, &owner, &given);
  for (int pass = 0; pass < 3; ++pass) {
    bool improved = false;
    for (std::size_t i = 0; i < regions.size(); ++i) {
      const auto& vs = verts[i];
      if (!std::any_of(vs.begin(), vs.end(), [&](int v) {
            return shared[static_cast<std::size_t>(v)] &&
                   killers[static_cast<std::size_t>(v)] > 0 &&
                   kills[static_cast<std::size_t>(v)] == 0;
          }))
        continue;
      const auto old_k = region_kills(cur[i]);
      const auto here = [](const std::vector<std::pair<int, int>>& k, int v) {
        const auto [a, b] = std::equal_range(k.begin(), k.end(), std::pair<int, int>{v, 1});
        return static_cast<int>(b - a);
      };
      for (const int v : vs)
        given[static_cast<std::size_t>(v)] =
            kills[static_cast<std::size_t>(v)] - here(old_k, v) > 0;
      RegionOut o = solve_region(with_given, in[i]);
      if (!o.found) continue;
      const auto new_k = region_kills(o);
      int delta = 0;
      for (const int v : vs) {
        const int before = kills[static_cast<std::size_t>(v)];
        const int after = before - here(old_k, v) + here(new_k, v);
        delta += (after == 0) - (before == 0);
      }
      if (delta >= 0) continue;
      for (const int v : vs) kills[static_cast<std::size_t>(v)] += here(new_k, v) - here(old_k, v);
      cur[i] = std::move(o);
      improved = true;
    }
    if (!improved) break;
  }
  Triangulation t3;
  if (join_regions(cur, t3, options) &&
      local_minima(domain, t3).size() <= local_minima(domain, t).size())
    t = std::move(t3);
  res.result.triangulation = std::move(t);
  return true;
}

}  // namespace hodt::detail
