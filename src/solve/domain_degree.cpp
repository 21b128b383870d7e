// SPDX-License-Identifier: GPL-3.0-or-later
// min-max-degree on a domain's regions (domain_regions.hpp: solve_regions_degree; Silveira &
// van Kreveld, Theorem 2 per walk, Section 6 for the regions). A region's walks are solved by
// the occurrence-degree DP of walk_dp.hpp, which bounds each vertex's degree from below within
// the region; the regions are coupled only through the vertices they share, whose degree is
// the sum over the regions around them.
//
// Lower bound: the largest region value (an occurrence's degree is at most its vertex's), and
// for every vertex its fixed edges plus the fewest diagonals each region around it must put
// there (the regions are independent for one vertex); raised while a budget propagation
// (the probe) proves the bound infeasible. Upper bound: the joined triangulation, then for D
// from the bound up every region gets at each of its vertices a budget of diagonals adding up
// to D less the fixed edges, so that any solution within the budgets has degree <= D; regions
// that fail within their budgets get what the others did not use, a few rounds.
#include <algorithm>
#include <climits>
#include <numeric>

#include "chord_graph.hpp"
#include "domain_regions.hpp"
#include "hodt/error.hpp"
#include "walk_dp.hpp"

namespace hodt::detail {

namespace {

using Caps = std::vector<std::vector<std::pair<int, int>>>;  // per region: (vertex, budget)

/// The degree walks: the least largest occurrence degree of a walk (Theorem 2's DP), its
/// vertices' fewest diagonals (RegionOut::min_diagonals) and, with caps, the diagonals the
/// solution uses (used_diagonals).
class DegreeWalks final : public WalkSolver {
 public:
  /// \param fixed the edges every triangulation has, sorted
  /// \param caps with caps: per region, the most diagonals it may put at each of its shared
  ///        vertices (sorted); nullptr: none
  /// \param probe with caps (relaxed: an occurrence may take all of its vertex's budget its
  ///        other occurrences do not need) and `degree_bound` everywhere: only whether the
  ///        region is feasible, and how few diagonals each vertex must then get (min_diagonals)
  DegreeWalks(const Context& context, const std::vector<Edge>& fixed, const Caps* caps, bool probe,
              int degree_bound)
      : WalkSolver(context),
        fixed_(fixed),
        caps_(caps),
        probe_(probe),
        degree_bound_(degree_bound) {}

  RegionOut solve(const std::vector<int>& walk, int region) const override;

  /// The fewest diagonals at a vertex over all combinations; the smaller value.
  void merge(RegionOut& best, RegionOut&& o) const override {
    if (best.found) {
      std::vector<std::pair<int, int>> merged;
      std::size_t x = 0;
      for (const auto& [v, d] : o.min_diagonals) {
        while (x < best.min_diagonals.size() && best.min_diagonals[x].first < v) ++x;
        const bool both = x < best.min_diagonals.size() && best.min_diagonals[x].first == v;
        merged.emplace_back(v, both ? std::min(d, best.min_diagonals[x].second) : 0);
      }
      o.min_diagonals = std::move(merged);
    }
    if (!best.found || o.value < best.value)
      best = std::move(o);
    else
      best.min_diagonals = std::move(o.min_diagonals);
  }

