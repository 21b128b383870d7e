// SPDX-License-Identifier: GPL-3.0-or-later
// Pair measures on a domain's regions (domain_regions.hpp: solve_regions_pairs; Silveira & van
// Kreveld, Theorem 4 per walk, Section 6 for the regions). A pair term belongs to an interior
// edge and its two triangles; an edge between two regions (or a region and itself) has its
// triangles in different solves, so the regions are coupled along their sides.
//
// First every region's triangulations are asked which third corners they can have on each of
// its walk sides (Use::Collect). The bound: every region solved on the relaxation, the DP of
// Theorem 4 per walk where a walk side that is not on the domain boundary carries the best term
// over the triangles the other side may have; for a Sum only one side of an edge does (the one
// whose other side has fewer triangles: exact when that is one, as next to a triangle region),
// so every edge counts once (Use::Relax). Then the relaxation's triangulation is improved region
// by region with the others fixed (Use::Given: a side's term pairs its triangle with the current
// one across it). For a Sum the bound is tightened by a Lagrangian relaxation of "both sides of
// an edge see the same triangles" (subgradient steps on the multipliers of the carrier sides).
// Edges with both sides on one walk (a dangling edge, a component's edge, a connection): when
// few, every choice of the triangle on one side is solved with the exact term on the other.
#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>

#include "chord_graph.hpp"
#include "domain_regions.hpp"
#include "hodt/error.hpp"
#include "walk_dp.hpp"

namespace hodt::detail {

namespace {

std::uint64_t directed_key(int a, int b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
         static_cast<std::uint32_t>(b);
}
/// At most so many choices of triangles on the edges with both sides on one walk are solved
/// one by one (solve_walk_pairs).
constexpr std::size_t kMaxTwinChoices = 16;

/// Every walk side p (positions p, p + 1) of the walk graph g, with each apex (a vertex) that
/// a triangle of g on that side can have: f(p, apex), repeats included.
template <class F>
void for_each_side_apex(const ChordGraph& g, const std::vector<int>& walk, F&& f) {
  const auto W = [&](int pos) { return walk[static_cast<std::size_t>(pos)]; };
  for (const Chord& ch : g.chords)
    for (std::uint32_t i = ch.split_begin; i < ch.split_end; ++i) {
      const Split& sp = g.splits[i];
      if (sp.left < 0) f(ch.s, W(ch.t));
      if (sp.right < 0) f(sp.q, W(ch.s));
      if (ch.s == 0 && ch.t == g.n - 1) f(g.n - 1, W(sp.q));
    }
}

// Directed edge (a << 32 | b) -> the third corners (left of a -> b) that the triangulations of
// the region on that side can have, sorted.
using Apexes = std::unordered_map<std::uint64_t, std::vector<int>>;
// Lagrange multipliers of the edge a - b, keyed by the directed side b -> a that does not carry
// the term, one per entry of apexes[b -> a]: the carrier a -> b takes the best of cost + lambda
// over the third corners y across, the other side pays -lambda of its own third corner (any
// lambda keeps the bound; solve_regions_pairs tunes them).
using Lambda = std::unordered_map<std::uint64_t, std::vector<double>>;
// Directed edge (a << 32 | b) of the current triangulation -> (the third corner of its
// triangle, left of a -> b; that triangle's region).
using Current = std::unordered_map<std::uint64_t, std::pair<int, int>>;

/// The pair walks of one measure: the DP of Theorem 4 per walk with side terms, or only the
/// third corners a walk's triangulations have on its sides.
class PairWalks final : public WalkSolver {
 public:
  enum class Use {
    Collect,  ///< no DP, only RegionOut::side_apex (over every combination of connections)
    Relax,    ///< the bound: side terms from `apexes` (and `lambda`, per carrier side)
    Given,    ///< one region re-solved with the rest fixed: side terms across from `current`
  };
  PairWalks(const Context& context, const PairMeasure& m, Use use, const Apexes* apexes,
            const Lambda* lambda, const Current* current)
      : WalkSolver(context),
        m_(m),
        use_(use),
        apexes_(apexes),
        lambda_(lambda),
        current_(current) {}

  RegionOut solve(const std::vector<int>& walk, int region) const override;

