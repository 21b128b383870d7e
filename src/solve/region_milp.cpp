// SPDX-License-Identifier: GPL-3.0-or-later
// A region solved exactly as a 0/1 program over its empty order-<=k triangles (see
// region_milp.hpp for the formulation and the tolerances). COIN-OR CBC (branch and bound) over
// CLP (the relaxations), through OSI; nothing of them leaves this file.
#include "region_milp.hpp"

#include <CbcEventHandler.hpp>
#include <CbcModel.hpp>
#include <CoinPackedMatrix.hpp>
#include <OsiClpSolverInterface.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <exception>
#include <limits>
#include <memory>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

#include "chord_graph.hpp"
#include "hodt/error.hpp"
#include "region_walk.hpp"

namespace hodt::detail {

namespace {

using Edge = std::array<int, 2>;

std::uint64_t key(int a, int b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
         static_cast<std::uint32_t>(b);
}

/// Side of the undirected edge {a, b} that lies left of a -> b: 0 when a < b (left of
/// min -> max, as OrderK::third_points numbers them), else 1.
int left_side(int a, int b) {
  return a < b ? 0 : 1;
}

/// A region edge (outer walk or component): per side (left of min -> max, right), whether the
/// region lies there: 0 no, 1 yes.
struct RegionEdge {
  std::int8_t side[2] = {0, 0};
};

/// The candidate triangles of a region and the constraint rows over them.
struct Program {
  std::vector<std::array<int, 3>> tri;  // counter-clockwise
  std::vector<int> order;
  std::vector<double> cost;
  // Rows: coefficients per row as (column, +-1), right-hand side (an equality).
  std::vector<std::vector<std::pair<int, int>>> rows;
  std::vector<int> rhs;
  bool infeasible = false;  // a region side no candidate covers
};

Program build_program(const std::vector<Point2>& pts, const std::vector<double>& z,
                      const OrderK& ok, int k, const Measure& m,
                      const std::function<bool(int, int)>& on_boundary,
                      const std::vector<int>& boundary,
                      const std::vector<RegionComponent>& components) {
  Program pg;
  std::vector<int> verts = boundary;
  std::vector<Edge> cons;
  std::unordered_map<std::uint64_t, RegionEdge> redge;
  const std::size_t L = boundary.size();
  for (std::size_t i = 0; i < L; ++i) {
    const int a = boundary[i], b = boundary[(i + 1) % L];
    redge[key(a, b)].side[left_side(a, b)] = 1;
  }
  // A component's edge faces the region on the sides its outer face walk takes (both sides of
  // a bridge on the outer face, one side of an edge on a cycle around it), and on no side
  // when it lies inside one of the component's own cycles (that is another region). The walk
  // starts at the lowest vertex (least y, then least x), on the edge to its first neighbour
  // counter-clockwise from +x walked backwards: the outer face lies on its left.
  for (const auto& c : components) {
    verts.insert(verts.end(), c.vertices.begin(), c.vertices.end());
    if (c.edges.empty()) continue;
    for (const auto& e : c.edges) redge[key(e[0], e[1])] = RegionEdge{};
    int v0 = c.vertices.front();
    for (const int v : c.vertices)
      if (higher(pts[static_cast<std::size_t>(v0)], pts[static_cast<std::size_t>(v)])) v0 = v;
    int w1 = -1;
    for (const auto& e : c.edges) {
      if (e[0] != v0 && e[1] != v0) continue;
      const int w = e[0] == v0 ? e[1] : e[0];
      if (w1 < 0 || ccw_before(pts[static_cast<std::size_t>(v0)], pts[static_cast<std::size_t>(w)],
                               pts[static_cast<std::size_t>(w1)]))
        w1 = w;
    }
    const std::vector<int> walk = face_walk(pts, c.edges, w1, v0);
    for (std::size_t i = 0; i < walk.size(); ++i) {
      const int a = walk[i], b = walk[(i + 1) % walk.size()];
      redge[key(a, b)].side[left_side(a, b)] = 1;
    }
  }
  for (const auto& [kk, e] : redge) {
    (void)e;
    cons.push_back({static_cast<int>(kk >> 32), static_cast<int>(kk & 0xffffffffu)});
  }
  std::sort(cons.begin(), cons.end());
  std::sort(verts.begin(), verts.end());
  verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
  const auto in_region = [&](int v) { return std::binary_search(verts.begin(), verts.end(), v); };
  std::unique_ptr<DiagonalOracle> oracle;  // built on the first free-segment question
  std::unordered_map<std::uint64_t, bool> free_cache;
  const auto is_free = [&](int u, int v) {
    const auto [it, fresh] = free_cache.try_emplace(key(u, v), false);
    if (fresh) {
      if (!oracle) oracle = std::make_unique<DiagonalOracle>(pts, verts, cons);
      it->second = oracle->is_diagonal(u, v);
    }
    return it->second;
  };
  // Flood over directed edges a -> b whose left side is to be explored.
  struct TripleHash {
    std::size_t operator()(const std::array<int, 3>& t) const {
      std::uint64_t h = static_cast<std::uint32_t>(t[0]);
      h = h * 0x9E3779B97F4A7C15ull + static_cast<std::uint32_t>(t[1]);
      h = h * 0x9E3779B97F4A7C15ull + static_cast<std::uint32_t>(t[2]);
      return static_cast<std::size_t>(h ^ (h >> 29));
    }
  };
  std::unordered_set<std::array<int, 3>, TripleHash> seen_tri;
  std::unordered_set<std::uint64_t> seen_side;  // key * 2 + side of the directed edges pushed
  std::vector<Edge> stack;
  const auto side_id = [](int a, int b) {
    return key(a, b) * 2 + static_cast<std::uint64_t>(left_side(a, b));
  };
  const auto push = [&](int a, int b) {
    if (seen_side.insert(side_id(a, b)).second) stack.push_back({a, b});
  };
  for (std::size_t i = 0; i < L; ++i) push(boundary[i], boundary[(i + 1) % L]);
  while (!stack.empty()) {
    const auto [a, b] = stack.back();
    stack.pop_back();
    const auto e = ok.find_edge(a, b);
    if (!e) continue;
    for (const ThirdPoint& tp : ok.third_points(*e, left_side(a, b))) {
      if (tp.order > k) continue;
      const int c = tp.c;
      if (!in_region(c)) continue;
      // The triangle's other two edges b -> c and c -> a (the triangle on their left).
      bool ok_tri = true;
      for (const Edge& d : {Edge{b, c}, Edge{c, a}}) {
        const auto it = redge.find(key(d[0], d[1]));
        if (it != redge.end()) {
          if (it->second.side[left_side(d[0], d[1])] == 0) ok_tri = false;
        } else if (!is_free(d[0], d[1])) {
          ok_tri = false;
        }
        if (!ok_tri) break;
      }
      if (!ok_tri) continue;
      // Reached: a triangle in the region (see the header). Reached again across another of
      // its edges: the same triangle.
      std::array<int, 3> srt{a, b, c};
      std::sort(srt.begin(), srt.end());
      if (!seen_tri.insert(srt).second) continue;
      pg.tri.push_back({a, b, c});
      pg.order.push_back(tp.order);
      TriangleView v{
          &pts, &z, a, b, c, tp.order, {on_boundary(a, b), on_boundary(b, c), on_boundary(c, a)}};
      pg.cost.push_back(m.cost ? m.cost(v) : 0.0);  // the coupled program: no triangle costs
      for (const Edge& d : {Edge{a, b}, Edge{b, c}, Edge{c, a}}) {
        const auto it = redge.find(key(d[0], d[1]));
        if (it == redge.end()) {
          push(d[1], d[0]);  // a free edge: the other side is in the region too
          continue;
        }
        const auto& sd = it->second.side;
        if (sd[1 - left_side(d[0], d[1])] == 1) push(d[1], d[0]);
      }
    }
  }
  // Rows: per region side where the region lies (sum = 1), per other edge (left - right = 0).
  std::unordered_map<std::uint64_t, int> row_of;  // key * 2 + side for region edges, key * 2 else
  const auto row = [&](std::uint64_t rk, int rhs) {
    const auto [it, fresh] = row_of.try_emplace(rk, static_cast<int>(pg.rows.size()));
    if (fresh) {
      pg.rows.emplace_back();
      pg.rhs.push_back(rhs);
    }
    return it->second;
  };
  // Every side facing the region has its row; one that no candidate reached leaves it empty
  // (no triangulation: every triangulation of the region has a triangle on that side).
  for (const auto& [kk, e] : redge)
    for (int s = 0; s < 2; ++s)
      if (e.side[s] == 1) row(kk * 2 + static_cast<std::uint64_t>(s), 1);
  const std::size_t region_rows = pg.rows.size();
  for (std::size_t t = 0; t < pg.tri.size(); ++t) {
    const auto& tr = pg.tri[t];
    for (int i = 0; i < 3; ++i) {
      const int u = tr[static_cast<std::size_t>(i)], v = tr[static_cast<std::size_t>((i + 1) % 3)];
      const int s = left_side(u, v);
      const std::uint64_t kk = key(u, v);
      if (redge.count(kk))
        pg.rows[static_cast<std::size_t>(row(kk * 2 + static_cast<std::uint64_t>(s), 1))]
            .emplace_back(static_cast<int>(t), 1);
      else
        pg.rows[static_cast<std::size_t>(row(kk * 2, 0))].emplace_back(static_cast<int>(t),
                                                                       s == 0 ? 1 : -1);
    }
  }
  for (std::size_t r = 0; r < region_rows; ++r)
    if (pg.rows[r].empty()) pg.infeasible = true;  // a side of the region no candidate covers
  return pg;
}

/// Stops CBC on a cancel or reports its progress. CBC keeps a clone: what the progress
/// callback throws is kept in `*error` (shared by the clones) and rethrown after the solve.
class Events : public CbcEventHandler {
 public:
  Events(const RegionMilpOptions& o, double sign, std::exception_ptr* error)
      : o_(o), sign_(sign), error_(error) {}
  CbcAction event(CbcEvent which) override {
    if (*error_) return stop;
    if (o_.cancel && o_.cancel->load(std::memory_order_relaxed)) return stop;
    if (o_.progress && (which == node || which == solution) && model_) {
      const auto now = std::chrono::steady_clock::now();
      if (now - last_ >= std::chrono::milliseconds(200) || which == solution) {
        last_ = now;
        const double inc = model_->bestSolution() ? sign_ * model_->getObjValue()
                                                  : std::numeric_limits<double>::quiet_NaN();
        try {
          o_.progress(inc, sign_ * model_->getBestPossibleObjValue());
        } catch (...) {
          *error_ = std::current_exception();
          return stop;
        }
      }
    }
    return noAction;
  }
  CbcEventHandler* clone() const override { return new Events(*this); }

