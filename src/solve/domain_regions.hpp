// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal: the region phase of solve_domain (Silveira & van Kreveld, Section 5, Theorem 5, and
// Section 6). A domain that is not a simple polygon is cut into regions (the faces of its
// constraint graph, or a point set's fixed-edge regions); each region is solved on its own, as
// the best over the combinations of connections of the walks it becomes (solve_region), and
// the regions' triangulations are joined. What "solved" means is the measure family's: a
// WalkSolver solves one walk and merges the results of two combinations.
#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "../detail/threads.hpp"
#include "hodt/domain.hpp"
#include "hodt/measure.hpp"
#include "hodt/nondecomposable.hpp"
#include "hodt/order_k.hpp"
#include "hodt/regions.hpp"
#include "hodt/solve_domain.hpp"
#include "hodt/triangulation.hpp"
#include "region_walk.hpp"

namespace hodt::detail {

/// A region to solve: the outer walk and its components.
struct RegionIn {
  const std::vector<int>* boundary;
  const std::vector<RegionComponent>* components;
  int id = -1;  // index among the domain's regions
};

/// A region's (or one walk's) best triangulation, and what the measure family's bound loops
/// need besides.
struct RegionOut {
  bool found = false;
  double value = 0;
  std::vector<std::array<int, 3>> triangles;
  std::vector<int> orders;
  // Degree: per vertex of the region (sorted), the fewest diagonals at it over the region's
  // triangulations (0 where it is repeated in a walk).
  std::vector<std::pair<int, int>> min_diagonals;
  // Degree: per vertex with diagonals in the returned triangulation, how many (sorted).
  std::vector<std::pair<int, int>> used_diagonals;
  // Pairs, collecting: (directed walk side a -> b as a << 32 | b, a third corner some
  // triangulation of the region has on it), over every combination of connections.
  std::vector<std::pair<std::uint64_t, int>> side_apex;
  // The 0/1 program (region_milp.hpp): solved by it; proven optimal (else `bound` is its
  // proven bound; the value when proven); stopped by the time limit before any triangulation.
  bool milp = false, proven = true, stopped = false;
  double bound = 0;
};

/// The data every walk of one domain solve reads: the points, the OrderK and k, the domain's
/// boundary edges and the OrderK neighbours of the components' highest vertices. Filled by
/// prepare_regions, read-only afterwards (shared by the threads).
struct Context {
  Context(const std::vector<Point2>& p, const std::vector<double>& zz, const OrderK& o, int kk)
      : pts(p), z(zz), ok(o), k(kk) {}
  const std::vector<Point2>& pts;
  const std::vector<double>& z;
  const OrderK& ok;
  int k;
  std::vector<Edge> domain_boundary;  // sorted: triangle sides on the domain's boundary
  std::vector<char> boundary_vertex;  // per vertex: an end of a domain_boundary edge
  // OrderK neighbours of the vertices that are the highest of some component (CSR).
  std::vector<int> nb_vertex, nb_begin, nb;

  bool on_boundary(int a, int b) const {
    // Most vertices are on no boundary edge (all but the hull's, for a point set).
    return boundary_vertex[static_cast<std::size_t>(a)] &&
           boundary_vertex[static_cast<std::size_t>(b)] &&
           std::binary_search(domain_boundary.begin(), domain_boundary.end(), sorted_edge(a, b));
  }
  std::span<const int> neighbours(int v) const {
    const auto it = std::lower_bound(nb_vertex.begin(), nb_vertex.end(), v);
    if (it == nb_vertex.end() || *it != v) return {};
    const auto i = static_cast<std::size_t>(it - nb_vertex.begin());
    return {nb.data() + nb_begin[i], static_cast<std::size_t>(nb_begin[i + 1] - nb_begin[i])};
  }
};

/// One measure family's solver of region walks. solve_region calls solve() once per walk (a
/// region without components: solve_boundary() on its outer walk; with components: solve() on
/// the walk of each valid combination of connections) and folds the found results with merge().
/// Implementations hold their own inputs; const calls are made from several threads at once.
class WalkSolver {
 public:
  explicit WalkSolver(const Context& context) : cx(context) {}
  virtual ~WalkSolver() = default;
  /// Best triangulation of `walk` (counter-clockwise, input indices, a vertex may repeat),
  /// a walk of region `region`; not found when it has none of order <= cx.k.
  virtual RegionOut solve(const std::vector<int>& walk, int region) const = 0;
  /// The same for a region without components, whose walk is its outer boundary.
  virtual RegionOut solve_boundary(const std::vector<int>& boundary, int region) const {
    return solve(boundary, region);
  }
  /// Folds `next` (found: another combination's result) into `best` (found or not).
  virtual void merge(RegionOut& best, RegionOut&& next) const = 0;
  /// Whether region r is solved whole by solve_whole instead of by its combinations of
  /// connections; `combinations` is their number, or -1 before they are counted (solve_region
  /// asks at both points). Never by default.
  virtual bool take_whole(const RegionIn& r, double combinations) const {
    (void)r, (void)combinations;
    return false;
  }
  virtual RegionOut solve_whole(const RegionIn& r) const {
    (void)r;
    return {};
  }

