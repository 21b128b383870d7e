// SPDX-License-Identifier: GPL-3.0-or-later
// Non-decomposable measures over order-k triangulations of a simple polygon (Silveira & van
// Kreveld, Section 4) and the lowest-order completion of a set of diagonals. Every DP runs over
// the chord graph of chord_graph.hpp (the candidate sub-polygons and their order-<=k
// triangles), in one forward pass, children before parents.
//
// Conventions. A chord (s, t) stands for the sub-polygon p_s..p_t WITHOUT the edge p_s p_t
// itself; a split q adds the triangle (p_s, p_q, p_t) with its edges p_s p_q and p_q p_t and the
// sub-polygons of (s, q) and (q, t). Every vertex strictly between s and t has all its edges
// inside the sub-polygon, so its final degree / whether it is a local minimum is settled there;
// only the two ends carry state upward. The root chord (p_0, p_{n-1}) is a polygon edge: its
// sub-polygon is the whole polygon and its edge is added at the end.
//
// - Local minima (Theorem 3): per chord and per state (is p_s "killed" inside, is p_t killed
//   inside; killed = has a neighbour at most as high, so it is not a minimum) the fewest minima
//   among the inner vertices. A split combines the 4 x 4 states of its children; p_q is a
//   minimum iff no child killed it and z_s > z_q and z_t > z_q. The base case is the polygon
//   edge (no inner vertex, nobody killed), NOT a triangle.
// - Max degree (Theorem 2): binary search on the bound D; per chord the Pareto-minimal pairs
//   (degree of p_s inside, degree of p_t inside) with every inner vertex of degree <= D. A split
//   pairs left entries (a1, b1) and right entries (a2, b2) with b1 + a2 + 2 <= D (the degree of
//   p_q) into (a1 + 1, b2 + 1); for each left entry the best right one is found by a monotone
//   pointer (left entries by a1 ascending have b1 descending), so a split costs O(D).
// - Pair measures (Theorem 4): per split (sub-polygon plus its triangle on the chord) the best
//   value of the sub-polygon's interior edges, including the chord's two inner sides: the edge
//   p_s p_q pairs this triangle with the child's chosen triangle on it. O(k) splits per chord,
//   each choosing among O(k) child splits per side: O(k^3 n).
// - Completion: a triangulation of a polygon contains a diagonal iff none of its edges crosses
//   it (a triangulation is a maximal set of non-crossing diagonals). Diagonals of a simple
//   polygon cross iff their end positions along the boundary interleave, so the DP excludes
//   chords that interleave a given diagonal, counted by a merge-sort tree in O(log^2 m).
#include "hodt/nondecomposable.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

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
#include "walk_dp.hpp"

