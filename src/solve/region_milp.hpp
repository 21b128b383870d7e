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
  /// Called now and then during a long branch and bound with (incumbent value, bound); may
  /// be empty. Called from the solving thread.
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

}  // namespace hodt::detail
