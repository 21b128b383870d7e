// SPDX-License-Identifier: GPL-3.0-or-later
// Command-line tests of the non-decomposable measures (`hodt triangulate --measure
// min-max-degree | min-local-minima | min-max-area-ratio | max-convex-edges`) and of
// `hodt complete`: the binary against the library on files of tests/data, and every bad input
// of issue 4 (exit 2, one line naming file and line, nothing written).
#include <gtest/gtest.h>

#include <array>
#include <set>
#include <string>
#include <vector>

#include "cli_fixture.hpp"
#include "hodt/domain.hpp"
#include "hodt/io.hpp"
#include "hodt/nondecomposable.hpp"
#include "hodt/order_k.hpp"
#include "hodt/triangulation.hpp"

using namespace hodt_cli_test;

namespace {

class CliNd : public Cli {};

const char* const kNd[] = {"min-max-degree", "min-local-minima", "min-max-area-ratio",
                           "max-convex-edges"};

std::vector<std::array<int, 3>> triangles_of(const json& j) {
  std::vector<std::array<int, 3>> t;
  for (const auto& x : j["triangles"])
    t.push_back({x[0].get<int>(), x[1].get<int>(), x[2].get<int>()});
  return t;
}

std::set<std::array<int, 2>> edges_of(const std::vector<std::array<int, 3>>& t) {
  std::set<std::array<int, 2>> e;
  for (const auto& x : t)
    for (int i = 0; i < 3; ++i) {
      const int a = x[static_cast<std::size_t>(i)], b = x[static_cast<std::size_t>((i + 1) % 3)];
      e.insert({std::min(a, b), std::max(a, b)});
    }
  return e;
}

TEST_F(CliNd, TriangulateAgreesWithTheLibrary) {
  const std::string file = data("terrain-polygon-40.poly");
  const hodt::Domain d = hodt::read_domain(file);
  ASSERT_TRUE(d.has_z());
  const int n = static_cast<int>(d.size());
  const hodt::OrderK ok(d.points(), n - 3);
  for (const char* m : kNd)
    for (const std::string k : {"0", "1", "3", "inf"}) {
      const std::string args = "triangulate " + quote(file) + " --k " + k + " --measure " + m;
      const json j = run_json(args);
      ASSERT_TRUE(j.is_object()) << args;
      const int kk = k == "inf" ? n - 3 : std::stoi(k);
      const hodt::SolveResult lib = hodt::solve_polygon_by_name(d, ok, kk, m);
      ASSERT_TRUE(lib.found) << args;  // a Delaunay-made polygon has an order-0 triangulation
      EXPECT_EQ(j["measure"], m);
      EXPECT_EQ(j["value"].get<double>(), lib.value) << args;
      if (k == "inf")
        EXPECT_EQ(j["k"], "inf");
      else
        EXPECT_EQ(j["k"], kk);
      // The triangles are a valid order-k triangulation whose value is the one reported.
      hodt::Triangulation t = hodt::make_triangulation(d.points(), triangles_of(j));
      EXPECT_NO_THROW(hodt::validate_triangulation(d, t.triangles)) << args;
      EXPECT_LE(t.max_order, kk) << args;
      EXPECT_EQ(j["max_order"], t.max_order) << args;
      EXPECT_EQ(hodt::nondecomposable_value(m, d, t), j["value"].get<double>()) << args;
      EXPECT_EQ(j["vertices"][0].size(), 3u) << "z is written: " << args;
    }
  // Counts are integers in the JSON; the ratio is a number >= 1.
  EXPECT_TRUE(run_json("triangulate " + quote(file) + " --k 2 --measure min-max-degree")["value"]
                  .is_number_integer());
  EXPECT_GE(run_json("triangulate " + quote(file) + " --k 2 --measure min-max-area-ratio")["value"]
                .get<double>(),
            1.0);
}

TEST_F(CliNd, LocalMinimaAreMarkedInTheSvg) {
  const std::string file = data("terrain-polygon-40.poly");
  const hodt::Domain d = hodt::read_domain(file);
  const hodt::OrderK ok(d.points(), 2);
  const hodt::SolveResult lib = hodt::solve_polygon_local_minima(d, ok, 2);
  ASSERT_TRUE(lib.found);
  ASSERT_GT(lib.value, 0) << "the test needs a polygon with forced minima";
  const std::string svg_path = out_path("pits.svg");
  const CliRun r = run("triangulate " + quote(file) +
                       " --k 2 --measure min-local-minima --format svg -o " + quote(svg_path));
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string svg = slurp(svg_path);
  ASSERT_NE(svg.find("class=\"local-minima\""), std::string::npos);
  std::size_t rings = 0;
  const std::size_t from = svg.find("class=\"local-minima\"");
  const std::size_t to = svg.find("</g>", from);
  for (std::size_t p = svg.find("<circle", from); p != std::string::npos && p < to;
       p = svg.find("<circle", p + 1))
    ++rings;
  EXPECT_EQ(rings, static_cast<std::size_t>(lib.value));
  EXPECT_NE(svg.find("local minimum (" + std::to_string(static_cast<int>(lib.value)) + ")"),
            std::string::npos);
  // A measure without z draws no minima.
  const CliRun r2 = run("triangulate " + quote(file) +
                        " --k 2 --measure min-max-degree --format svg -o " + quote(svg_path));
  ASSERT_EQ(r2.status, 0) << r2.err;
  EXPECT_EQ(slurp(svg_path).find("local-minima"), std::string::npos);
}

TEST_F(CliNd, NoOrderKTriangulationExitsThree) {
  for (const char* m : {"min-max-degree", "min-max-area-ratio"}) {
    const std::string o = out_path();
    const CliRun r = run("triangulate " + quote(data("cli-no-order0.poly")) + " --k 1 --measure " +
                         m + " -o " + quote(o));
    EXPECT_EQ(r.status, 3) << m << "\n" << r.err;
    EXPECT_EQ(r.err, "hodt: no order-1 triangulation of " + data("cli-no-order0.poly") +
                         " exists; the lowest order with one is 5\n");
    EXPECT_FALSE(fs::exists(o));
  }
}

TEST_F(CliNd, CompleteContainsTheDiagonalsAtTheLowestOrder) {
  const std::string poly = data("cli-no-order0.poly");
  const hodt::Domain d = hodt::read_domain(poly);
  const json j =
      run_json("complete " + quote(poly) + " --diagonals " + quote(data("diag-good.txt")));
  ASSERT_TRUE(j.is_object());
  const hodt::CompletionResult lib = hodt::complete_polygon(d, {{2, 7}, {3, 7}});
  ASSERT_EQ(lib.status, hodt::CompletionResult::Status::Found);
  EXPECT_EQ(j["k"], lib.order);
  EXPECT_EQ(j["value"], lib.order);
  EXPECT_EQ(j["measure"], "min-max-order");
  EXPECT_EQ(j["max_order"], lib.order);
  EXPECT_GE(lib.order, 5);  // the polygon's lowest order
  const auto t = triangles_of(j);
  EXPECT_NO_THROW(hodt::validate_triangulation(d, t));
  const auto e = edges_of(t);
  EXPECT_TRUE(e.count({2, 7}) && e.count({3, 7}));
  // Without diagonals: the polygon's lowest order.
  const fs::path empty = dir_ / "none.txt";
  std::ofstream(empty) << "# nothing\n";
  EXPECT_EQ(run_json("complete " + quote(poly) + " --diagonals " + quote(empty.string()))["k"], 5);
  // SVG draws the given diagonals.
  const std::string svg = out_path("c.svg");
  const CliRun r = run("complete " + quote(poly) + " --diagonals " + quote(data("diag-good.txt")) +
                       " --format svg -o " + quote(svg));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(slurp(svg).find("class=\"given\""), std::string::npos);
  EXPECT_NE(slurp(svg).find("given diagonal (2)"), std::string::npos);
}

TEST_F(CliNd, CompleteImpossibleExitsThree) {
  const std::string poly = data("cli-no-order0.poly");
  struct Case {
    std::string file, line;
  };
  const std::vector<Case> cases = {
      {"diag-crossing.txt", "hodt: no triangulation of " + poly + " contains the diagonals of " +
                                data("diag-crossing.txt") +
                                ": (0, 8) of line 2 and (1, 9) of line 3 cross\n"},
      {"diag-not-diagonal.txt",
       "hodt: no triangulation of " + poly + " contains the diagonals of " +
           data("diag-not-diagonal.txt") +
           ": (1, 6) of line 3 is not a diagonal (it leaves the polygon or passes through a "
           "vertex)\n"},
  };
  for (const auto& c : cases) {
    const std::string o = out_path();
    const CliRun r =
        run("complete " + quote(poly) + " --diagonals " + quote(data(c.file)) + " -o " + quote(o));
    EXPECT_EQ(r.status, 3) << c.file << "\n" << r.err;
    EXPECT_EQ(r.err, c.line);
    EXPECT_EQ(r.out, "");
    EXPECT_FALSE(fs::exists(o));
  }
}

TEST_F(CliNd, BadInputsExitTwo) {
  const std::string poly = quote(data("cli-no-order0.poly"));
  const std::string o = " -o " + quote(out_path());
  const auto df = [](const std::string& f) { return quote(data(f)); };
  struct Case {
    std::string args, prefix, part;
  };
  const std::vector<Case> cases = {
      {"complete " + poly + " --diagonals " + df("bad-diag-range.txt") + o,
       "hodt: error: " + data("bad-diag-range.txt") + ":2: ", "vertex index 10 out of range 0..9"},
      {"complete " + poly + " --diagonals " + df("bad-diag-repeat.txt") + o,
       "hodt: error: " + data("bad-diag-repeat.txt") + ":2: ", "repeats the diagonal of line 1"},
      {"complete " + poly + " --diagonals " + df("bad-diag-edge.txt") + o,
       "hodt: error: " + data("bad-diag-edge.txt") + ":3: ", "(0, 9) is a polygon edge"},
      {"complete " + poly + " --diagonals " + df("bad-diag-malformed.txt") + o,
       "hodt: error: " + data("bad-diag-malformed.txt") + ":2: ", "expected two vertex indices"},
      {"complete " + poly + " --diagonals " + df("bad-diag-three.txt") + o,
       "hodt: error: " + data("bad-diag-three.txt") + ":1: ", "expected two vertex indices"},
      {"complete " + poly + " --diagonals " + df("bad-diag-self.txt") + o,
       "hodt: error: " + data("bad-diag-self.txt") + ":1: ", "joins a vertex to itself"},
      {"complete " + poly + " --diagonals " + quote(out_path("missing.txt")) + o,
       "hodt: error: " + out_path("missing.txt") + ": ", "cannot open"},
      {"complete " + poly + o, "hodt: error: --diagonals", ""},
      {"complete " + quote(data("cli-kite.xyz")) + " --diagonals " + df("diag-good.txt") + o,
       "hodt: error: complete: ", "not a simple polygon"},
      {"complete " + poly + " --diagonals " + df("diag-good.txt") + " --format png" + o,
       "hodt: error: --format: unknown format 'png'", ""},
      {"triangulate " + quote(data("cli-no-order0.poly")) + " --k 2 --measure min-local-minima" + o,
       "hodt: error: --measure: 'min-local-minima' needs elevations (z)", "has none"},
      {"triangulate " + quote(data("cli-no-order0.poly")) + " --k 2 --measure max-convex-edges" + o,
       "hodt: error: --measure: 'max-convex-edges' needs elevations (z)", "has none"},
      {"triangulate " + quote(data("terrain-polygon-40.poly")) + " --k 2 --measure min-max-pits" +
           o,
       "hodt: error: --measure: unknown measure 'min-max-pits'", "min-local-minima"},
  };
  for (const auto& c : cases) {
    const std::string line = expect_error(run(c.args), c.prefix, c.args);
    EXPECT_TRUE(line.find(c.part) != std::string::npos) << c.args << ": " << line;
    EXPECT_FALSE(fs::exists(out_path())) << c.args;
  }
  // --k inf with a non-decomposable measure is k = n - 3 at any size (it was refused above 400
  // vertices): the same triangulation as --k 398 on 401 vertices, written with "k":"inf".
  const std::string big = out_path("big.poly");
  ASSERT_EQ(run("generate polygon --n 401 -o " + quote(big)).status, 0);
  const std::string args = "triangulate " + quote(big) + " --measure min-max-degree";
  json a = run_json(args + " --k inf"), b = run_json(args + " --k 398");
  EXPECT_EQ(a["k"], "inf");
  a.erase("k");
  b.erase("k");
  EXPECT_EQ(a.dump(), b.dump());
}

TEST_F(CliNd, HelpTeaches) {
  const CliRun c = run("complete --help");
  EXPECT_EQ(c.status, 0);
  EXPECT_NE(c.out.find("--diagonals"), std::string::npos);
  EXPECT_NE(c.out.find("Example"), std::string::npos);
  const CliRun t = run("triangulate --help");
  for (const char* m : kNd) EXPECT_NE(t.out.find(m), std::string::npos) << m;
  EXPECT_EQ(t.out.find("not implemented"), std::string::npos);
}

}  // namespace