namespace hodt {

namespace {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;

// Exact where the plain formula cancels (nearly collinear corners) or under- or overflows.
double twice_area(const Point2& a, const Point2& b, const Point2& c) {
  return std::abs(twice_signed_area(a, b, c));
}

PairMeasure make_pair(const char* name, Combine c, Sense s, bool needs_z, double none,
                      bool integral, std::function<double(const QuadView&)> f) {
  PairMeasure m;
  m.name = name;
  m.combine = c;
  m.sense = s;
  m.needs_z = needs_z;
  m.no_edge_value = none;
  m.integral = integral;
  m.cost = std::move(f);
  return m;
}

const std::vector<PairMeasure>& pair_builtins() {
  static const std::vector<PairMeasure> all = [] {
    std::vector<PairMeasure> v;
    v.push_back(make_pair("min-max-area-ratio", Combine::Max, Sense::Minimize, false, 1.0, false,
                          [](const QuadView& q) {
                            const double s = twice_area(q.p(q.a), q.p(q.b), q.p(q.c));
                            const double t = twice_area(q.p(q.b), q.p(q.a), q.p(q.d));
                            return std::max(s, t) / std::min(s, t);
                          }));
    v.push_back(make_pair(
        "max-convex-edges", Combine::Sum, Sense::Maximize, true, 0.0, true, [](const QuadView& q) {
          // (a, b, c) is counter-clockwise in the plane, so the positive side
          // of the lifted plane through a, b, c is above it.
          const auto L = [&](int v) { return Epick::Point_3(q.p(v).x, q.p(v).y, q.height(v)); };
          return CGAL::orientation(L(q.a), L(q.b), L(q.c), L(q.d)) == CGAL::NEGATIVE ? 1.0 : 0.0;
        }));
    return v;
  }();
  return all;
}

std::vector<std::array<int, 2>> unique_edges(const Triangulation& t) {
  std::vector<std::array<int, 2>> e;
  e.reserve(3 * t.triangles.size());
  for (const auto& tr : t.triangles)
    for (int i = 0; i < 3; ++i) {
      const int a = tr[static_cast<std::size_t>(i)], b = tr[static_cast<std::size_t>((i + 1) % 3)];
      e.push_back({std::min(a, b), std::max(a, b)});
    }
  std::sort(e.begin(), e.end());
  e.erase(std::unique(e.begin(), e.end()), e.end());
  return e;
}

void need_triangles(const Triangulation& t) {
  if (t.triangles.empty()) throw InputError("the triangulation has no triangle");
}

SolveResult with_lowest(SolveResult r, const Domain& polygon, const OrderK& ok, bool find) {
  if (!r.found && find) r.lowest_order = lowest_order(polygon, ok);
  return r;
}

int clamp_k(const Domain& polygon, int k) {
  return std::min(k, std::max(0, static_cast<int>(polygon.size()) - 3));
}

detail::ChordGraph graph_for(const Domain& polygon, const OrderK& ok, int k) {
  return detail::polygon_chord_graph(polygon, ok, clamp_k(polygon, k));
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Names and values

const PairMeasure& pair_measure(const std::string& name) {
  for (const auto& m : pair_builtins())
    if (m.name == name) return m;
  std::string valid;
  for (const auto& m : pair_builtins()) valid += (valid.empty() ? "" : ", ") + m.name;
  throw InputError("unknown pair measure '" + name + "' (valid: " + valid + ")");
}

std::vector<std::string> pair_measure_names() {
  std::vector<std::string> v;
  for (const auto& m : pair_builtins()) v.push_back(m.name);
  return v;
}

std::vector<std::string> nondecomposable_measure_names() {
  std::vector<std::string> v;
  for (const auto& m : measures())
    if (m.kind != MeasureKind::Decomposable) v.push_back(m.name);
  return v;
}

bool nondecomposable_needs_z(const std::string& name) {
  return measure_info(name).needs_z;
}

Sense nondecomposable_sense(const std::string& name) {
  return measure_info(name).sense;
}

std::vector<int> local_minima(const Domain& domain, const Triangulation& t) {
  detail::check_measure_input(domain, "min-local-minima", true);
  need_triangles(t);
  const auto& z = domain.z();
  std::vector<char> used(domain.size(), 0), killed(domain.size(), 0);
  for (const auto& [a, b] : unique_edges(t)) {
    used[static_cast<std::size_t>(a)] = used[static_cast<std::size_t>(b)] = 1;
    if (z[static_cast<std::size_t>(b)] <= z[static_cast<std::size_t>(a)])
      killed[static_cast<std::size_t>(a)] = 1;
    if (z[static_cast<std::size_t>(a)] <= z[static_cast<std::size_t>(b)])
      killed[static_cast<std::size_t>(b)] = 1;
  }
  std::vector<int> out;
  for (std::size_t v = 0; v < domain.size(); ++v)
    if (used[v] && !killed[v]) out.push_back(static_cast<int>(v));
  return out;
}

int max_vertex_degree(const Domain& domain, const Triangulation& t) {
  need_triangles(t);
  std::vector<int> deg(domain.size(), 0);
  for (const auto& [a, b] : unique_edges(t)) {
    ++deg[static_cast<std::size_t>(a)];
    ++deg[static_cast<std::size_t>(b)];
  }
  return *std::max_element(deg.begin(), deg.end());
}

double pair_measure_value(const PairMeasure& m, const Domain& domain, const Triangulation& t) {
  detail::check_measure_input(domain, m.name, m.needs_z);
  need_triangles(t);
  // Directed edge a->b of a counter-clockwise triangle -> its third corner (left of a->b).
  std::vector<std::pair<std::pair<int, int>, int>> dir;
  dir.reserve(3 * t.triangles.size());
  for (const auto& tr : t.triangles)
    for (int i = 0; i < 3; ++i)
      dir.push_back({{tr[static_cast<std::size_t>(i)], tr[static_cast<std::size_t>((i + 1) % 3)]},
                     tr[static_cast<std::size_t>((i + 2) % 3)]});
  std::sort(dir.begin(), dir.end());
  double v = identity(m.combine);
  bool any = false;
  for (const auto& [e, c] : dir) {
    const auto [a, b] = e;
    if (a > b) continue;
    const auto it =
        std::lower_bound(dir.begin(), dir.end(), std::make_pair(std::make_pair(b, a), INT_MIN));
    if (it == dir.end() || it->first != std::make_pair(b, a)) continue;
    v = combine(m.combine, v, m.cost(QuadView{&domain.points(), &domain.z(), a, b, c, it->second}));
    any = true;
  }
  return any ? v : m.no_edge_value;
}

double nondecomposable_value(const std::string& name, const Domain& domain,
                             const Triangulation& t) {
  return measure_value(measure_info(name), domain, t);
}

// ---------------------------------------------------------------------------------------------
// Local minima (Theorem 3)

namespace detail {

WalkNdResult local_minima_on_walk(const std::vector<double>& z, const std::vector<int>& bnd,
                                  const ChordGraph& g, const std::vector<char>& counted) {
  WalkNdResult res;
  if (!g.feasible()) return res;
  const auto Z = [&](int pos) {
    return z[static_cast<std::size_t>(bnd[static_cast<std::size_t>(pos)])];
  };
  const auto C = [&](int pos) { return counted[static_cast<std::size_t>(pos)] != 0; };
  constexpr int kInf = INT_MAX / 4;
  // State st = 2 * (p_s killed) + (p_t killed).
  std::vector<std::array<int, 4>> F(g.chords.size());
  std::vector<std::array<Pick, 4>> pick(g.chords.size());
  static constexpr std::array<int, 4> kAll{0, 1, 2, 3};
  static constexpr std::array<int, 1> kEdge{0};
  for (std::size_t c = 0; c < g.chords.size(); ++c) {
    const Chord& ch = g.chords[c];
    F[c].fill(kInf);
    const double zs = Z(ch.s), zt = Z(ch.t);
    for (std::uint32_t i = ch.split_begin; i < ch.split_end; ++i) {
      const Split& sp = g.splits[i];
      const double zq = Z(sp.q);
      const bool q_by_ends = zs <= zq || zt <= zq;
      const int q_counts = C(sp.q) ? 1 : 0;
      const std::span<const int> ls =
          sp.left >= 0 ? std::span<const int>(kAll) : std::span<const int>(kEdge);
      const std::span<const int> rs =
          sp.right >= 0 ? std::span<const int>(kAll) : std::span<const int>(kEdge);
      for (const int l : ls) {
        const int fl =
            sp.left >= 0 ? F[static_cast<std::size_t>(sp.left)][static_cast<std::size_t>(l)] : 0;
        if (fl >= kInf) continue;
        for (const int r : rs) {
          const int fr = sp.right >= 0
                             ? F[static_cast<std::size_t>(sp.right)][static_cast<std::size_t>(r)]
                             : 0;
          if (fr >= kInf) continue;
          const bool q_killed = q_by_ends || (l & 1) || (r >> 1);
          const bool s_killed = (l >> 1) || zq <= zs;
          const bool t_killed = (r & 1) || zq <= zt;
          const int v = fl + fr + (q_killed ? 0 : q_counts);
          const int st = 2 * s_killed + t_killed;
          if (v < F[c][static_cast<std::size_t>(st)]) {
            F[c][static_cast<std::size_t>(st)] = v;
            pick[c][static_cast<std::size_t>(st)] = {i, l, r};
          }
        }
      }
    }
  }
  // The root edge p_0 p_{n-1} joins the ends.
  const std::size_t root = static_cast<std::size_t>(g.root());
  const double z0 = Z(0), z1 = Z(g.n - 1);
  int best = -1, best_v = kInf;
  for (int st = 0; st < 4; ++st) {
    if (F[root][static_cast<std::size_t>(st)] >= kInf) continue;
    const bool k0 = (st >> 1) || z1 <= z0, k1 = (st & 1) || z0 <= z1;
    const int v = F[root][static_cast<std::size_t>(st)] + (!k0 && C(0)) + (!k1 && C(g.n - 1));
    if (v < best_v) best_v = v, best = st;
  }
  HODT_ASSERT(best >= 0);
  res.triangulation = reconstruct(bnd, g, best, [&](int c, int st) {
    return pick[static_cast<std::size_t>(c)][static_cast<std::size_t>(st)];
  });
  res.found = true;
  res.value = best_v;
  return res;
}

}  // namespace detail

SolveResult solve_polygon_local_minima(const Domain& polygon, const OrderK& ok, int k,
                                       bool find_lowest_order) {
  detail::check_solver_input(polygon, ok, k, "min-local-minima", true);
  const detail::ChordGraph g = graph_for(polygon, ok, k);
  SolveResult res;
  if (!g.feasible()) return with_lowest(res, polygon, ok, find_lowest_order);
  const std::vector<char> all(polygon.size(), 1);
  detail::WalkNdResult w = detail::local_minima_on_walk(polygon.z(), polygon.boundary(), g, all);
  res.triangulation = std::move(w.triangulation);
  res.found = true;
  res.value = static_cast<double>(local_minima(polygon, res.triangulation).size());
  HODT_ASSERT(res.value == w.value);
  return res;
}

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
  const detail::ChordGraph g = graph_for(polygon, ok, k);
  SolveResult res;
  if (!g.feasible()) return with_lowest(res, polygon, ok, find_lowest_order);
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

// ---------------------------------------------------------------------------------------------
// Pair measures (Theorem 4)

namespace detail {

WalkPairResult pairs_on_walk(const std::vector<Point2>& pts, const std::vector<double>& z,
                             const std::vector<int>& walk, const ChordGraph& g,
                             const PairMeasure& m, const WalkSideCost* side) {
  WalkPairResult res;
  if (!g.feasible()) return res;
  const auto V = [&](int pos) { return walk[static_cast<std::size_t>(pos)]; };
  const double id = identity(m.combine);
  const auto S = [&](int p, int apex) { return side ? (*side)(p, apex) : id; };
  std::vector<double> H(g.splits.size(), id);
  std::vector<std::int32_t> bl(g.splits.size(), -1), br(g.splits.size(), -1);
  // Best child split of chord `child` (edge a->b, this side's apex c): combine of its value
  // and the quad across a-b.
  const auto best_child = [&](int child, int a, int b, int c, std::int32_t& arg) {
    const Chord& ch = g.chords[static_cast<std::size_t>(child)];
    bool have = false;
    double best = 0;
    for (std::uint32_t j = ch.split_begin; j < ch.split_end; ++j) {
      const double v =
          combine(m.combine, H[j], m.cost(QuadView{&pts, &z, a, b, c, V(g.splits[j].q)}));
      if (!have || better(m.sense, v, best)) {
        have = true;
        best = v;
        arg = static_cast<std::int32_t>(j);
      }
    }
    return best;
  };
  for (std::size_t c = 0; c < g.chords.size(); ++c) {
    const Chord& ch = g.chords[c];
    for (std::uint32_t i = ch.split_begin; i < ch.split_end; ++i) {
      const Split& sp = g.splits[i];
      // The triangle (p_s, p_q, p_t) is counter-clockwise: p_t is left of p_s -> p_q and p_s
      // left of p_q -> p_t; the child triangles are on the right. A side without a child is
      // the walk edge s (q = s + 1) or q (t = q + 1).
      const double lv =
          sp.left >= 0 ? best_child(sp.left, V(ch.s), V(sp.q), V(ch.t), bl[i]) : S(ch.s, V(ch.t));
      const double rv =
          sp.right >= 0 ? best_child(sp.right, V(sp.q), V(ch.t), V(ch.s), br[i]) : S(sp.q, V(ch.s));
      H[i] = combine(m.combine, lv, rv);
    }
  }
  // The root chord (0, L - 1) is the walk edge L - 1 -> 0; its triangle's apex is p_q.
  const Chord& rc = g.chords.back();
  std::uint32_t best = rc.split_begin;
  double best_v = 0;
  for (std::uint32_t i = rc.split_begin; i < rc.split_end; ++i) {
    const double v = combine(m.combine, H[i], S(g.n - 1, V(g.splits[i].q)));
    if (i == rc.split_begin || better(m.sense, v, best_v)) best = i, best_v = v;
  }
  res.triangulation = reconstruct(walk, g, static_cast<int>(best), [&](int, int s) {
    const auto u = static_cast<std::size_t>(s);
    return Pick{static_cast<std::uint32_t>(s), bl[u], br[u]};
  });
  res.found = true;
  res.value = best_v;
  return res;
}

}  // namespace detail

SolveResult solve_polygon_pairs(const Domain& polygon, const OrderK& ok, int k,
                                const PairMeasure& m, bool find_lowest_order) {
  detail::check_measure_input(polygon, m.name, false, static_cast<bool>(m.cost));
  detail::check_solver_input(polygon, ok, k, m.name, m.needs_z);
  const detail::ChordGraph g = graph_for(polygon, ok, k);
  SolveResult res;
  if (!g.feasible()) return with_lowest(res, polygon, ok, find_lowest_order);
  detail::WalkPairResult w =
      detail::pairs_on_walk(polygon.points(), polygon.z(), polygon.boundary(), g, m);
  res.triangulation = std::move(w.triangulation);
  res.found = true;
  res.value = pair_measure_value(m, polygon, res.triangulation);
  return res;
}

SolveResult solve_polygon_by_name(const Domain& polygon, const OrderK& ok, int k,
                                  const std::string& measure, bool find_lowest_order) {
  const MeasureInfo& m = measure_info(measure);
  switch (m.kind) {
    case MeasureKind::Decomposable:
      return solve_polygon(polygon, ok, k, *m.decomposable, find_lowest_order);
    case MeasureKind::MaxDegree:
      return solve_polygon_max_degree(polygon, ok, k, find_lowest_order);
    case MeasureKind::LocalMinima:
      return solve_polygon_local_minima(polygon, ok, k, find_lowest_order);
    case MeasureKind::Pair:
      return solve_polygon_pairs(polygon, ok, k, *m.pair, find_lowest_order);
  }
  throw InternalError("solve_polygon_by_name: unknown measure kind");
}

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
