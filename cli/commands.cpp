// SPDX-License-Identifier: GPL-3.0-or-later
// The hodt command line: subcommands of the command-line contract, parsed with CLI11, each a
// few lines over the library; errors mapped to exit codes here and nowhere else.
#include "commands.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <climits>
#include <cmath>
#include <exception>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>

#include "common.hpp"
#include "hodt/domain.hpp"
#include "hodt/error.hpp"
#include "hodt/gis.hpp"
#include "hodt/io.hpp"
#include "hodt/order_k.hpp"
#include "hodt/regions.hpp"
#include "hodt/triangulation.hpp"
#include "hodt/triangulation_io.hpp"
#include "output.hpp"
#include "subcommands.hpp"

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
  unsigned threads = 0;

  void add(CLI::App& app) {
    auto* sub = app.add_subcommand("edges", "The useful order-k edges (and the fixed ones)");
    sub->group("Commands");
    add_input(sub, common);
    add_k(sub, k);
    sub->add_flag("--fixed", fixed, "Also list the fixed edges");
    sub->add_option("--format", format, "json (default) or svg (a picture)")->type_name("FORMAT");
    add_threads(sub, threads);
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
    with_threads(threads, [this] { run_on_threads(); });
  }
  void run_on_threads() const {
    const KArg karg = parse_k(k);
    if (format != "json" && format != "svg")
      throw UsageError("--format: unknown format '" + format + "' (expected json or svg)");
    const Domain domain = load(common);
    const OrderK ok(domain.points(), karg.build_k(domain.size()), threads);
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
  unsigned threads = 0;

  void add(CLI::App& app) {
    auto* sub = app.add_subcommand("triangles", "The useful order-k triangles with their orders");
    sub->group("Commands");
    add_input(sub, common);
    add_k(sub, k);
    add_threads(sub, threads);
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
    with_threads(threads, [this] { run_on_threads(); });
  }
  void run_on_threads() const {
    const KArg karg = parse_k(k);
    const Domain domain = load(common);
    const OrderK ok(domain.points(), karg.build_k(domain.size()), threads);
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
  unsigned threads = 0;

  void add(CLI::App& app) {
    auto* sub = app.add_subcommand("order", "The order of each triangle of a given triangulation");
    sub->group("Commands");
    add_input(sub, common);
    sub->add_option("--triangulation", triangulation, "The triangulation: .json or .ele")
        ->required()
        ->type_name("FILE");
    add_threads(sub, threads);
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
    with_threads(threads, [this] { run_on_threads(); });
  }
  void run_on_threads() const {
    const Domain domain = load(common, {common.output}, {triangulation});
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

/// The fixed edges, with the largest region (most Delaunay triangles; ties: most components,
/// then first in the list) shaded and its components inside marked (the paper's Figure 8).
/// Line widths and the canvas grow with sqrt(n) so that 10^2 and 10^5 points both read.
std::string regions_svg(const std::vector<Point2>& points, const DelaunayTriangulation& dt,
                        const std::vector<std::array<int, 2>>& fixed_edges,
                        const std::vector<Region>& regions, const std::vector<int>& tri_region,
                        const std::string& title) {
  const auto [x0, x1, y0, y1] = bounds_of(points);
  // In long double: a span of doubles may overflow or be subnormal (see edges_svg).
  const long double w = std::max<long double>(LD(x1) - x0, kTinyExtent);
  const long double h = std::max<long double>(LD(y1) - y0, kTinyExtent);
  const double n = static_cast<double>(points.size());
  const double side = std::clamp(6 * std::sqrt(n), 800.0, 2400.0);
  const long double scale = std::min(side / w, side / h);
  const double font = std::clamp(side / 57, 14.0, 28.0);  // the title, readable at any size
  const double margin = 24, top = font + 20;
  const double width = static_cast<double>(w * scale) + 2 * margin,
               height = static_cast<double>(h * scale) + 2 * margin + top;
  const double spacing = side / std::sqrt(n);  // mean distance between points, in pixels
  const double stroke = std::clamp(spacing / 10, 0.4, 2.0);
  const double r = std::clamp(spacing / 6, 0.8, 3.5);
  // x0 and y1 are copied: clang before 16 cannot capture a structured binding.
  auto px = [&, x0 = x0](int v) {
    return margin + static_cast<double>((LD(points[v].x) - x0) * scale);
  };
  auto py = [&, y1 = y1](int v) {  // y up
    return top + margin + static_cast<double>((LD(y1) - points[v].y) * scale);
  };
  std::size_t largest = 0;
  for (std::size_t i = 1; i < regions.size(); ++i)
    if (regions[i].size > regions[largest].size ||
        (regions[i].size == regions[largest].size &&
         regions[i].components.size() > regions[largest].components.size()))
      largest = i;

  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(2);
  s << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
    << "\" viewBox=\"0 0 " << width << " " << height << "\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    << "<text x=\"" << margin << "\" y=\"" << font + 10 << "\" font-family=\"sans-serif\" "
    << "font-size=\"" << font << "\" fill=\"#222\">" << title << "</text>\n";
  // The largest region: its Delaunay triangles, stroked in the fill colour to hide the seams.
  s << "<path fill=\"#f4b6ae\" stroke=\"#f4b6ae\" stroke-width=\"" << stroke
    << "\" stroke-linejoin=\"round\" d=\"";
  for (std::size_t t = 0; t < dt.triangles.size(); ++t) {
    if (tri_region[t] != static_cast<int>(largest)) continue;
    const auto& tri = dt.triangles[t];
    s << "M" << px(tri[0]) << " " << py(tri[0]) << "L" << px(tri[1]) << " " << py(tri[1]) << "L"
      << px(tri[2]) << " " << py(tri[2]) << "Z";
  }
  s << "\"/>\n";
  s << "<g stroke=\"#1b2a49\" stroke-width=\"" << stroke
    << "\" stroke-linecap=\"round\" fill=\"none\">\n";
  for (auto [a, b] : fixed_edges)
    s << "<line x1=\"" << px(a) << "\" y1=\"" << py(a) << "\" x2=\"" << px(b) << "\" y2=\"" << py(b)
      << "\"/>\n";
  s << "</g>\n";
  // The largest region's boundary and components in red.
  const Region& big = regions[largest];
  s << "<g stroke=\"#c0392b\" stroke-width=\"" << 1.6 * stroke
    << "\" stroke-linecap=\"round\" stroke-linejoin=\"round\" fill=\"none\">\n<polygon points=\"";
  for (std::size_t i = 0; i < big.boundary.size(); ++i)
    s << (i ? " " : "") << px(big.boundary[i]) << "," << py(big.boundary[i]);
  s << "\"/>\n";
  for (const auto& c : big.components)
    for (auto [a, b] : c.edges)
      s << "<line x1=\"" << px(a) << "\" y1=\"" << py(a) << "\" x2=\"" << px(b) << "\" y2=\""
        << py(b) << "\"/>\n";
  s << "</g>\n";
  if (points.size() <= 20000) {
    s << "<g fill=\"#1b2a49\">\n";
    for (int v = 0; v < static_cast<int>(points.size()); ++v)
      s << "<circle cx=\"" << px(v) << "\" cy=\"" << py(v) << "\" r=\"" << r << "\"/>\n";
    s << "</g>\n";
  }
  s << "<g fill=\"#c0392b\">\n";
  for (const auto& c : big.components)
    for (int v : c.vertices)
      s << "<circle cx=\"" << px(v) << "\" cy=\"" << py(v) << "\" r=\"" << 1.6 * r << "\"/>\n";
  s << "</g>\n</svg>\n";
  return s.str();
}

Json region_json(const Region& r) {
  Json comps = Json::array();
  for (const auto& c : r.components) {
    Json jc;
    jc["vertices"] = c.vertices;
    jc["edges"] = pairs_json(c.edges);
    comps.push_back(std::move(jc));
  }
  Json j;
  j["boundary"] = r.boundary;
  j["size"] = r.size;
  j["components"] = std::move(comps);
  return j;
}

struct AnalyzeCmd {
  Common common;
  std::string k;
  bool regions = false;
  std::string format = "json";
  unsigned threads = 0;

  void add(CLI::App& app) {
    auto* sub = app.add_subcommand("analyze", "Counts of the order-k structure of the input");
    sub->group("Commands");
    add_input(sub, common);
    add_k(sub, k);
    sub->add_flag("--regions", regions,
                  "Also list the regions of the fixed edges (boundary, size, components)");
    sub->add_option("--format", format,
                    "json (default), svg (the fixed edges, the largest region shaded) or gpkg "
                    "(layers fixed_edges, regions; -o OUT)")
        ->type_name("FORMAT");
    add_threads(sub, threads);
    add_io_options(sub, common);
    sub->footer(
        std::string() +
        "Counts, for order k: the input points, the useful order-k edges, the useful "
        "order-k\ntriangles (as listed by 'hodt triangles') and the fixed edges (useful "
        "edges that no\nother useful edge crosses), and the regions: the faces of the planar "
        "graph of fixed\nedges inside the convex hull. A region's size is the number of "
        "Delaunay triangles it\ncontains (the same for every Delaunay triangulation when "
        "points are cocircular); its\ncomponents are the connected pieces of fixed edges and "
        "the isolated points (no fixed\nedge) strictly inside it, not touching its outer "
        "boundary.\nFor a .poly with segments every figure, the regions included, is of its "
        "vertex set as\na point set (its convex hull): the boundary and the segments are not "
        "used.\n\n" +
        kFormatsHelp +
        "Output (JSON): {\"k\":K,\"points\":n,\"useful_edges\":E,\"triangles\":T,"
        "\"fixed_edges\":F,\n\"regions\":{\"count\":R,\"avg_size\":..,\"max_size\":..,"
        "\"avg_components\":..,\"max_components\":..}}\n"
        "With --regions, \"regions\" also has \"list\":[{\"boundary\":[v,...],\"size\":S,"
        "\"components\":\n[{\"vertices\":[v,...],\"edges\":[[a,b],...]},...]},...]: the "
        "boundary is the region's outer\nboundary walk, counter-clockwise from its "
        "leftmost (then lowest) vertex (a vertex repeats\nwhere the boundary touches itself or a "
        "fixed edge dangles inside); regions are sorted by\nthat walk, components by their "
        "leftmost (then lowest) vertex. An isolated point\nis a component with one vertex and "
        "no edges.\n--format svg draws the fixed edges and shades the largest region (most "
        "triangles),\nits boundary and components inside in red, as in Figure 8 of the "
        "paper.\n\nExample:\n  hodt analyze terrain.xyz --k 2 --pretty\n"
        "  hodt analyze terrain.xyz --k 5 --regions -o regions.json\n"
        "  hodt analyze terrain.xyz --k 5 --format svg -o regions.svg\n");
    sub->callback([this] { run(); });
  }

  void run() const {
    with_threads(threads, [this] { run_on_threads(); });
  }
  void run_on_threads() const {
    const KArg karg = parse_k(k);
    if (format != "json" && format != "svg" && format != "gpkg")
      throw UsageError("--format: unknown format '" + format + "' (expected json, svg or gpkg)");
    if (format == "gpkg" &&
        (common.output.empty() || common.output == "-" || !writes_regular_file(common.output)))
      throw UsageError("--format gpkg is written to a file: it needs -o OUT (a regular file)");
    if (format == "gpkg" && !have_gdal())
      throw UsageError("--format gpkg: this hodt was built without GDAL");
    const Domain domain = load(common);
    const OrderK ok(domain.points(), karg.build_k(domain.size()), threads);
    const int q = std::min(karg.build_k(domain.size()), ok.max_k());
    const FixedEdgePartition partition(ok);
    if (format == "gpkg") {  // layers fixed_edges and regions
      std::vector<RegionPolygon> polys;
      for (const Region& r : partition.regions(q))
        polys.push_back(
            {r.boundary, static_cast<long>(r.size), static_cast<long>(r.components.size())});
      std::vector<OutputFile> files;
      for (auto& f : write_analysis_layers(format, common.output, domain, ok.fixed_edges(q), polys,
                                           common.read_info.crs))
        files.push_back({std::move(f.path), std::move(f.bytes)});
      write_outputs(files);
      return;
    }
    if (format == "svg") {
      std::vector<int> tri_region;
      const auto list = partition.regions(q, &tri_region);
      const auto fixed_edges = ok.fixed_edges(q);
      const RegionFigures f = figures_of(list);
      std::size_t big = 0;
      for (const auto& r : list) big = std::max(big, r.size);
      std::size_t big_components = 0;
      for (const auto& r : list)
        if (r.size == big) big_components = std::max(big_components, r.components.size());
      const std::string title = std::to_string(domain.size()) + " points, k = " + karg.text() +
                                ": " + std::to_string(fixed_edges.size()) + " fixed edges, " +
                                std::to_string(f.count) +
                                " regions; the largest (shaded): " + std::to_string(big) +
                                " triangles, " + std::to_string(big_components) + " component" +
                                (big_components == 1 ? "" : "s") + " inside";
      write_output(
          regions_svg(domain.points(), partition.delaunay(), fixed_edges, list, tri_region, title),
          common.output);
      return;
    }
    std::vector<Region> list;
    RegionFigures f;
    if (regions) {
      list = partition.regions(q);
      f = figures_of(list);
    } else {
      f = partition.figures(q);
    }
    Json j;
    j["k"] = karg.json();
    j["points"] = domain.size();
    j["useful_edges"] = ok.useful_edges(q).size();
    j["triangles"] = ok.useful_triangles(q).size();
    j["fixed_edges"] = ok.fixed_edges(q).size();
    Json jr;
    jr["count"] = f.count;
    jr["avg_size"] = f.avg_size;
    jr["max_size"] = f.max_size;
    jr["avg_components"] = f.avg_components;
    jr["max_components"] = f.max_components;
    if (regions) {
      Json a = Json::array();
      for (const auto& r : list) a.push_back(region_json(r));
      jr["list"] = std::move(a);
    }
    j["regions"] = std::move(jr);
    write_output(json_text(j, common.pretty), common.output);
  }
};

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
  add_experiment_command(app);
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