 private:
  const RegionMilpOptions& o_;
  double sign_;
  std::exception_ptr* error_;
  std::chrono::steady_clock::time_point last_{};
};

/// One LP-then-MILP solve of a program's rows over columns with the given upper bounds and
/// objective (minimised). Extra columns and rows may be appended by the caller beforehand.
struct Solve {
  enum class Status { Optimal, Infeasible, Stopped } status = Status::Infeasible;
  std::vector<double> x;
  double objective = 0, bound = 0;
  bool has_solution = false;
  bool lp_integral = false;
  std::size_t nodes = 0;
};

class Lp {
 public:
  /// Columns: the program's triangles (0 / 1) then `extra_cols` more; rows: the program's, then
  /// `extra` (coefficients, lower, upper).
  struct ExtraRow {
    std::vector<std::pair<int, double>> coef;
    double lo, hi;
  };
  Lp(const Program& pg, int extra_cols, const std::vector<ExtraRow>& extra) {
    const int n = static_cast<int>(pg.tri.size()) + extra_cols;
    // The rows in compressed form, given to CLP at once: appending them one by one makes
    // CoinPackedMatrix copy itself again and again (quadratic: a region of 18,000 Delaunay
    // triangles at k = 10 spent minutes there).
    std::vector<CoinBigIndex> start{0};
    std::vector<int> idx;
    std::vector<double> val, rlo, rhi;
    const auto add_row = [&](const auto& coef, double lo, double hi) {
      for (const auto& [c, v] : coef) {
        idx.push_back(c);
        val.push_back(static_cast<double>(v));
      }
      start.push_back(static_cast<CoinBigIndex>(idx.size()));
      rlo.push_back(lo);
      rhi.push_back(hi);
    };
    for (std::size_t r = 0; r < pg.rows.size(); ++r) add_row(pg.rows[r], pg.rhs[r], pg.rhs[r]);
    for (const auto& e : extra) add_row(e.coef, e.lo, e.hi);
    const int m = static_cast<int>(rlo.size());
    std::vector<int> len(static_cast<std::size_t>(m));
    for (int r = 0; r < m; ++r)
      len[static_cast<std::size_t>(r)] = static_cast<int>(start[static_cast<std::size_t>(r) + 1] -
                                                          start[static_cast<std::size_t>(r)]);
    const CoinPackedMatrix mat(false, n, m, static_cast<CoinBigIndex>(idx.size()), val.data(),
                               idx.data(), start.data(), len.data());
    std::vector<double> clo(static_cast<std::size_t>(n), 0.0),
        chi(static_cast<std::size_t>(n), 1.0), obj(static_cast<std::size_t>(n), 0.0);
    si_.messageHandler()->setLogLevel(0);
    si_.loadProblem(mat, clo.data(), chi.data(), obj.data(), rlo.data(), rhi.data());
    for (int c = 0; c < n; ++c) si_.setInteger(c);
    si_.setDblParam(OsiPrimalTolerance, 1e-9);
    si_.setDblParam(OsiDualTolerance, 1e-9);
    // The dual simplex from the start: these programs are very degenerate (most rows are
    // left = right with right-hand side 0), where CLP's primal stalls (measured in
    // bench/RESULTS.md, issue 15: "CLP primal simplex ... dual simplex").
    si_.setHintParam(OsiDoDualInInitial, true, OsiHintDo);
    si_.setHintParam(OsiDoReducePrint, true, OsiHintTry);
    n_ = n;
  }
  int columns() const { return n_; }
  void set_objective(const std::vector<double>& c) { si_.setObjective(c.data()); }
  void set_upper(int col, double u) { si_.setColUpper(col, u); }
  void set_lower(int col, double l) { si_.setColLower(col, l); }