  void merge(RegionOut& best, RegionOut&& o) const override {
    if (use_ == Use::Collect) {
      best.found = true;
      best.side_apex.insert(best.side_apex.end(), o.side_apex.begin(), o.side_apex.end());
    } else if (!best.found || better(m_.sense, o.value, best.value)) {
      best = std::move(o);
    }
  }

 private:
  const PairMeasure& m_;
  Use use_;
  const Apexes* apexes_;
  const Lambda* lambda_;
  const Current* current_;
};

RegionOut PairWalks::solve(const std::vector<int>& walk, int region) const {
  RegionOut out;
  const WalkChords chords(cx.pts, walk);
  const ChordGraph g =
      build_walk_graph(cx.ok, cx.k, walk, [&](int s, int t) { return chords(s, t); });
  if (!g.feasible()) return out;
  const std::size_t L = walk.size();
  if (use_ == Use::Collect) {
    const auto W = [&](int pos) { return walk[static_cast<std::size_t>(pos)]; };
    const auto note = [&](int p, int apex) {
      out.side_apex.emplace_back(directed_key(W(p), W((p + 1) % static_cast<int>(L))), apex);
    };
    for_each_side_apex(g, walk, note);
    std::sort(out.side_apex.begin(), out.side_apex.end());
    out.side_apex.erase(std::unique(out.side_apex.begin(), out.side_apex.end()),
                        out.side_apex.end());
    out.found = true;
    return out;
  }
  const PairMeasure& m = m_;
  const bool once = m.combine == Combine::Sum;  // a term on one side of its edge only
  const double id = identity(m.combine);
  // Per walk side: the third corners across it that its term takes the best over (none: no
  // term), and the terms computed so far by apex.
  std::vector<std::vector<int>> across(L);
  std::vector<std::vector<std::pair<int, double>>> memo(L);
  // Lagrange multipliers (Context::lambda): of the carrier's across, of a non-carrier's own.
  std::vector<const std::vector<double>*> lam_across(L, nullptr), lam_own(L, nullptr);
  std::vector<const std::vector<int>*> own(L, nullptr);
  const auto multipliers = [&](std::uint64_t key) -> const std::vector<double>* {
    if (!lambda_) return nullptr;
    const auto it = lambda_->find(key);
    return it == lambda_->end() ? nullptr : &it->second;
  };
  for (std::size_t p = 0; p < L; ++p) {
    const int a = walk[p], b = walk[(p + 1) % L];
    if (cx.on_boundary(a, b)) continue;
    if (use_ == Use::Relax) {
      const auto there = apexes_->find(directed_key(b, a));
      if (there == apexes_->end()) continue;  // nothing can be across (never in a solution)
      if (once) {
        // The side whose other side has fewer triangles carries the term (a < b on a tie).
        const auto here = apexes_->find(directed_key(a, b));
        const std::size_t mine = here == apexes_->end() ? 0 : here->second.size();
        const std::size_t theirs = there->second.size();
        if (theirs > mine || (theirs == mine && a > b)) {
          if (here != apexes_->end() && (lam_own[p] = multipliers(directed_key(a, b))))
            own[p] = &here->second;
          continue;
        }
        lam_across[p] = multipliers(directed_key(b, a));
      }
      across[p] = there->second;
    } else {
      const auto it = current_->find(directed_key(b, a));
      if (it == current_->end()) continue;  // a connection the current solution lacks
      // The same walk on both sides (a dangling edge, a component's or a connection): the
      // current triangle across stands in for the one this solve picks.
      if (it->second.second == region && once && a > b) continue;
      across[p].push_back(it->second.first);
    }
  }
  // Edges with both sides on this walk (a dangling edge, a component's edge, a connection):
  // when few, every choice of the triangle on one side (`fixed`, the others refused by a
  // penalty) is solved with the exact term on the other (`partner`). The penalty must make a
  // value worse whatever it is combined with: not for a Min minimised or a Max maximised.
  const bool penalties =
      m.combine == Combine::Sum || (m.combine == Combine::Max) == (m.sense == Sense::Minimize);
  const double penalty = m.sense == Sense::Minimize ? std::numeric_limits<double>::infinity()
                                                    : -std::numeric_limits<double>::infinity();
  std::vector<int> fixed(L, -1), partner(L, -1);
  struct Twin {
    int p, q;             // p carries the term, q's triangle is chosen
    std::vector<int> ys;  // the third corners q's triangles can have
  };
  std::vector<Twin> twins;
  std::size_t choices = 1;
  // Such an edge a - b makes a vertex occur twice on the walk.
  bool repeats = false;
  {
    std::vector<int> vs = walk;
    std::sort(vs.begin(), vs.end());
    repeats = std::adjacent_find(vs.begin(), vs.end()) != vs.end();
  }
  if (penalties && repeats) {
    std::unordered_map<std::uint64_t, int> at;
    for (std::size_t p = 0; p < L; ++p)
      at.emplace(directed_key(walk[p], walk[(p + 1) % L]), static_cast<int>(p));
    for (std::size_t p = 0; p < L; ++p) {
      const auto it = at.find(directed_key(walk[(p + 1) % L], walk[p]));
      if (it != at.end() && static_cast<int>(p) < it->second &&
          !cx.on_boundary(walk[p], walk[(p + 1) % L]))
        twins.push_back({static_cast<int>(p), it->second, {}});
    }
    if (!twins.empty()) {
      std::vector<int> twin_of(L, -1);
      for (std::size_t i = 0; i < twins.size(); ++i)
        twin_of[static_cast<std::size_t>(twins[i].q)] = static_cast<int>(i);
      const auto note = [&](int p, int apex) {
        if (const int i = twin_of[static_cast<std::size_t>(p)]; i >= 0)
          twins[static_cast<std::size_t>(i)].ys.push_back(apex);
      };
      for_each_side_apex(g, walk, note);
      for (Twin& tw : twins) {
        std::sort(tw.ys.begin(), tw.ys.end());
        tw.ys.erase(std::unique(tw.ys.begin(), tw.ys.end()), tw.ys.end());
        choices *= std::max<std::size_t>(tw.ys.size(), 1);
        if (choices > kMaxTwinChoices) break;
      }
      if (choices > kMaxTwinChoices) twins.clear();
    }
  }
  const WalkSideCost side = [&](int p, int apex) {
    const auto P = static_cast<std::size_t>(p);
    if (fixed[P] >= 0) return apex == fixed[P] ? id : penalty;
    const int a = walk[P], b = walk[(P + 1) % L];
    if (partner[P] >= 0) return m.cost(QuadView{&cx.pts, &cx.z, a, b, apex, partner[P]});
    if (lam_own[P]) {
      const auto it = std::lower_bound(own[P]->begin(), own[P]->end(), apex);
      return it != own[P]->end() && *it == apex
                 ? -(*lam_own[P])[static_cast<std::size_t>(it - own[P]->begin())]
                 : 0.0;
    }
    if (across[P].empty()) return id;
    for (const auto& [x, v] : memo[P])
      if (x == apex) return v;
    double best = 0;
    for (std::size_t i = 0; i < across[P].size(); ++i) {
      const double v = m.cost(QuadView{&cx.pts, &cx.z, a, b, apex, across[P][i]}) +
                       (lam_across[P] ? (*lam_across[P])[i] : 0.0);
      if (i == 0 || better(m.sense, v, best)) best = v;
    }
    memo[P].emplace_back(apex, best);
    return best;
  };
  WalkPairResult w;
  if (twins.empty()) {
    w = pairs_on_walk(cx.pts, cx.z, walk, g, m, &side);
  } else {
    std::vector<std::size_t> pick(twins.size(), 0);
    for (;;) {
      bool possible = true;
      for (std::size_t i = 0; i < twins.size(); ++i) {
        const Twin& tw = twins[i];
        possible = possible && !tw.ys.empty();
        const int y = tw.ys.empty() ? -1 : tw.ys[pick[i]];
        fixed[static_cast<std::size_t>(tw.q)] = y;
        partner[static_cast<std::size_t>(tw.p)] = y;
      }
      if (!possible) break;
      WalkPairResult x = pairs_on_walk(cx.pts, cx.z, walk, g, m, &side);
      if (x.found && x.value != penalty && (!w.found || better(m.sense, x.value, w.value)))
        w = std::move(x);
      std::size_t i = 0;
      while (i < twins.size() && ++pick[i] == twins[i].ys.size()) pick[i++] = 0;
      if (i == twins.size()) break;
    }
  }
  out.found = w.found;
  out.value = w.value;
  out.triangles = std::move(w.triangulation.triangles);
  out.orders = std::move(w.triangulation.orders);
  return out;
}

}  // namespace

bool solve_regions_pairs(const Domain& domain, const Context& cx, const PairMeasure& m,
                         const std::vector<RegionIn>& in, DomainSolveResult& res,
                         const DomainSolveOptions& options) {
  // The triangles each region's triangulations can have on its sides.
  Apexes apexes;
  {
    const PairWalks collect(cx, m, PairWalks::Use::Collect, nullptr, nullptr, nullptr);
    std::vector<RegionOut> sides = solve_regions(collect, in, options);
    for (RegionOut& o : sides) {
      if (!o.found) return false;
      for (const auto& [key, apex] : o.side_apex) apexes[key].push_back(apex);
      o = {};
    }
    for (auto& [key, v] : apexes) {
      std::sort(v.begin(), v.end());
      v.erase(std::unique(v.begin(), v.end()), v.end());
    }
  }
  // The bound: every region on the relaxation (PairWalks::Use::Relax), combined. `lambda`, the
  // Lagrange multipliers, stays empty until the Lagrangian bound of a Sum.
  Lambda lambda;
  const PairWalks relax(cx, m, PairWalks::Use::Relax, &apexes, &lambda, nullptr);
  std::vector<RegionOut> cur = solve_regions(relax, in, options);
  Triangulation t;
  if (!join_regions(cur, t, options)) return false;
  double bound = identity(m.combine);
  for (const RegionOut& o : cur) bound = combine(m.combine, bound, o.value);
  std::vector<RegionOut> relaxed;  // kept for the Lagrangian bound of a Sum
  if (m.combine == Combine::Sum) relaxed = cur;

  // Then that triangulation improved region by region with the others fixed: the local value
  // of a region (its interior edges and the edges between it and its neighbours, each once)
  // is what a change of that region alone changes, so a region's new triangulation is kept
  // when its local value is better (a Sum changes by the difference; a Max or Min does not
  // get worse, as every term that changed is in the better local value).
  const std::size_t R = in.size();
  Current current;
  current.reserve(3 * t.triangles.size());
  const auto place = [&](const std::vector<std::array<int, 3>>& tris, int region, bool add) {
    for (const auto& tr : tris)
      for (int e = 0; e < 3; ++e) {
        const std::uint64_t key = directed_key(tr[static_cast<std::size_t>(e)],
                                               tr[static_cast<std::size_t>((e + 1) % 3)]);
        if (add)
          current[key] = {tr[static_cast<std::size_t>((e + 2) % 3)], region};
        else
          current.erase(key);
      }
  };
  for (std::size_t i = 0; i < R; ++i) place(cur[i].triangles, static_cast<int>(i), true);
  const auto local = [&](std::size_t region, const std::vector<std::array<int, 3>>& tris) {
    std::vector<std::pair<std::uint64_t, int>> dir;  // directed edge -> third corner
    dir.reserve(3 * tris.size());
    for (const auto& tr : tris)
      for (int e = 0; e < 3; ++e)
        dir.emplace_back(directed_key(tr[static_cast<std::size_t>(e)],
                                      tr[static_cast<std::size_t>((e + 1) % 3)]),
                         tr[static_cast<std::size_t>((e + 2) % 3)]);
    std::sort(dir.begin(), dir.end());
    double v = identity(m.combine);
    for (const auto& [key, c] : dir) {
      const int a = static_cast<int>(key >> 32), b = static_cast<int>(key & 0xffffffffu);
      const std::uint64_t rev = directed_key(b, a);
      const auto it =
          std::lower_bound(dir.begin(), dir.end(), std::pair<std::uint64_t, int>{rev, INT_MIN});
      int d = -1;
      if (it != dir.end() && it->first == rev) {
        if (a > b) continue;  // an edge inside the region: once
        d = it->second;
      } else if (const auto f = current.find(rev);
                 f != current.end() && f->second.second != static_cast<int>(region)) {
        d = f->second.first;
      } else {
        continue;  // the domain's boundary
      }
      v = combine(m.combine, v, m.cost(QuadView{&cx.pts, &cx.z, a, b, c, d}));
    }
    return v;
  };
  const auto neighbours = [&](std::size_t region) {
    std::vector<std::size_t> out;
    for (const auto& tr : cur[region].triangles)
      for (int e = 0; e < 3; ++e) {
        const auto f = current.find(directed_key(tr[static_cast<std::size_t>((e + 1) % 3)],
                                                 tr[static_cast<std::size_t>(e)]));
        if (f != current.end() && f->second.second != static_cast<int>(region))
          out.push_back(static_cast<std::size_t>(f->second.second));
      }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  };
  std::vector<double> value(R);
  for (std::size_t i = 0; i < R; ++i) value[i] = local(i, cur[i].triangles);
  // A triangle region has one triangulation: nothing to re-solve.
  const auto fixed_region = [&](std::size_t i) {
    return in[i].components->empty() && in[i].boundary->size() == 3;
  };
  const PairWalks with_current(cx, m, PairWalks::Use::Given, nullptr, nullptr, &current);
  const auto improve = [&](std::size_t i) {
    if (fixed_region(i)) return false;
    RegionOut o = solve_region(with_current, in[i]);
    if (!o.found) return false;
    const double v = local(i, o.triangles);
    if (!better(m.sense, v, value[i])) return false;
    place(cur[i].triangles, static_cast<int>(i), false);
    place(o.triangles, static_cast<int>(i), true);
    cur[i] = std::move(o);
    value[i] = v;
    return true;
  };
  if (m.combine != Combine::Sum) {
    // Only the regions at the extreme value matter: those re-solved while that improves.
    for (int round = 0; round < 16; ++round) {
      double worst = identity(m.combine);
      for (const double v : value) worst = combine(m.combine, worst, v);
      bool improved = false;
      for (std::size_t i = 0; i < R; ++i) {
        if (value[i] != worst || !improve(i)) continue;
        improved = true;
        for (const std::size_t j : neighbours(i)) value[j] = local(j, cur[j].triangles);
      }
      if (!improved) break;
    }
  } else {
    // Every region, then those next to a region that changed, a few rounds.
    std::vector<char> dirty(R, 1);
    for (int round = 0; round < 4; ++round) {
      bool improved = false;
      for (std::size_t i = 0; i < R; ++i) {
        if (!dirty[i]) continue;
        dirty[i] = 0;
        if (!improve(i)) continue;
        improved = true;
        for (const std::size_t j : neighbours(i)) {
          value[j] = local(j, cur[j].triangles);  // its side terms changed with region i
          dirty[j] = 1;
        }
      }
      if (!improved) break;
    }
  }
  if (!join_regions(cur, t, options)) return false;
  res.result.triangulation = std::move(t);
  res.result.found = true;
  res.result.value = pair_measure_value(m, domain, res.result.triangulation);
  if (m.combine == Combine::Sum && res.result.value != bound) {
    // A tighter bound for a Sum: Lagrangian relaxation of "both sides of an edge see the same
    // triangles". With multipliers lambda, the carrier side of a - b takes the best of
    // cost(x, y) + lambda(y) over y across, and the other side, with its own third corner y',
    // -lambda(y'): when y = y' that is the real term, so every lambda gives a bound; the best
    // over the steps is kept. A subgradient step moves lambda where the two sides disagree
    // (y != y' in the relaxation's solution); only the regions next to a changed multiplier
    // are solved again.
    std::vector<RegionOut> rel = std::move(relaxed);
    const double dir = m.sense == Sense::Minimize ? 1.0 : -1.0;  // ascent for a lower bound
    // Polyak's step: the gap to the best value known over the squared subgradient.
    double at_lambda = bound;  // the relaxation's value at the current multipliers
    for (int iter = 0; iter < options.pair_bound_rounds && res.result.value != bound; ++iter) {
      std::unordered_map<std::uint64_t, std::pair<int, int>>
          sol;  // directed edge -> (apex, region)
      for (std::size_t i = 0; i < R; ++i)
        for (const auto& tr : rel[i].triangles)
          for (int e = 0; e < 3; ++e)
            sol[directed_key(tr[static_cast<std::size_t>(e)],
                             tr[static_cast<std::size_t>((e + 1) % 3)])] = {
                tr[static_cast<std::size_t>((e + 2) % 3)], static_cast<int>(i)};
      std::vector<char> dirty(R, 0);
      bool any = false;
      struct Move {
        std::vector<double>* lam;
        std::size_t up, down;
      };
      std::vector<Move> moves;
      for (const auto& [key, ys] : apexes) {
        const int a = static_cast<int>(key >> 32), b = static_cast<int>(key & 0xffffffffu);
        // key = a -> b; the carrier is the side whose other side has fewer triangles.
        const auto rev = apexes.find(directed_key(b, a));
        if (rev == apexes.end()) continue;
        const std::size_t mine = ys.size(), theirs = rev->second.size();
        if (theirs > mine || (theirs == mine && a > b)) continue;  // a -> b does not carry
        const auto xa = sol.find(key), yb = sol.find(directed_key(b, a));
        if (xa == sol.end() || yb == sol.end() || cx.on_boundary(a, b)) continue;
        const std::vector<int>& Y = rev->second;  // the triangles across a -> b
        std::vector<double>& lam = lambda[directed_key(b, a)];
        if (lam.empty()) lam.assign(Y.size(), 0.0);
        std::size_t ia = 0;
        double best = 0;
        for (std::size_t i = 0; i < Y.size(); ++i) {
          const double v = m.cost(QuadView{&cx.pts, &cx.z, a, b, xa->second.first, Y[i]}) + lam[i];
          if (i == 0 || better(m.sense, v, best)) best = v, ia = i;
        }
        const auto ib = std::lower_bound(Y.begin(), Y.end(), yb->second.first);
        if (ib == Y.end() || *ib != yb->second.first ||
            static_cast<std::size_t>(ib - Y.begin()) == ia)
          continue;
        moves.push_back({&lam, ia, static_cast<std::size_t>(ib - Y.begin())});
        dirty[static_cast<std::size_t>(xa->second.second)] =
            dirty[static_cast<std::size_t>(yb->second.second)] = 1;
        any = true;
      }
      if (!any) break;
      // On the grid of 2^-10: with integer costs every sum is then exact in doubles.
      const double grid = 1.0 / 1024;
      const double step =
          std::max(grid, std::floor(std::fabs(at_lambda - res.result.value) /
                                    (2.0 * static_cast<double>(moves.size())) / grid) *
                             grid);
      for (const Move& mv : moves) {
        (*mv.lam)[mv.up] += dir * step;
        (*mv.lam)[mv.down] -= dir * step;
      }
      std::vector<RegionIn> todo;
      for (std::size_t i = 0; i < R; ++i)
        if (dirty[i]) todo.push_back(in[i]);
      std::vector<RegionOut> again = solve_regions(relax, todo, options);
      // Feasibility does not depend on the multipliers; should a re-solve fail anyway, the
      // regions would mix two multiplier states, which bounds nothing: stop.
      if (std::any_of(again.begin(), again.end(), [](const RegionOut& o) { return !o.found; }))
        break;
      for (std::size_t x = 0; x < todo.size(); ++x)
        rel[static_cast<std::size_t>(todo[x].id)] = std::move(again[x]);
      double b2 = identity(m.combine);
      for (const RegionOut& o : rel) b2 = combine(m.combine, b2, o.value);
      at_lambda = b2;
      if (better(m.sense, bound, b2)) bound = b2;  // the tighter of the two
    }
    // The built-in max-convex-edges counts: its optimum is an integer (and the sums above are
    // exact: 0/1 costs, multipliers on the grid).
    if (m.integral) bound = std::floor(bound);
  }
  // One triangle: no interior edge in any triangulation, the value is m.no_edge_value.
  res.lower_bound = res.result.triangulation.triangles.size() == 1 ? res.result.value : bound;
  res.proven_optimal = res.result.value == res.lower_bound;
  res.status = DomainSolveResult::Status::Found;
  return true;
}

}  // namespace hodt::detail
