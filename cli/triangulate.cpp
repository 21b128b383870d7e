// SPDX-License-Identifier: GPL-3.0-or-later
// hodt triangulate: parse the options, hodt::triangulate (which chooses the solver: see
// src/triangulate.cpp), write the result as JSON, OFF, Triangle's .ele/.node or SVG.

#include "hodt/triangulate.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>

#include "common.hpp"
#include "hodt/error.hpp"
#include "hodt/gis.hpp"
#include "hodt/measure.hpp"
#include "hodt/nondecomposable.hpp"
#include "hodt/select.hpp"
#include "hodt/triangulation.hpp"
#include "output.hpp"
#include "progress.hpp"
#include "subcommands.hpp"
#include "triangulation_output.hpp"

namespace hodt::cli {

namespace {

const MeasureInfo& find_measure_option(const std::string& name) {
  if (const MeasureInfo* m = find_measure(name)) return *m;
  throw UsageError("--measure: unknown measure '" + name +
                   "' (expected one of: " + measure_names_joined() + ")");
}

RegionSolver parse_region_solver(const std::string& s) {
  if (s == "auto") return RegionSolver::Auto;
  if (s == "enumerate") return RegionSolver::Enumerate;
  if (s == "milp") return RegionSolver::Milp;
  throw UsageError("--region-solver: unknown value '" + s + "' (expected auto, enumerate or milp)");
}

/// --time-limit: a finite non-negative number of seconds (0: none).
double parse_time_limit(const std::string& s) {
  const std::string msg =
      "--time-limit: expected a non-negative number of seconds, got '" + s + "'";
  if (s.empty() || std::isspace(static_cast<unsigned char>(s.front()))) throw UsageError(msg);
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || errno != 0 || !std::isfinite(v) || v < 0 || std::signbit(v))
    throw UsageError(msg);
  return v;
}

struct TriangulateCmd {
  Common common;
  std::string region_solver = "auto";
  std::string time_limit = "0";
  std::string k;
  std::string measure;
  std::string format;  // "" : by the extension of -o OUT for the TIN formats, else json
  double max_error = -1;
  std::size_t max_points = 0;
  std::size_t max_components = TriangulateOptions{}.max_components;
  unsigned threads = 0;