  Solve run(const RegionMilpOptions& opt, double sign, double seconds_left, bool first) {
    const auto start = std::chrono::steady_clock::now();
    Solve out = run_unchecked(opt, sign, seconds_left, first);
    // Past the time limit CLP and CBC may report anything (an unsolved relaxation as
    // infeasible): nothing they say then is proven.
    if (seconds_left > 0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >=
            0.99 * seconds_left)
      out.status = Solve::Status::Stopped;
    return out;
  }

 private:
  Solve run_unchecked(const RegionMilpOptions& opt, double sign, double seconds_left, bool first) {
    Solve out;
    // The time limit bounds the relaxation too (a large coupled program's LP takes long).
    if (seconds_left > 0) si_.getModelPtr()->setMaximumSeconds(seconds_left);
    if (first)
      si_.initialSolve();
    else
      si_.resolve();
    if (si_.isProvenPrimalInfeasible() && si_.getModelPtr()->status() == 1) return out;
    if (!si_.isProvenOptimal() && seconds_left > 0) {
      out.status = Solve::Status::Stopped;  // the relaxation ran out of time: nothing proven
      return out;
    }
    if (!si_.isProvenOptimal()) {
      // CLP gave up (should not happen on these bounded programs): let CBC decide.
    } else {
      const double* x = si_.getColSolution();
      bool integral = true;
      for (int c = 0; c < n_ && integral; ++c)
        if (std::fabs(x[c] - std::round(x[c])) > 1e-9) integral = false;
      if (integral && !opt.branch_always) {
        out.status = Solve::Status::Optimal;
        out.x.assign(x, x + n_);
        out.objective = out.bound = si_.getObjValue();
        out.has_solution = out.lp_integral = true;
        return out;
      }
    }
    CbcModel model(si_);
    model.setLogLevel(0);
    model.messageHandler()->setLogLevel(0);
    model.solver()->messageHandler()->setLogLevel(0);
    model.setAllowableFractionGap(kMilpRelativeGap);
    model.setAllowableGap(0);
    model.setIntegerTolerance(1e-9);
    if (seconds_left > 0) model.setMaximumSeconds(seconds_left);
    model.setUseElapsedTime(true);  // --time-limit is wall-clock seconds (CBC counts CPU time)
    std::exception_ptr error;
    Events ev(opt, sign, &error);
    model.passInEventHandler(&ev);
    model.branchAndBound();
    if (error) std::rethrow_exception(error);
    out.nodes = static_cast<std::size_t>(model.getNodeCount());
    if (model.bestSolution()) {
      out.has_solution = true;
      out.x.assign(model.bestSolution(), model.bestSolution() + n_);
      out.objective = model.getObjValue();
    }
    out.bound = model.getBestPossibleObjValue();
    if (model.isProvenOptimal() && !model.isSecondsLimitReached() && model.status() == 0)
      out.status = out.has_solution ? Solve::Status::Optimal : Solve::Status::Infeasible;
    else if (model.isProvenInfeasible() && !model.isSecondsLimitReached() && model.status() == 0)
      out.status = Solve::Status::Infeasible;
    else
      out.status = Solve::Status::Stopped;
    return out;
  }

