// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal: a region (an outer boundary walk and the components strictly inside it, as the
// Theorem 5 enumeration takes it) solved exactly as a 0/1 program over its empty order-<=k
// triangles, with COIN-OR CBC (CLP for the relaxations). The solver library stays inside
// region_milp.cpp.
//
// Candidates: the empty order-<=k triangles of the OrderK that lie in the region, found by a
// flood from the outer walk's sides across triangle edges (every triangle of every
// triangulation of the region is reached: a triangulation is connected through its edges to
// the outer walk). A triangle entered across an edge lies in the region when its corners are
// region vertices and each of its two other edges is a region edge with the region on the
// triangle's side, or a free segment of the region (crossing no region edge, through no region
// vertex): OrderK triangles are empty, so nothing of the region's boundary enters them.
//
// Program: x_t in {0, 1} per candidate; per region edge and each side where the region lies,
// the chosen triangles on that side sum to 1; per other candidate edge, the chosen triangles on
// its left sum to those on its right. Then the number of chosen triangles covering a point of
// the plane is 0 outside the region, goes up by one across the outer walk and a one-sided
// component edge, and is unchanged across every other edge (a triangle edge through a point is
// the only edge through it: no input point lies on a triangle edge), so it is 1 everywhere in
// the region: the chosen triangles tile the region, and being empty they are a triangulation of
// it (every region vertex a corner). Conversely every order-k triangulation of the region is a
// solution.
//
// Objectives: a Sum measure is the linear objective (the LP relaxation first, branch and bound
// only when the LP optimum is fractional); Max / Min measures (bottleneck: min of a max, max of
// a min; min-max-order too) by a binary search over the distinct triangle costs with
// feasibility solves on the triangles at least as good as the threshold; a max of a max (or a
// min of a min) by one program choosing also the best triangle among the chosen ones.
//
// Values and tolerance: the chosen triangles are read back rounded, their validity re-checked
// with integer counts (each constraint exactly), and the value recomputed from their costs in a
// fixed order. For a Sum, "optimal" means no triangulation of the region is better by more than
// kMilpRelativeGap relative (CBC's gap; CLP's primal and dual tolerances 1e-9); bottleneck
// values are exact (a threshold is a triangle's cost, and feasibility is decided per threshold).
#include <array>
#include <atomic>
#include <cstddef>
#include <functional>
#include <vector>

#include "hodt/measure.hpp"
#include "hodt/nondecomposable.hpp"
#include "hodt/order_k.hpp"
#include "hodt/predicates.hpp"
#include "hodt/regions.hpp"