  void add(CLI::App& app) {
    auto* sub = app.add_subcommand("triangulate", "An optimal order-k triangulation for a measure");
    sub->group("Commands");
    add_input(sub, common);
    add_k(sub, k);
    sub->add_option("--measure", measure, "What to optimise (the list below)")
        ->required()
        ->type_name("M");
    sub->add_option("--format", format,
                    "json (default), off, ele, svg; gpkg, geojson, shp, fgb, ply, obj, stl, 2dm, "
                    "xml (also by the extension of OUT)")
        ->type_name("FORMAT");
    sub->add_option("--max-error", max_error,
                    "Terrain: choose the vertices first, by greedy insertion, until every input "
                    "point is within E (vertically) of their Delaunay TIN")
        ->type_name("E")
        ->check(CLI::NonNegativeNumber);
    sub->add_option("--max-points", max_points,
                    "Terrain: choose at most N vertices (with or without --max-error)")
        ->type_name("N")
        ->check(non_negative_integer());
    sub->add_option("--max-components", max_components,
                    "Point sets and polygons with points: the most components inside a region "
                    "that is enumerated (default 6); more go to the MILP (auto) or are refused "
                    "(enumerate, and the non-decomposable measures)")
        ->type_name("N")
        ->check(non_negative_integer());
    sub->add_option("--region-solver", region_solver,
                    "auto (default), enumerate or milp: how a region with components inside is "
                    "solved (decomposable measures; see below)")
        ->type_name("S");
    sub->add_option("--time-limit", time_limit,
                    "Seconds for the MILP solves (default 0: none); when reached the answer is "
                    "the best found, with \"optimal\":false and its bound")
        ->type_name("SEC");
    sub->add_option("--threads", threads,
                    "Threads for the order-k structure and the regions (default 0: all cores; "
                    "the result does not depend on it)")
        ->type_name("T")
        ->check(non_negative_integer());
    add_io_options(sub, common);
    std::string table;
    for (const MeasureInfo& m : measures())
      table += "  " + m.name + std::string(std::max<std::size_t>(22 - m.name.size(), 1), ' ') +
               m.description + "\n";
    sub->footer(
        std::string() +
        "Computes an optimal order-k triangulation of a simple polygon: among the "
        "triangulations\nwhose triangles each have at most k input points strictly inside "
        "their circumcircle,\none that is best for the measure M (min-: smallest value, max-: "
        "largest). K = inf\nputs no limit on the order (every triangulation of the polygon). "
        "The dynamic programs\nof Silveira & van Kreveld take, after the order-k structure, "
        "O(k^2 n) for the\ndecomposable measures and min-local-minima (Theorems 1, 3), "
        "O(k^3 n) for the measures\nof adjacent triangles (Theorem 4), O(k^2 n D log n) for "
        "min-max-degree (D the\ndegree found); K = inf takes O(n^3) (decomposable) or builds "
        "the structure for\nk = n - 3 for the others (seconds at 1000 vertices).\n\n"
        "Measures (min-/max- say which way is better):\n" +
        table +
        "  Elevations (z) come from the first vertex attribute of a .poly; the SVG of a\n"
        "  measure that needs z marks the local minima (red).\n\n" +
        kFormatsHelp +
        "Domains: a simple polygon (.poly); a polygon with points, segments and holes inside\n"
        "(each face of the segments solved on its own, holes left out; the components inside\n"
        "a face are joined to its boundary by every combination of candidate edges, at most\n"
        "--max-components of them per face); a point set (.xyz, .node, ...: its convex hull,\n"
        "cut by the fixed order-k edges into regions solved in parallel and joined). On the\n"
        "last two, K = inf is k = n - 3 (no triangle has more points inside; few edges are\n"
        "fixed then, so only small inputs stay within --max-components). Every measure is\n"
        "solved exactly there. The regions share the vertices and edges on their sides, which\n"
        "couples them for min-max-degree and min-local-minima (vertices) and for the measures\n"
        "of adjacent triangles (the edges between regions): each region is first solved on a\n"
        "relaxation that bounds the optimum, then improved region by region; when that bound\n"
        "does not prove the answer, all regions are solved together as one 0/1 program (CBC).\n"
        "The JSON has \"optimal\":true; only when --time-limit stops that program it has\n"
        "\"optimal\":false and \"lower_bound\":B (the optimum lies between B and the value),\n"
        "for a maximised measure \"upper_bound\":B (the optimum is at most B).\n\n"
        "Output (--format):\n"
        "  json  (default) {\"k\":K,\"measure\":M,\"value\":V,\"vertices\":[[x,y] or "
        "[x,y,z],...],\n"
        "        \"triangles\":[[a,b,c],...],\"orders\":[...],\"max_order\":m}: triangles\n"
        "        counter-clockwise, orders[i] the order of triangle i; K = inf writes "
        "\"k\":\"inf\"\n"
        "  off   OFF mesh: the vertices 'x y z' (z = 0 without elevations), faces '3 a b c'\n"
        "  ele   Triangle's .ele written to OUT (-o required), with the matching .node beside\n"
        "        it (OUT with the extension .node); both numbered from 0\n"
        "  svg   a picture: triangles shaded by order (order 0 white, higher orders darker),\n"
        "        the boundary heavy, a legend with k, the measure and its value\n"
        "Exit 3 when the polygon has no order-k triangulation; stderr then names the lowest\n"
        "order that has one, and nothing is written.\n\n"
        "Example:\n"
        "  hodt triangulate polygon.poly --k 2 --measure min-weight -o polygon-k2.json\n"
        "  hodt triangulate polygon.poly --k 2 --measure max-min-angle --format svg -o k2.svg\n");
  }

