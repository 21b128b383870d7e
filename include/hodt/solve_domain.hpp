// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// \file solve_domain.hpp
/// Optimal order-k triangulations of domains that are not simple polygons (Silveira & van
/// Kreveld, Sections 5 and 6): a polygon with points, segments and holes inside (Theorem 5), and
/// a whole point set, cut by its fixed order-k edges into regions that are solved one by one
/// and joined.
///
/// A region is an outer boundary walk (counter-clockwise, a vertex may repeat where the
/// boundary touches itself) with components strictly inside (isolated points and trees of
/// constraint / fixed edges). Each component is joined to the rest by one edge from its
/// highest vertex u (largest y, then largest x) to a higher vertex: every triangulation has
/// such an edge at u (u is surrounded by its neighbours), and it is an edge of an order-<=k
/// triangle, so an OrderK edge at u. Every combination of those candidates (the O(k)^h of
/// Lemma 4) turns the region into one weakly simple polygon, solved by the DP of Equation (1)
/// over positions of its boundary walk; the best combination wins.

#include <cstddef>
#include <functional>
#include <optional>
#include <string>

#include "hodt/domain.hpp"
#include "hodt/measure.hpp"
#include "hodt/order_k.hpp"
#include "hodt/solve_polygon.hpp"
#include "hodt/triangulate.hpp"
#include "hodt/triangulation.hpp"

