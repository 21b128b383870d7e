// SPDX-License-Identifier: GPL-3.0-or-later
// hodt::triangulate: the choices between the solvers, made once for every caller (the command
// line, the Python module, your program).
//  - A simple polygon: with no order limit and a decomposable measure, Klincsek's O(n^3) DP
//    (no order-k structure is needed); otherwise the polygon's own order-k structure
//    (polygon_order_k: its root edge and the diagonals reached from it), then Theorem 1 (or
//    2-4 for the other measures). No order limit for the others builds it for k = n - 3 (every
//    triangle has order <= n - 3). No triangulation: the lowest order that has one, from the
//    structure for k = n.
//  - Anything else: the full OrderK for k (n - 3 without limit) and the regions of Sections
//    5-6 (solve_domain and its non-decomposable and pair variants); a value that the regions'
//    coupling leaves unproven comes back with its bound, whose direction is the measure's sense.
// Cancellation: the progress callback's false becomes an exception private to this file, thrown
// between stages or from the regions' progress (oneTBB carries it out of the parallel loop).
#include "hodt/triangulate.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <string>

#include "detail/check_input.hpp"
#include "detail/threads.hpp"
#include "hodt/error.hpp"
#include "hodt/nondecomposable.hpp"
#include "hodt/order_k.hpp"
#include "hodt/solve_domain.hpp"
#include "hodt/solve_polygon.hpp"

namespace hodt {

namespace {

struct Cancelled {};

/// What to optimise: a registry entry, or the caller's own measure (exactly one is set).
struct Target {
  std::string name;
  MeasureKind kind;
  Sense sense;
  bool needs_z;
  const Measure* decomposable = nullptr;
  const PairMeasure* pair = nullptr;
};

class Run {
 public:
  Run(const Domain& d, int k, const Target& m, const TriangulateOptions& o)
      : d_(d), k_(k), m_(m), o_(o) {}

  TriangulateResult operator()() {
    TriangulateResult r;
    r.measure = m_.name;
    r.k = k_;
    try {
      if (k_ < 0) throw InputError("k must be >= 0 (or no limit), not " + std::to_string(k_));
      detail::check_measure_input(d_, m_.name, m_.needs_z);
      if (d_.is_simple_polygon())
        polygon(r);
      else
        general(r);
      if (r.status == TriangulateStatus::Found) check(r);
    } catch (const Cancelled&) {
      r = {};
      r.measure = m_.name;
      r.k = k_;
      r.status = TriangulateStatus::Cancelled;
    }
    return r;
  }

 private:
  void stage(const std::string& name) {
    if (o_.progress && !o_.progress(name, 0, 0)) throw Cancelled{};
  }

  /// Builds with HODT_ASSERTS: the result must triangulate the domain, keep to order k and
  /// have the value reported.
  void check(const TriangulateResult& r) const {
#if defined(HODT_ENABLE_ASSERTS) || !defined(NDEBUG)
    try {
      validate_triangulation(d_, r.triangulation.triangles);
    } catch (const InputError& e) {
      throw InternalError(std::string("the solver's triangulation is invalid: ") + e.what());
    }
    if (k_ != kNoLimit && r.triangulation.max_order > k_)
      throw InternalError("the solver's triangulation has order " +
                          std::to_string(r.triangulation.max_order) +
                          " > k = " + std::to_string(k_));
    double v = 0;
    switch (m_.kind) {
      case MeasureKind::Decomposable:
        v = measure_value(*m_.decomposable, d_, r.triangulation);
        break;
      case MeasureKind::Pair:
        v = pair_measure_value(*m_.pair, d_, r.triangulation);
        break;
      default:
        v = measure_value(measure_info(m_.name), d_, r.triangulation);
    }
    // Sums are added in another order by the solver: equal up to rounding.
    const bool sum =
        m_.kind == MeasureKind::Decomposable && m_.decomposable->combine == Combine::Sum;
    const double tol = sum ? 1e-9 * std::max(1.0, std::fabs(v)) : 0.0;
    const bool both_nan = std::isnan(v) && std::isnan(r.value);  // beyond the doubles: the
                                                                 // caller reports it
    if (!(v == r.value || both_nan || std::fabs(v - r.value) <= tol))
      throw InternalError("the solver reports the value " + std::to_string(r.value) +
                          " but its triangulation has " + std::to_string(v));
#else
    (void)r;
#endif
  }

  int n() const {
    return static_cast<int>(d_.size());
  }
  /// The order the structure is built for: k, or n - 3 without limit.
  int build_k() const {
    return k_ == kNoLimit ? std::max(0, n() - 3) : k_;
  }

  static void take(TriangulateResult& r, SolveResult&& s) {
    r.status = s.found ? TriangulateStatus::Found : TriangulateStatus::NoTriangulation;
    r.triangulation = std::move(s.triangulation);
    r.value = s.value;
    r.lowest_order = s.lowest_order;
  }

  SolveResult solve_polygon_with(const OrderK& ok, int kk) const {
    switch (m_.kind) {
      case MeasureKind::Decomposable:
        return solve_polygon(d_, ok, kk, *m_.decomposable, o_.find_lowest_order);
      case MeasureKind::MaxDegree:
        return solve_polygon_max_degree(d_, ok, kk, o_.find_lowest_order);
      case MeasureKind::LocalMinima:
        return solve_polygon_local_minima(d_, ok, kk, o_.find_lowest_order);
      case MeasureKind::Pair:
        return solve_polygon_pairs(d_, ok, kk, *m_.pair, o_.find_lowest_order);
    }
    throw InternalError("triangulate: unknown measure kind");
  }

