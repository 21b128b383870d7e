// The hodt command line: subcommands of the command-line contract, parsed with CLI11, each a
// few lines over the library; errors mapped to exit codes here and nowhere else.
#include "commands.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <climits>
#include <exception>
#include <iostream>
#include <optional>
#include <string>

#include "common.hpp"
#include "hodt/domain.hpp"
#include "hodt/error.hpp"
#include "hodt/io.hpp"
#include "hodt/order_k.hpp"
#include "hodt/triangulation.hpp"
#include "output.hpp"
#include "subcommands.hpp"
#include "triangulation_file.hpp"

namespace hodt::cli {

namespace {

constexpr const char* kVersion = HODT_VERSION;  // project(hodt VERSION ...) in CMakeLists.txt

Json pairs_json(const std::vector<std::array<int, 2>>& edges) {
  Json a = Json::array();
  for (auto [u, v] : edges) a.push_back({u, v});
  return a;
}

// ---- hodt edges --------------------------------------------------------------------------

struct EdgesCmd {
  Common common;
  std::string k;
  bool fixed = false;
  std::string format = "json";

  void add(CLI::App& app) {
    auto* sub = app.add_subcommand("edges", "The useful order-k edges (and the fixed ones)");
    sub->group("Commands");
    add_input(sub, common);
    add_k(sub, k);
    sub->add_flag("--fixed", fixed, "Also list the fixed edges");
    sub->add_option("--format", format, "json (default) or svg (a picture)")->type_name("FORMAT");
    add_io_options(sub, common);
    sub->footer(
        std::string() +
        "Computes every useful order-k edge: an edge of at least one order-k "
        "triangulation\n(a triangulation whose triangles each have at most k input "
        "points strictly inside\ntheir circumcircle).\n\n" +
        kFormatsHelp +
        "Output (JSON): {\"k\":K,\"edges\":[[a,b],...]} with a < b, sorted; with "
        "--fixed also\n\"fixed\":[[a,b],...]: the fixed edges, useful edges that no other useful "
        "edge "
        "crosses\n(they are in every order-k triangulation). K = inf writes \"k\":\"inf\".\n"
        "--format svg draws the points, the useful edges light and the fixed edges heavy.\n\n"
        "Example:\n  hodt edges terrain.xyz --k 2 --fixed -o edges.json\n"
        "  hodt edges terrain.xyz --k 2 --format svg -o edges.svg\n");
    sub->callback([this] { run(); });
  }

  void run() const {
    const KArg karg = parse_k(k);
    if (format != "json" && format != "svg")
      throw UsageError("--format: unknown format '" + format + "' (expected json or svg)");
    const Domain domain = load(common);
    const OrderK ok(domain.points(), karg.build_k(domain.size()));
    const int q = std::min(karg.build_k(domain.size()), ok.max_k());
    const auto edges = ok.useful_edges(q);
    if (format == "svg") {
      const auto fixed_edges = ok.fixed_edges(q);
      const std::string kname = karg.inf ? "inf" : std::to_string(karg.value);
      const std::string title = std::to_string(domain.size()) + " points, order k = " + kname +
                                ": " + std::to_string(edges.size()) + " useful edges (light), " +
                                std::to_string(fixed_edges.size()) + " fixed (heavy)";
      write_output(edges_svg(domain.points(), edges, fixed_edges, title), common.output);
      return;
    }
    Json j;
    j["k"] = karg.json();
    j["edges"] = pairs_json(edges);
    if (fixed) j["fixed"] = pairs_json(ok.fixed_edges(q));
    write_output(json_text(j, common.pretty), common.output);
  }
};

// ---- hodt triangles ----------------------------------------------------------------------

struct TrianglesCmd {
  Common common;
  std::string k;

  void add(CLI::App& app) {
    auto* sub = app.add_subcommand("triangles", "The useful order-k triangles with their orders");
    sub->group("Commands");
    add_input(sub, common);
    add_k(sub, k);
    add_io_options(sub, common);
    sub->footer(std::string() +
                "Lists every empty triangle (no input point in the closed triangle but its "
                "corners)\nwith at most k input points strictly inside its circumcircle whose "
                "three edges are\nuseful order-k edges; its order is that number of points.\n\n" +
                kFormatsHelp +
                "Output (JSON): {\"k\":K,\"triangles\":[[a,b,c,order],...]} with a < b < c, "
                "sorted.\n\nExample:\n  hodt triangles points.csv --k 1\n");
    sub->callback([this] { run(); });
  }