  OsiClpSolverInterface si_;
  int n_ = 0;
};

/// The triangles chosen by x (rounded), checked against every row exactly.
std::vector<std::size_t> chosen(const Program& pg, const std::vector<double>& x) {
  std::vector<std::size_t> out;
  std::vector<char> on(pg.tri.size(), 0);
  for (std::size_t t = 0; t < pg.tri.size(); ++t)
    if (x[t] > 0.5) {
      out.push_back(t);
      on[t] = 1;
    }
  for (std::size_t r = 0; r < pg.rows.size(); ++r) {
    int s = 0;
    for (const auto& [c, v] : pg.rows[r])
      if (on[static_cast<std::size_t>(c)]) s += v;
    if (s != pg.rhs[r])
      throw std::logic_error("solve_region_milp: the solver's solution is not a triangulation");
  }
  return out;
}

/// Seconds left of a time limit (0: none, then 0) counted from `start`, at least 1 ms.
double time_left(double limit, std::chrono::steady_clock::time_point start) {
  if (limit <= 0) return 0;
  const double used =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return std::max(1e-3, limit - used);
}

bool first_better(const Measure& m, double a, double b) {
  return m.sense == Sense::Minimize ? a < b : a > b;
}

}  // namespace

RegionMilpResult solve_region_milp(const std::vector<Point2>& pts, const std::vector<double>& z,
                                   const OrderK& ok, int k, const Measure& m,
                                   const std::function<bool(int, int)>& on_boundary,
                                   const std::vector<int>& boundary,
                                   const std::vector<RegionComponent>& components,
                                   const RegionMilpOptions& options) {
  RegionMilpResult res;
  const auto start = std::chrono::steady_clock::now();
  const auto seconds_left = [&] { return time_left(options.time_limit, start); };
  const Program pg = build_program(pts, z, ok, k, m, on_boundary, boundary, components);
  res.candidates = pg.tri.size();
  res.rows = pg.rows.size();
  if (pg.infeasible || pg.tri.empty()) {
    res.infeasible = true;
    return res;
  }
  const std::size_t T = pg.tri.size();
  const auto finish = [&](const std::vector<double>& x) {
    const auto pick = chosen(pg, x);
    res.found = true;
    res.triangles.clear();
    res.orders.clear();
    double v = 0;
    for (std::size_t i = 0; i < pick.size(); ++i) {
      res.triangles.push_back(pg.tri[pick[i]]);
      res.orders.push_back(pg.order[pick[i]]);
      v = i == 0 ? pg.cost[pick[i]] : combine(m, v, pg.cost[pick[i]]);
    }
    res.value = v;
  };
  const double sign = m.sense == Sense::Minimize ? 1.0 : -1.0;  // CBC minimises sign * objective
  // One solve of the whole program (a sum, or a max of maxima): its solution, or why none.
  const auto solve_once = [&](Lp& lp) {
    const Solve s = lp.run(options, sign, seconds_left(), true);
    ++res.solves;
    res.nodes += s.nodes;
    res.lp_integral = s.lp_integral;
    if (s.status == Solve::Status::Infeasible) {
      res.infeasible = true;
      return res;
    }
    if (s.has_solution) finish(s.x);
    res.optimal = s.status == Solve::Status::Optimal;
    res.bound = res.optimal ? res.value : sign * s.bound;
    return res;
  };
  res.lp_integral = true;
  const bool bottleneck = (m.combine == Combine::Max && m.sense == Sense::Minimize) ||
                          (m.combine == Combine::Min && m.sense == Sense::Maximize);
  if (m.combine == Combine::Sum) {
    Lp lp(pg, 0, {});
    std::vector<double> c(T);
    for (std::size_t t = 0; t < T; ++t) c[t] = sign * pg.cost[t];
    lp.set_objective(c);
    return solve_once(lp);
  }
  if (bottleneck) {
    // Distinct costs, best first; feasible(i): a triangulation with every cost at least as
    // good as thr[i]. Monotone in i: binary search for the first feasible.
    std::vector<double> thr = pg.cost;
    std::sort(thr.begin(), thr.end(), [&](double a, double b) { return first_better(m, a, b); });
    thr.erase(std::unique(thr.begin(), thr.end()), thr.end());
    std::vector<int> rank(T);
    for (std::size_t t = 0; t < T; ++t)
      rank[t] = static_cast<int>(
          std::lower_bound(thr.begin(), thr.end(), pg.cost[t],
                           [&](double a, double b) { return first_better(m, a, b); }) -
          thr.begin());
    Lp lp(pg, 0, {});
    // The LP objective leans on the better triangles (ranks), which makes integral vertices
    // likelier; any objective decides feasibility.
    std::vector<double> c(T);
    for (std::size_t t = 0; t < T; ++t)
      c[t] = static_cast<double>(rank[t]) / static_cast<double>(thr.size());
    lp.set_objective(c);
    bool first = true;
    bool stopped = false;
    RegionMilpOptions quiet = options;  // a feasibility objective is no value to report
    quiet.progress = nullptr;
    const auto feasible = [&](std::size_t i) -> int {  // 1 yes, 0 no, -1 stopped
      for (std::size_t t = 0; t < T; ++t)
        lp.set_upper(static_cast<int>(t), static_cast<std::size_t>(rank[t]) <= i ? 1.0 : 0.0);
      const Solve s = lp.run(quiet, 1.0, seconds_left(), first);
      first = false;
      ++res.solves;
      res.nodes += s.nodes;
      if (!s.lp_integral) res.lp_integral = false;
      if (s.has_solution) {
        const RegionMilpResult keep = res;
        finish(s.x);
        if (keep.found && !first_better(m, res.value, keep.value)) {
          res.triangles = keep.triangles;
          res.orders = keep.orders;
          res.value = keep.value;
        }
      }
      if (s.status == Solve::Status::Stopped) return s.has_solution ? 1 : -1;
      return s.status == Solve::Status::Optimal ? 1 : 0;
    };
    std::size_t hi = thr.size() - 1;  // feasible
    const int top = feasible(hi);
    if (top == 0) {
      res.infeasible = true;
      return res;
    }
    if (top < 0) return res;  // stopped before any triangulation
    std::size_t lo = 0;       // thr[lo - 1] infeasible (none for lo = 0)
    while (lo < hi) {
      const std::size_t mid = lo + (hi - lo) / 2;
      const int f = feasible(mid);
      if (f < 0 || (options.cancel && options.cancel->load())) {
        stopped = true;
        break;
      }
      if (f == 1)
        hi = mid;
      else
        lo = mid + 1;
    }
    // The incumbent's value is at most thr[hi]; every threshold before lo is infeasible.
    res.optimal = !stopped;
    res.bound = stopped ? thr[lo] : res.value;
    if (!stopped && res.value != thr[hi])
      throw std::logic_error("solve_region_milp: bottleneck value differs from its threshold");
    return res;
  }
  // A max of maxima (or a min of minima): one more 0/1 column per triangle, y_t <= x_t,
  // sum y = 1, the objective the chosen y's cost.
  std::vector<Lp::ExtraRow> extra;
  Lp::ExtraRow one{{}, 1, 1};
  for (std::size_t t = 0; t < T; ++t) {
    extra.push_back({{{static_cast<int>(T + t), 1.0}, {static_cast<int>(t), -1.0}}, -1e30, 0});
    one.coef.emplace_back(static_cast<int>(T + t), 1.0);
  }
  extra.push_back(one);
  Lp lp(pg, static_cast<int>(T), extra);
  std::vector<double> c(2 * T, 0.0);
  for (std::size_t t = 0; t < T; ++t) c[T + t] = sign * pg.cost[t];
  lp.set_objective(c);
  return solve_once(lp);
}

CoupledMilpResult solve_coupled_milp(const std::vector<Point2>& pts, const std::vector<double>& z,
                                     const OrderK& ok, int k,
                                     const std::function<bool(int, int)>& on_boundary,
                                     const CoupledMilpInput& in, const RegionMilpOptions& options) {
  CoupledMilpResult res;
  res.bound = in.bound;
  const auto start = std::chrono::steady_clock::now();
  const auto seconds_left = [&] { return time_left(options.time_limit, start); };
  const auto out_of_time = [&] {
    return (options.cancel && options.cancel->load()) ||
           (options.time_limit > 0 &&
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >=
                options.time_limit);
  };
  const auto report = [&](double incumbent, double bound) {
    if (options.progress) options.progress(incumbent, bound);
  };
  report(std::numeric_limits<double>::quiet_NaN(), in.bound);
  // Every region's program over one set of columns.
  Program pg;
  const Measure no_cost;
  for (const CoupledRegion& r : in.regions) {
    Program p = build_program(pts, z, ok, k, no_cost, on_boundary, *r.boundary, *r.components);
    if (p.infeasible || p.tri.empty())
      throw std::logic_error("solve_coupled_milp: a region has no triangulation");
    const int offset = static_cast<int>(pg.tri.size());
    pg.tri.insert(pg.tri.end(), p.tri.begin(), p.tri.end());
    pg.order.insert(pg.order.end(), p.order.begin(), p.order.end());
    pg.cost.insert(pg.cost.end(), p.cost.begin(), p.cost.end());
    for (auto& row : p.rows) {
      for (auto& cv : row) cv.first += offset;
      pg.rows.push_back(std::move(row));
    }
    pg.rhs.insert(pg.rhs.end(), p.rhs.begin(), p.rhs.end());
  }
  const std::size_t T = pg.tri.size();
  res.candidates = T;
  // Candidate edges: the triangles on each side (left of min -> max, right).
  struct Sides {
    std::vector<int> side[2];
  };
  std::unordered_map<std::uint64_t, Sides> edges;
  for (std::size_t t = 0; t < T; ++t)
    for (int i = 0; i < 3; ++i) {
      const int u = pg.tri[t][static_cast<std::size_t>(i)],
                v = pg.tri[t][static_cast<std::size_t>((i + 1) % 3)];
      edges[key(u, v)].side[left_side(u, v)].push_back(static_cast<int>(t));
    }
  const auto is_fixed = [&](int a, int b) {
    const std::array<int, 2> e{std::min(a, b), std::max(a, b)};
    return std::binary_search(in.fixed.begin(), in.fixed.end(), e);
  };
  const auto ends = [](std::uint64_t kk) {
    return std::pair<int, int>{static_cast<int>(kk >> 32), static_cast<int>(kk & 0xffffffffu)};
  };
  const std::size_t n = pts.size();
  // The triangulation of a solution, its figures.
  const auto take = [&](const std::vector<double>& x) {
    res.triangles.clear();
    res.orders.clear();
    for (const std::size_t t : chosen(pg, x)) {
      res.triangles.push_back(pg.tri[t]);
      res.orders.push_back(pg.order[t]);
    }
    res.improved = true;
  };
  const auto count = [&](const Solve& sv) {
    ++res.solves;
    res.nodes += sv.nodes;
  };
  const double inf = std::numeric_limits<double>::infinity();

  if (in.measure == CoupledMeasure::MaxDegree || in.measure == CoupledMeasure::LocalMinima) {
    const bool degree = in.measure == CoupledMeasure::MaxDegree;
    // Whole-number measures: better than the incumbent by 1, not better than the bound.
    const double lo = std::ceil(in.bound - 1e-9), hi = in.incumbent - 1;
    if (hi < lo) {
      res.optimal = true;
      res.bound = in.incumbent;
      return res;
    }
    // Per vertex: the free edges' left-side triangles at it (the edge's variable), and its
    // fixed edges (degree: all; minima: those to a vertex at most as high).
    std::vector<std::vector<std::pair<int, double>>> at(n);
    std::vector<int> fixed_at(n, 0);
    std::vector<char> present(n, 0);
    for (const auto& tr : pg.tri)
      for (const int v : tr) present[static_cast<std::size_t>(v)] = 1;
    const auto counts = [&](int v, int u) {  // edge v-u counts for v
      return degree || z[static_cast<std::size_t>(u)] <= z[static_cast<std::size_t>(v)];
    };
    for (const auto& [a, b] : in.fixed) {
      if (counts(a, b)) ++fixed_at[static_cast<std::size_t>(a)];
      if (counts(b, a)) ++fixed_at[static_cast<std::size_t>(b)];
    }
    for (const auto& [kk, sd] : edges) {
      const auto [a, b] = ends(kk);
      if (is_fixed(a, b)) continue;
      for (const auto& [v, u] : {std::pair<int, int>{a, b}, std::pair<int, int>{b, a}})
        if (counts(v, u))
          for (const int t : sd.side[0]) at[static_cast<std::size_t>(v)].emplace_back(t, 1.0);
    }
    std::vector<Lp::ExtraRow> extra;
    int extra_cols = 0;
    std::vector<double> c;
    if (degree) {
      // fixed_at[v] + sum(edge variables at v) <= D, D in [lo, hi].
      extra_cols = 1;
      const int D = static_cast<int>(T);
      for (std::size_t v = 0; v < n; ++v) {
        if (!present[v]) continue;
        auto coef = at[v];
        coef.emplace_back(D, -1.0);
        extra.push_back({std::move(coef), -inf, -static_cast<double>(fixed_at[v])});
      }
      c.assign(T + 1, 0.0);
      c[T] = 1;
    } else {
      // m_v + sum(edge variables down from v) >= 1 for v with no fixed edge down; sum m <= hi.
      Lp::ExtraRow cut{{}, -inf, hi};
      for (std::size_t v = 0; v < n; ++v) {
        if (!present[v] || fixed_at[v] > 0) continue;
        const int col = static_cast<int>(T) + extra_cols++;
        auto coef = at[v];
        coef.emplace_back(col, 1.0);
        extra.push_back({std::move(coef), 1.0, inf});
        cut.coef.emplace_back(col, 1.0);
      }
      if (cut.coef.empty()) {  // every vertex has a lower neighbour in every triangulation
        res.optimal = true;
        res.bound = in.incumbent;
        return res;
      }
      extra.push_back(std::move(cut));
      c.assign(T + static_cast<std::size_t>(extra_cols), 0.0);
      for (int j = 0; j < extra_cols; ++j) c[T + static_cast<std::size_t>(j)] = 1;
    }
    Lp lp(pg, extra_cols, extra);
    if (degree) {
      lp.set_lower(static_cast<int>(T), lo);
      lp.set_upper(static_cast<int>(T), hi);
    }
    lp.set_objective(c);
    const Solve sv = lp.run(options, 1.0, seconds_left(), true);
    count(sv);
    if (sv.has_solution) take(sv.x);
    if (sv.status == Solve::Status::Infeasible) {
      res.optimal = true;
      res.bound = in.incumbent;
    } else if (sv.status == Solve::Status::Optimal) {
      res.optimal = true;
      res.bound = std::round(sv.objective);
    } else if (std::fabs(sv.bound) < 1e40) {  // (CBC's 1e50: no bound)
      res.bound = std::min(std::max(in.bound, std::ceil(sv.bound - 1e-6)), in.incumbent);
    }
    return res;
  }

  // Pair measures: a column per pair of triangles across a candidate edge.
  const PairMeasure& m = *in.pair;
  struct Pair {
    int s, t;
    double cost;
  };
  std::vector<Pair> pairs;
  std::vector<Lp::ExtraRow> extra;
  for (const auto& [kk, sd] : edges) {
    if (sd.side[0].empty() || sd.side[1].empty()) continue;
    // Named ends, not a structured binding: clang 14 does not capture bindings in lambdas.
    const auto ab = ends(kk);
    const int a = ab.first, b = ab.second;
    const auto apex = [&](int t) {
      for (const int v : pg.tri[static_cast<std::size_t>(t)])
        if (v != a && v != b) return v;
      return -1;
    };
    const int first = static_cast<int>(T + pairs.size());
    const std::size_t L = sd.side[0].size(), R = sd.side[1].size();
    for (const int s : sd.side[0])
      for (const int t : sd.side[1])
        pairs.push_back({s, t, m.cost(QuadView{&pts, &z, a, b, apex(s), apex(t)})});
    // sum_t w_st = x_s, sum_s w_st = x_t
    for (std::size_t i = 0; i < L; ++i) {
      Lp::ExtraRow r{{{sd.side[0][i], -1.0}}, 0, 0};
      for (std::size_t j = 0; j < R; ++j)
        r.coef.emplace_back(first + static_cast<int>(i * R + j), 1.0);
      extra.push_back(std::move(r));
    }
    for (std::size_t j = 0; j < R; ++j) {
      Lp::ExtraRow r{{{sd.side[1][j], -1.0}}, 0, 0};
      for (std::size_t i = 0; i < L; ++i)
        r.coef.emplace_back(first + static_cast<int>(i * R + j), 1.0);
      extra.push_back(std::move(r));
    }
  }
  res.pairs = pairs.size();
  const std::size_t P = pairs.size();
  const auto better = [&](double a, double b) {
    return m.sense == Sense::Minimize ? a < b : a > b;
  };
  // The value of a solution over its chosen pairs (every interior edge has one).
  const auto value_of = [&](const std::vector<double>& x) {
    double v = identity(m.combine);
    for (std::size_t p = 0; p < P; ++p)
      if (x[T + p] > 0.5) v = combine(m.combine, v, pairs[p].cost);
    return v;
  };
  if (m.combine == Combine::Sum) {
    const double sign = m.sense == Sense::Minimize ? 1.0 : -1.0;
    if (m.integral) {
      // sign * sum <= sign * incumbent - 1, and not better than the bound.
      const double b =
          m.sense == Sense::Minimize ? std::ceil(in.bound - 1e-9) : std::floor(in.bound + 1e-9);
      if (!better(b, in.incumbent)) {
        res.optimal = true;
        res.bound = in.incumbent;
        return res;
      }
      Lp::ExtraRow cut{{}, -inf, sign * in.incumbent - 1};
      for (std::size_t p = 0; p < P; ++p) cut.coef.emplace_back(static_cast<int>(T + p), sign);
      extra.push_back(std::move(cut));
    }
    Lp lp(pg, static_cast<int>(P), extra);
    std::vector<double> c(T + P, 0.0);
    for (std::size_t p = 0; p < P; ++p) c[T + p] = sign * pairs[p].cost;
    lp.set_objective(c);
    const Solve sv = lp.run(options, sign, seconds_left(), true);
    count(sv);
    if (sv.has_solution && better(value_of(sv.x), in.incumbent)) take(sv.x);
    const double best = res.improved ? value_of(sv.x) : in.incumbent;
    if (sv.status == Solve::Status::Infeasible) {
      res.optimal = m.integral;  // without the cut, "infeasible" cannot happen
      res.bound = in.incumbent;
    } else if (sv.status == Solve::Status::Optimal) {
      res.optimal = true;
      res.bound = best;
    } else if (std::fabs(sv.bound) < 1e40) {  // (CBC's 1e50: no bound)
      double b = sign * sv.bound;
      if (m.integral) b = m.sense == Sense::Minimize ? std::ceil(b - 1e-6) : std::floor(b + 1e-6);
      if (better(b, in.bound)) b = in.bound;  // the tighter of the two
      if (better(best, b)) b = best;          // never past the best known
      res.bound = b;
    }
    return res;
  }
  const bool bottleneck = (m.combine == Combine::Max && m.sense == Sense::Minimize) ||
                          (m.combine == Combine::Min && m.sense == Sense::Maximize);
  if (!bottleneck) return res;  // a max of maxima: not handled (see the header)
  // Thresholds: the distinct pair costs better than the incumbent and not better than the
  // bound, best first; feasible(i): no chosen pair worse than thr[i].
  std::vector<double> thr;
  for (const Pair& p : pairs)
    if (better(p.cost, in.incumbent) && !better(p.cost, in.bound)) thr.push_back(p.cost);
  std::sort(thr.begin(), thr.end(), better);
  thr.erase(std::unique(thr.begin(), thr.end()), thr.end());
  if (thr.empty()) {
    res.optimal = true;
    res.bound = in.incumbent;
    return res;
  }
  const auto rank = [&](double cost) {  // index of the first threshold not better than cost
    return static_cast<std::size_t>(std::lower_bound(thr.begin(), thr.end(), cost, better) -
                                    thr.begin());
  };
  Lp lp(pg, static_cast<int>(P), extra);
  std::vector<double> c(T + P, 0.0);
  for (std::size_t p = 0; p < P; ++p)
    c[T + p] = static_cast<double>(std::min(rank(pairs[p].cost), thr.size())) /
               static_cast<double>(thr.size());
  lp.set_objective(c);
  RegionMilpOptions quiet = options;  // the objective is no value: progress between solves
  quiet.progress = nullptr;
  bool first = true;
  double best = in.incumbent;
  const auto feasible = [&](std::size_t i) -> int {  // 1 yes, 0 no, -1 stopped
    for (std::size_t p = 0; p < P; ++p)
      lp.set_upper(static_cast<int>(T + p), better(thr[i], pairs[p].cost) ? 0.0 : 1.0);
    const Solve sv = lp.run(quiet, 1.0, seconds_left(), first);
    first = false;
    count(sv);
    if (sv.has_solution) {
      const double v = value_of(sv.x);
      if (better(v, best)) {
        best = v;
        take(sv.x);
      }
    }
    if (sv.status == Solve::Status::Stopped) return sv.has_solution ? 1 : -1;
    return sv.status == Solve::Status::Optimal ? 1 : 0;
  };
  std::size_t lo = 0, hi = thr.size() - 1;  // thr[lo - 1] infeasible (by the bound for 0)
  report(best, thr[lo]);
  const int top = feasible(hi);
  if (top == 0) {
    res.optimal = true;
    res.bound = in.incumbent;
    return res;
  }
  if (top < 0) {
    res.bound = thr[lo];
    return res;
  }
  hi = std::min(hi, rank(best));  // best == thr[rank(best)]
  while (lo < hi) {
    report(best, thr[lo]);
    if (out_of_time()) break;
    const std::size_t mid = lo + (hi - lo) / 2;
    const int f = feasible(mid);
    if (f < 0) break;
    if (f == 1)
      hi = std::min(mid, rank(best));
    else
      lo = mid + 1;
  }
  res.optimal = lo >= hi;
  res.bound = res.optimal ? best : thr[lo];
  return res;
}

}  // namespace hodt::detail