  void run() const {
    const KArg karg = parse_k(k);
    std::string format = this->format;
    if (format.empty()) format = tin_format_of_path(common.output);
    if (format.empty()) format = "json";
    check_triangulation_format(format, common.output);
    const MeasureInfo& m = find_measure_option(measure);
    const bool selecting = max_error >= 0 || max_points > 0;
    if (!std::isfinite(max_error) && max_error >= 0)
      throw UsageError("--max-error: expected a finite number");
    const RegionSolver rs = parse_region_solver(region_solver);
    const double seconds = parse_time_limit(time_limit);

    StageProgress progress;
    Domain input = load(common, triangulation_outputs(format, common.output), {});
    progress.read_done(input.size());
    // Terrain: the vertices chosen by error first (the JSON's "selection").
    Json extra = input_json(common);
    std::vector<int> chosen;
    Domain domain;
    if (selecting) {
      if (!input.is_point_set())
        throw UsageError("--max-error/--max-points: " + common.input + " is not a point set");
      if (!input.has_z())
        throw UsageError("--max-error/--max-points: " + common.input + " has no elevations (z)");
      progress.begin("selection");
      SelectionOptions so;
      so.max_error = max_error;
      so.max_points = max_points;
      Selection sel = select_points(input, so);
      progress.end();
      std::vector<Point2> pts;
      std::vector<double> z;
      for (int i : sel.chosen) {
        pts.push_back(input.point(i));
        z.push_back(input.z()[static_cast<std::size_t>(i)]);
      }
      extra["selection"] = {{"chosen", sel.chosen.size()},
                            {"input_points", input.size()},
                            {"max_error_delaunay", sel.max_error_delaunay},
                            {"max_error", nullptr}};
      chosen = std::move(sel.chosen);
      domain = Domain::point_set(std::move(pts), std::move(z));
    } else {
      domain = std::move(input);
    }
    if (m.needs_z && !domain.has_z())
      throw UsageError("--measure: '" + m.name + "' needs elevations (z) and " + common.input +
                       " has none");

    if (karg.inf && m.kind == MeasureKind::Decomposable && !domain.is_simple_polygon() &&
        rs != RegionSolver::Enumerate && domain.size() > kNoLimitMaxPoints)
      throw UsageError("--k inf: " + common.input + " has " + std::to_string(domain.size()) +
                       " points; the exact solve with no order limit (the minimum-weight "
                       "triangulation problem is NP-hard) is limited to " +
                       std::to_string(kNoLimitMaxPoints) + " points: give a finite --k");
    TriangulateOptions opt;
    opt.threads = threads;
    opt.max_components = max_components;
    opt.region_solver = rs;
    opt.time_limit = seconds;
    if (progress.on()) opt.progress = progress.callback();
    opt.milp_progress = progress.milp_callback();
    const TriangulateResult r = triangulate(domain, karg.inf ? kNoLimit : karg.value, m.name, opt);
    progress.end();
    if (r.status == TriangulateStatus::TooManyComponents) {
      std::string walk;
      for (std::size_t i = 0; i < r.culprit_boundary.size() && i < 8; ++i)
        walk += (i ? " " : "") + std::to_string(r.culprit_boundary[i]);
      if (r.culprit_boundary.size() > 8) walk += " ...";
      throw UsageError("a region of " + common.input + " (boundary " + walk + ") has " +
                       std::to_string(r.culprit_components) +
                       " components inside, more than --max-components " +
                       std::to_string(max_components) +
                       " (the work grows like O(k)^components); raise --max-components or "
                       "lower --k");
    }
    if (r.status == TriangulateStatus::NoTriangulation) {
      std::string lowest = r.lowest_order ? std::to_string(*r.lowest_order) : "unknown";
      throw NoTriangulationError("no order-" + karg.text() + " triangulation of " + common.input +
                                 " exists; the lowest order with one is " + lowest);
    }
    if (r.status == TriangulateStatus::Stopped)
      throw UsageError("--time-limit " + time_limit +
                       " reached before a triangulation of every "
                       "region of " +
                       common.input + " was found; raise --time-limit");
    if (r.status != TriangulateStatus::Found)
      throw InternalError("hodt triangulate: the run ended without a result");
    if (!r.optimal)
      std::cerr << "hodt: note: --time-limit " << time_limit << " reached: the value "
                << exact_number(r.value) << " is not proven optimal; the optimum is at "
                << (r.bound_is_upper ? "most " : "least ") << exact_number(*r.bound) << "\n";
    // A value beyond the doubles (lengths or areas of points near 1e308) cannot be written.
    if (!std::isfinite(r.value))
      throw InputError(common.input + ": the " + m.name + " value of its triangulation, " +
                       exact_number(r.value) +
                       ", is beyond the range of doubles: the coordinates are too large for this "
                       "measure");

    TriangulateInfo info{karg.json(),
                         karg.text(),
                         m.name,
                         r.value,
                         std::filesystem::path(common.input).filename().string(),
                         {},
                         {},
                         {},
                         r.bound};
    info.bound_is_upper = r.bound_is_upper;
    info.optimal = r.optimal;
    if (m.needs_z) info.marked = local_minima(domain, r.triangulation);
    info.crs = common.read_info.crs;
    if (selecting) {
      progress.begin("error of the returned TIN");
      extra["selection"]["max_error"] = max_vertical_error(input, chosen, r.triangulation);
      progress.end();
    }
    info.extra = std::move(extra);
    progress.begin("write");
    write_triangulation(format, common, domain, r.triangulation, info,
                        "hodt triangulate " + common.input + " --k " + karg.text() + " --measure " +
                            m.name + ": value " + exact_number(r.value));
    progress.end();
  }
};

}  // namespace

void add_triangulate_command(CLI::App& app) {
  auto cmd = std::make_shared<TriangulateCmd>();
  cmd->add(app);
  // The callback owns the command, whose members the options write to.
  app.get_subcommand("triangulate")->callback([cmd] { cmd->run(); });
}

}  // namespace hodt::cli