  void run() const {
    const KArg karg = parse_k(k);
    const Domain domain = load(common);
    const OrderK ok(domain.points(), karg.build_k(domain.size()));
    const int q = std::min(karg.build_k(domain.size()), ok.max_k());
    Json tris = Json::array();
    for (const auto& t : ok.useful_triangles(q)) tris.push_back({t.a, t.b, t.c, t.order});
    Json j;
    j["k"] = karg.json();
    j["triangles"] = std::move(tris);
    write_output(json_text(j, common.pretty), common.output);
  }
};

// ---- hodt order --------------------------------------------------------------------------

struct OrderCmd {
  Common common;
  std::string triangulation;

  void add(CLI::App& app) {
    auto* sub = app.add_subcommand("order", "The order of each triangle of a given triangulation");
    sub->group("Commands");
    add_input(sub, common);
    sub->add_option("--triangulation", triangulation, "The triangulation: .json or .ele")
        ->required()
        ->type_name("FILE");
    add_io_options(sub, common);
    sub->footer(std::string() +
                "Checks that FILE is a triangulation of the input's domain (of the convex hull, "
                "every\npoint a vertex, for a point set; of the polygon for a .poly with "
                "segments) and gives\neach triangle's order: the number of input points "
                "strictly inside its circumcircle\n(a point on the circle is not inside). "
                "Clockwise triangles are turned counter-\nclockwise.\n\n" +
                kFormatsHelp +
                "Triangulation FILE: .json {\"triangles\":[[a,b,c],...]} (0-based), or .ele "
                "(Triangle:\n'<#triangles> 3 0', then '<number> <a> <b> <c>' a line; numbered "
                "from 0 or 1 like the\nvertices of the input).\n"
                "Output (JSON): {\"triangles\":[[a,b,c],...],\"orders\":[...],\"max_order\":m}, "
                "triangles\ncounter-clockwise, in the order of FILE.\n\nExample:\n"
                "  hodt order mesh.node --triangulation mesh.ele\n");
    sub->callback([this] { run(); });
  }

  void run() const {
    const Domain domain = load(common);
    TriangulationFile file = read_triangulation_file(triangulation);
    orient_counter_clockwise(domain.points(), file.triangles);
    validate_triangulation(domain, file.triangles, file.source);
    const Triangulation t = make_triangulation(domain.points(), std::move(file.triangles));
    Json tris = Json::array();
    for (const auto& tri : t.triangles) tris.push_back({tri[0], tri[1], tri[2]});
    Json j;
    j["triangles"] = std::move(tris);
    j["orders"] = t.orders;
    j["max_order"] = t.max_order;
    write_output(json_text(j, common.pretty), common.output);
  }
};

// ---- hodt analyze ------------------------------------------------------------------------

struct AnalyzeCmd {
  Common common;
  std::string k;
  bool regions = false;

  void add(CLI::App& app) {
    auto* sub = app.add_subcommand("analyze", "Counts of the order-k structure of the input");
    sub->group("Commands");
    add_input(sub, common);
    add_k(sub, k);
    sub->add_flag("--regions", regions, "Regions of the fixed edges (not implemented yet)");
    add_io_options(sub, common);
    sub->footer(std::string() +
                "Counts, for order k: the input points, the useful order-k edges, the useful "
                "order-k\ntriangles (as listed by 'hodt triangles') and the fixed edges (useful "
                "edges that no\nother useful edge crosses).\n\n" +
                kFormatsHelp +
                "Output (JSON): {\"k\":K,\"points\":n,\"useful_edges\":E,\"triangles\":T,"
                "\"fixed_edges\":F}\n\nExample:\n  hodt analyze terrain.xyz --k 2 --pretty\n");
    sub->callback([this] { run(); });
  }

