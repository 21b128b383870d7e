// SPDX-License-Identifier: GPL-3.0-or-later
// The hodt command line (docs/cli.md): the subcommands, each in its own file (cli/<command>.cpp),
// parsed with CLI11; errors mapped to exit codes here and nowhere else.
#include "commands.hpp"

#include <CLI/CLI.hpp>
#include <cctype>
#include <exception>
#include <iostream>
#include <string>

#include "common.hpp"
#include "hodt/error.hpp"
#include "subcommands.hpp"

namespace hodt::cli {

namespace {

constexpr const char* kVersion = HODT_VERSION;  // project(hodt VERSION ...) in CMakeLists.txt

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

  add_triangulate_command(app);
  add_edges_command(app);
  add_triangles_command(app);
  add_order_command(app);
  add_analyze_command(app);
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
