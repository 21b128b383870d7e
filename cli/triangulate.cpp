// hodt triangulate: an optimal order-k triangulation of a simple polygon for a measure of the
// contract (Silveira & van Kreveld: decomposable ones by Theorem 1, k = inf by Klincsek's
// dynamic program; min-max-degree, min-local-minima and the measures of edge-adjacent
// triangles by Theorems 2-4), written as JSON, OFF, Triangle's .ele/.node or SVG.
#include <tbb/global_control.h>
#include <tbb/task_arena.h>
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
#include "hodt/nondecomposable.hpp"
#include "hodt/order_k.hpp"
#include "hodt/solve.hpp"
#include "hodt/solve_domain.hpp"
#include "hodt/triangulation.hpp"
#include "output.hpp"
#include "subcommands.hpp"
#include "triangulation_output.hpp"

namespace hodt::cli {

namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

/// A measure of the contract: decomposable (`dec` set) or not.
struct ChosenMeasure {
  std::string name;
  const Measure* dec = nullptr;
  bool needs_z = false;
};

ChosenMeasure find_measure(const std::string& name) {
  const auto names = decomposable_measure_names();
  if (std::find(names.begin(), names.end(), name) != names.end()) {
    const Measure& m = decomposable_measure(name);
    return {name, &m, m.needs_z};
  }
  const auto nd = nondecomposable_measure_names();
  if (std::find(nd.begin(), nd.end(), name) != nd.end())
    return {name, nullptr, nondecomposable_needs_z(name)};
  auto all = names;
  all.insert(all.end(), nd.begin(), nd.end());
  throw UsageError("--measure: unknown measure '" + name + "' (expected one of: " + joined(all) +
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
    stage_ = "hodt: " + stage;
    std::cerr << stage_ << " ..." << std::flush;
  }
  void end() {
    if (!on_) return;
    if (bar_) std::cerr << "\r\033[K" << stage_ << " done";
    bar_ = false;
    std::cerr << " " << seconds() << " s\n";
  }
  bool on() const { return on_; }
  /// A bar for the current stage (redrawn in place, at most every 1/10 s).
  void bar(std::size_t done, std::size_t all) {
    if (!on_ || all == 0) return;
    const auto now = Clock::now();
    if (bar_ && done < all && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    bar_ = true;
    const int width = 30;
    const int filled = static_cast<int>(width * static_cast<double>(done) / static_cast<double>(all));
    std::cerr << "\r" << stage_ << " [" << std::string(static_cast<std::size_t>(filled), '#')
              << std::string(static_cast<std::size_t>(width - filled), '.') << "] " << done << "/"
              << all << std::flush;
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
  bool bar_ = false;
  std::string stage_;
  Clock::time_point t0_, last_;
};

/// Debug builds: the result must triangulate the domain, keep to order k and have the value
/// the solver reports.
void check_result(const Domain& d, const SolveResult& r, const ChosenMeasure& m, const KArg& k) {
#if defined(HODT_ENABLE_ASSERTS) || !defined(NDEBUG)
  try {
    validate_triangulation(d, r.triangulation.triangles);
  } catch (const InputError& e) {
    throw InternalError(std::string("the solver's triangulation is invalid: ") + e.what());
  }
  if (!k.inf && r.triangulation.max_order > k.value)
    throw InternalError("the solver's triangulation has order " +
                        std::to_string(r.triangulation.max_order) + " > k = " + k.text());
  const double v = m.dec ? measure_value(*m.dec, d, r.triangulation)
                         : nondecomposable_value(m.name, d, r.triangulation);
  // Sums are added in another order by the solver: equal up to rounding.
  const double tol =
      m.dec && m.dec->combine == Combine::Sum ? 1e-9 * std::max(1.0, std::fabs(v)) : 0.0;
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
  std::size_t max_components = DomainSolveOptions{}.max_components;
  unsigned threads = 0;

  void add(CLI::App& app) {
    auto* sub = app.add_subcommand("triangulate", "An optimal order-k triangulation for a measure");
    sub->group("Commands");
    add_input(sub, common);
    add_k(sub, k);
    sub->add_option("--measure", measure, "What to optimise (the list below)")
        ->required()
        ->type_name("M");
    sub->add_option("--format", format, "json (default), off, ele or svg")->type_name("FORMAT");
    sub->add_option("--max-components", max_components,
                    "Point sets and polygons with points: refuse a region with more components "
                    "inside (default 6)")
        ->type_name("N")
        ->check(non_negative_integer());
    sub->add_option("--threads", threads,
                    "Threads for the order-k structure and the regions (default 0: all cores; "
                    "the result does not depend on it)")
        ->type_name("T")
        ->check(non_negative_integer());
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
             {"min-max-order", "the largest triangle order (--k is an upper bound)"},
             {"min-max-degree", "the largest vertex degree (not decomposable)"},
             {"min-local-minima", "vertices whose every neighbour is strictly higher (needs z)"},
             {"min-max-area-ratio", "the largest larger/smaller area of two adjacent triangles"},
             {"max-convex-edges", "interior edges where the lifted surface is convex (needs z)"}}) {
      measures +=
          "  " + name + std::string(std::max<std::size_t>(22 - name.size(), 1), ' ') + line + "\n";
    }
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
        measures +
        "  Elevations (z) come from the first vertex attribute of a .poly; the SVG of a\n"
        "  measure that needs z marks the local minima (red).\n\n" +
        kFormatsHelp +
        "Domains: a simple polygon (.poly); a polygon with points, segments and holes inside\n"
        "(each face of the segments solved on its own, holes left out; the components inside\n"
        "a face are joined to its boundary by every combination of candidate edges, at most\n"
        "--max-components of them per face); a point set (.xyz, .node, ...: its convex hull,\n"
        "cut by the fixed order-k edges into regions solved in parallel and joined). On the\n"
        "last two, K = inf is k = n - 3 (no triangle has more points inside; few edges are\n"
        "fixed then, so only small inputs stay within --max-components), the decomposable\n"
        "measures exactly, and the others with a\n"
        "proven bound: the regions share the vertices and edges on their sides, which couples\n"
        "them for min-max-degree and min-local-minima (vertices) and for the measures of\n"
        "adjacent triangles (the edges between regions), so each region is solved on a\n"
        "relaxation that bounds the optimum (from below; max-convex-edges from above), then\n"
        "improved region by region with the others fixed. The answer is a valid order-k\n"
        "triangulation with its exact value; when it is not proven optimal, stderr says so and\n"
        "the JSON has \"optimal\":false and \"lower_bound\":B (the optimum lies between B and\n"
        "the value), for max-convex-edges \"upper_bound\":B (the optimum is at most B).\n\n"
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
    // Every parallel step (reading, the structure, the regions, writing) on --threads threads
    // (at most as many as the process may use: more would only make oneTBB warn).
    if (threads == 0) return run_on_threads();
    const std::size_t limit =
        tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
    tbb::task_arena arena(
        static_cast<int>(std::min<std::size_t>(threads, std::max<std::size_t>(limit, 1))));
    arena.execute([&] { run_on_threads(); });
  }

  void run_on_threads() const {
    const KArg karg = parse_k(k);
    check_triangulation_format(format, common.output);
    const ChosenMeasure m = find_measure(measure);

    Progress progress;
    const Domain domain = load(common, triangulation_outputs(format, common.output), {});
    progress.read_done(domain.size());
    if (m.needs_z && !domain.has_z())
      throw UsageError("--measure: '" + m.name + "' needs elevations (z) and " + common.input +
                       " has none");

    SolveResult r;
    const int n = static_cast<int>(domain.size());
    if (!domain.is_simple_polygon()) {
      std::optional<double> bound;
      r = solve_general(domain, m, karg, progress, bound);
      finish(domain, r, m, karg, progress, bound);
      return;
    }
    // No order limit for a non-decomposable measure builds the polygon's structure for
    // k = n - 3 (every triangle of the polygon; its own pairs only, see polygon_order_k): about
    // 0.3 s at 450 vertices, 1.7 s at 1000, 9 s at 2000 for min-max-degree (2026-12-17).
    if (karg.inf && m.dec) {
      progress.begin("DP (no order limit)");
      r = solve_polygon_unrestricted(domain, *m.dec);
      progress.end();
    } else {
      // No order limit for a non-decomposable measure: every triangle has order <= n - 3.
      const int kk = karg.inf ? std::max(0, n - 3) : karg.value;
      // Only the polygon's own pairs (its root edge and diagonals): what the DPs read.
      progress.begin("OrderK (k = " + std::to_string(kk) + ")");
      const OrderK ok = polygon_order_k(domain, kk, threads);
      progress.end();
      progress.begin("DP");
      r = m.dec ? solve_polygon(domain, ok, kk, *m.dec) : solve_polygon_by_name(domain, ok, kk, m.name);
      progress.end();
      if (!r.found && !r.lowest_order) {
        const OrderK all = polygon_order_k(domain, n, threads);
        r.lowest_order = lowest_order(domain, all);
      }
    }
    finish(domain, r, m, karg, progress);
  }

  /// A point set or a polygon with components inside: decomposable measures exactly, the
  /// non-decomposable ones with a proven bound (`bound` is set when the value is not proven
  /// optimal).
  SolveResult solve_general(const Domain& domain, const ChosenMeasure& m, const KArg& karg,
                            Progress& progress, std::optional<double>& bound) const {
    const std::string what = domain.is_point_set() ? "point sets" : "polygons with points inside";
    // No order limit: every triangle has order <= n - 3.
    const int k = karg.inf ? std::max(0, static_cast<int>(domain.size()) - 3) : karg.value;
    progress.begin("OrderK (k = " + std::to_string(k) + ")");
    const OrderK ok(domain.points(), k, threads);
    progress.end();
    DomainSolveOptions opt;
    opt.max_components = max_components;
    opt.threads = threads;
    if (progress.on()) {
      progress.begin("regions");
      opt.progress = [&progress](std::size_t done, std::size_t all) { progress.bar(done, all); };
    }
    DomainSolveResult d = m.dec ? solve_domain(domain, ok, k, *m.dec, opt)
                                : solve_domain_nondecomposable(domain, ok, k, m.name, opt);
    progress.end();
    if (d.status == DomainSolveResult::Status::TooManyComponents) {
      std::string walk;
      for (std::size_t i = 0; i < d.culprit_boundary.size() && i < 8; ++i)
        walk += (i ? " " : "") + std::to_string(d.culprit_boundary[i]);
      if (d.culprit_boundary.size() > 8) walk += " ...";
      throw UsageError("a region of " + common.input + " (boundary " + walk + ") has " +
                       std::to_string(d.culprit_components) +
                       " components inside, more than --max-components " +
                       std::to_string(max_components) +
                       " (the work grows like O(k)^components); raise --max-components or "
                       "lower --k");
    }
    if (d.status == DomainSolveResult::Status::Found && !d.proven_optimal) {
      // For a maximised measure the bound is from above.
      const bool up = !m.dec && nondecomposable_sense(m.name) == Sense::Maximize;
      const bool pairs = m.name != "min-max-degree" && m.name != "min-local-minima";
      bound = d.lower_bound;
      std::cerr << "hodt: note: " << m.name << " on " << what << ": the value "
                << exact_number(d.result.value) << " is not proven optimal; the optimum is at "
                << (up ? "most " : "least ") << exact_number(d.lower_bound) << " (the regions share "
                << (pairs ? "edges" : "vertices") << "; see --help)\n";
    }
    SolveResult r = std::move(d.result);
    return r;
  }

  void finish(const Domain& domain, const SolveResult& r, const ChosenMeasure& m,
              const KArg& karg, Progress& progress,
              std::optional<double> bound = std::nullopt) const {
    if (!r.found) {
      std::string lowest = r.lowest_order ? std::to_string(*r.lowest_order) : "unknown";
      throw NoTriangulationError("no order-" + karg.text() + " triangulation of " + common.input +
                                 " exists; the lowest order with one is " + lowest);
    }
    // A value beyond the doubles (lengths or areas of points near 1e308) cannot be written.
    if (!std::isfinite(r.value))
      throw InputError(common.input + ": the " + m.name + " value of its triangulation, " +
                       exact_number(r.value) +
                       ", is beyond the range of doubles: the coordinates are too large for this "
                       "measure");
    check_result(domain, r, m, karg);

    TriangulateInfo info{karg.json(), karg.text(), m.name, r.value,
                         std::filesystem::path(common.input).filename().string(), {}, {}, {},
                         bound};
    info.bound_is_upper = !m.dec && nondecomposable_sense(m.name) == Sense::Maximize;
    if (m.needs_z) info.marked = local_minima(domain, r.triangulation);
    progress.begin("write");
    write_triangulation(format, common, domain, r.triangulation, info,
                        "hodt triangulate " + common.input + " --k " + karg.text() +
                            " --measure " + m.name + ": value " + exact_number(r.value));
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