  void run() const {
    const KArg karg = parse_k(k);
    if (regions) throw UsageError("--regions is not implemented yet");
    const Domain domain = load(common);
    const OrderK ok(domain.points(), karg.build_k(domain.size()));
    const int q = std::min(karg.build_k(domain.size()), ok.max_k());
    Json j;
    j["k"] = karg.json();
    j["points"] = domain.size();
    j["useful_edges"] = ok.useful_edges(q).size();
    j["triangles"] = ok.useful_triangles(q).size();
    j["fixed_edges"] = ok.fixed_edges(q).size();
    write_output(json_text(j, common.pretty), common.output);
  }
};

// ---- commands of the contract not implemented yet -------------------------------------------

void add_not_implemented(CLI::App& app, const std::string& name, const std::string& what,
                         const std::string& usage) {
  auto* sub = app.add_subcommand(name, what);
  sub->allow_extras();
  sub->group("Commands of the contract not implemented yet");
  sub->footer("Usage (from the contract): " + usage + "\nNot implemented in this version.\n");
  sub->callback([name] { throw UsageError("'" + name + "' is not implemented yet"); });
}

int fail(const std::string& message) {
  std::cerr << "hodt: error: " << one_line(message) << std::endl;
  return kExitBadInput;
}

/// CLI11 takes "--k -1" for an option "-1"; catch it first to say what is wrong.
void check_negative_k(int argc, char** argv) {
  for (int i = 1; i + 1 < argc; ++i) {
    const std::string a = argv[i];
    const std::string v = argv[i + 1];
    if (a == "--") return;
    if (a == "--k" && v.size() > 1 && v[0] == '-' &&
        (std::isdigit(static_cast<unsigned char>(v[1])) || v[1] == '.'))
      throw UsageError("--k: expected a non-negative integer or 'inf', got '" + v + "'");
  }
}

}  // namespace

int run(int argc, char** argv) {
  CLI::App app{
      "hodt: optimal higher-order Delaunay triangulations.\n\n"
      "A triangle has order k when k input points lie strictly inside its "
      "circumcircle; an\norder-k triangulation uses only triangles of order at most "
      "k (order 0: Delaunay).",
      "hodt"};
  app.set_version_flag("--version", std::string("hodt ") + kVersion);
  app.get_formatter()->column_width(26);
  app.get_formatter()->label("Subcommands", "Commands");
  app.get_formatter()->label("SUBCOMMAND", "COMMAND");
  app.require_subcommand(0, 1);
  app.footer(
      "Concepts:\n"
      "  useful order-k edge  an edge of at least one order-k triangulation\n"
      "  fixed edge           a useful edge that no other useful edge crosses (it is in every\n"
      "                       order-k triangulation)\n"
      "  K                    a non-negative integer, or 'inf' (no limit on the order)\n"
      "Input: .poly/.node (Triangle), .xyz/.txt/.csv ('x y [z]' a line); '-' is stdin with\n"
      "--input-format. Output: JSON on stdout (one line; --pretty indents) or -o OUT.\n"
      "Exit codes: 0 ok, 1 internal error, 2 bad input or usage (one line 'hodt: error: ...'),\n"
      "3 no order-k triangulation exists.\n"
      "Run 'hodt COMMAND --help' for the details of a command.\n"
      "Examples:\n"
      "  hodt generate polygon --n 60 --seed 7 -o polygon.poly\n"
      "  hodt triangulate polygon.poly --k 2 --measure min-weight --format svg -o k2.svg\n"
      "  hodt edges terrain.xyz --k 2 --fixed\n");

  EdgesCmd edges;
  TrianglesCmd triangles;
  OrderCmd order;
  AnalyzeCmd analyze;
  add_triangulate_command(app);
  edges.add(app);
  triangles.add(app);
  order.add(app);
  analyze.add(app);
  add_complete_command(app);
  add_not_implemented(app, "experiment", "The experiment of Section 6 of the paper",
                      "hodt experiment [--n 1000,2000,3000,4000,5000] [--k 1-10] [--runs 200] "
                      "[--seed S]");
  add_generate_command(app);

  try {
    try {
      check_negative_k(argc, argv);
      app.parse(argc, argv);
      if (app.get_subcommands().empty())
        throw UsageError(
            "a command is required: triangulate, edges, triangles, order, complete, "
            "analyze, experiment or generate (see 'hodt --help')");
      return kExitOk;
    } catch (const CLI::ParseError& e) {
      if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
      if (app.get_subcommands().empty() && dynamic_cast<const CLI::ExtrasError*>(&e)) {
        const auto extras = app.remaining();
        if (!extras.empty() && !extras[0].empty() && extras[0][0] != '-')
          return fail("unknown command '" + extras[0] + "' (see 'hodt --help')");
      }
      // Our own exceptions thrown from a callback arrive here unchanged; CLI11's own are
      // usage errors.
      return fail(e.what());
    }
  } catch (const UsageError& e) {
    return fail(e.what());
  } catch (const NoTriangulationError& e) {
    std::cerr << "hodt: " << one_line(e.what()) << std::endl;
    return kExitNoTriangulation;
  } catch (const InputError& e) {
    return fail(e.what());
  } catch (const std::exception& e) {
    std::cerr << "hodt: internal error: " << one_line(e.what()) << std::endl;
    return kExitInternal;
  } catch (...) {
    std::cerr << "hodt: internal error: unknown exception" << std::endl;
    return kExitInternal;
  }
}

}  // namespace hodt::cli
