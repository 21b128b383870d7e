// SPDX-License-Identifier: GPL-3.0-or-later
// The entry points of solve_domain.hpp: the checks, a simple polygon's exact solvers, and the
// region phase (domain_regions.hpp) with the measure family's walk solver and bound loop. When
// no order-k triangulation exists, the lowest order that has one is found on OrderKs of
// doubling order (min-max-order).
#include "hodt/solve_domain.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <string>

#include "../detail/check_input.hpp"
#include "domain_regions.hpp"
#include "hodt/error.hpp"
#include "hodt/nondecomposable.hpp"
#include "hodt/solve_polygon.hpp"
#include "region_milp.hpp"

namespace hodt {

namespace {

using detail::Context;
using detail::Edge;
using detail::RegionIn;
using detail::RegionOut;
using detail::sorted_edge;

/// The checks of the entry points; returns k clamped to n - 3.
int check_domain_input(const Domain& domain, const OrderK& ok, int k) {
  k = detail::check_order_k_fits(domain, ok, k, "solve_domain", "domain");
  if (ok.restricted() && !domain.is_simple_polygon())
    throw InputError(
        "solve_domain: the OrderK was built for a simple polygon "
        "(OrderK::for_polygon); a point set or a polygon with points needs the full "
        "build");
  return k;
}

/// A simple polygon's exact answer as a domain result (one region, bound = value).
DomainSolveResult polygon_result(SolveResult r) {
  DomainSolveResult res;
  res.regions = 1;
  res.status =
      r.found ? DomainSolveResult::Status::Found : DomainSolveResult::Status::NoTriangulation;
  res.lower_bound = r.value;
  res.result = std::move(r);
  return res;
}

/// The lowest order with a triangulation of a domain that has none of order k: the
/// min-max-order optimum over OrderKs of doubling order (K = n - 3 has every triangle).
int lowest_domain_order(const Domain& domain, int k, const DomainSolveOptions& options) {
  const Measure& mo = decomposable_measure("min-max-order");
  const int top = std::max(0, static_cast<int>(domain.size()) - 3);
  DomainSolveOptions o = options;
  o.progress = nullptr;
  o.find_lowest_order = false;
  o.max_components = std::max<std::size_t>(options.max_components, 64);
  for (int K = std::min(top, std::max(1, 2 * k));; K = std::min(top, 2 * K)) {
    const OrderK big(domain.points(), K);
    const DomainSolveResult r = solve_domain(domain, big, K, mo, o);
    if (r.result.found) return r.result.triangulation.max_order;
    if (K >= top) throw InternalError("solve_domain: no triangulation at k = n - 3");
  }
}

/// `res` (whose regions were prepared) as the answer "no order-k triangulation", with the
/// lowest order that has one when the options ask for it.
DomainSolveResult no_triangulation(DomainSolveResult res, const Domain& domain, int k,
                                   const DomainSolveOptions& options) {
  res.status = DomainSolveResult::Status::NoTriangulation;
  res.result = {};
  if (options.find_lowest_order) res.result.lowest_order = lowest_domain_order(domain, k, options);
  return res;
}

/// The edges every triangulation of the prepared regions has: region sides and component
/// edges, sorted.
std::vector<Edge> fixed_edges(const std::vector<Region>& regions) {
  std::vector<Edge> fixed;
  for (const Region& r : regions) {
    for (std::size_t j = 0; j < r.boundary.size(); ++j)
      fixed.push_back(sorted_edge(r.boundary[j], r.boundary[(j + 1) % r.boundary.size()]));
    for (const auto& c : r.components) fixed.insert(fixed.end(), c.edges.begin(), c.edges.end());
  }
  std::sort(fixed.begin(), fixed.end());
  fixed.erase(std::unique(fixed.begin(), fixed.end()), fixed.end());
  return fixed;
}

/// The fast path's answer in `res` (found, value, lower_bound) made exact when it is not
/// proven: every region in one coupled 0/1 program (region_milp.hpp), which either finds a
/// better triangulation or proves the fast path's optimal. Under a time limit the better of the
/// two with the tighter bound (proven_optimal false when stopped).
void prove_coupled(const Domain& domain, const Context& cx, const std::vector<Region>& regions,
                   detail::CoupledMeasure kind, const PairMeasure* pair, const std::string& measure,
                   const std::vector<Edge>& fixed, DomainSolveResult& res,
                   const DomainSolveOptions& options) {
  res.proven_optimal = res.result.value == res.lower_bound;
  if (res.proven_optimal) return;
  detail::CoupledMilpInput in;
  in.measure = kind;
  in.pair = pair;
  for (const Region& r : regions) in.regions.push_back({&r.boundary, &r.components});
  in.fixed = fixed;
  in.incumbent = res.result.value;
  in.bound = res.lower_bound;
  detail::RegionMilpOptions o;
  o.time_limit = options.time_limit;
  o.progress = options.milp_progress;
  const detail::CoupledMilpResult c = detail::solve_coupled_milp(
      cx.pts, cx.z, cx.ok, cx.k, [&](int a, int b) { return cx.on_boundary(a, b); }, in, o);
  ++res.milp_regions;
  if (c.improved) {
    Triangulation t;
    t.triangles = c.triangles;
    t.orders = c.orders;
    t.max_order = t.orders.empty() ? 0 : *std::max_element(t.orders.begin(), t.orders.end());
    const double v =
        pair ? pair_measure_value(*pair, domain, t) : nondecomposable_value(measure, domain, t);
    const Sense sense = pair ? pair->sense : nondecomposable_sense(measure);
    const bool better = sense == Sense::Minimize ? v < res.result.value : v > res.result.value;
    if (better) {
      res.result.triangulation = std::move(t);
      res.result.value = v;
    } else if (c.optimal) {
      throw InternalError("solve_domain: the coupled program's triangulation is not better");
    }
  }
  res.lower_bound = c.optimal ? res.result.value : c.bound;
  res.proven_optimal = c.optimal;
}

/// A non-decomposable measure on a domain with a region of more components than the fast path
/// enumerates: the coupled program over every region from the incumbent of a min-max-order
/// triangulation (the decomposable solver, whose large regions go to their own program), with
/// a bound that holds for every triangulation (0 for degree and minima; none, an infinity, for
/// a pair measure). Status Stopped when a time limit leaves no finite bound.
DomainSolveResult coupled_from_scratch(const Domain& domain, const OrderK& ok, int k,
                                       const std::string& measure, const PairMeasure* pair,
                                       const DomainSolveOptions& options) {
  DomainSolveOptions o = options;
  o.region_solver = RegionSolver::Auto;
  o.max_components = std::numeric_limits<std::size_t>::max();
  DomainSolveResult res =
      detail::solve_domain(domain, ok, k, decomposable_measure("min-max-order"), o, {});
  if (res.status == DomainSolveResult::Status::Stopped) return res;
  res.milp_regions = 0;
  if (!res.result.found) return no_triangulation(std::move(res), domain, k, options);
  Context cx(domain.points(), domain.z(), ok, k);
  std::vector<Region> regions;
  std::vector<RegionIn> in;
  DomainSolveResult prep;
  if (!detail::prepare_regions(domain, cx, regions, in, prep, o))
    throw InternalError("solve_domain: the regions could not be prepared twice");
  const Triangulation& t = res.result.triangulation;
  res.result.value =
      pair ? pair_measure_value(*pair, domain, t) : nondecomposable_value(measure, domain, t);
  const double inf = std::numeric_limits<double>::infinity();
  res.lower_bound = !pair ? 0 : pair->sense == Sense::Minimize ? -inf : inf;
  res.proven_optimal = false;
  res.status = DomainSolveResult::Status::Found;
  const detail::CoupledMeasure kind = pair ? detail::CoupledMeasure::Pair
                                      : measure == "min-max-degree"
                                          ? detail::CoupledMeasure::MaxDegree
                                          : detail::CoupledMeasure::LocalMinima;
  prove_coupled(domain, cx, regions, kind, pair, measure, fixed_edges(regions), res, options);
  if (!res.proven_optimal && !std::isfinite(res.lower_bound)) {
    res.status = DomainSolveResult::Status::Stopped;
    res.result = {};
  }
  return res;
}

}  // namespace

namespace detail {

DomainSolveResult solve_domain(const Domain& domain, const OrderK& ok, int k, const Measure& m,
                               const DomainSolveOptions& options, const InternalOptions& internal) {
  check_measure_input(domain, m);
  k = check_domain_input(domain, ok, k);
  if (domain.is_simple_polygon()) return polygon_result(solve_polygon(domain, ok, k, m));
  DomainSolveResult res;
  Context cx(domain.points(), domain.z(), ok, k);
  std::vector<Region> regions;
  std::vector<RegionIn> in;
  // Only the enumeration refuses regions for their components (Auto and Milp take any).
  DomainSolveOptions prep = options;
  if (options.region_solver != RegionSolver::Enumerate)
    prep.max_components = std::numeric_limits<std::size_t>::max();
  if (!detail::prepare_regions(domain, cx, regions, in, res, prep)) return res;
  DecomposableWalks walks(cx, m, internal.force_walk_graph);
  walks.region_solver = options.region_solver;
  walks.max_components = options.max_components;
  walks.enumerate_limit = options.enumerate_limit;
  walks.milp_progress = options.milp_progress;
  if (options.time_limit > 0)
    walks.deadline = std::chrono::steady_clock::now() +
                     std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                         std::chrono::duration<double>(options.time_limit));
  std::vector<RegionOut> out = solve_regions(walks, in, options);
  // The 0/1 programs: how many, whether the time limit stopped one, the combined bound.
  bool proven = true, stopped = false;
  double bound = 0;
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (out[i].milp) ++res.milp_regions;
    if (!out[i].proven) proven = false;
    if (out[i].stopped) stopped = true;
    const double b = out[i].milp ? out[i].bound : out[i].value;
    bound = i == 0 ? b : combine(m, bound, b);
  }
  if (stopped) {
    res.status = DomainSolveResult::Status::Stopped;
    return res;
  }
  // Only the regions' triangulations are read from here on, and only until joined: what is no
  // longer needed goes first (the peak memory of a large point set is here).
  std::vector<RegionIn>().swap(in);
  std::vector<Region>().swap(regions);
  Triangulation& t = res.result.triangulation;
  const bool joined = join_regions(out, t, options);
  std::vector<RegionOut>().swap(out);
  if (!joined) return no_triangulation(std::move(res), domain, k, options);
  res.result.found = true;
  res.result.value = joined_value(cx, m, domain, t, options);  // = measure_value(m, domain, t)
  res.status = DomainSolveResult::Status::Found;
  res.lower_bound = proven ? res.result.value : bound;
  res.proven_optimal = proven;
  return res;
}

