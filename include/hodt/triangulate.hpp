// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// \file triangulate.hpp
/// The library's one entry point: an optimal order-k triangulation of any domain (a simple
/// polygon, a polygon with points, segments and holes inside, a point set) for any measure of
/// the contract, or for your own. It makes every choice the command line makes: which solver
/// (Theorem 1 on a polygon, Klincsek's DP for a polygon without order limit, Theorems 2-4, the
/// regions of Sections 5-6 on the others), which order-k structure (the polygon's own pairs or
/// the full OrderK), the lowest order when no order-k triangulation exists, and the direction of
/// a bound that is not proven optimal.
///
///     hodt::Domain d = hodt::read_domain("terrain.xyz");
///     hodt::TriangulateResult r = hodt::triangulate(d, 3, "min-weight");
///     if (r.status == hodt::TriangulateStatus::Found) use(r.triangulation, r.value);

#include <cstddef>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <string_view>

#include "hodt/domain.hpp"
#include "hodt/measure.hpp"
#include "hodt/triangulation.hpp"

namespace hodt {

struct PairMeasure;  // nondecomposable.hpp

/// k = kNoLimit: no limit on the order (every triangulation of the domain; `--k inf`).
inline constexpr int kNoLimit = std::numeric_limits<int>::max();

/// Called at the start of each stage with (stage, 0, 0) and during a stage that counts its work
/// with (stage, done, total); returning false cancels the run (TriangulateStatus::Cancelled).
/// Stages: "OrderK (k = K)", "DP", "DP (no order limit)", "regions", "MILP" (the 0/1
/// programs: a non-decomposable measure whose regions' bound did not prove their
/// triangulation optimal, or a region solved by the program; their incumbents and bounds go
/// to TriangulateOptions::milp_progress).
/// Called on the thread that called triangulate() except for "regions", whose counts may come
/// from worker threads (one at a time).
using ProgressCallback =
    std::function<bool(std::string_view stage, std::size_t done, std::size_t total)>;

/// How a region of a point set or of a polygon with points is solved (decomposable measures):
///  - Auto: a region without components by the walk DP; one with components by the Theorem 5
///    enumeration when it has at most max_components of them and few enough combinations of
///    connections (DomainSolveOptions::enumerate_limit), else exactly as a 0/1 program over its
///    empty order-<=k triangles (COIN-OR CBC: optimal within 1e-9 relative for the sums,
///    exact for the bottleneck measures);
///  - Enumerate: the enumeration always (a region with more than max_components components is
///    refused: TooManyComponents);
///  - Milp: every region by the 0/1 program.
/// The non-decomposable measures enumerate (then, when the regions' bound does not prove the
/// answer, the coupled regions are solved as one 0/1 program); min-max-degree and
/// min-local-minima with a region beyond max_components go to that program at once (not
/// under Enumerate), and so do the measures of adjacent triangles except a max of maxima (or
/// min of minima), which refuse it (TooManyComponents).
enum class RegionSolver { Auto, Enumerate, Milp };

/// No order limit (kNoLimit) on a point set or a polygon with points, decomposable measure: the
/// 0/1 program over every empty triangle of the whole domain (minimum-weight triangulation is
/// NP-hard), refused beyond this many points (InputError, before any work; the times near the
/// limit are in bench/RESULTS.md).
inline constexpr std::size_t kNoLimitMaxPoints = 200;

/// Whether triangulate(domain, k, a measure of `kind`, options with `region_solver`) refuses the
/// domain for its size (the InputError above): k = kNoLimit, a decomposable measure, a point set
/// or a polygon with points, more than kNoLimitMaxPoints points and not RegionSolver::Enumerate.
/// O(1). For a caller that wants to say so in its own words before reading more input.
bool beyond_no_limit_size(const Domain& domain, int k, MeasureKind kind,
                          RegionSolver region_solver);

/// How triangulate() works; none of it changes the answer (but time_limit may stop it early).
struct TriangulateOptions {
  /// Worker threads for the order-k structure and the regions (0: all cores).
  unsigned threads = 0;
  /// Point sets and polygons with points inside: the most components inside a region that the
  /// enumeration of Lemma 4 (exponential in them) takes; a region with more goes to the 0/1
  /// program under RegionSolver::Auto and is refused (TriangulateStatus::TooManyComponents)
  /// under Enumerate (and for a pair measure that is a max of maxima or a min of minima).
  std::size_t max_components = 6;
  RegionSolver region_solver = RegionSolver::Auto;
  /// Seconds for the 0/1 programs (0: no limit). When it runs out the best triangulation found
  /// is returned with optimal = false and its bound (Stopped when a region has none yet).
  double time_limit = 0;
  /// When no order-k triangulation exists, find the lowest order that has one (may cost much
  /// more than the solve itself).
  bool find_lowest_order = true;
  /// May be empty. See ProgressCallback.
  ProgressCallback progress;
  /// May be empty. Called at the start of the non-decomposable measures' coupled 0/1 program
  /// and now and then during a branch and bound (at most 5 times a second per program, and at
  /// each new solution) with the best value found so far (NaN before the program has one) and
  /// the proven bound on the optimum, in the measure's units (for a region's program of a
  /// decomposable measure, that region's); returning false cancels the run
  /// (TriangulateStatus::Cancelled), stopping CBC at its next event. Called on the thread that
  /// called triangulate(), or for the regions' programs on worker threads, one at a time.
  std::function<bool(double incumbent, double bound)> milp_progress;
};

/// Outcome of triangulate().
enum class TriangulateStatus {
  Found,              ///< `triangulation` is an order-k triangulation of the domain
  NoTriangulation,    ///< no order-k triangulation exists; `lowest_order` when known
  TooManyComponents,  ///< a region has more than options.max_components components inside
  Cancelled,          ///< the progress callback returned false
  Stopped,            ///< options.time_limit ran out before every region had a triangulation
};

struct TriangulateResult {
  TriangulateStatus status = TriangulateStatus::Found;
  std::string measure;          ///< the measure's name
  int k = 0;                    ///< the order limit used (kNoLimit as given: n - 3 or Klincsek)
  Triangulation triangulation;  ///< Found: counter-clockwise triangles, their orders, max_order
  double value = 0;             ///< Found: the measure's value, recomputed from the triangles
  /// Found: the value is optimal over every order-k triangulation of the domain. When false,
  /// `bound` bounds the optimum: from below for a minimised measure (the optimum lies in
  /// [bound, value]), from above for a maximised one (`bound_is_upper`).
  bool optimal = true;
  std::optional<double> bound;
  bool bound_is_upper = false;
  std::optional<int> lowest_order;  ///< NoTriangulation: the lowest order that has one
  /// TooManyComponents: the culprit region's outer boundary walk (input indices) and its count.
  std::vector<int> culprit_boundary;
  std::size_t culprit_components = 0;
};

/// An optimal order-k triangulation of `domain` for the contract's measure named `measure`
/// (measures() lists them).
/// \param k the order limit, >= 0, or kNoLimit
/// \pre domain is a validated Domain (read_domain or the Domain constructors)
/// \returns status Found with the triangulation, or why there is none
/// \throws InputError for an unknown measure (listing the valid ones), a measure that needs z
///         on a domain without, or k < 0
/// Complexity: the order-k structure (about K^1.5 n for a point set) plus the solver's (O(k^2 n)
/// for a polygon and a decomposable measure; see solve_polygon.hpp and solve_domain.hpp).
TriangulateResult triangulate(const Domain& domain, int k, std::string_view measure,
                              const TriangulateOptions& options = {});

/// The same for your own decomposable measure.
TriangulateResult triangulate(const Domain& domain, int k, const Measure& measure,
                              const TriangulateOptions& options = {});

/// The same for your own function of edge-adjacent triangles (Theorem 4).
TriangulateResult triangulate(const Domain& domain, int k, const PairMeasure& measure,
                              const TriangulateOptions& options = {});

}  // namespace hodt
