// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// \file nondecomposable.hpp
/// Measures that do not decompose over triangles (Silveira & van Kreveld, Section 4) and the
/// lowest-order completion of a set of diagonals, for simple polygons:
///  - `min-local-minima` (Theorem 3): the number of vertices whose every neighbour is strictly
///    higher (needs z);
///  - `min-max-degree` (Theorem 2): the largest vertex degree, boundary edges included;
///  - functions of two triangles sharing an interior edge (Theorem 4): `min-max-area-ratio`,
///    `max-convex-edges` (needs z), and user-defined ones (PairMeasure);
///  - complete_polygon: the triangulation of lowest order that contains given diagonals.
/// Each solver runs over the same candidates as solve_polygon (order-<=k empty triangles of
/// the OrderK, diagonals checked exactly) and returns the optimum over all order-k
/// triangulations of the polygon.
/// (The methods: src/solve/local_minima_dp.cpp, max_degree_dp.cpp, pair_dp.cpp,
/// complete_polygon.cpp; the measures' values: pair_measure.cpp.)

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "hodt/domain.hpp"
#include "hodt/measure.hpp"
#include "hodt/order_k.hpp"
#include "hodt/solve_polygon.hpp"
#include "hodt/triangulation.hpp"

namespace hodt {

/// Two triangles sharing the interior edge a-b: (a, b, c) and (b, a, d), both
/// counter-clockwise (c left of a->b, d right of it), as Theorem 4's measures see them.
struct QuadView {
  const std::vector<Point2>* points;
  const std::vector<double>* z;  ///< elevations (empty when the input has none)
  int a, b, c, d;                ///< input indices
  const Point2& p(int v) const { return (*points)[static_cast<std::size_t>(v)]; }
  double height(int v) const { return (*z)[static_cast<std::size_t>(v)]; }
};

/// A function of edge-adjacent triangles (Theorem 4): value(T) = combine, over the interior
/// edges of T, of cost(the two triangles of the edge); `no_edge_value` when T has no interior
/// edge (a triangle). A min-max function is Combine::Max with Sense::Minimize; a count of a
/// property is Combine::Sum of a 0/1 cost, with either sense. The cost must not depend on
/// which of the two triangles is (a, b, c): cost(a, b, c, d) == cost(b, a, d, c).
struct PairMeasure {
  std::string name;
  Combine combine = Combine::Max;
  Sense sense = Sense::Minimize;
  bool needs_z = false;
  double no_edge_value = 0;
  bool integral = false;  ///< every cost and no_edge_value is a whole number (a count): bounds
                          ///< on the value may then be rounded to whole numbers
  std::function<double(const QuadView&)> cost;
};

/// The built-in pair measure `name`: `min-max-area-ratio` (larger area / smaller area of the
/// two triangles of an interior edge; 1 without interior edges) or `max-convex-edges` (interior
/// edges a-b whose lifted d lies strictly below the plane through the lifted a, b, c; decided
/// by an exact orientation test). \throws InputError for another name, listing the valid ones.
const PairMeasure& pair_measure(const std::string& name);
/// Names of the built-in pair measures.
std::vector<std::string> pair_measure_names();

/// Names of the non-decomposable measures of the contract: min-max-degree, min-local-minima,
/// min-max-area-ratio, max-convex-edges.
std::vector<std::string> nondecomposable_measure_names();
/// True for the measures of nondecomposable_measure_names() that need z.
bool nondecomposable_needs_z(const std::string& name);

/// Sense::Minimize unless the named non-decomposable measure is maximised.
Sense nondecomposable_sense(const std::string& name);

// ---- values recomputed from a triangulation (any domain; edges from the triangles) ----

/// Vertices (input indices, ascending) whose every neighbour in t is strictly higher.
/// \throws InputError when the domain has no z or t has no triangle.
std::vector<int> local_minima(const Domain& domain, const Triangulation& t);
/// The largest number of edges of t at one vertex (boundary edges included).
int max_vertex_degree(const Domain& domain, const Triangulation& t);
/// The value of m on t. \throws InputError when m needs z and the domain has none.
double pair_measure_value(const PairMeasure& m, const Domain& domain, const Triangulation& t);
/// The value of the named non-decomposable measure on t (a count as a double).
double nondecomposable_value(const std::string& name, const Domain& domain, const Triangulation& t);

// ---- solvers for simple polygons (preconditions and errors as solve_polygon) ----

/// Fewest local minima over the order-k triangulations (Theorem 3): the DP of Equation (1)
/// with, per sub-polygon, the best count for each of the four states "has each end vertex a
/// neighbour at most as high inside it". O(k^2 n) after the OrderK.
SolveResult solve_polygon_local_minima(const Domain& polygon, const OrderK& ok, int k,
                                       bool find_lowest_order = true);

/// Lowest maximum vertex degree over the order-k triangulations (Theorem 2): a binary search
/// on the degree bound D; for each D, per sub-polygon the Pareto-minimal pairs (degree of
/// one end, degree of the other) reachable with every inner vertex of degree <= D.
/// O(k^2 n D log n) after the OrderK.
SolveResult solve_polygon_max_degree(const Domain& polygon, const OrderK& ok, int k,
                                     bool find_lowest_order = true);

/// Optimum of a pair measure over the order-k triangulations (Theorem 4): subproblems are
/// (sub-polygon, its triangle on the chord), O(k^2 n) of them, each combining O(k) choices per
/// side: O(k^3 n) after the OrderK.
SolveResult solve_polygon_pairs(const Domain& polygon, const OrderK& ok, int k,
                                const PairMeasure& m, bool find_lowest_order = true);

/// Dispatch by name: any decomposable measure (solve_polygon) or non-decomposable one.
/// \throws InputError for an unknown name (listing the valid ones) or missing z.
SolveResult solve_polygon_by_name(const Domain& polygon, const OrderK& ok, int k,
                                  const std::string& measure, bool find_lowest_order = true);

/// Outcome of complete_polygon.
struct CompletionResult {
  enum class Status {
    Found,        ///< triangulation holds every diagonal; order = its (lowest) order
    Crossing,     ///< diagonals[culprit[0]] and diagonals[culprit[1]] cross
    NotDiagonal,  ///< diagonals[culprit[0]] is not a diagonal (outside, or through a vertex)
  };
  Status status = Status::Found;
  std::array<int, 2> culprit{-1, -1};  ///< positions in the diagonals list
  Triangulation triangulation;         ///< when Found: counter-clockwise, with orders
  int order = 0;                       ///< when Found: the lowest order of a completion
};

/// The triangulation of lowest order of a simple polygon that contains every given diagonal
/// (pairs of input indices). A triangulation contains a diagonal iff none of its edges crosses
/// it; the DP of min-max-order over the order-K candidates that cross no given diagonal, with
/// K doubled from a small value until it succeeds (K = n - 3 always does). Ties: the DP's.
/// \throws InputError when the domain is not a simple polygon, an index is out of range, a
/// pair repeats (either way round), a pair is a polygon edge, or a < 0.
CompletionResult complete_polygon(const Domain& polygon,
                                  const std::vector<std::array<int, 2>>& diagonals);

}  // namespace hodt