bool DecomposableWalks::take_whole(const RegionIn& r, double combinations) const {
  switch (region_solver) {
    case RegionSolver::Milp:
      return true;
    case RegionSolver::Enumerate:
      return false;
    case RegionSolver::Auto:
      return combinations < 0 ? r.components->size() > max_components
                              : combinations > enumerate_limit;
  }
  return false;
}

RegionOut DecomposableWalks::solve_whole(const RegionIn& r) const {
  RegionMilpOptions o;
  if (deadline) {
    const double left =
        std::chrono::duration<double>(*deadline - std::chrono::steady_clock::now()).count();
    o.time_limit = std::max(left, 1e-3);
  }
  o.progress = milp_progress;
  RegionMilpResult res = solve_region_milp(
      cx.pts, cx.z, cx.ok, cx.k, m, [&](int a, int b) { return cx.on_boundary(a, b); }, *r.boundary,
      *r.components, o);
  RegionOut out;
  out.milp = true;
  out.found = res.found;
  out.value = res.value;
  out.proven = res.optimal;
  out.bound = res.optimal ? res.value : res.bound;
  out.stopped = !res.found && !res.infeasible;
  out.triangles = std::move(res.triangles);
  out.orders = std::move(res.orders);
  return out;
}

}  // namespace detail

