// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// \file measure.hpp
/// What to optimise. A decomposable measure is a triangle cost, a combine operator (sum, max,
/// min) and a sense (minimise or maximise); the built-ins carry the names of the command-line
/// contract (`docs/cli.md`, "Measures"), and users define their own in a few lines.

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "hodt/domain.hpp"
#include "hodt/predicates.hpp"
#include "hodt/triangulation.hpp"

namespace hodt {

/// How triangle costs combine into the value of a triangulation.
enum class Combine { Sum, Max, Min };
/// Whether the best value is the smallest or the largest.
enum class Sense { Minimize, Maximize };

/// A triangle as the measures see it: its three corners (counter-clockwise, input indices), the
/// points (and elevations, empty when the input has none), its order, and which of its edges
/// lie on the domain boundary (edge i joins corner i and corner (i + 1) % 3).
struct TriangleView {
  const std::vector<Point2>* points;
  const std::vector<double>* z;
  int a, b, c;
  int order;              ///< points strictly inside the circumcircle (-1 when unknown: only
                          ///< when the measure does not set needs_order)
  bool boundary_edge[3];  ///< edge i (corner i to corner (i + 1) % 3) on the domain boundary
  const Point2& p(int i) const {
    return (*points)[static_cast<std::size_t>(i == 0 ? a : i == 1 ? b : c)];
  }
};

/// A decomposable measure: value(T) = combine over the triangles t of T of cost(t).
/// The value must equal the contract's definition of the measure exactly when recomputed from
/// the triangles (for example min-weight counts every edge once, boundary edges included).
struct Measure {
  std::string name;
  Combine combine = Combine::Sum;
  Sense sense = Sense::Minimize;
  bool needs_z = false;      ///< elevations required (TriangleView::z non-empty)
  bool needs_order = false;  ///< cost reads TriangleView::order (solvers without an OrderK
                             ///< must then compute triangle orders, which costs time)
  std::function<double(const TriangleView&)> cost;
};

/// The built-in decomposable measure of the contract named `name` (min-weight, min-max-edge,
/// max-min-edge, max-min-angle, min-max-angle, min-max-area, max-min-area,
/// min-max-circumradius, max-min-circumradius, min-max-radius-edge, min-max-order).
/// \throws InputError for an unknown name, listing the valid ones.
const Measure& decomposable_measure(const std::string& name);

/// Names of the built-in decomposable measures, in the contract's order.
std::vector<std::string> decomposable_measure_names();

/// True when a is strictly better than b under m (NaN never is).
bool better(const Measure& m, double a, double b);

/// Combines two partial values under m (a + b, max or min).
double combine(const Measure& m, double a, double b);

/// The identity of a combine operator: 0 for Sum, -inf for Max, +inf for Min.
double identity(Combine c);
/// a + b, max(a, b) or min(a, b).
double combine(Combine c, double a, double b);
/// True when a is strictly better than b under the sense (NaN never is).
bool better(Sense s, double a, double b);

struct PairMeasure;  // nondecomposable.hpp

/// Which solver family a measure of the registry belongs to.
enum class MeasureKind {
  Decomposable,  ///< a triangle cost combined over the triangles (Theorem 1): `decomposable`
  MaxDegree,     ///< min-max-degree (Theorem 2)
  LocalMinima,   ///< min-local-minima (Theorem 3)
  Pair,          ///< a function of edge-adjacent triangles (Theorem 4): `pair`
};

/// One measure of the contract, as the solvers, the command line and the writers see it.
struct MeasureInfo {
  std::string name;  ///< the contract's name (`--measure`)
  MeasureKind kind;
  Sense sense;              ///< which way is better
  bool needs_z;             ///< elevations required
  bool integral;            ///< every value is a whole number (counts, orders, degrees)
  std::string description;  ///< one line, as `hodt triangulate --help` lists it
  const Measure* decomposable = nullptr;  ///< kind == Decomposable: the measure
  const PairMeasure* pair = nullptr;      ///< kind == Pair: the measure
};

/// Every measure of the contract, in its order (the 11 decomposable ones, then min-max-degree,
/// min-local-minima, min-max-area-ratio, max-convex-edges). The one table every part of hodt
/// reads a measure's properties from.
const std::vector<MeasureInfo>& measures();

/// The registry's entry named `name`, or nullptr.
const MeasureInfo* find_measure(std::string_view name);

/// The registry's entry named `name`. \throws InputError for an unknown name, listing the
/// valid ones.
const MeasureInfo& measure_info(std::string_view name);

/// The value of the measure m (any kind) on a triangulation of `domain`, recomputed from its
/// triangles (counts as doubles). \throws InputError as measure_value and local_minima.
double measure_value(const MeasureInfo& m, const Domain& domain, const Triangulation& t);

/// The names of measures(), comma-separated (for messages and help texts).
std::string measure_names_joined();

/// The value of measure m on a triangulation of `domain`, recomputed from its triangles:
/// combine over the triangles of cost(triangle). A triangle edge is a boundary edge when it
/// lies on one triangle only (for a simple polygon: when it is a polygon edge). Orders are
/// taken from `t.orders` when it has one entry per triangle, else computed (only when
/// m.needs_order). Triangles are visited in the given order (so equal inputs give bitwise
/// equal values). O(T log T).
/// \throws InputError if m needs z and the domain has none, or if t has no triangle.
double measure_value(const Measure& m, const Domain& domain, const Triangulation& t);

}  // namespace hodt