  void polygon(TriangulateResult& r) {
    SolveResult s;
    if (k_ == kNoLimit && m_.kind == MeasureKind::Decomposable) {
      stage("DP (no order limit)");
      s = solve_polygon_unrestricted(d_, *m_.decomposable);
    } else {
      const int kk = build_k();
      stage("OrderK (k = " + std::to_string(kk) + ")");
      const OrderK ok = polygon_order_k(d_, kk, o_.threads);
      stage("DP");
      s = solve_polygon_with(ok, kk);
      if (!s.found && !s.lowest_order && o_.find_lowest_order) {
        const OrderK all = polygon_order_k(d_, n(), o_.threads);
        s.lowest_order = lowest_order(d_, all);
      }
    }
    take(r, std::move(s));
  }

  void general(TriangulateResult& r) {
    if (beyond_no_limit_size(d_, k_, m_.kind, o_.region_solver))
      throw InputError("no order limit on " + std::to_string(d_.size()) +
                       " points: the exact solve (minimum-weight triangulation is NP-hard) is "
                       "limited to " +
                       std::to_string(kNoLimitMaxPoints) + " points");
    if (!(o_.time_limit >= 0) || !std::isfinite(o_.time_limit))
      throw InputError("time_limit must be a finite number of seconds >= 0");
    const int kk = build_k();
    stage("OrderK (k = " + std::to_string(kk) + ")");
    const OrderK ok(d_.points(), kk, o_.threads);
    DomainSolveOptions opt;
    opt.max_components = o_.max_components;
    opt.region_solver = o_.region_solver;
    opt.time_limit = o_.time_limit;
    opt.threads = o_.threads;
    opt.find_lowest_order = o_.find_lowest_order;
    stage("regions");
    if (o_.progress)
      opt.progress = [this](std::size_t done, std::size_t all) {
        if (!o_.progress("regions", done, all)) throw Cancelled{};
      };
    // The first report of a 0/1 program announces its stage; CBC is stopped by the throw
    // (region_milp.cpp catches it in CBC's event handler and rethrows it after the solve).
    // Regions' programs run on worker threads: one report at a time.
    bool milp_stage = false;
    std::mutex milp_mutex;
    if (o_.progress || o_.milp_progress)
      opt.milp_progress = [this, &milp_stage, &milp_mutex](double incumbent, double bound) {
        const std::lock_guard<std::mutex> lock(milp_mutex);
        if (!milp_stage) {
          milp_stage = true;
          stage("MILP");
        }
        if (o_.milp_progress && !o_.milp_progress(incumbent, bound)) throw Cancelled{};
      };
    DomainSolveResult ds;
    switch (m_.kind) {
      case MeasureKind::Decomposable:
        ds = solve_domain(d_, ok, kk, *m_.decomposable, opt);
        break;
      case MeasureKind::Pair:
        ds = solve_domain_pairs(d_, ok, kk, *m_.pair, opt);
        break;
      case MeasureKind::MaxDegree:
      case MeasureKind::LocalMinima:
        ds = solve_domain_nondecomposable(d_, ok, kk, m_.name, opt);
        break;
    }
    if (ds.status == DomainSolveResult::Status::TooManyComponents) {
      r.status = TriangulateStatus::TooManyComponents;
      r.culprit_boundary = std::move(ds.culprit_boundary);
      r.culprit_components = ds.culprit_components;
      return;
    }
    if (ds.status == DomainSolveResult::Status::Stopped) {
      r.status = TriangulateStatus::Stopped;
      return;
    }
    take(r, std::move(ds.result));
    if (r.status == TriangulateStatus::Found && !ds.proven_optimal) {
      r.optimal = false;
      r.bound = ds.lower_bound;
      r.bound_is_upper = m_.sense == Sense::Maximize;
    }
  }

  const Domain& d_;
  int k_;
  const Target& m_;
  const TriangulateOptions& o_;
};

TriangulateResult solve(const Domain& d, int k, const Target& m, const TriangulateOptions& o) {
  Run run(d, k, m, o);
  TriangulateResult r;
  detail::with_threads(o.threads, [&] { r = run(); });
  return r;
}

}  // namespace

bool beyond_no_limit_size(const Domain& domain, int k, MeasureKind kind,
                          RegionSolver region_solver) {
  return k == kNoLimit && kind == MeasureKind::Decomposable && !domain.is_simple_polygon() &&
         region_solver != RegionSolver::Enumerate && domain.size() > kNoLimitMaxPoints;
}

TriangulateResult triangulate(const Domain& domain, int k, std::string_view measure,
                              const TriangulateOptions& options) {
  const MeasureInfo& m = measure_info(measure);
  return solve(domain, k, {m.name, m.kind, m.sense, m.needs_z, m.decomposable, m.pair}, options);
}

TriangulateResult triangulate(const Domain& domain, int k, const Measure& measure,
                              const TriangulateOptions& options) {
  detail::check_measure_input(domain, measure.name, false, static_cast<bool>(measure.cost));
  return solve(
      domain, k,
      {measure.name, MeasureKind::Decomposable, measure.sense, measure.needs_z, &measure, nullptr},
      options);
}

TriangulateResult triangulate(const Domain& domain, int k, const PairMeasure& measure,
                              const TriangulateOptions& options) {
  detail::check_measure_input(domain, measure.name, false, static_cast<bool>(measure.cost));
  return solve(domain, k,
               {measure.name, MeasureKind::Pair, measure.sense, measure.needs_z, nullptr, &measure},
               options);
}

}  // namespace hodt
