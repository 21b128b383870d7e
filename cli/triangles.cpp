// SPDX-License-Identifier: GPL-3.0-or-later
// hodt triangles: the useful order-k triangles of the input with their orders.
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
}  // namespace

void add_triangles_command(CLI::App& app) {
  add_command<TrianglesCmd>(app, "triangles");
}

}  // namespace hodt::cli