DomainSolveResult solve_domain(const Domain& domain, const OrderK& ok, int k, const Measure& m,
                               const DomainSolveOptions& options) {
  return detail::solve_domain(domain, ok, k, m, options, {});
}

DomainSolveResult solve_domain_nondecomposable(const Domain& domain, const OrderK& ok, int k,
                                               const std::string& measure,
                                               const DomainSolveOptions& options) {
  const bool minima = measure == "min-local-minima", degree = measure == "min-max-degree";
  const auto names = nondecomposable_measure_names();
  if (std::find(names.begin(), names.end(), measure) == names.end())
    throw InputError("unknown non-decomposable measure '" + measure + "'");
  detail::check_measure_input(domain, measure, nondecomposable_needs_z(measure));
  k = check_domain_input(domain, ok, k);
  DomainSolveResult res;
  if (domain.is_simple_polygon())
    return polygon_result(solve_polygon_by_name(domain, ok, k, measure, options.find_lowest_order));
  if (!minima && !degree) return solve_domain_pairs(domain, ok, k, pair_measure(measure), options);
  Context cx(domain.points(), domain.z(), ok, k);
  std::vector<Region> regions;
  std::vector<RegionIn> in;
  if (!detail::prepare_regions(domain, cx, regions, in, res, options)) {
    if (res.status != DomainSolveResult::Status::TooManyComponents || !options.exact ||
        options.region_solver == RegionSolver::Enumerate)
      return res;
    return coupled_from_scratch(domain, ok, k, measure, nullptr, options);
  }
  // Vertices of more than one region, and the edges every triangulation has (region sides and
  // component edges).
  const std::size_t n = domain.size();
  std::vector<int> seen_in(n, -1), regions_of(n, 0);
  for (std::size_t i = 0; i < regions.size(); ++i) {
    const Region& r = regions[i];
    const auto touch = [&](int v) {
      if (seen_in[static_cast<std::size_t>(v)] != static_cast<int>(i)) {
        seen_in[static_cast<std::size_t>(v)] = static_cast<int>(i);
        ++regions_of[static_cast<std::size_t>(v)];
      }
    };
    for (const int v : r.boundary) touch(v);
    for (const auto& c : r.components)
      for (const int v : c.vertices) touch(v);
  }
  std::vector<char> shared(n, 0);
  for (std::size_t v = 0; v < n; ++v) shared[v] = regions_of[v] > 1;
  const std::vector<Edge> fixed = fixed_edges(regions);

  const bool found =
      degree ? detail::solve_regions_degree(domain, cx, in, fixed, res, options)
             : detail::solve_regions_minima(domain, cx, regions, in, fixed, shared, res, options);
  if (!found) return no_triangulation(std::move(res), domain, k, options);
  res.result.found = true;
  res.result.value = nondecomposable_value(measure, domain, res.result.triangulation);
  res.status = DomainSolveResult::Status::Found;
  if (options.exact)
    prove_coupled(domain, cx, regions,
                  degree ? detail::CoupledMeasure::MaxDegree : detail::CoupledMeasure::LocalMinima,
                  nullptr, measure, fixed, res, options);
  else
    res.proven_optimal = res.result.value == res.lower_bound;
  return res;
}

