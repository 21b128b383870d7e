// hodt triangulate: an optimal order-k triangulation of a simple polygon for a decomposable
// measure (Silveira & van Kreveld, Theorem 1; k = inf: Klincsek's dynamic program), written as
// JSON, OFF, Triangle's .ele/.node or SVG.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "common.hpp"
#include "hodt/error.hpp"
#include "hodt/measure.hpp"
#include "hodt/order_k.hpp"
#include "hodt/solve.hpp"
#include "hodt/triangulation.hpp"
#include "output.hpp"
#include "subcommands.hpp"
#include "triangulation_output.hpp"

namespace hodt::cli {

namespace {

/// Measures of the contract that are not decomposable (later versions).
const char* const kLaterMeasures[] = {"min-max-degree", "min-local-minima", "min-max-area-ratio",
                                      "max-convex-edges"};

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

const Measure& find_measure(const std::string& name) {
  const auto names = decomposable_measure_names();
  if (std::find(names.begin(), names.end(), name) != names.end()) return decomposable_measure(name);
  for (const char* later : kLaterMeasures)
    if (name == later)
      throw UsageError("--measure: '" + name +
                       "' is not implemented yet (available: " + joined(names) + ")");
  throw UsageError("--measure: unknown measure '" + name + "' (expected one of: " + joined(names) +
                   ")");
}

/// Stage lines on stderr for large inputs, only when stderr is a terminal.
class Progress {
 public:
  static constexpr std::size_t kLargeInput = 100000;
  Progress() : terminal_(isatty(STDERR_FILENO) == 1), t0_(Clock::now()) {}
  /// After reading: turns progress on for a large input and reports the read stage.
  void read_done(std::size_t n) {
    on_ = terminal_ && n > kLargeInput;
    if (on_) std::cerr << "hodt: read " << n << " vertices (" << seconds() << " s)\n";
  }
  void begin(const std::string& stage) {
    if (!on_) return;
    t0_ = Clock::now();
    std::cerr << "hodt: " << stage << " ..." << std::flush;
  }
  void end() {
    if (on_) std::cerr << " " << seconds() << " s\n";
  }

 private:
  using Clock = std::chrono::steady_clock;
  std::string seconds() const {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f",
                  std::chrono::duration<double>(Clock::now() - t0_).count());
    return buf;
  }
  bool terminal_;
  bool on_ = false;
  Clock::time_point t0_;
};

/// Debug builds: the result must triangulate the domain, keep to order k and have the value
/// the solver reports.
void check_result(const Domain& d, const SolveResult& r, const Measure& m, const KArg& k) {
#if defined(HODT_ENABLE_ASSERTS) || !defined(NDEBUG)
  try {
    validate_triangulation(d, r.triangulation.triangles);
  } catch (const InputError& e) {
    throw InternalError(std::string("the solver's triangulation is invalid: ") + e.what());
  }
  if (!k.inf && r.triangulation.max_order > k.value)
    throw InternalError("the solver's triangulation has order " +
                        std::to_string(r.triangulation.max_order) + " > k = " + k.text());
  const double v = measure_value(m, d, r.triangulation);
  // Sums are added in another order by the solver: equal up to rounding.
  const double tol = m.combine == Combine::Sum ? 1e-9 * std::max(1.0, std::fabs(v)) : 0.0;
  if (!(std::fabs(v - r.value) <= tol))
    throw InternalError("the solver reports the value " + exact_number(r.value) + " but its " +
                        "triangulation has " + exact_number(v));
#else
  (void)d, (void)r, (void)m, (void)k;
#endif
}

struct TriangulateCmd {
  Common common;
  std::string k;
  std::string measure;
  std::string format = "json";

