// SPDX-License-Identifier: GPL-3.0-or-later
// hodt complete: the triangulation of lowest order of a simple polygon that contains a given
// set of diagonals (Silveira & van Kreveld, Section 4: completing a partial triangulation).
#include <charconv>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include "common.hpp"
#include "hodt/error.hpp"
#include "hodt/nondecomposable.hpp"
#include "hodt/triangulation.hpp"
#include "hodt/triangulation_io.hpp"
#include "output.hpp"
#include "subcommands.hpp"
#include "triangulation_output.hpp"

namespace hodt::cli {

namespace {

struct CompleteCmd {
  Common common;
  std::string diagonals;
  std::string format = "json";

  void add(CLI::App& app) {
    auto* sub =
        app.add_subcommand("complete", "The lowest-order triangulation containing given diagonals");
    sub->group("Commands");
    add_input(sub, common);
    sub->add_option("--diagonals", diagonals,
                    "File of diagonals, one pair 'a b' of 0-based vertex indices a line")
        ->required()
        ->type_name("FILE");
    sub->add_option("--format", format, "json (default), off, ele or svg")->type_name("FORMAT");
    add_io_options(sub, common);
    sub->footer(
        std::string() +
        "Completes a set of diagonals of a simple polygon to a triangulation of the lowest\n"
        "possible order: among the triangulations that contain every given diagonal, one\n"
        "whose largest triangle order (points strictly inside a circumcircle) is smallest.\n"
        "The output is the JSON of 'hodt triangulate' with k the order found and the measure\n"
        "min-max-order; the SVG draws the given diagonals in blue.\n\n"
        "The diagonals file: one pair 'a b' a line (input vertex indices from 0, separated\n"
        "by white space or a comma); '#' starts a comment. An index out of range, a repeated\n"
        "pair, a polygon edge or a line that is not two integers: exit 2. Diagonals that\n"
        "cross, or a pair that is not a diagonal (it leaves the polygon or passes through a\n"
        "vertex): exit 3, nothing written.\n\n" +
        kFormatsHelp +
        "Example:\n"
        "  hodt complete polygon.poly --diagonals fixed.txt --format svg -o completed.svg\n");
  }

  void run() const {
    check_triangulation_format(format, common.output);
    if (diagonals == "-" && (common.input == "-"))
      throw UsageError("--diagonals: INPUT is already read from stdin");
    const Domain domain = load(common, triangulation_outputs(format, common.output), {diagonals});
    if (!domain.is_simple_polygon())
      throw UsageError("complete: " + common.input +
                       " is not a simple polygon (a .poly whose segments form one cycle through "
                       "all its vertices)");
    const DiagonalsFile df = read_diagonals_file(diagonals, domain);
    const CompletionResult r = complete_polygon(domain, df.pairs);
    const auto pair_text = [&](int i) {
      const auto& p = df.pairs[static_cast<std::size_t>(i)];
      return "(" + std::to_string(p[0]) + ", " + std::to_string(p[1]) + ") of line " +
             std::to_string(df.line[static_cast<std::size_t>(i)]);
    };
    if (r.status == CompletionResult::Status::Crossing)
      throw NoTriangulationError(
          "no triangulation of " + common.input + " contains the diagonals of " + diagonals + ": " +
          pair_text(r.culprit[0]) + " and " + pair_text(r.culprit[1]) + " cross");
    if (r.status == CompletionResult::Status::NotDiagonal)
      throw NoTriangulationError("no triangulation of " + common.input +
                                 " contains the diagonals of " + diagonals + ": " +
                                 pair_text(r.culprit[0]) +
                                 " is not a diagonal (it leaves the polygon or passes through a "
                                 "vertex)");
#if defined(HODT_ENABLE_ASSERTS) || !defined(NDEBUG)
    validate_triangulation(domain, r.triangulation.triangles);
#endif
    TriangulateInfo info{Json(r.order),
                         std::to_string(r.order),
                         "min-max-order",
                         static_cast<double>(r.order),
                         std::filesystem::path(common.input).filename().string(),
                         {},
                         {},
                         {},
                         std::nullopt};
    info.title = "Lowest-order completion (order " + std::to_string(r.order) + ") of " +
                 info.input_name + " with " + std::to_string(df.pairs.size()) + " diagonals";
    info.given = df.pairs;
    write_triangulation(format, common, domain, r.triangulation, info,
                        "hodt complete " + common.input + " --diagonals " + diagonals + ": order " +
                            std::to_string(r.order));
  }
};

}  // namespace

void add_complete_command(CLI::App& app) {
  add_command<CompleteCmd>(app, "complete");
}

}  // namespace hodt::cli
