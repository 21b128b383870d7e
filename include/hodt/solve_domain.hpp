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
#include "hodt/solve.hpp"
#include "hodt/triangulation.hpp"

namespace hodt {

/// Limits and feedback of solve_domain.
struct DomainSolveOptions {
  /// Regions with more components inside are refused (the enumeration is exponential in
  /// them): TooManyComponents.
  std::size_t max_components = 6;
  /// Worker threads for the regions (0: all cores).
  unsigned threads = 0;
  /// When no order-k triangulation exists (a polygon with points), find the lowest order that
  /// has one (result.lowest_order): min-max-order over OrderKs of doubling order, which may
  /// cost much more than the solve itself.
  bool find_lowest_order = true;
  /// Called now and then with (regions done, regions in all); may be empty.
  std::function<void(std::size_t, std::size_t)> progress;
};

/// Outcome of solve_domain.
struct DomainSolveResult {
  enum class Status {
    Found,              ///< `result` holds an optimal order-k triangulation of the domain
    NoTriangulation,    ///< no order-k triangulation exists (result.lowest_order when known)
    TooManyComponents,  ///< a region has more than max_components components inside
  };
  Status status = Status::Found;
  SolveResult result;
  std::size_t regions = 0;         ///< regions solved (1 for a polygon with components)
  std::size_t max_components = 0;  ///< most components inside one region
  /// Found: a proven lower bound on the optimum. Equal to result.value except for the
  /// non-decomposable measures on domains with several regions (solve_domain_nondecomposable).
  double lower_bound = 0;
  /// Found: result.value is the optimum (always, except as said for lower_bound).
  bool proven_optimal = true;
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

/// The non-decomposable measures `min-max-degree` and `min-local-minima` on any domain (a
/// simple polygon: solve_polygon_by_name, exact; any other measure only there).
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
/// whose regions count every occurrence), result.value its exact value, lower_bound the bound,
/// and proven_optimal says whether they meet (then result is optimal).
/// \throws InputError for an unknown measure, a measure needing z without z, k < 0, an OrderK
///         that does not fit, or a pair measure on a domain that is not a simple polygon
DomainSolveResult solve_domain_nondecomposable(const Domain& domain, const OrderK& ok, int k,
                                               const std::string& measure,
                                               const DomainSolveOptions& options = {});

}  // namespace hodt
