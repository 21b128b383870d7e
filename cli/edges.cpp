// SPDX-License-Identifier: GPL-3.0-or-later
// hodt edges: the useful order-k edges of the input (and the fixed ones), as JSON or SVG.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <memory>
#include <string>

#include "common.hpp"
#include "hodt/domain.hpp"
#include "hodt/order_k.hpp"
#include "output.hpp"
#include "subcommands.hpp"

namespace hodt::cli {

namespace {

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
}  // namespace

void add_edges_command(CLI::App& app) {
  add_command<EdgesCmd>(app, "edges");
}

}  // namespace hodt::cli
