// SPDX-License-Identifier: GPL-3.0-or-later
// hodt analyze: the counts of the order-k structure, the regions of the fixed edges, and their
// picture (the paper's Figure 8).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>
#include <string>

#include "common.hpp"
#include "hodt/delaunay.hpp"
#include "hodt/domain.hpp"
#include "hodt/gis.hpp"
#include "hodt/order_k.hpp"
#include "hodt/regions.hpp"
#include "output.hpp"
#include "subcommands.hpp"

namespace hodt::cli {

namespace {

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
}  // namespace

void add_analyze_command(CLI::App& app) {
  add_command<AnalyzeCmd>(app, "analyze");
}

}  // namespace hodt::cli