namespace hodt::detail {

/// The relative optimality gap a Sum solve is stopped at (see the file comment).
inline constexpr double kMilpRelativeGap = 1e-9;

struct RegionMilpOptions {
  /// Seconds for the whole region (0: none); past it the best triangulation found is returned
  /// with optimal = false and its bound.
  double time_limit = 0;
  /// Set (by another thread) to stop the solve: then like a time limit.
  const std::atomic<bool>* cancel = nullptr;
  /// Called now and then during a long branch and bound with (incumbent value, bound) in the
  /// measure's units (the incumbent is NaN before the first solution); may be empty. Called
  /// from the solving thread. It may throw (to cancel): CBC is then stopped and the exception
  /// rethrown from the solve.
  std::function<void(double incumbent, double bound)> progress;
  /// Tests: every solve through CBC's branch and bound, even when the LP optimum is integral.
  bool branch_always = false;
};

struct RegionMilpResult {
  bool found = false;    ///< a triangulation of the region is returned
  bool optimal = false;  ///< proven optimal (within kMilpRelativeGap for a Sum)
  /// Proven: no order-k triangulation of the region exists (found is then false).
  bool infeasible = false;
  double value = 0;  ///< the measure over `triangles`, recomputed
  double bound = 0;  ///< proven bound on the optimum (= value when optimal)
  std::vector<std::array<int, 3>> triangles;  ///< counter-clockwise, input indices
  std::vector<int> orders;
  // Figures: candidate triangles, constraint rows, LP or MILP solves, branch-and-bound nodes.
  std::size_t candidates = 0, rows = 0, solves = 0, nodes = 0;
  bool lp_integral = false;  ///< every solve was decided by its LP relaxation
};

/// The region with outer walk `boundary` (counter-clockwise, the region on its left, vertices
/// may repeat where it touches itself) and `components` solved for measure m over the empty
/// order-<=k triangles of `ok` (orders count every point of ok). `on_boundary(a, b)`: the
/// edge a-b is on the domain's boundary (TriangleView::boundary_edge). Thread-safe (each call
/// its own solver).
/// \pre k <= ok.max_k(); m.cost set; z as the measure needs
RegionMilpResult solve_region_milp(const std::vector<Point2>& pts, const std::vector<double>& z,
                                   const OrderK& ok, int k, const Measure& m,
                                   const std::function<bool(int, int)>& on_boundary,
                                   const std::vector<int>& boundary,
                                   const std::vector<RegionComponent>& components,
                                   const RegionMilpOptions& options = {});

// ---- the coupled program of the non-decomposable measures on a domain's regions ----
//
// Every region's program (the rows above) over one set of columns: a solution is any
// triangulation of the domain that keeps its regions' sides (every triangulation does: they
// are edges all of them have). On top, the measure's coupling, exactly:
//  - an edge's variable: a fixed edge (`fixed`: region sides and component edges) is 1; any
//    other candidate edge has both sides in one region and is chosen iff the chosen triangles
//    on its left (which equal those on its right) sum to 1, so it is that sum;
//  - min-max-degree: per vertex, its fixed edges plus its other edges' variables <= D (the
//    degree is the number of edges at the vertex, boundary edges included), D an integer
//    column minimised, in [ceil(bound), incumbent - 1];
//  - min-local-minima: per vertex with no fixed edge to a vertex at most as high, a column
//    m_v >= 1 - (its edges to a vertex at most as high), their sum minimised and at most
//    incumbent - 1;
//  - a pair measure: per candidate edge with triangles on both sides, a column w_st per pair
//    (s on the left, t on the right) with sum_t w_st = x_s and sum_s w_st = x_t: for 0/1 x
//    exactly the product x_s x_t (one triangle on each side when the edge is chosen, none
//    otherwise). A Sum is the linear objective (a count: better than the incumbent by 1); a
//    bottleneck (Max minimised, Min maximised) by a search over the distinct pair costs
//    between the bound and the incumbent, with the worse pairs' columns fixed to 0 in
//    feasibility solves. A max of maxima (min of minima) is not handled (improved = false,
//    optimal = false).
// The answer: a triangulation better than the incumbent, or the proof that none is (then the
// incumbent is optimal).

enum class CoupledMeasure { MaxDegree, LocalMinima, Pair };

struct CoupledRegion {
  const std::vector<int>* boundary;
  const std::vector<RegionComponent>* components;
};

struct CoupledMilpInput {
  CoupledMeasure measure = CoupledMeasure::MaxDegree;
  const PairMeasure* pair = nullptr;  ///< measure Pair
  std::vector<CoupledRegion> regions;
  std::vector<std::array<int, 2>> fixed;  ///< sorted (a < b): the edges every triangulation has
  double incumbent = 0;                   ///< the value of a known triangulation of the domain
  double bound = 0;                       ///< a proven bound on the optimum
};

struct CoupledMilpResult {
  bool improved = false;  ///< `triangles` is a triangulation better than the incumbent
  /// Proven: no triangulation is better than the returned one (`triangles` when improved,
  /// else the incumbent).
  bool optimal = false;
  double bound = 0;  ///< proven bound on the optimum (valid also when not optimal)
  std::vector<std::array<int, 3>> triangles;  ///< improved: counter-clockwise, input indices
  std::vector<int> orders;
  // Figures: candidate triangles, pair columns, LP or MILP solves, branch-and-bound nodes.
  std::size_t candidates = 0, pairs = 0, solves = 0, nodes = 0;
};

/// The coupled program of the file comment over the regions of `in`, on the empty
/// order-<=k triangles of `ok`. Progress reports the incumbent and the bound in the measure's
/// units; time_limit / cancel stop it (optimal = false, the bound so far).
/// \pre the regions tile the domain; the incumbent is the value of a triangulation of it
CoupledMilpResult solve_coupled_milp(const std::vector<Point2>& pts, const std::vector<double>& z,
                                     const OrderK& ok, int k,
                                     const std::function<bool(int, int)>& on_boundary,
                                     const CoupledMilpInput& in,
                                     const RegionMilpOptions& options = {});

}  // namespace hodt::detail
