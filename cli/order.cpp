// SPDX-License-Identifier: GPL-3.0-or-later
// hodt order: checks a given triangulation of the input and gives each triangle its order.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <memory>
#include <string>

#include "common.hpp"
#include "hodt/domain.hpp"
#include "hodt/triangulation.hpp"
#include "hodt/triangulation_io.hpp"
#include "output.hpp"
#include "subcommands.hpp"

namespace hodt::cli {

namespace {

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
}  // namespace

void add_order_command(CLI::App& app) {
  add_command<OrderCmd>(app, "order");
}

}  // namespace hodt::cli
