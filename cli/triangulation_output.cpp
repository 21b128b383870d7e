// SPDX-License-Identifier: GPL-3.0-or-later
#include "triangulation_output.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <utility>
#include <vector>

#include "hodt/error.hpp"
#include "hodt/gis.hpp"
#include "hodt/measure.hpp"
#include "hodt/nondecomposable.hpp"
#include "output.hpp"
#include "subcommands.hpp"

namespace hodt::cli {

namespace {

std::string xml_escape(const std::string& in) {
  std::string out;
  for (char c : in) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string grey_hex(int level) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", level, level, level);
  return buf;
}

/// The grey of an order: 0 white, 1 light grey, each further order darker, down to a dark grey
/// for the top order (steps of at most 40 levels, so that few orders stay tellable apart from
/// white and many stay tellable from each other).
int grey_level(int order, int top) {
  if (order <= 0) return 255;
  if (top <= 1) return 200;
  const double step = std::min(40.0, 150.0 / (top - 1));
  return static_cast<int>(std::lround(210.0 - step * (order - 1)));
}

std::string short_number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

std::string triangulation_svg(const Domain& d, const Triangulation& t,
                              const TriangulateInfo& info) {
  const auto& pts = d.points();
  const std::size_t n = pts.size();
  const auto [x0, x1, y0, y1] = bounds_of(pts);
  // In long double: a span of doubles may overflow or be subnormal (see edges_svg).
  const long double w = std::max<long double>(LD(x1) - x0, kTinyExtent);
  const long double h = std::max<long double>(LD(y1) - y0, kTinyExtent);
  // The drawing fits in 800 x 800 px (aspect kept); title band above, legend band below.
  const long double scale = std::min(800.0L / w, 800.0L / h);
  const double margin = 24;
  const double top = 58;
  const double legend_h = 64;
  const double width = std::max(static_cast<double>(w * scale) + 2 * margin, 560.0);
  const double height = static_cast<double>(h * scale) + 2 * margin + top + legend_h;
  const double left = (width - static_cast<double>(w * scale)) / 2;
  // x0 and y1 are copied: clang before 16 cannot capture a structured binding.
  auto px = [&, x0 = x0](const Point2& p) {
    return left + static_cast<double>((LD(p.x) - x0) * scale);
  };
  auto py = [&, y1 = y1](const Point2& p) {  // y up
    return top + margin + static_cast<double>((LD(y1) - p.y) * scale);
  };

  // Density: typical edge length in pixels, for line widths, dots and labels.
  const double spacing = 800.0 / std::sqrt(static_cast<double>(std::max<std::size_t>(n, 1)));
  const double edge_w = std::clamp(spacing / 60.0, 0.2, 1.0);
  // Dense drawings: fainter edges, so that the order shades stay visible between them.
  const double edge_opacity = std::clamp(spacing / 40.0, 0.3, 1.0);
  const double boundary_w = std::clamp(spacing / 20.0, 0.8, 2.5);
  const bool dots = n <= 300;
  const bool labels = n <= 40;
  const double dot_r = std::clamp(spacing / 25.0, 1.2, 3.5);

  const int max_order = t.max_order;
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(2);
  auto xy = [&](int i) {
    std::ostringstream c;
    c.setf(std::ios::fixed);
    c.precision(2);
    c << px(pts[static_cast<std::size_t>(i)]) << ' ' << py(pts[static_cast<std::size_t>(i)]);
    return c.str();
  };

  const std::string title =
      !info.title.empty()
          ? info.title
          : (info.k_text == "inf" ? std::string("Optimal triangulation (no order limit) of ")
                                  : "Optimal order-" + info.k_text + " triangulation of ") +
                info.input_name + " for " + info.measure;
  const std::string subtitle = std::to_string(n) + " vertices, " +
                               std::to_string(t.triangles.size()) + " triangles, highest order " +
                               std::to_string(max_order);
  s << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
    << "\" viewBox=\"0 0 " << width << " " << height << "\" font-family=\"sans-serif\">\n"
    << "<title>" << xml_escape(title) << "</title>\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    << "<text x=\"" << margin << "\" y=\"24\" font-size=\"16\" fill=\"#222\">" << xml_escape(title)
    << "</text>\n"
    << "<text x=\"" << margin << "\" y=\"44\" font-size=\"12\" fill=\"#555\">"
    << xml_escape(subtitle) << "</text>\n";

  // Triangles: one path per order, filled with its grey.
  std::vector<std::vector<std::size_t>> by_order(static_cast<std::size_t>(max_order) + 1);
  for (std::size_t i = 0; i < t.triangles.size(); ++i)
    by_order[static_cast<std::size_t>(std::max(0, t.orders[i]))].push_back(i);
  s << "<g stroke=\"none\">\n";
  for (int o = 0; o <= max_order; ++o) {
    const auto& list = by_order[static_cast<std::size_t>(o)];
    if (list.empty()) continue;
    const std::string fill = grey_hex(grey_level(o, max_order));
    // A hairline of the same grey closes the anti-aliasing seams between neighbours.
    s << "<path class=\"order-" << o << "\" fill=\"" << fill << "\" stroke=\"" << fill
      << "\" stroke-width=\"0.3\" d=\"";
    for (std::size_t i : list) {
      const auto& tri = t.triangles[i];
      s << 'M' << xy(tri[0]) << 'L' << xy(tri[1]) << 'L' << xy(tri[2]) << 'Z';
    }
    s << "\"/>\n";
  }
  s << "</g>\n";

  // Interior edges once each, thin; then the boundary, heavy.
  std::vector<std::pair<int, int>> edges;
  edges.reserve(t.triangles.size() * 3);
  for (const auto& tri : t.triangles)
    for (int e = 0; e < 3; ++e) {
      const int a = tri[static_cast<std::size_t>(e)],
                b = tri[static_cast<std::size_t>((e + 1) % 3)];
      edges.emplace_back(std::min(a, b), std::max(a, b));
    }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  std::vector<std::pair<int, int>> boundary;
  const auto& cycle = d.boundary();
  for (std::size_t i = 0; i < cycle.size(); ++i) {
    const int a = cycle[i], b = cycle[(i + 1) % cycle.size()];
    boundary.emplace_back(std::min(a, b), std::max(a, b));
  }
  std::sort(boundary.begin(), boundary.end());
  s << "<path fill=\"none\" stroke=\"#555\" stroke-width=\"" << edge_w << "\" stroke-opacity=\""
    << edge_opacity << "\" stroke-linecap=\"round\" d=\"";
  for (const auto& e : edges)
    if (!std::binary_search(boundary.begin(), boundary.end(), e))
      s << 'M' << xy(e.first) << 'L' << xy(e.second);
  s << "\"/>\n";
  if (!info.given.empty()) {
    s << "<path class=\"given\" fill=\"none\" stroke=\"#1f5fbf\" stroke-width=\""
      << std::max(1.5 * edge_w, 1.2) << "\" stroke-linecap=\"round\" d=\"";
    for (const auto& e : info.given) s << 'M' << xy(e[0]) << 'L' << xy(e[1]);
    s << "\"/>\n";
  }
  if (!cycle.empty()) {
    s << "<path fill=\"none\" stroke=\"#111\" stroke-width=\"" << boundary_w
      << "\" stroke-linejoin=\"round\" d=\"";
    for (std::size_t i = 0; i < cycle.size(); ++i) s << (i == 0 ? 'M' : 'L') << xy(cycle[i]);
    s << "Z\"/>\n";
  }
  if (!d.is_simple_polygon()) {
    // The rest of the domain's boundary (a point set's hull, the sides of holes): the edges of
    // one triangle only; and the interior segments, which every triangulation keeps.
    std::vector<std::pair<int, int>> all;
    for (const auto& tri : t.triangles)
      for (int e = 0; e < 3; ++e) {
        const int a = tri[static_cast<std::size_t>(e)],
                  b = tri[static_cast<std::size_t>((e + 1) % 3)];
        all.emplace_back(std::min(a, b), std::max(a, b));
      }
    std::sort(all.begin(), all.end());
    s << "<path class=\"domain-boundary\" fill=\"none\" stroke=\"#111\" stroke-width=\""
      << boundary_w << "\" stroke-linecap=\"round\" d=\"";
    for (std::size_t i = 0; i < all.size(); ++i) {
      const bool once =
          (i == 0 || all[i - 1] != all[i]) && (i + 1 == all.size() || all[i + 1] != all[i]);
      if (once && !std::binary_search(boundary.begin(), boundary.end(), all[i]))
        s << 'M' << xy(all[i].first) << 'L' << xy(all[i].second);
    }
    for (const auto& [a, b] : d.segments()) s << 'M' << xy(a) << 'L' << xy(b);
    s << "\"/>\n";
  }
  if (dots) {
    s << "<g fill=\"#111\">\n";
    for (std::size_t i = 0; i < n; ++i)
      s << "<circle cx=\"" << px(pts[i]) << "\" cy=\"" << py(pts[i]) << "\" r=\"" << dot_r
        << "\"/>\n";
    s << "</g>\n";
  }
  // Local minima (terrain measures): red rings, drawn over everything but the labels.
  const double min_r = std::clamp(spacing / 10.0, 2.5, 6.0);
  if (!info.marked.empty()) {
    s << "<g class=\"local-minima\" fill=\"#d62728\" stroke=\"white\" stroke-width=\"0.8\">\n";
    for (int v : info.marked)
      s << "<circle cx=\"" << px(pts[static_cast<std::size_t>(v)]) << "\" cy=\""
        << py(pts[static_cast<std::size_t>(v)]) << "\" r=\"" << min_r << "\"/>\n";
    s << "</g>\n";
  }
  if (labels) {
    s << "<g font-size=\"11\" fill=\"#1b4f9c\">\n";
    for (std::size_t i = 0; i < n; ++i)
      s << "<text class=\"vertex-label\" x=\"" << px(pts[i]) + 4 << "\" y=\"" << py(pts[i]) - 4
        << "\">" << i << "</text>\n";
    s << "</g>\n";
  }

  // Legend: the shades (one per order, or a sample of them when there are many), then k, the
  // measure and its value.
  const double ly = height - legend_h + 12;
  s << "<g font-size=\"12\" fill=\"#222\">\n";
  s << "<text x=\"" << margin << "\" y=\"" << ly + 11 << "\">order</text>\n";
  std::vector<int> shown;
  const int slots = 12;
  if (max_order + 1 <= slots) {
    for (int o = 0; o <= max_order; ++o) shown.push_back(o);
  } else {
    for (int i = 0; i < slots; ++i)
      shown.push_back(
          static_cast<int>(std::lround(static_cast<double>(i) * max_order / (slots - 1))));
  }
  double x = margin + 44;
  for (int o : shown) {
    s << "<rect x=\"" << x << "\" y=\"" << ly << "\" width=\"14\" height=\"14\" fill=\""
      << grey_hex(grey_level(o, max_order)) << "\" stroke=\"#555\" stroke-width=\"0.8\"/>\n"
      << "<text x=\"" << x + 18 << "\" y=\"" << ly + 11 << "\">" << o << "</text>\n";
    x += 18 + 8 * static_cast<double>(std::to_string(o).size()) + 12;
  }
  if (!info.given.empty()) {
    x += 12;
    s << "<line x1=\"" << x << "\" y1=\"" << ly + 7 << "\" x2=\"" << x + 16 << "\" y2=\"" << ly + 7
      << "\" stroke=\"#1f5fbf\" stroke-width=\"2\"/>\n"
      << "<text x=\"" << x + 20 << "\" y=\"" << ly + 11 << "\">given diagonal ("
      << info.given.size() << ")</text>\n";
    x += 150;
  }
  if (!info.marked.empty()) {
    x += 12;
    s << "<circle cx=\"" << x + 7 << "\" cy=\"" << ly + 7 << "\" r=\"5\" fill=\"#d62728\"/>\n"
      << "<text x=\"" << x + 18 << "\" y=\"" << ly + 11 << "\">local minimum ("
      << info.marked.size() << ")</text>\n";
  }
  s << "<text x=\"" << margin << "\" y=\"" << ly + 34 << "\">k = " << xml_escape(info.k_text)
    << "  \u00b7  " << xml_escape(info.measure) << " = " << xml_escape(short_number(info.value));
  if (info.lower_bound)
    s << " (not proven optimal: optimum " << (info.bound_is_upper ? "\u2264 " : "\u2265 ")
      << xml_escape(short_number(*info.lower_bound)) << ")";
  s << "</text>\n";
  s << "</g>\n</svg>\n";
  return s.str();
}

namespace {
std::string node_path_of(const std::string& output) {
  return std::filesystem::path(output).replace_extension(".node").string();
}
}  // namespace

void check_triangulation_format(const std::string& format, const std::string& output) {
  if (is_tin_format(format)) {
    if (output.empty() || output == "-" || !writes_regular_file(output))
      throw UsageError("--format " + format +
                       " is written to a file: it needs -o OUT (a regular file)");
    if (is_vector_format(format) && !have_gdal())
      throw UsageError("--format " + format + ": this hodt was built without GDAL");
    return;
  }
  if (format != "json" && format != "off" && format != "ele" && format != "svg")
    throw UsageError("--format: unknown format '" + format + "' (expected json, off, ele or svg)");
  if (format != "ele") return;
  if (output.empty() || output == "-")
    throw UsageError("--format ele writes two files (.ele and .node): it needs -o OUT");
  // Beside a device, FIFO or descriptor (say /dev/null) the .node would be a new file there.
  if (!writes_regular_file(output))
    throw UsageError(
        "-o: with --format ele OUT must be a regular file (the .node is written "
        "beside it); '" +
        output + "' is not");
  if (node_path_of(output) == output)
    throw UsageError("-o: with --format ele OUT is the .ele file; '" + output +
                     "' would be overwritten by the .node file");
}

std::vector<std::string> triangulation_outputs(const std::string& format,
                                               const std::string& output) {
  if (format == "ele") return {node_path_of(output), output};
  // (A .prj beside a mesh is checked too, whether or not a CRS turns up.)
  if (is_tin_format(format)) return tin_output_paths(format, output, true);
  return {output};
}

void write_triangulation(const std::string& format, const Common& c, const Domain& d,
                         const Triangulation& t, const TriangulateInfo& info,
                         const std::string& what) {
  if (is_tin_format(format)) {
    std::vector<int> minima;
    if (d.has_z()) minima = local_minima(d, t);
    std::vector<OutputFile> files;
    for (auto& f : write_tin(format, c.output, d, t, minima, info.crs))
      files.push_back({std::move(f.path), std::move(f.bytes)});
    write_outputs(files);
  } else if (format == "json") {
    ResultHeader h;
    if (info.k_text != "inf") h.k = std::stoi(info.k_text);
    h.measure = info.measure;
    h.value = info.value;
    const MeasureInfo* measure = find_measure(info.measure);
    h.integral = measure && measure->integral;
    h.bound = info.lower_bound;
    h.bound_is_upper = info.bound_is_upper;
    h.optimal = info.optimal;
    std::string text = triangulation_json(d, t, h);
    // The terrain fields after the contract's ones (the text ends in "}\n").
    if (!info.extra.empty()) {
      text.resize(text.size() - 2);
      for (const auto& [key, value] : info.extra.items())
        text += "," + Json(key).dump() + ":" + value.dump();
      text += "}\n";
    }
    write_output(c.pretty ? json_text(Json::parse(text), true) : text, c.output);
  } else if (format == "off") {
    write_output(triangulation_off(d, t), c.output);
  } else if (format == "svg") {
    write_output(triangulation_svg(d, t, info), c.output);
  } else {
    write_outputs(
        {{node_path_of(c.output), domain_node(d, what)}, {c.output, triangulation_ele(t, what)}});
  }
}

void throw_unless_found(const TriangulateResult& r, const std::string& input,
                        const std::string& k_text, std::size_t max_components,
                        const std::string& time_limit) {
  switch (r.status) {
    case TriangulateStatus::Found:
      return;
    case TriangulateStatus::TooManyComponents: {
      std::string walk;
      for (std::size_t i = 0; i < r.culprit_boundary.size() && i < 8; ++i)
        walk += (i ? " " : "") + std::to_string(r.culprit_boundary[i]);
      if (r.culprit_boundary.size() > 8) walk += " ...";
      throw UsageError("a region of " + input + " (boundary " + walk + ") has " +
                       std::to_string(r.culprit_components) +
                       " components inside, more than --max-components " +
                       std::to_string(max_components) +
                       " (the work grows like O(k)^components); raise --max-components or "
                       "lower --k");
    }
    case TriangulateStatus::NoTriangulation: {
      std::string lowest = r.lowest_order ? std::to_string(*r.lowest_order) : "unknown";
      throw NoTriangulationError("no order-" + k_text + " triangulation of " + input +
                                 " exists; the lowest order with one is " + lowest);
    }
    case TriangulateStatus::Stopped:
      throw UsageError("--time-limit " + time_limit +
                       " reached before a triangulation of every "
                       "region of " +
                       input + " was found; raise --time-limit");
    case TriangulateStatus::Cancelled:
      break;
  }
  throw InternalError("hodt triangulate: the run ended without a result");
}

}  // namespace hodt::cli
