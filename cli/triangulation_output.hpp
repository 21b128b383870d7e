// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// \file triangulation_output.hpp
/// The result of `hodt triangulate` and `hodt complete` written to -o: JSON (the contract's
/// object), OFF and Triangle's .ele/.node pair through the library's writers
/// (hodt/triangulation_io.hpp), and an SVG picture with the triangles shaded by order.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "common.hpp"
#include "hodt/domain.hpp"
#include "hodt/triangulate.hpp"
#include "hodt/triangulation.hpp"
#include "hodt/triangulation_io.hpp"
#include "output.hpp"

namespace hodt::cli {

/// What is written besides the triangulation itself.
struct TriangulateInfo {
  Json k;                   ///< the --k value (an integer or "inf")
  std::string k_text;       ///< the same as text
  std::string measure;      ///< the measure's name
  double value = 0;         ///< the measure's value of the triangulation
  std::string input_name;   ///< the input file as given (for the SVG's title)
  std::vector<int> marked;  ///< vertices the SVG marks as local minima (terrain measures)
  std::string title;        ///< the SVG's title when not the default "Optimal order-k ..."
  std::vector<std::array<int, 2>> given;  ///< edges the SVG draws as given (hodt complete)
  /// When the solver could not prove `value` optimal: the bound it proved on the optimum
  /// (JSON "optimal":false and "lower_bound", or "upper_bound" when `bound_is_upper`; the SVG
  /// legend says "optimum >= ..." or "optimum <= ...").
  std::optional<double> lower_bound;
  /// The bound is from above (a maximised measure: max-convex-edges).
  bool bound_is_upper = false;
  /// JSON "optimal":true when there is no bound (hodt triangulate's answers).
  bool optimal = false;
  /// Fields written after the contract's ones ("crs", "merged_duplicates", "selection").
  Json extra = Json::object();
  /// The CRS (WKT) of the TIN formats' outputs, "" when unknown.
  std::string crs{};
};

/// An SVG picture: the triangles shaded by order (order 0 white, higher orders darker greys),
/// the triangle edges thin, the domain boundary heavy, vertex dots and index labels when there
/// are few vertices, a title, and a legend with the order shades, k, the measure and its value.
std::string triangulation_svg(const Domain& d, const Triangulation& t, const TriangulateInfo& info);

/// Checks --format (json, off, ele or svg) against -o before any work is done: ele writes two
/// files and needs -o OUT, whose .node sibling must be another file. \throws UsageError
void check_triangulation_format(const std::string& format, const std::string& output);

/// The files written for `format` and -o `output`: `output`, and for ele first the .node
/// beside it.
std::vector<std::string> triangulation_outputs(const std::string& format,
                                               const std::string& output);

/// Writes t in `format` to c.output (stdout when empty or "-"); ele also writes the .node
/// beside it. `what` is the one-line comment of .ele/.node files. Both files or neither, each
/// whole.
void write_triangulation(const std::string& format, const Common& c, const Domain& d,
                         const Triangulation& t, const TriangulateInfo& info,
                         const std::string& what);

/// `hodt triangulate`'s end for every status but Found: TooManyComponents (naming the region's
/// boundary and --max-components) and Stopped (--time-limit) throw UsageError (exit 2),
/// NoTriangulation throws NoTriangulationError (exit 3, naming the lowest order), anything else
/// InternalError. `input`, `k_text`, `max_components` and `time_limit` as given on the command
/// line, for the messages (docs/cli.md).
void throw_unless_found(const TriangulateResult& r, const std::string& input,
                        const std::string& k_text, std::size_t max_components,
                        const std::string& time_limit);

}  // namespace hodt::cli