namespace hodt {

struct PairMeasure;  // nondecomposable.hpp

/// Limits and feedback of solve_domain.
struct DomainSolveOptions {
  /// How a region is solved (solve_domain, decomposable measures):
  ///  - Auto: a region without components by the walk DP; one with components by the Theorem 5
  ///    enumeration when it has at most max_components of them and its number of combinations
  ///    of connections (the product of the components' candidate counts) is at most
  ///    enumerate_limit, else exactly as a 0/1 program over its empty order-<=k triangles
  ///    (COIN-OR CBC; optimal within 1e-9 relative for the sums, exact for the bottleneck
  ///    measures);
  ///  - Enumerate: the enumeration always; a region with more than max_components components is
  ///    refused (TooManyComponents);
  ///  - Milp: every region by the 0/1 program.
  /// The non-decomposable measures enumerate; when their regions' bound does not prove the
  /// answer, all regions are solved together as one 0/1 program (`exact`). A region beyond
  /// max_components goes to that program at once (with `exact`, not under Enumerate), except
  /// for a pair measure that is a max of maxima or a min of minima, which refuses it.
  using RegionSolver = hodt::RegionSolver;
  RegionSolver region_solver = RegionSolver::Auto;
  /// Enumerate, and a pair measure that is a max of maxima: regions with more components inside are
  /// refused (the enumeration is exponential in them): TooManyComponents. Auto: regions with
  /// more go to the 0/1 program.
  std::size_t max_components = 6;
  /// Auto: most combinations of connections a region is enumerated with (measured: beyond it
  /// the 0/1 program is faster; bench/RESULTS.md).
  double enumerate_limit = 2000;
  /// Seconds for the 0/1 programs of the whole solve (0: no limit). When it runs out, each
  /// region keeps the best triangulation found so far and the result is not proven optimal
  /// (proven_optimal false, lower_bound the proven bound); a region with none yet: Stopped.
  double time_limit = 0;
  /// Worker threads for the regions (0: all cores).
  unsigned threads = 0;
  /// When no order-k triangulation exists (a polygon with points), find the lowest order that
  /// has one (result.lowest_order): min-max-order over OrderKs of doubling order, which may
  /// cost much more than the solve itself.
  bool find_lowest_order = true;
  /// solve_domain_pairs with a Sum (max-convex-edges): at most so many subgradient steps of
  /// the Lagrangian bound (each solves again the regions next to a changed multiplier; 0: the
  /// plain relaxation's bound).
  int pair_bound_rounds = 8;
  /// Called now and then with (regions done, regions in all); may be empty.
  std::function<void(std::size_t, std::size_t)> progress;
  /// The non-decomposable measures (solve_domain_nondecomposable, solve_domain_pairs): when
  /// the regions' bound does not prove their joined triangulation optimal, solve the coupled
  /// regions exactly as one 0/1 program (COIN-OR CBC; src/solve/region_milp.hpp). False: the
  /// fast path alone (proven_optimal false with its bound when unproven).
  bool exact = true;
  /// Called now and then during that program with (incumbent, bound) in the measure's units
  /// (the incumbent NaN before the program has its first solution); may be empty; may throw
  /// to cancel (the exception leaves the solve).
  std::function<void(double incumbent, double bound)> milp_progress;
};

/// Outcome of solve_domain.
struct DomainSolveResult {
  enum class Status {
    Found,              ///< `result` holds an optimal order-k triangulation of the domain
    NoTriangulation,    ///< no order-k triangulation exists (result.lowest_order when known)
    TooManyComponents,  ///< a region has more than max_components components inside
    Stopped,            ///< time_limit reached before a region had any triangulation
  };
  Status status = Status::Found;
  SolveResult result;
  std::size_t regions = 0;         ///< regions solved (1 for a polygon with components)
  std::size_t max_components = 0;  ///< most components inside one region
  /// Found: a proven lower bound on the optimum (for a maximised measure: an upper bound).
  /// Equal to result.value unless time_limit stopped a 0/1 program, or the non-decomposable
  /// measures ran with exact = false and their regions' bound was not met.
  double lower_bound = 0;
  /// Found: result.value is the optimum (always, except as said for lower_bound).
  bool proven_optimal = true;
  std::size_t milp_regions = 0;  ///< regions solved by the 0/1 program
  /// TooManyComponents: the region's outer boundary walk (input indices) and its count.
  std::vector<int> culprit_boundary;
  std::size_t culprit_components = 0;
};

/// Optimal order-k triangulation of `domain` for a decomposable measure:
///  - a simple polygon: solve_polygon;
///  - a polygon with interior points, segments and holes: every face of the constraint graph
///    (boundary and segments) inside the boundary and without a hole point is a region
///    (Theorem 5 for each), the hole faces are left out;
///  - a point set: the regions of the fixed order-k edges of `ok`, solved independently (in
///    parallel) and joined; every input point is a vertex of the result.
/// \param ok the OrderK of domain.points() with ok.max_k() >= min(k, n - 3)
/// \throws InputError for a measure needing z without z, k < 0, or an OrderK that does not fit
DomainSolveResult solve_domain(const Domain& domain, const OrderK& ok, int k, const Measure& m,
                               const DomainSolveOptions& options = {});

/// The non-decomposable measures of the contract on any domain (a simple polygon:
/// solve_polygon_by_name, exact); the pair measures `min-max-area-ratio` and
/// `max-convex-edges` go to solve_domain_pairs.
///
/// Regions share the vertices on their sides, and both measures couple the regions through
/// them (a vertex's degree sums over its regions; it is a minimum only if it is one in each),
/// so the regions cannot be optimised one by one. Each region (each combination of
/// connections) is solved by the DP of Theorem 2 or 3 on a relaxation, per occurrence of a
/// vertex on the region's boundary walk, which gives a proven lower bound:
///  - min-max-degree: the least D with every occurrence of degree <= D, maximised over the
///    regions, and the number of fixed edges (region sides, segments) at any vertex;
///  - min-local-minima: the fewest minima among the vertices that occur once in one region,
///    summed over the regions, plus the shared vertices that are minima in every
///    triangulation (every OrderK or fixed edge at them goes up).
/// result is the joined triangulation of those DPs (for minima the better of it and the one
/// whose regions count every occurrence), result.value its exact value, lower_bound the bound.
/// When they differ (and options.exact), every region goes into one 0/1 program with the
/// coupling written out exactly (src/solve/region_milp.hpp: per vertex, its edges <= D; a 0/1
/// per vertex for the minima), which finds a better triangulation or proves none exists:
/// result is then optimal (proven_optimal), except when options.time_limit stops it.
/// \throws InputError for an unknown measure, a measure needing z without z, k < 0, or an
///         OrderK that does not fit
DomainSolveResult solve_domain_nondecomposable(const Domain& domain, const OrderK& ok, int k,
                                               const std::string& measure,
                                               const DomainSolveOptions& options = {});

/// A function of edge-adjacent triangles (Theorem 4: the built-in pair measures or your own
/// PairMeasure) on any domain; a simple polygon: solve_polygon_pairs, exact.
///
/// A region side that is not on the domain's boundary (a fixed edge between two regions, a
/// segment, a dangling edge, a component's edge, a connection) is an interior edge whose two
/// triangles are solved apart, so the regions cannot be optimised one by one. Each region
/// (each combination of connections) is solved by the Theorem 4 DP over its walk, every side
/// carrying the best term over the triangles the other side may have: with a Max or Min
/// combine on both sides of the edge, with a Sum on one of them. Every order-k
/// triangulation's restriction to a region is
/// one the region's DP considers, and each side's term is at most as good as the real one, so
/// the regions' optima combined bound the optimum: from below for a minimised measure, from
/// above for a maximised one (`lower_bound` holds it either way). The candidates across a side
/// are the third corners the triangulations of the region there have on it (over every
/// combination of connections); a Sum puts the term on the side whose other side has fewer,
/// exact when that is one. An edge with both sides on one walk is solved exactly when the
/// choices of its triangles (over all such edges of the walk) are at most 16, one DP each. For
/// a Sum the bound is then tightened by a Lagrangian relaxation of the agreement of the two
/// sides (options.pair_bound_rounds subgradient steps). The joined triangulation is
/// then improved region by region with the others fixed (a side's term pairs the region's
/// triangle with its neighbour's), kept while the region's local value improves. result.value
/// is the exact value of the returned triangulation (pair_measure_value). When it is not the
/// bound (and options.exact), every region goes into one 0/1 program with a column per pair of
/// triangles across each candidate edge (region_milp.hpp; a Sum as its objective, a min-max
/// by a threshold search), which finds a better triangulation or proves none exists: result
/// is then optimal, except when options.time_limit stops it (a max of maxima or a min of
/// minima, user-defined only, keeps the fast path's bound).
/// \throws InputError for a measure without cost, a measure needing z without z, k < 0, or an
///         OrderK that does not fit
DomainSolveResult solve_domain_pairs(const Domain& domain, const OrderK& ok, int k,
                                     const PairMeasure& m, const DomainSolveOptions& options = {});

}  // namespace hodt