 private:
  const std::vector<Edge>& fixed_;
  const Caps* caps_;
  bool probe_;
  int degree_bound_;
};

RegionOut DegreeWalks::solve(const std::vector<int>& walk, int region) const {
  RegionOut out;
  const WalkChords chords(cx.pts, walk);
  const ChordGraph g =
      build_walk_graph(cx.ok, cx.k, walk, [&](int s, int t) { return chords(s, t); });
  if (!g.feasible()) return out;
  WalkNdResult w;
  // Per vertex of the walk: its positions, and its connection edges (walk edges that are not
  // fixed: the region's diagonals that the combination of connections chose).
  const std::size_t L = walk.size();
  std::vector<std::pair<int, int>> at;  // (vertex, position)
  for (std::size_t p = 0; p < L; ++p) at.emplace_back(walk[p], static_cast<int>(p));
  std::sort(at.begin(), at.end());
  std::vector<Edge> conn;
  for (std::size_t p = 0; p < L; ++p) {
    const Edge e = sorted_edge(walk[p], walk[(p + 1) % L]);
    if (!std::binary_search(fixed_.begin(), fixed_.end(), e)) conn.push_back(e);
  }
  std::sort(conn.begin(), conn.end());
  conn.erase(std::unique(conn.begin(), conn.end()), conn.end());
  const auto connections = [&](int v) {
    return static_cast<int>(std::count_if(conn.begin(), conn.end(),
                                          [&](const Edge& e) { return e[0] == v || e[1] == v; }));
  };
  std::vector<int> all(L);
  std::iota(all.begin(), all.end(), 0);
  const std::vector<int> mc = min_chords_at(g, all);
  // For each vertex with a budget in this region: its occurrences at[i, j) and what the
  // budget leaves beyond its connections and its occurrences' fewest chords; false when
  // that is negative (no triangulation of this walk keeps to the budget).
  const auto budgets = [&](const auto& assign) {
    const auto& caps = (*caps_)[static_cast<std::size_t>(region)];
    for (std::size_t i = 0; i < at.size();) {
      std::size_t j = i;
      while (j < at.size() && at[j].first == at[i].first) ++j;
      const int v = at[i].first;
      const auto it = std::lower_bound(caps.begin(), caps.end(), std::pair<int, int>{v, INT_MIN});
      if (it != caps.end() && it->first == v) {
        int rest = it->second - connections(v);
        for (std::size_t x = i; x < j; ++x) rest -= mc[static_cast<std::size_t>(at[x].second)];
        if (rest < 0) return false;
        assign(i, j, rest);
      }
      i = j;
    }
    return true;
  };
  std::vector<int> cap;
  if (probe_) {
    // Relaxed: each occurrence may take all the rest.
    cap.assign(L, static_cast<int>(L));
    std::vector<int> chord_cap(L, static_cast<int>(L));
    const bool fits = budgets([&](std::size_t i, std::size_t j, int rest) {
      for (std::size_t x = i; x < j; ++x) {
        const std::size_t p = static_cast<std::size_t>(at[x].second);
        chord_cap[p] = mc[p] + rest;
        cap[p] = 2 + chord_cap[p];
      }
    });
    if (!fits) return out;
    const int D = degree_bound_;
    if (!degree_feasible(walk, g, D, &cap)) return out;
    std::vector<int> least_at(L);
    for (std::size_t p = 0; p < L; ++p) {
      // The fewest chords at p with the others' caps: feasibility grows with p's cap.
      int lo = mc[p], hi = std::min(chord_cap[p], static_cast<int>(L));
      const int keep = cap[p];
      while (lo < hi) {
        const int mid = lo + (hi - lo) / 2;
        cap[p] = 2 + mid;
        if (degree_feasible(walk, g, D, &cap))
          hi = mid;
        else
          lo = mid + 1;
      }
      cap[p] = keep;
      least_at[p] = lo;
    }
    for (std::size_t i = 0; i < at.size();) {
      std::size_t j = i;
      const int v = at[i].first;
      int least = connections(v);
      while (j < at.size() && at[j].first == v)
        least += least_at[static_cast<std::size_t>(at[j++].second)];
      out.min_diagonals.emplace_back(v, least);
      i = j;
    }
    out.found = true;
    return out;
  }
  if (caps_) {
    // The vertex's budget of diagonals in this region, less its connections, shared among
    // its occurrences (each at least its fewest chords); an occurrence's degree is its two
    // walk edges and its chords.
    cap.assign(L, static_cast<int>(L));
    const bool fits = budgets([&](std::size_t i, std::size_t j, int rest) {
      const int m = static_cast<int>(j - i);
      for (std::size_t x = i; x < j; ++x) {
        const std::size_t p = static_cast<std::size_t>(at[x].second);
        cap[p] = 2 + mc[p] + rest / m + (static_cast<int>(x - i) < rest % m);
      }
    });
    if (!fits) return out;
  }
  w = max_degree_on_walk(walk, g, static_cast<int>(L) - 1, caps_ ? &cap : nullptr);
  if (w.found) {
    // Fewest diagonals per vertex (a lower bound: the sum of each occurrence's fewest) and,
    // with caps, the diagonals the solution uses.
    std::vector<Edge> used;
    for (const auto& t : w.triangulation.triangles)
      for (int e = 0; e < 3; ++e)
        used.push_back(
            sorted_edge(t[static_cast<std::size_t>(e)], t[static_cast<std::size_t>((e + 1) % 3)]));
    std::sort(used.begin(), used.end());
    used.erase(std::unique(used.begin(), used.end()), used.end());
    for (std::size_t i = 0; i < at.size();) {
      std::size_t j = i;
      const int v = at[i].first;
      int least = connections(v);
      while (j < at.size() && at[j].first == v)
        least += mc[static_cast<std::size_t>(at[j++].second)];
      out.min_diagonals.emplace_back(v, least);
      i = j;
    }
    for (const Edge& e : used)
      if (!std::binary_search(fixed_.begin(), fixed_.end(), e)) {
        out.used_diagonals.emplace_back(e[0], 1);
        out.used_diagonals.emplace_back(e[1], 1);
      }
    std::sort(out.used_diagonals.begin(), out.used_diagonals.end());
    std::vector<std::pair<int, int>> counts;
    for (const auto& [v, one] : out.used_diagonals) {
      if (!counts.empty() && counts.back().first == v)
        ++counts.back().second;
      else
        counts.emplace_back(v, one);
    }
    out.used_diagonals = std::move(counts);
  }
  out.found = w.found;
  out.value = w.value;
  out.triangles = std::move(w.triangulation.triangles);
  out.orders = std::move(w.triangulation.orders);
  return out;
}

}  // namespace

bool solve_regions_degree(const Domain& domain, const Context& cx, const std::vector<RegionIn>& in,
                          const std::vector<Edge>& fixed, DomainSolveResult& res,
                          const DomainSolveOptions& options) {
  const std::size_t n = domain.size();
  std::vector<int> fdeg(n, 0);  // edges every triangulation has at a vertex
  for (const auto& [a, b] : fixed) {
    ++fdeg[static_cast<std::size_t>(a)];
    ++fdeg[static_cast<std::size_t>(b)];
  }
  Triangulation t;
  // Lower bound: the largest region value (an occurrence's degree is at most its vertex's),
  // and for every vertex its fixed edges plus the fewest diagonals each region around it
  // must put there (the regions are independent for one vertex).
  const DegreeWalks plain(cx, fixed, nullptr, false, 0);
  const std::vector<RegionOut> out = solve_regions(plain, in, options);
  if (!join_regions(out, t, options)) return false;
  double lb = 0;
  for (const RegionOut& o : out) lb = std::max(lb, o.value);
  std::vector<int> need = fdeg;  // fixed edges + the regions' fewest diagonals
  std::vector<std::vector<int>> regions_at(n);
  for (std::size_t i = 0; i < out.size(); ++i)
    for (const auto& [v, d] : out[i].min_diagonals) {
      need[static_cast<std::size_t>(v)] += d;
      regions_at[static_cast<std::size_t>(v)].push_back(static_cast<int>(i));
    }
  for (const int d : need) lb = std::max(lb, static_cast<double>(d));
  res.lower_bound = lb;
  // Upper bound: that triangulation; then, for D from the bound up, every region gets at each
  // of its vertices a budget of diagonals (its fewest plus a share of the vertex's slack, the
  // budgets adding up to D less the fixed edges), so that any solution within the budgets
  // has degree <= D everywhere. When regions fail within their budgets, the others give up
  // what they did not use and the failed ones share it, a few rounds.
  int best = max_vertex_degree(domain, t);
  std::vector<std::vector<std::pair<int, int>>> caps(out.size());
  // Raise the bound while it is proven infeasible: propagate the budgets (a region's budget
  // at v is D less v's fixed edges and the fewest diagonals the other regions need there;
  // each region then needs at least so many under those budgets) until they settle; a
  // region with no triangulation within its budgets proves that no triangulation has
  // degree <= D.
  const auto infeasible = [&](int D) {
    std::vector<std::vector<std::pair<int, int>>> mins(out.size());
    for (std::size_t i = 0; i < out.size(); ++i) mins[i] = out[i].min_diagonals;
    for (int round = 0; round < 8; ++round) {
      std::vector<int> total = fdeg;
      for (const auto& mr : mins)
        for (const auto& [v, d] : mr) total[static_cast<std::size_t>(v)] += d;
      for (std::size_t i = 0; i < mins.size(); ++i) {
        caps[i].clear();
        for (const auto& [v, d] : mins[i]) {
          const int b = D - total[static_cast<std::size_t>(v)] + d;
          if (b < d) return true;
          caps[i].emplace_back(v, b);
        }
      }
      const DegreeWalks prober(cx, fixed, &caps, true, D);
      const std::vector<RegionOut> probe = solve_regions(prober, in, options);
      bool changed = false;
      for (std::size_t i = 0; i < probe.size(); ++i) {
        if (!probe[i].found) return true;
        changed = changed || probe[i].min_diagonals != mins[i];
        mins[i] = probe[i].min_diagonals;
      }
      if (!changed) return false;
    }
    return false;
  };
  while (lb < best && infeasible(static_cast<int>(lb))) ++lb;
  res.lower_bound = lb;
  const auto least = [&](int r, int v) {
    const auto& md = out[static_cast<std::size_t>(r)].min_diagonals;
    return std::lower_bound(md.begin(), md.end(), std::pair<int, int>{v, INT_MIN})->second;
  };
  for (int D = static_cast<int>(lb); D < best; ++D) {
    // budget[v][j]: region regions_at[v][j]'s budget at v
    std::vector<std::vector<int>> budget(n);
    for (std::size_t v = 0; v < n; ++v) {
      const auto& rs = regions_at[v];
      const int m = static_cast<int>(rs.size());
      if (m == 0) continue;
      const int slack = D - need[v];
      for (int j = 0; j < m; ++j)
        budget[v].push_back(least(rs[static_cast<std::size_t>(j)], static_cast<int>(v)) +
                            slack / m + (j < slack % m));
    }
    // Regions solved within their budgets keep their solution; the others are solved again
    // with what is left at their vertices.
    std::vector<RegionOut> sol(out.size());
    for (int round = 0; round < 12; ++round) {
      for (auto& c : caps) c.clear();
      for (std::size_t v = 0; v < n; ++v)
        for (std::size_t j = 0; j < regions_at[v].size(); ++j)
          caps[static_cast<std::size_t>(regions_at[v][j])].emplace_back(static_cast<int>(v),
                                                                        budget[v][j]);
      std::vector<RegionIn> todo;
      for (std::size_t i = 0; i < sol.size(); ++i)
        if (!sol[i].found) todo.push_back(in[i]);
      const DegreeWalks within(cx, fixed, &caps, false, 0);
      std::vector<RegionOut> capped = solve_regions(within, todo, options);
      for (std::size_t x = 0; x < todo.size(); ++x)
        if (capped[x].found) sol[static_cast<std::size_t>(todo[x].id)] = std::move(capped[x]);
      Triangulation tc;
      if (join_regions(sol, tc, options)) {
        const int d = max_vertex_degree(domain, tc);
        HODT_ASSERT(d <= D);
        if (d < best) {
          best = d;
          t = std::move(tc);
        }
        break;
      }
      // Each vertex's slack beyond what the solved regions use goes to the unsolved ones.
      bool changed = false;
      for (std::size_t v = 0; v < n; ++v) {
        const auto& rs = regions_at[v];
        int free = D - fdeg[v];
        std::vector<std::size_t> failed;
        for (std::size_t j = 0; j < rs.size(); ++j) {
          const RegionOut& o = sol[static_cast<std::size_t>(rs[j])];
          if (o.found) {
            const auto& u = o.used_diagonals;
            const auto it = std::lower_bound(u.begin(), u.end(),
                                             std::pair<int, int>{static_cast<int>(v), INT_MIN});
            free -= it != u.end() && it->first == static_cast<int>(v) ? it->second : 0;
          } else {
            failed.push_back(j);
            free -= least(rs[j], static_cast<int>(v));
          }
        }
        const int m = static_cast<int>(failed.size());
        for (int x = 0; x < m; ++x) {
          const std::size_t j = failed[static_cast<std::size_t>(x)];
          const int b = least(rs[j], static_cast<int>(v)) + free / m + (x < free % m);
          changed = changed || b != budget[v][j];
          budget[v][j] = b;
        }
      }
      if (!changed) {
        // Stuck: the solved regions around an unsolved one give their diagonals at its
        // vertices up to their fewest, and all of them are solved again.
        std::vector<char> release(sol.size(), 0);
        for (std::size_t v = 0; v < n; ++v) {
          const auto& rs = regions_at[v];
          if (!std::any_of(rs.begin(), rs.end(),
                           [&](int r) { return !sol[static_cast<std::size_t>(r)].found; }))
            continue;
          const int slack = D - need[v];
          const int m = static_cast<int>(rs.size());
          for (int j = 0; j < m; ++j) {
            release[static_cast<std::size_t>(rs[static_cast<std::size_t>(j)])] = 1;
            budget[v][static_cast<std::size_t>(j)] =
                least(rs[static_cast<std::size_t>(j)], static_cast<int>(v)) + slack / m +
                (j < slack % m);
          }
        }
        bool any = false;
        for (std::size_t i = 0; i < sol.size(); ++i)
          if (release[i] && sol[i].found) sol[i] = {}, any = true;
        if (!any) break;
      }
    }
    if (best <= D) break;
  }
  res.result.triangulation = std::move(t);
  return true;
}

}  // namespace hodt::detail
