// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// \file polygon_nd_reference.hpp
/// Brute-force reference for the non-decomposable measures of the contract (Silveira & van
/// Kreveld, Section 4) and for the lowest-order completion of a set of diagonals, on simple
/// polygons (tests only).
///
/// Independent of the library: it works on the exhaustive list of triangulations of
/// BrutePolygon (tests/reference/polygon_brute_force, GMP-exact, its own orders) and evaluates
/// every triangulation from the contract's definitions, written here from scratch (no hodt
/// measure, predicate or solver code; exact decisions on GMP rationals):
/// - edges of a triangulation: the sides of its triangles, polygon edges included, each once;
///   an interior edge is one shared by two triangles;
/// - local minimum: a vertex whose every neighbour (other end of an edge) is strictly higher;
/// - degree: number of edges at a vertex; min-max-degree's value is the largest degree;
/// - area ratio of an interior edge: larger area / smaller area of its two triangles (exact
///   rational, converted to double once); value: the largest over interior edges, 1 when there
///   is none;
/// - convex edge: interior edge ab with triangles abc and abd such that the lifted d lies
///   strictly below the plane through the lifted a, b, c (exact, on the double coordinates
///   and elevations as rationals; no epsilon); value: their number.
/// The optimum over the order-k triangulations is the best value over the listed ones whose
/// triangles all have order <= k. The completion of a set of pairs is the lowest max order
/// over the listed triangulations that have every pair as an edge.

#include <array>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "hodt/predicates.hpp"
#include "reference/polygon_brute_force.hpp"

namespace hodt::reference {

using RefTriangulation = std::vector<RefTriangle>;

/// An interior edge a-b with its two triangles: (a, b, c) counter-clockwise (c left of a->b)
/// and (b, a, d) counter-clockwise (d right of a->b). Input indices.
struct RefQuad {
  int a, b, c, d;
};

/// The edges of t (polygon edges included), each once as (min, max), sorted.
std::vector<std::array<int, 2>> ref_edges(const RefTriangulation& t);
/// The interior edges of t with their two triangles, sorted by (min(a, b), max(a, b)).
std::vector<RefQuad> ref_interior_quads(const RefTriangulation& t);
/// Degree of every vertex 0..n-1 of t.
std::vector<int> ref_degrees(std::size_t n, const RefTriangulation& t);

/// Vertices (ascending) whose every neighbour in t is strictly higher. \pre z.size() == n
std::vector<int> ref_local_minima(const std::vector<double>& z, const RefTriangulation& t);
/// The largest vertex degree of t.
int ref_max_degree(std::size_t n, const RefTriangulation& t);
/// Largest (larger area / smaller area) over the interior edges, 1 without interior edge.
/// Exact rationals, rounded to double at the end.
double ref_max_area_ratio(const std::vector<Point2>& pts, const RefTriangulation& t);
/// True when the lifted d is strictly below the plane through the lifted a, b, c (a, b, c not
/// collinear in the plane). Exact.
bool ref_lifted_below(const std::vector<Point2>& pts, const std::vector<double>& z, int a, int b,
                      int c, int d);
/// Number of convex interior edges of t (see the file comment). Exact.
int ref_convex_edges(const std::vector<Point2>& pts, const std::vector<double>& z,
                     const RefTriangulation& t);

enum class RefPairCombine { Sum, Max, Min };

/// A function of edge-adjacent triangles, written independently of hodt::PairMeasure: value =
/// combine over the interior edges of cost(quad), or no_edge_value without interior edge.
struct RefPairMeasure {
  std::string name;
  RefPairCombine combine = RefPairCombine::Max;
  bool maximise = false;
  double no_edge_value = 0;
  std::function<double(const std::vector<Point2>& pts, const std::vector<double>& z,
                       const RefQuad& q)>
      cost;
};
/// Value of m on t.
double ref_pair_value(const RefPairMeasure& m, const std::vector<Point2>& pts,
                      const std::vector<double>& z, const RefTriangulation& t);

/// The value of the named contract measure (min-local-minima, min-max-degree,
/// min-max-area-ratio, max-convex-edges) on t; counts as doubles. z may be empty for the
/// measures that do not need it. Throws std::invalid_argument for another name.
double ref_nd_value(const std::string& name, const std::vector<Point2>& pts,
                    const std::vector<double>& z, const RefTriangulation& t);
/// True when the named measure is maximised (max-convex-edges).
bool ref_nd_maximise(const std::string& name);
/// The four contract names, in the contract's order.
const std::vector<std::string>& ref_nd_names();

/// Largest triangle order of t.
int ref_max_order(const RefTriangulation& t);

/// Answer of the reference for one (measure, k).
struct RefOptimum {
  bool found = false;             ///< an order-k triangulation exists
  double value = 0;               ///< when found: the optimum
  std::size_t best = 0;           ///< when found: index (in triangulations()) of the first optimum
  std::size_t optimal_count = 0;  ///< when found: number of triangulations with the optimum
  std::size_t eligible = 0;       ///< number of order-k triangulations
  int lowest_order = 0;           ///< the polygon's lowest order (always filled)
};

/// The value of every triangulation of `brute` under `value` (index as triangulations()).
std::vector<double> ref_all_values(const BrutePolygon& brute,
                                   const std::function<double(const RefTriangulation&)>& value);
/// Optimum over the triangulations of order <= k (k = nullopt: all) given their values.
/// Values are compared exactly (callers compute them deterministically).
RefOptimum ref_optimum(const BrutePolygon& brute, const std::vector<double>& values, bool maximise,
                       std::optional<int> k);

/// Answer of the completion reference.
struct RefCompletion {
  bool found = false;     ///< some triangulation has every pair as an edge
  int order = 0;          ///< when found: the lowest max order of such a triangulation
  std::size_t best = 0;   ///< when found: index of the first such triangulation of that order
  std::size_t count = 0;  ///< number of triangulations that have every pair
  std::size_t optimal_count = 0;  ///< of those, how many have the lowest order
  /// Positions of the pairs that are no diagonal (outside the polygon, through a vertex, or a
  /// polygon edge or a repeat: whatever is in no triangulation as a diagonal).
  std::vector<int> not_diagonal;
  /// Positions (i < j) of two diagonals that no triangulation has together.
  std::vector<std::array<int, 2>> crossing;
};

/// Lowest-order completion of `pairs` (input indices) by enumeration.
RefCompletion ref_completion(const BrutePolygon& brute,
                             const std::vector<std::array<int, 2>>& pairs);

/// True when t has the edge {a, b}.
bool ref_has_edge(const RefTriangulation& t, int a, int b);

}  // namespace hodt::reference