  void add(CLI::App& app) {
    auto* sub = app.add_subcommand("triangulate", "An optimal order-k triangulation for a measure");
    sub->group("Commands");
    add_input(sub, common);
    add_k(sub, k);
    sub->add_option("--measure", measure, "What to optimise (the list below)")
        ->required()
        ->type_name("M");
    sub->add_option("--format", format, "json (default), off, ele or svg")->type_name("FORMAT");
    add_io_options(sub, common);
    std::string measures;
    for (const auto& [name, line] : std::vector<std::pair<std::string, std::string>>{
             {"min-weight", "the total length of all edges (boundary edges included)"},
             {"min-max-edge", "the longest edge"},
             {"max-min-edge", "the shortest edge"},
             {"max-min-angle", "the smallest interior angle (degrees)"},
             {"min-max-angle", "the largest interior angle (degrees)"},
             {"min-max-area", "the largest triangle area"},
             {"max-min-area", "the smallest triangle area"},
             {"min-max-circumradius", "the largest circumradius"},
             {"max-min-circumradius", "the smallest circumradius"},
             {"min-max-radius-edge", "the largest circumradius / shortest edge of a triangle"},
             {"min-max-order", "the largest triangle order (--k is an upper bound)"}}) {
      measures +=
          "  " + name + std::string(std::max<std::size_t>(22 - name.size(), 1), ' ') + line + "\n";
    }
    sub->footer(
        std::string() +
        "Computes an optimal order-k triangulation of a simple polygon: among the "
        "triangulations\nwhose triangles each have at most k input points strictly inside "
        "their circumcircle,\none that is best for the measure M (min-: smallest value, max-: "
        "largest). K = inf\nputs no limit on the order (every triangulation of the polygon). "
        "The dynamic program\nof Silveira & van Kreveld (Theorem 1) takes O(k^2 n) after the "
        "order-k structure;\nK = inf takes O(n^3).\n\n"
        "Measures (min-/max- say which way is better):\n" +
        measures +
        "  (min-max-degree, min-local-minima, min-max-area-ratio and max-convex-edges are\n"
        "  not implemented yet.)\n\n" +
        kFormatsHelp +
        "This version triangulates simple polygons: a .poly whose segments form one boundary\n"
        "cycle through all its vertices (no points, segments or holes inside).\n\n"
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
    if (format != "json" && format != "off" && format != "ele" && format != "svg")
      throw UsageError("--format: unknown format '" + format +
                       "' (expected json, off, ele or svg)");
    const bool to_stdout = common.output.empty() || common.output == "-";
    std::string node_path;
    if (format == "ele") {
      if (to_stdout)
        throw UsageError("--format ele writes two files (.ele and .node): it needs -o OUT");
      node_path = std::filesystem::path(common.output).replace_extension(".node").string();
      if (node_path == common.output)
        throw UsageError("-o: with --format ele OUT is the .ele file; '" + common.output +
                         "' would be overwritten by the .node file");
    }
    const Measure& m = find_measure(measure);

    Progress progress;
    const Domain domain = load(common);
    progress.read_done(domain.size());
    if (!domain.is_simple_polygon())
      throw UsageError(
          "triangulate: point sets and polygons with points inside come with a later version");
    if (m.needs_z && !domain.has_z())
      throw UsageError("--measure: '" + m.name + "' needs elevations (z) and " + common.input +
                       " has none");

    SolveResult r;
    if (karg.inf) {
      progress.begin("DP (no order limit)");
      r = solve_polygon_unrestricted(domain, m);
      progress.end();
    } else {
      progress.begin("OrderK (k = " + karg.text() + ")");
      const OrderK ok(domain.points(), karg.value);
      progress.end();
      progress.begin("DP");
      r = solve_polygon(domain, ok, karg.value, m);
      progress.end();
      if (!r.found && !r.lowest_order) {
        const OrderK all(domain.points(), static_cast<int>(domain.size()));
        r.lowest_order = lowest_order(domain, all);
      }
    }
    if (!r.found) {
      std::string lowest = r.lowest_order ? std::to_string(*r.lowest_order) : "unknown";
      throw NoTriangulationError("no order-" + karg.text() + " triangulation of " + common.input +
                                 " exists; the lowest order with one is " + lowest);
    }
    check_result(domain, r, m, karg);

    const TriangulateInfo info{karg.json(), karg.text(), m.name, r.value,
                               std::filesystem::path(common.input).filename().string()};
    progress.begin("write");
    if (format == "json") {
      write_output(json_text(triangulation_json(domain, r.triangulation, info), common.pretty),
                   common.output);
    } else if (format == "off") {
      write_output(triangulation_off(domain, r.triangulation), common.output);
    } else if (format == "svg") {
      write_output(triangulation_svg(domain, r.triangulation, info), common.output);
    } else {
      const std::string what = "hodt triangulate " + common.input + " --k " + karg.text() +
                               " --measure " + m.name + ": value " + exact_number(r.value);
      write_output(domain_node(domain, what), node_path);
      write_output(triangulation_ele(r.triangulation, what), common.output);
    }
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