DomainSolveResult solve_domain_pairs(const Domain& domain, const OrderK& ok, int k,
                                     const PairMeasure& m, const DomainSolveOptions& options) {
  detail::check_measure_input(domain, m);
  k = check_domain_input(domain, ok, k);
  DomainSolveResult res;
  if (domain.is_simple_polygon())
    return polygon_result(solve_polygon_pairs(domain, ok, k, m, options.find_lowest_order));
  Context cx(domain.points(), domain.z(), ok, k);
  std::vector<Region> regions;
  std::vector<RegionIn> in;
  if (!detail::prepare_regions(domain, cx, regions, in, res, options)) {
    // A max of maxima (or min of minima) has no coupled program (region_milp.hpp).
    const bool coupled =
        m.combine == Combine::Sum || (m.combine == Combine::Max) == (m.sense == Sense::Minimize);
    if (res.status != DomainSolveResult::Status::TooManyComponents || !options.exact ||
        options.region_solver == RegionSolver::Enumerate || !coupled)
      return res;
    return coupled_from_scratch(domain, ok, k, m.name, &m, options);
  }
  if (!detail::solve_regions_pairs(domain, cx, m, in, res, options))
    return no_triangulation(std::move(res), domain, k, options);
  if (options.exact)
    prove_coupled(domain, cx, regions, detail::CoupledMeasure::Pair, &m, m.name,
                  fixed_edges(regions), res, options);
  return res;
}

}  // namespace hodt
