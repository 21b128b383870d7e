// SPDX-License-Identifier: GPL-3.0-or-later
// hodt triangulate: parse the options, hodt::triangulate (which chooses the solver: see
// src/triangulate.cpp), write the result as JSON, OFF, Triangle's .ele/.node or SVG.

#include "hodt/triangulate.hpp"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include "common.hpp"
#include "help_text.hpp"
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
    sub->add_option("--format", format, triangulate_help::kFormat)->type_name("FORMAT");
    sub->add_option("--max-error", max_error, triangulate_help::kMaxError)
        ->type_name("E")
        ->check(CLI::NonNegativeNumber);
    sub->add_option("--max-points", max_points, triangulate_help::kMaxPoints)
        ->type_name("N")
        ->check(non_negative_integer());
    sub->add_option("--max-components", max_components, triangulate_help::kMaxComponents)
        ->type_name("N")
        ->check(non_negative_integer());
    sub->add_option("--region-solver", region_solver, triangulate_help::kRegionSolver)
        ->type_name("S");
    sub->add_option("--time-limit", time_limit, triangulate_help::kTimeLimit)->type_name("SEC");
    sub->add_option("--threads", threads, triangulate_help::kThreads)
        ->type_name("T")
        ->check(non_negative_integer());
    add_io_options(sub, common);
    sub->footer(triangulate_help_footer());
  }

  void run() const {
    const KArg karg = parse_k(k);
    std::string format = this->format;
    if (format.empty()) format = tin_format_of_path(common.output);
    if (format.empty()) format = "json";
    check_triangulation_format(format, common.output);
    const MeasureInfo& m = parse_measure(measure);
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
    SelectedDomain sel;
    if (selecting) {
      if (!input.is_point_set())
        throw UsageError("--max-error/--max-points: " + common.input + " is not a point set");
      if (!input.has_z())
        throw UsageError("--max-error/--max-points: " + common.input + " has no elevations (z)");
      progress.begin("selection");
      sel = select_domain(input, {max_error, max_points});
      progress.end();
      extra["selection"] = {{"chosen", sel.selection.chosen.size()},
                            {"input_points", input.size()},
                            {"max_error_delaunay", sel.selection.max_error_delaunay},
                            {"max_error", nullptr}};
    } else {
      sel.domain = std::move(input);
    }
    const Domain& domain = sel.domain;
    if (m.needs_z && !domain.has_z())
      throw UsageError("--measure: '" + m.name + "' needs elevations (z) and " + common.input +
                       " has none");
    const int kk = karg.inf ? kNoLimit : karg.value;
    if (beyond_no_limit_size(domain, kk, m.kind, rs))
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
    const TriangulateResult r = triangulate(domain, kk, m.name, opt);
    progress.end();
    throw_unless_found(r, common.input, karg.text(), max_components, time_limit);
    if (!r.optimal) note_not_optimal(r);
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
      extra["selection"]["max_error"] =
          max_vertical_error(input, sel.selection.chosen, r.triangulation);
      progress.end();
    }
    info.extra = std::move(extra);
    progress.begin("write");
    write_triangulation(format, common, domain, r.triangulation, info,
                        "hodt triangulate " + common.input + " --k " + karg.text() + " --measure " +
                            m.name + ": value " + exact_number(r.value));
    progress.end();
  }

  /// The stderr note of a value that --time-limit left not proven optimal, with its bound.
  void note_not_optimal(const TriangulateResult& r) const {
    std::cerr << "hodt: note: --time-limit " << time_limit << " reached: the value "
              << exact_number(r.value) << " is not proven optimal; the optimum is at "
              << (r.bound_is_upper ? "most " : "least ") << exact_number(*r.bound) << "\n";
  }
};

}  // namespace

void add_triangulate_command(CLI::App& app) {
  add_command<TriangulateCmd>(app, "triangulate");
}

}  // namespace hodt::cli