  const Context& cx;
};

/// Decomposable measures: Equation (1) on each walk (the small-walk DP up to kSmallWalk
/// positions, triangles and quadrilaterals directly; build_walk_graph otherwise), regions
/// compared by the measure. small_walk_dp.cpp.
class DecomposableWalks final : public WalkSolver {
 public:
  /// \param force_walk_graph every walk through build_walk_graph (tests compare the paths)
  DecomposableWalks(const Context& context, const Measure& measure, bool force_walk_graph)
      : WalkSolver(context), m(measure), force_walk_graph_(force_walk_graph) {}
  RegionOut solve(const std::vector<int>& walk, int region) const override;
  RegionOut solve_boundary(const std::vector<int>& boundary, int region) const override;
  void merge(RegionOut& best, RegionOut&& next) const override;
  /// The 0/1 program of region_milp.hpp as `region_solver` says (DomainSolveOptions): every
  /// region (Milp), or under Auto one with more than max_components components or more than
  /// enumerate_limit combinations. solve_domain.cpp.
  bool take_whole(const RegionIn& r, double combinations) const override;
  RegionOut solve_whole(const RegionIn& r) const override;

  const Measure& m;
  RegionSolver region_solver = RegionSolver::Enumerate;
  std::size_t max_components = 0;
  double enumerate_limit = 0;
  std::optional<std::chrono::steady_clock::time_point> deadline;  // of the time limit
  std::function<void(double, double)> milp_progress;  // DomainSolveOptions::milp_progress

 private:
  bool force_walk_graph_;
};

/// The regions of a domain that is not a simple polygon, with the context's domain boundary
/// and component neighbours filled in; false (and `res` says why) when a region has more
/// components than the options allow. `in` points into `regions`.
bool prepare_regions(const Domain& domain, Context& cx, std::vector<Region>& regions,
                     std::vector<RegionIn>& in, DomainSolveResult& res,
                     const DomainSolveOptions& options);

/// Best triangulation of one region (Theorem 5): every combination of connections, one per
/// component from its highest vertex to a higher one, whose walk the solver solves.
/// O(prod r_i) walks for r_i candidate connections of component i.
RegionOut solve_region(const WalkSolver& solver, const RegionIn& r);

/// Every region of `in` solved, in parallel, largest first; out[i] is in[i]'s.
std::vector<RegionOut> solve_regions(const WalkSolver& solver, const std::vector<RegionIn>& in,
                                     const DomainSolveOptions& options);

/// The union of the regions' triangulations (in region order, so the output does not depend
/// on the threads); false when a region has none.
bool join_regions(const std::vector<RegionOut>& out, Triangulation& t,
                  const DomainSolveOptions& options);

/// measure_value(m, domain, t) of the joined triangulation t, bitwise equal, computed in
/// parallel for a point set.
double joined_value(const Context& cx, const Measure& m, const Domain& domain,
                    const Triangulation& t, const DomainSolveOptions& options);

// The bound loops of the non-decomposable families on a domain's regions (prepared by
// prepare_regions). Each fills res.result.triangulation and res.lower_bound (pairs: the whole
// result) and returns false when a region has no order-k triangulation.

/// min-max-degree (Theorem 2 per walk; domain_degree.cpp). `fixed`: the edges every
/// triangulation has (region sides, component edges), sorted.
bool solve_regions_degree(const Domain& domain, const Context& cx, const std::vector<RegionIn>& in,
                          const std::vector<Edge>& fixed, DomainSolveResult& res,
                          const DomainSolveOptions& options);

/// min-local-minima (Theorem 3 per walk; domain_minima.cpp). `shared`: per vertex, in more
/// than one region.
bool solve_regions_minima(const Domain& domain, const Context& cx,
                          const std::vector<Region>& regions, const std::vector<RegionIn>& in,
                          const std::vector<Edge>& fixed, const std::vector<char>& shared,
                          DomainSolveResult& res, const DomainSolveOptions& options);

/// A pair measure (Theorem 4 per walk; domain_pairs.cpp): res gets the result, its value and
/// bound, proven_optimal and the status Found.
bool solve_regions_pairs(const Domain& domain, const Context& cx, const PairMeasure& m,
                         const std::vector<RegionIn>& in, DomainSolveResult& res,
                         const DomainSolveOptions& options);

/// solve_domain with the internal options (solve_domain.cpp).
struct InternalOptions {
  bool force_walk_graph = false;  // see DecomposableWalks
};
DomainSolveResult solve_domain(const Domain& domain, const OrderK& ok, int k, const Measure& m,
                               const DomainSolveOptions& options, const InternalOptions& internal);

}  // namespace hodt::detail
