// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of the `hodt` command line against the contract (docs/cli.md): runs the
// built binary (HODT_CLI_PATH) on files of tests/data (HODT_TEST_DATA_DIR) and checks exit
// codes, the one-line error messages, that -o files appear whole or not at all, and the JSON.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_fixture.hpp"
#include "hodt/domain.hpp"
#include "hodt/generate.hpp"
#include "hodt/io.hpp"
#include "hodt/measure.hpp"
#include "hodt/order_k.hpp"
#include "hodt/regions.hpp"
#include "hodt/solve_polygon.hpp"
#include "hodt/triangulation.hpp"

using namespace hodt_cli_test;

namespace {

// ---- help and version ---------------------------------------------------------------------

TEST_F(Cli, HelpListsTheCommandsAndConcepts) {
  const CliRun r = run("--help");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.err, "");
  for (const char* word :
       {"edges", "triangles", "order", "analyze", "triangulate", "complete", "experiment",
        "generate", "useful order-k edge", "fixed edge", "inf", "Exit codes"})
    EXPECT_TRUE(Contains(r.out, word));
  for (const char* cmd : {"edges", "triangles", "order", "analyze"}) {
    const CliRun h = run(std::string(cmd) + " --help");
    EXPECT_EQ(h.status, 0) << cmd;
    EXPECT_TRUE(Contains(h.out, "Example")) << cmd;
    EXPECT_TRUE(Contains(h.out, "Output (JSON)")) << cmd;
    EXPECT_TRUE(Contains(h.out, ".xyz")) << cmd;
    EXPECT_TRUE(Contains(h.out, "hodt " + std::string(cmd) + " ")) << cmd;
  }
  const CliRun v = run("--version");
  EXPECT_EQ(v.status, 0);
  EXPECT_EQ(v.out.rfind("hodt ", 0), 0u) << v.out;
}

// ---- bad input: exit 2, one line "hodt: error: FILE:LINE: ...", no OUT -------------------

struct BadFile {
  const char* file;
  long line;         // expected line (0: no line, the message is "FILE: ...")
  const char* part;  // a piece of the description
};

// One per kind of bad input in the contract (the files and lines are in tests/data/README.md).
const BadFile kBadFiles[] = {
    {"bad-duplicate.xyz", 5, "duplicate point"},
    {"bad-too-few.xyz", 2, "at least 3 points"},
    {"bad-collinear.xyz", 5, "collinear"},
    {"bad-nan.xyz", 3, "not finite"},
    {"bad-nan.node", 3, "not finite"},
    {"bad-inf.xyz", 3, "not finite"},
    {"bad-overflow.xyz", 2, "not finite"},
    {"bad-malformed.xyz", 3, "expected a number"},
    {"bad-empty.xyz", 1, "empty"},
    {"bad-comments-only.xyz", 3, "no points"},
    {"bad-selfintersect.poly", 10, "intersects itself"},
    {"bad-two-cycles.poly", 16, "more than one boundary cycle"},
    {"bad-open-chain.poly", 3, "not closed"},
    {"bad-point-outside.poly", 7, "outside the boundary"},
    {"bad-point-in-hole.poly", 11, "vertex 8 (2, 1.8) lies inside hole 0"},
    {"bad-hole-removes-all.poly", 13, "removes the whole domain"},
    {"bad-hole-ring.poly", 5, "vertex 0 (0, 0) is on the boundary and hole 0 (1, 1) removes"},
    {"bad-segments-cross.poly", 17, "crosses"},
    {"bad-truncated.poly", 10, "ends after"},
    {"unknown.ext", 0, "unknown input extension"},
};

TEST_F(Cli, BadInputsOfTheContract) {
  for (const auto& b : kBadFiles) {
    const std::string path = data(b.file);
    const std::string where = b.line > 0 ? path + ":" + std::to_string(b.line) + ": " : path + ": ";
    for (const char* cmd : {"edges %s --k 1", "triangles %s --k 2", "analyze %s --k inf",
                            "order %s --triangulation " HODT_TEST_DATA_DIR "/cli-kite.ele"}) {
      std::string args = cmd;
      args.replace(args.find("%s"), 2, quote(path));
      args += " -o " + quote(out_path());
      const std::string line = expect_error(run(args), "hodt: error: " + where, args);
      EXPECT_TRUE(Contains(line, b.part)) << args;
      EXPECT_FALSE(fs::exists(out_path())) << args << ": -o file written on error";
      EXPECT_TRUE(scratch_files().empty()) << args << ": left " << scratch_files().front();
    }
  }
}

TEST_F(Cli, EveryBadDataFileGivesOneLocatedLine) {
  int seen = 0;
  for (const auto& e : fs::directory_iterator(kData)) {
    const std::string name = e.path().filename();
    if (name.rfind("bad-", 0) != 0) continue;
    ++seen;
    const std::string path = e.path().string();
    const std::string args = "edges " + quote(path) + " --k 1 -o " + quote(out_path());
    const std::string line = expect_error(run(args), "hodt: error: " + path + ":", args);
    // FILE:LINE: with a 1-based line number.
    const std::string rest =
        line.substr(std::min(line.size(), ("hodt: error: " + path + ":").size()));
    std::size_t digits = 0;
    while (digits < rest.size() && std::isdigit(static_cast<unsigned char>(rest[digits]))) ++digits;
    EXPECT_GT(digits, 0u) << line;
    EXPECT_EQ(rest.substr(digits, 2), ": ") << line;
    EXPECT_FALSE(fs::exists(out_path())) << args;
  }
  EXPECT_GE(seen, 10);
}

// tests/data/README.md lists each bad file with its line and description: the CLI prints
// exactly "hodt: error: FILE:LINE: description".
TEST_F(Cli, EveryBadFileOfTheReadmeGivesItsExactLine) {
  std::ifstream readme(data("README.md"));
  ASSERT_TRUE(readme) << "tests/data/README.md";
  int rows = 0;
  for (std::string row; std::getline(readme, row);) {
    // | `bad-x.xyz` | 5 | `description` (remarks) |
    if (row.rfind("| `", 0) != 0) continue;
    std::vector<std::string> cells;
    std::stringstream ss(row.substr(1));
    for (std::string c; std::getline(ss, c, '|');) cells.push_back(c);
    if (cells.size() < 3) continue;
    auto ticked = [](const std::string& cell) {
      const auto a = cell.find('`');
      const auto b = cell.find('`', a + 1);
      return a == std::string::npos || b == std::string::npos ? std::string()
                                                              : cell.substr(a + 1, b - a - 1);
    };
    const std::string file = ticked(cells[0]);
    std::string line = cells[1];
    line.erase(std::remove(line.begin(), line.end(), ' '), line.end());
    std::string description = ticked(cells[2]);
    const bool numbered = !line.empty() && std::all_of(line.begin(), line.end(), ::isdigit);
    const bool no_line = line == "—";
    if (!numbered && !no_line) continue;  // the good-input table
    for (std::size_t p; (p = description.find("DIR/")) != std::string::npos;)
      description.replace(p, 4, kData + "/");
    const std::string path = data(file);
    // Without a line the description starts with the file name (what() is "FILE: ...").
    const std::string expected = numbered ? "hodt: error: " + path + ":" + line + ": " + description
                                          : "hodt: error: " + kData + "/" + description;
    const std::string args = "analyze " + quote(path) + " --k 2 -o " + quote(out_path());
    const CliRun r = run(args);
    expect_error(r, "hodt: error: ", args);
    EXPECT_EQ(r.err, expected + "\n") << args;
    EXPECT_FALSE(fs::exists(out_path())) << args;
    ++rows;
  }
  EXPECT_GE(rows, 30);
}

TEST_F(Cli, ErrorLeavesAnExistingOutputUntouched) {
  { std::ofstream(out_path()) << "old\n"; }
  expect_error(run("edges " + quote(data("bad-duplicate.xyz")) + " --k 1 -o " + quote(out_path())),
               "hodt: error: ", "bad input with an existing OUT");
  EXPECT_EQ(slurp(out_path()), "old\n");
  EXPECT_EQ(scratch_files(), std::vector<std::string>{"out.json"});
}

TEST_F(Cli, MissingInputFile) {
  const std::string path = data("cli-no-such-file.xyz");
  const std::string line =
      expect_error(run("edges " + quote(path) + " --k 1 -o " + quote(out_path())),
                   "hodt: error: " + path + ": ", "missing file");
  EXPECT_TRUE(Contains(line, "cannot open"));
  EXPECT_FALSE(fs::exists(out_path()));
}

// ---- usage errors ---------------------------------------------------------------------------

TEST_F(Cli, UsageErrors) {
  const std::string kite = quote(data("cli-kite.xyz"));
  const std::string o = " -o " + quote(out_path());
  struct Case {
    std::string args;
    std::string prefix;
  };
  const std::vector<Case> cases = {
      {"edges " + kite + " --k -1" + o, "hodt: error: --k: "},
      {"edges " + kite + " --k=-1" + o, "hodt: error: --k: "},
      {"edges " + kite + " --k -3" + o, "hodt: error: --k: "},
      {"triangles " + kite + " --k two" + o, "hodt: error: --k: "},
      {"analyze " + kite + " --k 1.5" + o, "hodt: error: --k: "},
      {"analyze " + kite + " --k ''" + o, "hodt: error: --k: "},
      {"edges " + kite + " --k 99999999999999" + o, "hodt: error: --k: "},
      {"edges " + kite + o, "hodt: error: --k"},
      {"edges " + kite + " --k", "hodt: error: --k"},
      {"edges --k 1" + o, "hodt: error: INPUT"},
      {"order " + kite + o, "hodt: error: --triangulation"},
      {"edges " + kite + " --k 1 --bogus" + o, "hodt: error: "},
      {"edges " + kite + " --k 1 --format png" + o, "hodt: error: --format: "},
      {"edges - --k 1" + o, "hodt: error: INPUT: "},
      {"edges - --k 1 --input-format yaml" + o, "hodt: error: --input-format: "},
      {"frobnicate" + o, "hodt: error: unknown command 'frobnicate'"},
      {"", "hodt: error: a command is required"},
      {"complete " + kite + " --diagonals x" + o, "hodt: error: complete: "},
  };
  for (const auto& c : cases) {
    expect_error(run(c.args), c.prefix, c.args);
    EXPECT_FALSE(fs::exists(out_path())) << c.args;
  }
}

TEST_F(Cli, IntegerOptionsAreNonNegativeDecimals) {
  // CLI11 alone took "--max-components -1" as the largest count (no limit at all, so a hard
  // input ran on and on) and read "0x10" and "010" as 16 and 8.
  const std::string base = "triangulate " + quote(data("cli-kite.xyz")) +
                           " --k 1 --measure min-weight -o " + quote(out_path());
  for (const std::string& option : {"--max-components", "--threads"}) {
    for (const std::string& value : {"-1", "-5", "1.5", "x", "0x10", "+2", "' 3'", "''",
                                     "4294967296", "99999999999999999999999"}) {
      for (const std::string& args :
           {base + " " + option + " " + value, base + " " + option + "=" + value}) {
        expect_error(run(args), "hodt: error: " + option + ": ", args);
        EXPECT_FALSE(fs::exists(out_path())) << args;
      }
    }
  }
  // Leading zeros are decimal, not octal.
  const json j =
      run_json("triangulate " + quote(data("cli-kite.xyz")) + " --k 1 --measure min-weight");
  EXPECT_EQ(run_json("triangulate " + quote(data("cli-kite.xyz")) +
                     " --k 1 --measure min-weight --max-components 010 --threads 01"),
            j);
}

// ---- good input -------------------------------------------------------------------------------

bool sorted_pairs(const json& edges) {
  std::vector<std::array<int, 2>> v;
  for (const auto& e : edges) {
    if (!e.is_array() || e.size() != 2 || e[0].get<int>() >= e[1].get<int>()) return false;
    v.push_back({e[0].get<int>(), e[1].get<int>()});
  }
  return std::is_sorted(v.begin(), v.end()) && std::adjacent_find(v.begin(), v.end()) == v.end();
}

std::vector<std::array<int, 2>> pairs(const json& edges) {
  std::vector<std::array<int, 2>> v;
  for (const auto& e : edges) v.push_back({e[0].get<int>(), e[1].get<int>()});
  return v;
}

// The same four points at unit scale, times 1e-160 (products of coordinate differences are
// subnormal) and times 1e200 (they overflow): the same edges, triangles and orders, the same
// optimal triangulation, and angles that do not depend on the scale.
TEST_F(Cli, ExtremeScalesGiveTheUnitScaleAnswers) {
  const std::string unit = quote(data("cli-scale-unit.xyz"));
  for (const char* name : {"cli-scale-tiny.xyz", "cli-scale-huge.xyz"}) {
    SCOPED_TRACE(name);
    const std::string f = quote(data(name));
    for (const char* k : {"0", "1"}) {
      EXPECT_EQ(run_json("edges " + f + " --k " + k + " --fixed").dump(),
                run_json("edges " + unit + " --k " + k + " --fixed").dump());
      EXPECT_EQ(run_json("triangles " + f + " --k " + k).dump(),
                run_json("triangles " + unit + " --k " + k).dump());
    }
    EXPECT_EQ(run_json("triangles " + f + " --k 1")["triangles"].size(), 4u);
    for (const char* m : {"min-weight", "max-min-angle", "min-max-radius-edge"}) {
      const json a = run_json("triangulate " + f + " --k 1 --measure " + m);
      const json b = run_json("triangulate " + unit + " --k 1 --measure " + m);
      EXPECT_EQ(a["triangles"], b["triangles"]) << m;
      EXPECT_EQ(a["orders"], b["orders"]) << m;
      if (std::string(m) != "min-weight")
        EXPECT_NEAR(a["value"].get<double>(), b["value"].get<double>(), 1e-12) << m;
    }
  }
}

// Pictures of points at extreme scales have finite coordinates (the extent of cli-scale-max.xyz,
// 2e308, overflows a double; that of cli-scale-tiny.xyz is 1e-160).
TEST_F(Cli, PicturesAtExtremeScales) {
  for (const char* name : {"cli-scale-max.xyz", "cli-scale-tiny.xyz", "cli-scale-huge.xyz"}) {
    const std::string f = quote(data(name));
    for (const std::string& args :
         {"edges " + f + " --k 0 --fixed --format svg", "analyze " + f + " --k 0 --format svg",
          "triangulate " + f + " --k 0 --measure max-min-angle --format svg"}) {
      const CliRun r = run(args);
      ASSERT_EQ(r.status, 0) << args << ": " << r.err;
      EXPECT_TRUE(Contains(r.out, "<svg")) << args;
      for (const char* bad : {"nan", "inf"})
        EXPECT_FALSE(Contains(r.out, bad)) << args << ": " << bad;
    }
  }
}

// A value beyond the doubles (the total edge length of cli-scale-max.xyz is about 5e308) cannot
// be written: exit 2 naming the file, nothing written (the angles of the same points are fine).
TEST_F(Cli, ValueBeyondTheDoublesIsAnError) {
  const std::string f = quote(data("cli-scale-max.xyz"));
  expect_error(run("triangulate " + f + " --k 0 --measure min-weight -o " + quote(out_path())),
               "hodt: error: " + data("cli-scale-max.xyz") + ": ", "beyond the range of doubles");
  EXPECT_FALSE(fs::exists(out_path()));
  EXPECT_EQ(run_json("triangulate " + f + " --k 0 --measure max-min-angle")["value"], 45.0);
}

TEST_F(Cli, EdgesOfTheKite) {
  const std::string kite = quote(data("cli-kite.xyz"));
  // k = 0: the Delaunay edges (edge 0-1 has the empty triangles (0,1,2) and (0,1,3)... of
  // order 2, so it appears from k = 2 on).
  json j = run_json("edges " + kite + " --k 0");
  EXPECT_EQ(run("edges " + kite + " --k 0").out,
            R"({"k":0,"edges":[[0,2],[0,3],[0,4],[0,5],[1,2],[1,3],[1,4],[1,5],[2,3],[2,5],[3,4]]})"
            "\n");
  j = run_json("edges " + kite + " --k 2 --fixed");
  EXPECT_EQ(j["k"], 2);
  EXPECT_TRUE(sorted_pairs(j["edges"]));
  EXPECT_TRUE(sorted_pairs(j["fixed"]));
  // 0-1 and 2-3 cross: neither is fixed at k = 2; everything else is.
  EXPECT_EQ(j["edges"].size(), 12u);
  EXPECT_EQ(pairs(j["fixed"]),
            (std::vector<std::array<int, 2>>{
                {0, 2}, {0, 3}, {0, 4}, {0, 5}, {1, 2}, {1, 3}, {1, 4}, {1, 5}, {2, 5}, {3, 4}}));
  // Keys in the order of the contract.
  EXPECT_EQ(run("edges " + kite + " --k 2 --fixed").out.rfind(R"({"k":2,"edges":[)", 0), 0u);
  j = run_json("edges " + kite + " --k inf");
  EXPECT_EQ(j["k"], "inf");
  EXPECT_FALSE(j.contains("fixed"));
  EXPECT_EQ(j["edges"].size(), 12u);
}

TEST_F(Cli, AgreesWithTheLibraryAndKeepsHullEdgesFixed) {
  const std::string file = data("cli-random-30.csv");
  const hodt::Domain d = hodt::read_domain(file);
  const auto hull = hodt::convex_hull_with_collinear(d.points());
  for (const std::string k : {"0", "1", "3", "inf"}) {
    const int kk = k == "inf" ? static_cast<int>(d.size()) : std::stoi(k);
    const hodt::OrderK ok(d.points(), kk);
    const int q = std::min(kk, ok.max_k());
    const json e = run_json("edges " + quote(file) + " --k " + k + " --fixed");
    EXPECT_EQ(e["k"], k == "inf" ? json("inf") : json(kk));
    ASSERT_TRUE(sorted_pairs(e["edges"]));
    ASSERT_TRUE(sorted_pairs(e["fixed"]));
    EXPECT_EQ(pairs(e["edges"]), ok.useful_edges(q));
    EXPECT_EQ(pairs(e["fixed"]), ok.fixed_edges(q));
    const auto fixed = pairs(e["fixed"]);
    for (std::size_t i = 0; i < hull.size(); ++i) {
      const int a = hull[i];
      const int b = hull[(i + 1) % hull.size()];
      EXPECT_TRUE(std::binary_search(fixed.begin(), fixed.end(),
                                     std::array<int, 2>{std::min(a, b), std::max(a, b)}))
          << "hull edge " << a << "-" << b << " not fixed, k = " << k;
    }
    const json t = run_json("triangles " + quote(file) + " --k " + k);
    EXPECT_EQ(t["k"], e["k"]);
    std::vector<hodt::OrderKTriangle> tris;
    for (const auto& x : t["triangles"]) {
      ASSERT_EQ(x.size(), 4u);
      tris.push_back({x[0].get<int>(), x[1].get<int>(), x[2].get<int>(), x[3].get<int>()});
      EXPECT_TRUE(tris.back().a < tris.back().b && tris.back().b < tris.back().c);
      if (k != "inf") EXPECT_LE(tris.back().order, kk);
    }
    EXPECT_TRUE(std::is_sorted(tris.begin(), tris.end()));
    EXPECT_EQ(tris, ok.useful_triangles(q));
    const json a = run_json("analyze " + quote(file) + " --k " + k);
    json without_regions = a;  // the regions are checked in AnalyzeRegionsAgreeWithTheLibrary
    without_regions.erase("regions");
    EXPECT_EQ(without_regions.dump(),
              json::parse("{\"k\":" + e["k"].dump() +
                          ",\"points\":30,\"useful_edges\":" + std::to_string(e["edges"].size()) +
                          ",\"triangles\":" + std::to_string(tris.size()) +
                          ",\"fixed_edges\":" + std::to_string(fixed.size()) + "}")
                  .dump());
    EXPECT_TRUE(a.contains("regions"));
  }
}

TEST_F(Cli, AnalyzeKeysInContractOrder) {
  const CliRun r = run("analyze " + quote(data("cli-kite.xyz")) + " --k 2");
  EXPECT_EQ(r.out,
            "{\"k\":2,\"points\":6,\"useful_edges\":12,\"triangles\":8,\"fixed_edges\":10,"
            "\"regions\":{\"count\":5,\"avg_size\":1.2,\"max_size\":2,\"avg_components\":0.0,"
            "\"max_components\":0}}\n");
}

TEST_F(Cli, OrderOfAHandMadeTriangulation) {
  // cli-kite: hull 0 (0,0), 4 (5,-4), 1 (10,0), 5 (5,4); inside 2 (5,1) and 3 (5,-1).
  // (0,1,2): circumcentre (5,-12), r^2 = 169; 3 (distance^2 121) and 4 (64) are inside, 5 (256)
  // is not: order 2. (0,3,1) is its mirror image: order 2. (1,5,2) has centre (7.9, 2.5) and
  // r^2 = 10.66, and 0 (68.7), 3 (20.66), 4 (64.4) are outside: order 0; (5,0,2), (0,4,3),
  // (4,1,3) are its mirror images: order 0.
  const std::string expected =
      R"({"triangles":[[0,1,2],[1,5,2],[5,0,2],[0,3,1],[0,4,3],[4,1,3]],"orders":[2,0,0,2,0,0],"max_order":2})"
      "\n";
  // .ele numbered from 1.
  CliRun r = run("order " + quote(data("cli-kite.xyz")) + " --triangulation " +
                 quote(data("cli-kite.ele")));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, expected);
  // JSON with the second triangle clockwise: turned counter-clockwise.
  r = run("order " + quote(data("cli-kite.xyz")) + " --triangulation " +
          quote(data("cli-kite.json")));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, expected);
  // Four cocircular points: the fourth is on each circle, not inside.
  r = run("order " + quote(data("cli-square.xyz")) + " --triangulation " +
          quote(data("cli-square.ele")));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "{\"triangles\":[[0,1,2],[0,2,3]],\"orders\":[0,0],\"max_order\":0}\n");
}

TEST_F(Cli, OrderOfTheOutputOfTriangulateJson) {
  // The JSON of `triangulate` carries more fields; only "triangles" is read.
  const fs::path t = dir_ / "tri.json";
  {
    std::ofstream(t)
        << R"({"k":2,"measure":"min-weight","value":1.0,"vertices":[[0,0],[2,0],[2,2],[0,2]],)"
        << R"("triangles":[[0,1,3],[1,2,3]],"orders":[0,0],"max_order":0})";
  }
  const json j =
      run_json("order " + quote(data("cli-square.xyz")) + " --triangulation " + quote(t.string()));
  EXPECT_EQ(j["orders"], json::parse("[0,0]"));
  EXPECT_EQ(j["triangles"], json::parse("[[0,1,3],[1,2,3]]"));
}

TEST_F(Cli, OrderRejectsBadTriangulations) {
  const std::string kite = quote(data("cli-kite.xyz"));
  const std::string o = " -o " + quote(out_path());
  struct Case {
    std::string file;
    long line;
    std::string part;
  };
  const std::vector<Case> cases = {
      {data("cli-kite-gap.ele"), 6, "edge (3, 1) of triangle 3 (0, 3, 1) is in no other triangle"},
      {data("cli-kite-range.json"), 9, "triangle 5 (4, 1, 6): vertex index 6 out of range"},
      {data("cli-kite-bad.json"), 2, "invalid JSON"},
      {data("cli-square.ele"), 0, ""},  // a triangulation of another point set
      {data("cli-no-such.ele"), 0, "cannot open"},
  };
  for (const auto& c : cases) {
    const std::string args = "order " + kite + " --triangulation " + quote(c.file) + o;
    const std::string where =
        c.line > 0 ? c.file + ":" + std::to_string(c.line) + ": " : c.file + ":";
    const std::string line = expect_error(run(args), "hodt: error: " + where, args);
    EXPECT_TRUE(Contains(line, c.part)) << args;
    EXPECT_FALSE(fs::exists(out_path())) << args;
  }
  // .ele problems of its own.
  const fs::path e = dir_ / "t.ele";
  const std::vector<std::pair<std::string, std::string>> eles = {
      {"", "t.ele:1: empty triangulation file"},
      {"2 3 0\n0 0 1 2\n", "t.ele:2: the header announces 2 triangles"},
      {"1 3 0\n0 0 1 x\n", "t.ele:2: expected an integer"},
      {"1 3 0\n5 0 1 2\n", "t.ele:2: the first triangle is numbered 5"},
      {"2 3 0\n1 1 2 3\n3 1 3 4\n", "t.ele:3: triangle number 3 out of sequence"},
      {"1 3 0\n1 0 1 2\n", "t.ele:2: vertex number 0 below"},
  };
  for (const auto& [text, msg] : eles) {
    { std::ofstream(e) << text; }
    const CliRun r = run("order " + kite + " --triangulation " + quote(e.string()));
    const std::string line = expect_error(r, "hodt: error: ", text);
    EXPECT_TRUE(Contains(line, msg)) << text;
  }
}

TEST_F(Cli, OrderRejectsJsonNumbersBeyondTheirTypes) {
  // A number that overflows a double (anywhere, under a key hodt ignores too) is bad input on
  // its line; an index beyond every integer type is named as written, not wrapped.
  const std::string kite = quote(data("cli-kite.xyz"));
  const fs::path t = dir_ / "t.json";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"8e587", "t.json:1: invalid JSON: number overflow parsing '8e587'"},
      {"{\"triangles\":[[0,1,2],\n[1,2,5e400]]}",
       "t.json:2: invalid JSON: number overflow parsing '5e400'"},
      {"{\"triangles\":[[0,1,2]],\n\n\"x\":-1e400}",
       "t.json:3: invalid JSON: number overflow parsing '-1e400'"},
      {"{\"triangles\":[[18446744073709551615,1,2]]}",
       "t.json:1: triangle 0: vertex 18446744073709551615 is not a vertex index"},
      {"{\"triangles\":[[0,1,2],\n[1,9223372036854775808,2]]}",
       "t.json:2: triangle 1: vertex 9223372036854775808 is not a vertex index"},
      {"{\"triangles\":[[0,1,2],\n[1,4294967297,2]]}",
       "t.json:2: triangle 1: vertex 4294967297 is not a vertex index"},
  };
  for (const auto& [text, msg] : cases) {
    { std::ofstream(t) << text; }
    const std::string args = "order " + kite + " --triangulation " + quote(t.string());
    const std::string line = expect_error(run(args), "hodt: error: " + t.string() + ":", text);
    EXPECT_TRUE(Contains(line, msg)) << line;
  }
}

TEST_F(Cli, OrderRejectsDeepOrLongJsonInOneShortLine) {
  // A triangle that is an array nested 10^5 deep, or a long one, is shown by its start: the
  // message is short and showing it does not overflow the stack.
  const std::string kite = quote(data("cli-kite.xyz"));
  const fs::path t = dir_ / "t.json";
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  std::string wide = "[0";
  for (int i = 1; i < 100000; ++i) wide += "," + std::to_string(i);
  wide += "]";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"{\"triangles\":[" + deep + "]}",
       "t.json:1: triangle 0: expected [a, b, c], got [[[[...]]]]"},
      {"{\"triangles\":[[0,1," + deep + "]]}",
       "t.json:1: triangle 0: vertex [[[[...]]]] is not a vertex index"},
      {"{\"triangles\":[\n" + wide + "]}", "t.json:2: triangle 0: expected [a, b, c], got [0,1,2,"},
      {"{\"triangles\":[[0,1,{\"a\":\"" + std::string(1000, 'x') + "\"}]]}",
       "t.json:1: triangle 0: vertex {\"a\":\"xxx"},
  };
  for (const auto& [text, msg] : cases) {
    { std::ofstream(t) << text; }
    const std::string args = "order " + kite + " --triangulation " + quote(t.string());
    const std::string line = expect_error(run(args), "hodt: error: " + t.string() + ":", msg);
    EXPECT_TRUE(Contains(line, msg)) << line.substr(0, 200);
    EXPECT_LT(line.size(), 200u + t.string().size());
  }
}

TEST_F(Cli, StdinNeedsInputFormat) {
  const json a = run_json("edges - --k 1 --input-format xyz", data("cli-kite.xyz"));
  const json b = run_json("edges " + quote(data("cli-kite.xyz")) + " --k 1");
  EXPECT_EQ(a, b);
  const json c = run_json("analyze - --k 2 --input-format csv", data("cli-random-30.csv"));
  EXPECT_EQ(c["points"], 30);
  // --input-format also overrides an unknown extension.
  EXPECT_EQ(
      run_json("analyze " + quote(data("unknown.ext")) + " --k 0 --input-format xyz")["points"], 3);
  // Errors on stdin are located in "-".
  expect_error(run("edges - --k 1 --input-format xyz", data("bad-duplicate.xyz")),
               "hodt: error: -:5: ", "bad stdin");
}

TEST_F(Cli, OutputFileAndPretty) {
  const std::string kite = quote(data("cli-kite.xyz"));
  const CliRun plain = run("triangles " + kite + " --k 2");
  ASSERT_EQ(plain.status, 0);
  const CliRun to_file = run("triangles " + kite + " --k 2 -o " + quote(out_path()));
  EXPECT_EQ(to_file.status, 0) << to_file.err;
  EXPECT_EQ(to_file.out, "");
  EXPECT_EQ(slurp(out_path()), plain.out);
  EXPECT_EQ(scratch_files(), std::vector<std::string>{"out.json"});  // no temporary left
  // Overwrites an existing file.
  const CliRun again = run("analyze " + kite + " --k 2 --output " + quote(out_path()));
  EXPECT_EQ(again.status, 0);
  EXPECT_EQ(json::parse(slurp(out_path()))["points"], 6);
  const CliRun pretty = run("triangles " + kite + " --k 2 --pretty");
  EXPECT_EQ(pretty.status, 0);
  EXPECT_GT(lines_of(pretty.out).size(), 3u);
  EXPECT_EQ(json::parse(pretty.out), json::parse(plain.out));
  EXPECT_TRUE(Contains(pretty.out, "[0, 1, 2, 2]"));  // inner arrays on one line
}

TEST_F(Cli, PolygonInputs) {
  // A .poly with segments: edges of its vertex set; order checks against the polygon.
  const json e = run_json("edges " + quote(data("square.poly")) + " --k 0 --fixed");
  EXPECT_TRUE(sorted_pairs(e["edges"]));
  const fs::path t = dir_ / "sq.json";
  { std::ofstream(t) << R"({"triangles":[[0,1,2],[0,2,3]]})"; }
  const json o =
      run_json("order " + quote(data("square.poly")) + " --triangulation " + quote(t.string()));
  EXPECT_EQ(o["orders"], json::parse("[0,0]"));

  // The square with a square hole: a triangulation of the annulus (and of the point 8).
  const std::string annulus =
      "[[0,1,5],[0,5,4],[1,2,6],[1,6,5],[2,3,8],[2,8,7],[2,7,6],[3,0,4],[3,4,8],[4,7,8]]";
  { std::ofstream(t) << "{\"triangles\":" << annulus << "}"; }
  const std::string hole = quote(data("polygon-with-hole.poly"));
  const json h = run_json("order " + hole + " --triangulation " + quote(t.string()));
  EXPECT_EQ(h["triangles"], json::parse(annulus));
  const hodt::Domain d = hodt::read_domain(data("polygon-with-hole.poly"));
  std::vector<int> orders;
  for (const auto& tri : h["triangles"]) {
    int inside = 0;
    for (const auto& p : d.points())
      inside += hodt::in_circle(d.point(tri[0]), d.point(tri[1]), d.point(tri[2]), p) ==
                hodt::Sign::Positive;
    orders.push_back(inside);
  }
  EXPECT_EQ(h["orders"], json(orders));
  EXPECT_EQ(h["max_order"], *std::max_element(orders.begin(), orders.end()));
  // Filling the hole is an error naming the triangle and its line.
  {
    std::ofstream(t) << "{\"triangles\":[[0,1,5],[0,5,4],[1,2,6],[1,6,5],[2,3,8],[2,8,7],\n"
                        "[2,7,6],[3,0,4],[3,4,8],[4,7,8],\n[4,5,6],[4,6,7]]}";
  }
  expect_error(run("order " + hole + " --triangulation " + quote(t.string())),
               "hodt: error: " + t.string() + ":3: triangle 10 (4, 5, 6) covers hole point 0",
               "hole filled");
}

TEST_F(Cli, EdgesSvg) {
  const CliRun r = run("edges " + quote(data("cli-kite.xyz")) + " --k 2 --format svg -o " +
                       quote(out_path("e.svg")));
  EXPECT_EQ(r.status, 0) << r.err;
  const std::string svg = slurp(out_path("e.svg"));
  EXPECT_TRUE(Contains(svg, "<svg"));
  EXPECT_EQ(std::count(svg.begin(), svg.end(), '\n') > 10, true);
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
  // 12 useful edges (light) + 10 fixed (heavy) + 6 points.
  const std::string s = svg;
  std::size_t lines = 0, circles = 0;
  for (std::size_t p = 0; (p = s.find("<line", p)) != std::string::npos; ++p) ++lines;
  for (std::size_t p = 0; (p = s.find("<circle", p)) != std::string::npos; ++p) ++circles;
  EXPECT_EQ(lines, 22u);
  EXPECT_EQ(circles, 6u);
}

// ---- hodt triangulate ---------------------------------------------------------------------

/// Checks a triangulate JSON object against the contract and the library: keys in order, the
/// vertices of the input, a valid counter-clockwise triangulation of the polygon with the
/// orders recomputed, orders <= k, and the value of the measure recomputed from the triangles.
void check_triangulate_json(const json& j, const std::string& file, const std::string& k,
                            const std::string& measure) {
  const hodt::Domain d = hodt::read_domain(file);
  // (nlohmann::json sorts keys: the order on the wire is checked on the text.)
  EXPECT_EQ(j.size(), 8u);
  EXPECT_EQ(j["optimal"], true);  // the contract's Exactness
  EXPECT_EQ(j["k"], k == "inf" ? json("inf") : json(std::stoi(k)));
  EXPECT_EQ(j["measure"], measure);
  ASSERT_TRUE(j["value"].is_number());
  ASSERT_EQ(j["vertices"].size(), d.size());
  for (std::size_t i = 0; i < d.size(); ++i) {
    ASSERT_EQ(j["vertices"][i].size(), d.has_z() ? 3u : 2u);
    EXPECT_EQ(j["vertices"][i][0].get<double>(), d.points()[i].x);
    EXPECT_EQ(j["vertices"][i][1].get<double>(), d.points()[i].y);
  }
  hodt::Triangulation t;
  for (const auto& tri : j["triangles"]) {
    ASSERT_EQ(tri.size(), 3u);
    t.triangles.push_back({tri[0].get<int>(), tri[1].get<int>(), tri[2].get<int>()});
    EXPECT_EQ(hodt::orientation(d.point(t.triangles.back()[0]), d.point(t.triangles.back()[1]),
                                d.point(t.triangles.back()[2])),
              hodt::Sign::Positive);
  }
  EXPECT_EQ(t.triangles.size(), d.size() - 2);
  EXPECT_NO_THROW(hodt::validate_triangulation(d, t.triangles));
  t.orders = j["orders"].get<std::vector<int>>();
  EXPECT_EQ(t.orders, hodt::triangle_orders(d.points(), t.triangles));
  t.max_order = j["max_order"].get<int>();
  EXPECT_EQ(t.max_order, *std::max_element(t.orders.begin(), t.orders.end()));
  if (k != "inf") EXPECT_LE(t.max_order, std::stoi(k));
  const hodt::Measure& m = hodt::decomposable_measure(measure);
  const double v = hodt::measure_value(m, d, t);
  EXPECT_NEAR(j["value"].get<double>(), v, 1e-9 * std::max(1.0, std::fabs(v))) << measure;
}

TEST_F(Cli, TriangulateJsonOfThePolygonExample) {
  const std::string file = kData + "/../../examples/data/polygon-60.poly";
  const hodt::Domain d = hodt::read_domain(file);
  for (const std::string& measure : hodt::decomposable_measure_names()) {
    for (const std::string k : {"0", "2", "inf"}) {
      const std::string args = "triangulate " + quote(file) + " --k " + k + " --measure " + measure;
      const CliRun r = run(args);
      ASSERT_EQ(r.status, 0) << args << "\n" << r.err;
      EXPECT_EQ(r.err, "");
      EXPECT_EQ(lines_of(r.out).size(), 1u);
      // Keys in the order of the contract.
      EXPECT_EQ(r.out.rfind("{\"k\":" + (k == "inf" ? std::string("\"inf\"") : k) +
                                ",\"measure\":\"" + measure + "\",\"value\":",
                            0),
                0u)
          << r.out.substr(0, 80);
      EXPECT_TRUE(Contains(r.out, "],\"triangles\":[["));
      EXPECT_TRUE(Contains(r.out, "]],\"orders\":["));
      EXPECT_TRUE(Contains(r.out, "],\"max_order\":"));
      EXPECT_TRUE(Contains(r.out, ",\"optimal\":true}\n")) << "the contract's Exactness";
      const json j = json::parse(r.out);
      check_triangulate_json(j, file, k, measure);
      // The same optimum as the library.
      const hodt::Measure& m = hodt::decomposable_measure(measure);
      hodt::SolveResult lib;
      if (k == "inf") {
        lib = hodt::solve_polygon_unrestricted(d, m);
      } else {
        const hodt::OrderK ok(d.points(), std::stoi(k));
        lib = hodt::solve_polygon(d, ok, std::stoi(k), m);
      }
      ASSERT_TRUE(lib.found) << measure << " k = " << k;
      EXPECT_EQ(j["value"].get<double>(), lib.value) << measure << " k = " << k;
    }
  }
  // A larger k is never worse.
  auto value = [&](const std::string& k, const std::string& m) {
    return run_json("triangulate " + quote(file) + " --k " + k + " --measure " + m)["value"]
        .get<double>();
  };
  EXPECT_LE(value("2", "min-weight"), value("0", "min-weight"));
  EXPECT_LE(value("inf", "min-weight"), value("2", "min-weight"));
  EXPECT_GE(value("2", "max-min-angle"), value("0", "max-min-angle"));
}

TEST_F(Cli, TriangulateWithZAndPretty) {
  // A polygon with elevations: vertices carry z.
  const fs::path p = dir_ / "z.poly";
  {
    std::ofstream(p) << "5 2 1 0\n0 0 0 10\n1 4 0 11\n2 5 3 12\n3 2 5 13\n4 -1 3 14\n"
                        "5 0\n0 0 1\n1 1 2\n2 2 3\n3 3 4\n4 4 0\n0\n";
  }
  const json j = run_json("triangulate " + quote(p.string()) + " --k 1 --measure max-min-angle");
  check_triangulate_json(j, p.string(), "1", "max-min-angle");
  EXPECT_EQ(j["vertices"][2], json::parse("[5,3,12]"));
  const CliRun pretty =
      run("triangulate " + quote(p.string()) + " --k 1 --measure max-min-angle --pretty");
  EXPECT_EQ(pretty.status, 0);
  EXPECT_GT(lines_of(pretty.out).size(), 5u);
  EXPECT_EQ(json::parse(pretty.out), j);
}

TEST_F(Cli, TriangulateOff) {
  const std::string file = data("cli-no-order0.poly");
  const hodt::Domain d = hodt::read_domain(file);
  const json j = run_json("triangulate " + quote(file) + " --k 5 --measure min-weight");
  const CliRun r = run("triangulate " + quote(file) + " --k 5 --measure min-weight --format off");
  ASSERT_EQ(r.status, 0) << r.err;
  std::istringstream in(r.out);
  std::string magic;
  std::size_t nv = 0, nf = 0, ne = 9;
  in >> magic >> nv >> nf >> ne;
  EXPECT_EQ(magic, "OFF");
  EXPECT_EQ(nv, d.size());
  EXPECT_EQ(nf, j["triangles"].size());
  EXPECT_EQ(ne, 0u);
  for (std::size_t i = 0; i < nv; ++i) {
    double x, y, z;
    ASSERT_TRUE(in >> x >> y >> z);
    EXPECT_EQ(x, d.points()[i].x);
    EXPECT_EQ(y, d.points()[i].y);
    EXPECT_EQ(z, 0.0);
  }
  json faces = json::array();
  for (std::size_t f = 0; f < nf; ++f) {
    int c, a, b, e;
    ASSERT_TRUE(in >> c >> a >> b >> e);
    EXPECT_EQ(c, 3);
    faces.push_back({a, b, e});
  }
  std::string rest;
  EXPECT_FALSE(in >> rest) << "trailing '" << rest << "'";
  EXPECT_EQ(faces, j["triangles"]);
}

TEST_F(Cli, TriangulateEleAndNode) {
  const std::string file = kData + "/../../examples/data/polygon-60.poly";
  const json j = run_json("triangulate " + quote(file) + " --k 2 --measure min-weight");
  const std::string ele = out_path("tri.ele");
  const CliRun r = run("triangulate " + quote(file) +
                       " --k 2 --measure min-weight --format ele -o " + quote(ele));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(scratch_files(), (std::vector<std::string>{"tri.ele", "tri.node"}));
  // The .node reads back as the same points; the .ele as the same triangles, whose orders
  // `hodt order` confirms.
  const std::string node = out_path("tri.node");
  const hodt::Domain in = hodt::read_domain(file);
  const hodt::Domain back = hodt::read_domain(node);
  EXPECT_EQ(back.points(), in.points());
  EXPECT_FALSE(back.has_z());
  const json o = run_json("order " + quote(file) + " --triangulation " + quote(ele));
  EXPECT_EQ(o["triangles"], j["triangles"]);
  EXPECT_EQ(o["orders"], j["orders"]);
  // (The .node alone is a point set, whose domain is the convex hull: not this polygon.)
  // -o is required; an OUT ending in .node would be overwritten by the .node.
  expect_error(run("triangulate " + quote(file) + " --k 2 --measure min-weight --format ele"),
               "hodt: error: --format ele ", "ele to stdout");
  expect_error(run("triangulate " + quote(file) + " --k 2 --measure min-weight --format ele -o " +
                   quote(out_path("x.node"))),
               "hodt: error: -o: ", "ele to .node");
  EXPECT_FALSE(fs::exists(out_path("x.node")));
  // OUT without extension: OUT and OUT.node.
  fs::remove(ele);
  fs::remove(node);
  ASSERT_EQ(run("triangulate " + quote(file) + " --k 2 --measure min-weight --format ele -o " +
                quote(out_path("mesh")))
                .status,
            0);
  EXPECT_EQ(scratch_files(), (std::vector<std::string>{"mesh", "mesh.node"}));
}

std::size_t count_of(const std::string& s, const std::string& part) {
  std::size_t c = 0;
  for (std::size_t p = 0; (p = s.find(part, p)) != std::string::npos; p += part.size()) ++c;
  return c;
}

TEST_F(Cli, TriangulateSvg) {
  const std::string file = data("cli-no-order0.poly");
  const std::string svg_path = out_path("t.svg");
  const CliRun r = run("triangulate " + quote(file) +
                       " --k inf --measure min-weight --format svg -o " + quote(svg_path));
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string svg = slurp(svg_path);
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_TRUE(Contains(svg, "<svg xmlns=\"http://www.w3.org/2000/svg\""));
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
  EXPECT_TRUE(Contains(svg, "k = inf"));
  EXPECT_TRUE(Contains(svg, "min-weight = "));
  EXPECT_EQ(count_of(svg, "<circle"), 10u);                 // few vertices: dots
  EXPECT_EQ(count_of(svg, "class=\"vertex-label\""), 10u);  // and their indices
  // Order 0 is white.
  EXPECT_TRUE(Contains(svg, "class=\"order-0\" fill=\"#ffffff\""));
  // A dense polygon: no dots, no labels.
  const fs::path big = dir_ / "big.poly";
  ASSERT_EQ(run("generate polygon --n 400 --seed 3 -o " + quote(big.string())).status, 0);
  ASSERT_EQ(run("triangulate " + quote(big.string()) +
                " --k inf --measure min-weight --format "
                "svg -o " +
                quote(svg_path))
                .status,
            0);
  const std::string dense = slurp(svg_path);
  EXPECT_EQ(count_of(dense, "<circle"), 0u);
  EXPECT_EQ(count_of(dense, "class=\"vertex-label\""), 0u);
  EXPECT_EQ(dense.substr(dense.size() - 7), "</svg>\n");
}

TEST_F(Cli, TriangulateNoOrderKTriangulation) {
  const std::string file = data("cli-no-order0.poly");
  for (const std::string k : {"0", "4"}) {
    for (const std::string format : {"json", "svg", "ele"}) {
      const std::string args = "triangulate " + quote(file) + " --k " + k +
                               " --measure min-weight --format " + format + " -o " +
                               quote(out_path("x." + format));
      const CliRun r = run(args);
      EXPECT_EQ(r.status, 3) << args << "\n" << r.err;
      EXPECT_EQ(r.out, "");
      EXPECT_EQ(r.err, "hodt: no order-" + k + " triangulation of " + file +
                           " exists; the lowest order with one is 5\n");
      EXPECT_TRUE(scratch_files().empty()) << args;
    }
  }
  const json j = run_json("triangulate " + quote(file) + " --k 5 --measure min-max-order");
  EXPECT_EQ(j["value"], 5.0);
  EXPECT_EQ(j["max_order"], 5);
  check_triangulate_json(j, file, "5", "min-max-order");
}

TEST_F(Cli, TriangulateBadInputs) {
  const std::string o = " -o " + quote(out_path());
  const std::string poly = quote(data("cli-no-order0.poly"));
  // A repeated vertex and a repeated boundary vertex, made here.
  const fs::path rep = dir_ / "repeated.poly";
  {
    std::ofstream(rep)
        << "4 2 0 0\n0 0 0\n1 1 0\n2 1 1\n3 1 0\n4 0\n0 0 1\n1 1 2\n2 2 3\n3 3 0\n0\n";
  }
  struct Case {
    std::string args;
    std::string prefix;
    std::string part;
  };
  const std::vector<Case> cases = {
      {"triangulate " + quote(data("bad-selfintersect.poly")) + " --k 1 --measure min-weight" + o,
       "hodt: error: " + data("bad-selfintersect.poly") + ":10: ", "intersects itself"},
      {"triangulate " + quote(rep.string()) + " --k 1 --measure min-weight" + o,
       "hodt: error: " + rep.string() + ":5: ", "duplicate point"},
      {"triangulate " + quote(data("bad-duplicate.xyz")) + " --k 1 --measure min-weight" + o,
       "hodt: error: " + data("bad-duplicate.xyz") + ":5: ", "duplicate point"},
      {"triangulate " + poly + " --k 1 --measure min-wieght" + o,
       "hodt: error: --measure: unknown measure 'min-wieght'", "min-max-radius-edge"},
      {"triangulate " + poly + " --k 1 --measure min-local-minima" + o,
       "hodt: error: --measure: 'min-local-minima' needs elevations (z) and " +
           data("cli-no-order0.poly"),
       "has none"},
      {"triangulate " + poly + " --k 1 --measure max-convex-edges" + o,
       "hodt: error: --measure: 'max-convex-edges' needs elevations (z)", "has none"},
      {"triangulate " + poly + " --k 1 --measure min-weight --format png" + o,
       "hodt: error: --format: unknown format 'png'", "json, off, ele or svg"},
      {"triangulate " + poly + " --k -1 --measure min-weight" + o, "hodt: error: --k: ", ""},
      {"triangulate " + poly + " --k=-2 --measure min-weight" + o, "hodt: error: --k: ", ""},
      {"triangulate " + poly + " --k 1.5 --measure min-weight" + o, "hodt: error: --k: ", ""},
      {"triangulate " + poly + " --measure min-weight" + o, "hodt: error: --k", ""},
      {"triangulate " + poly + " --k 1" + o, "hodt: error: --measure", ""},
      {"triangulate " + quote(data("grid5.xyz")) +
           " --k 4 --measure min-weight --max-components 2 --region-solver enumerate" + o,
       "hodt: error: a region of " + data("grid5.xyz") + " (boundary ",
       "has 9 components inside, more than --max-components 2"},
      {"triangulate " + poly + " --k 1 --measure min-weight --region-solver simplex" + o,
       "hodt: error: --region-solver: unknown value 'simplex'", "auto, enumerate or milp"},
      {"triangulate " + poly + " --k 1 --measure min-weight --time-limit -1" + o,
       "hodt: error: --time-limit: expected a non-negative number of seconds", "'-1'"},
      {"triangulate " + poly + " --k 1 --measure min-weight --time-limit abc" + o,
       "hodt: error: --time-limit: expected a non-negative number of seconds", "'abc'"},
      {"triangulate " + poly + " --k 1 --measure min-weight --time-limit inf" + o,
       "hodt: error: --time-limit: expected a non-negative number of seconds", "'inf'"},
      {"triangulate " + poly + " --k 1 --measure min-weight --time-limit ''" + o,
       "hodt: error: --time-limit: expected a non-negative number of seconds", "''"},
  };
  for (const auto& c : cases) {
    const std::string line = expect_error(run(c.args), c.prefix, c.args);
    EXPECT_TRUE(Contains(line, c.part)) << c.args;
    EXPECT_FALSE(fs::exists(out_path())) << c.args;
    for (const auto& f : scratch_files()) EXPECT_EQ(f, "repeated.poly") << c.args;
  }
  // The unknown measure's message lists every valid name.
  const std::string line = expect_error(run("triangulate " + poly + " --k 1 --measure nope"),
                                        "hodt: error: --measure: ", "nope");
  for (const auto& name : hodt::decomposable_measure_names()) EXPECT_TRUE(Contains(line, name));
  for (const char* name :
       {"min-max-degree", "min-local-minima", "min-max-area-ratio", "max-convex-edges"})
    EXPECT_TRUE(Contains(line, name));
}

// --k inf on a point set or a polygon with points inside is k = n - 3 (no triangle has more
// points inside its circumcircle): the same triangulation, written with "k":"inf".
TEST_F(Cli, TriangulateInfOnPointSetsAndPolygonsWithPoints) {
  struct Case {
    std::string file, measure;
    int n;
  };
  for (const Case& c :
       {Case{"cli-kite.xyz", "min-weight", 6}, Case{"cli-kite.xyz", "max-min-angle", 6},
        Case{"cli-kite.xyz", "min-max-area-ratio", 6},
        Case{"interior-segments.poly", "max-convex-edges", 9}}) {
    SCOPED_TRACE(c.file + " " + c.measure);
    const std::string args = "triangulate " + quote(data(c.file)) + " --measure " + c.measure;
    const CliRun inf = run(args + " --k inf");
    ASSERT_EQ(inf.status, 0) << inf.err;
    json a = json::parse(inf.out), b = run_json(args + " --k " + std::to_string(c.n - 3));
    EXPECT_EQ(a["k"], "inf");
    a.erase("k");
    b.erase("k");
    EXPECT_EQ(a.dump(), b.dump());
  }
  // Few edges are fixed at k = n - 3: a larger point set is one region with many components,
  // refused by the enumeration, solved by the 0/1 program (auto, the default).
  expect_error(
      run("triangulate " + quote(data("cli-random-30.csv")) +
          " --k inf --measure min-weight --region-solver enumerate -o " + quote(out_path())),
      "hodt: error: a region of ", "more than --max-components 6");
  EXPECT_FALSE(fs::exists(out_path()));
  const std::string args =
      "triangulate " + quote(data("cli-random-30.csv")) + " --measure min-weight";
  json a = run_json(args + " --k inf"), b = run_json(args + " --k 27 --region-solver milp");
  EXPECT_EQ(a["k"], "inf");
  EXPECT_EQ(a["optimal"], true);
  EXPECT_NEAR(a["value"].get<double>(), b["value"].get<double>(), 1e-9 * b["value"].get<double>());
  // Beyond the 0/1 program's limit: refused at once, naming the size and the limit.
  const CliRun gen = run("generate points --n 201 --seed 3");
  ASSERT_EQ(gen.status, 0);
  const fs::path big = fs::path(out_path()).parent_path() / "big-201.xyz";
  {
    std::ofstream f(big);
    f << gen.out;
  }
  const auto t0 = std::chrono::steady_clock::now();
  expect_error(run("triangulate " + quote(big.string()) + " --k inf --measure min-weight -o " +
                   quote(out_path())),
               "hodt: error: --k inf: " + big.string() + " has 201 points",
               "is limited to 200 points: give a finite --k");
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(20));
  EXPECT_FALSE(fs::exists(out_path()));
  fs::remove(big);
}

TEST_F(Cli, TriangulateAndGenerateHelp) {
  const CliRun t = run("triangulate --help");
  EXPECT_EQ(t.status, 0);
  for (const std::string& name : hodt::decomposable_measure_names())
    EXPECT_TRUE(Contains(t.out, "  " + name + " ")) << name;
  for (const char* word : {"json", "off", "ele", "svg", "Example", "hodt triangulate ", "inf",
                           "Exit 3", ".xyz", "Output"})
    EXPECT_TRUE(Contains(t.out, word)) << word;
  const CliRun g = run("generate --help");
  EXPECT_EQ(g.status, 0);
  for (const char* word :
       {"points", "polygon", "terrain", "--seed", ".poly", ".xyz", "Example", "hodt generate "})
    EXPECT_TRUE(Contains(g.out, word)) << word;
}

// ---- hodt generate ------------------------------------------------------------------------

TEST_F(Cli, GenerateIsDeterministicAndReadsBack) {
  for (const std::string kind : {"points", "polygon", "terrain"}) {
    const std::string ext = kind == "polygon" ? ".poly" : ".xyz";
    const std::string a = out_path("a" + ext);
    const std::string b = out_path("b" + ext);
    ASSERT_EQ(run("generate " + kind + " --n 50 --seed 9 -o " + quote(a)).status, 0) << kind;
    ASSERT_EQ(run("generate " + kind + " --n 50 --seed 9 -o " + quote(b)).status, 0) << kind;
    EXPECT_EQ(slurp(a), slurp(b)) << kind;
    const CliRun s = run("generate " + kind + " --n 50 --seed 9");
    EXPECT_EQ(s.status, 0);
    EXPECT_EQ(s.err, "");
    EXPECT_EQ(s.out, slurp(a)) << kind << ": stdout and -o differ";
    EXPECT_EQ(s.out.rfind("# hodt generate " + kind + " --n 50 --seed 9\n", 0), 0u) << kind;
    EXPECT_NE(run("generate " + kind + " --n 50 --seed 10").out, s.out) << kind;
    // Default seed 1.
    EXPECT_EQ(run("generate " + kind + " --n 20").out,
              run("generate " + kind + " --n 20 --seed 1").out);
    // Reads back exactly: the same numbers as the library's generator.
    const hodt::Domain d = hodt::read_domain(a);
    ASSERT_EQ(d.size(), 50u);
    if (kind == "points") {
      EXPECT_TRUE(d.is_point_set());
      EXPECT_FALSE(d.has_z());
      EXPECT_EQ(d.points(), hodt::random_points(50, 9));
    } else if (kind == "terrain") {
      EXPECT_TRUE(d.is_point_set());
      const hodt::Terrain t = hodt::random_terrain(50, 9);
      EXPECT_EQ(d.points(), t.points);
      EXPECT_EQ(d.z(), t.z);
    } else {
      EXPECT_TRUE(d.is_simple_polygon());
      EXPECT_EQ(d.points(), hodt::random_delaunay_polygon(50, 9));  // --shape delaunay default
      std::vector<int> cycle(50);
      for (int i = 0; i < 50; ++i) cycle[static_cast<std::size_t>(i)] = i;
      EXPECT_EQ(d.boundary(), cycle);  // counter-clockwise, in vertex order
      // And hodt triangulates it.
      const json j = run_json("triangulate " + quote(a) + " --k inf --measure min-weight");
      EXPECT_EQ(j["triangles"].size(), 48u);
    }
  }
}

TEST_F(Cli, GeneratePointsInADisk) {
  const std::string a = out_path("disk.xyz");
  const CliRun r = run("generate points --n 80 --seed 5 --domain disk -o " + quote(a));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(slurp(a).rfind("# hodt generate points --n 80 --seed 5 --domain disk\n", 0), 0u);
  EXPECT_EQ(hodt::read_domain(a).points(), hodt::random_disk_points(80, 5));
  EXPECT_EQ(run("generate points --n 80 --seed 5 --domain disk").out, slurp(a));
  // The default is the square, and naming it changes nothing (the header included).
  EXPECT_EQ(run("generate points --n 80 --seed 5 --domain square").out,
            run("generate points --n 80 --seed 5").out);
  const CliRun h = run("generate --help");
  EXPECT_TRUE(Contains(h.out, "--domain")) << h.out;
}

TEST_F(Cli, GeneratePolygonShapes) {
  const std::string del = out_path("del.poly"), part = out_path("part.poly");
  ASSERT_EQ(run("generate polygon --n 60 --seed 7 -o " + quote(del)).status, 0);
  EXPECT_EQ(slurp(del), run("generate polygon --n 60 --seed 7 --shape delaunay").out);
  const CliRun p = run("generate polygon --n 60 --seed 7 --shape partition -o " + quote(part));
  ASSERT_EQ(p.status, 0) << p.err;
  EXPECT_EQ(slurp(part).rfind("# hodt generate polygon --n 60 --seed 7 --shape partition\n", 0),
            0u);
  EXPECT_EQ(hodt::read_domain(del).points(), hodt::random_delaunay_polygon(60, 7));
  EXPECT_EQ(hodt::read_domain(part).points(), hodt::random_simple_polygon(60, 7));
  // The Delaunay polygon has order-k triangulations for every k, even 0.
  for (const std::string k : {"0", "1", "3", "5"}) {
    const json j = run_json("triangulate " + quote(del) + " --k " + k + " --measure min-weight");
    EXPECT_EQ(j["triangles"].size(), 58u) << k;
  }
  const json j = run_json("triangulate " + quote(del) + " --k inf --measure min-max-order");
  EXPECT_EQ(j["value"], 0.0);
  // The spiky one has none at k = 3.
  const CliRun r = run("triangulate " + quote(part) + " --k 3 --measure min-weight");
  EXPECT_EQ(r.status, 3) << r.err;
  const CliRun h = run("generate --help");
  for (const char* word : {"--shape", "delaunay", "partition"})
    EXPECT_TRUE(Contains(h.out, word)) << word;
}

TEST_F(Cli, GenerateUsageErrors) {
  const std::string o = " -o " + quote(out_path());
  for (const auto& [args, prefix] : std::vector<std::pair<std::string, std::string>>{
           {"generate circles --n 10" + o, "hodt: error: generate: unknown kind 'circles'"},
           {"generate points" + o, "hodt: error: --n"},
           {"generate points --n 2" + o, "hodt: error: --n: at least 3"},
           {"generate points --n ten" + o, "hodt: error: --n: "},
           {"generate points --n -5" + o, "hodt: error: "},
           {"generate points --n 10 --seed x" + o, "hodt: error: --seed: "},
           {"generate --n 10" + o, "hodt: error: KIND"},
           {"generate polygon --n 10 --shape star" + o, "hodt: error: --shape: unknown shape"},
           {"generate points --n 10 --shape partition" + o, "hodt: error: --shape: only for"},
           {"generate points --n 10 --domain circle" + o,
            "hodt: error: --domain: unknown domain 'circle' (expected square or disk)"},
           {"generate points --n 10 --domain square,disk" + o, "hodt: error: --domain: unknown"},
           {"generate polygon --n 10 --domain disk" + o, "hodt: error: --domain: only for points"},
           {"generate terrain --n 10 --domain square" + o, "hodt: error: --domain: only for"},
       }) {
    expect_error(run(args), prefix, args);
    EXPECT_FALSE(fs::exists(out_path())) << args;
  }
}

// ---- hodt analyze: regions ------------------------------------------------------------------

json regions_json_of(const std::vector<hodt::Region>& regions) {
  json list = json::array();
  for (const auto& r : regions) {
    json comps = json::array();
    for (const auto& c : r.components) {
      json edges = json::array();
      for (const auto& e : c.edges) edges.push_back({e[0], e[1]});
      comps.push_back({{"vertices", c.vertices}, {"edges", edges}});
    }
    list.push_back({{"boundary", r.boundary}, {"size", r.size}, {"components", comps}});
  }
  return list;
}

TEST_F(Cli, AnalyzeRegionsAgreeWithTheLibrary) {
  const std::string file = data("cli-random-30.csv");
  const hodt::Domain d = hodt::read_domain(file);
  const auto hull = hodt::convex_hull_with_collinear(d.points());
  for (const std::string k : {"0", "1", "3", "inf"}) {
    const int kk = k == "inf" ? static_cast<int>(d.size()) : std::stoi(k);
    const hodt::OrderK ok(d.points(), kk);
    const int q = std::min(kk, ok.max_k());
    const hodt::FixedEdgePartition part(ok);
    const auto regions = part.regions(q);
    const auto f = hodt::figures_of(regions);
    // The keys of "regions" in the order of the contract, then "list" with --regions.
    const CliRun plain = run("analyze " + quote(file) + " --k " + k);
    EXPECT_EQ(plain.status, 0) << plain.err;
    const auto at = plain.out.find(",\"regions\":{\"count\":");
    ASSERT_NE(at, std::string::npos) << plain.out;
    std::size_t last = at;
    for (const char* key :
         {"\"avg_size\":", "\"max_size\":", "\"avg_components\":", "\"max_components\":"}) {
      const auto p = plain.out.find(key, last);
      EXPECT_NE(p, std::string::npos) << key;
      last = p;
    }
    const json a = json::parse(plain.out);
    EXPECT_EQ(a["regions"].size(), 5u);
    EXPECT_EQ(a["regions"]["count"], f.count);
    EXPECT_EQ(a["regions"]["avg_size"].get<double>(), f.avg_size);
    EXPECT_EQ(a["regions"]["max_size"], f.max_size);
    EXPECT_EQ(a["regions"]["avg_components"].get<double>(), f.avg_components);
    EXPECT_EQ(a["regions"]["max_components"], f.max_components);
    const json b = run_json("analyze " + quote(file) + " --k " + k + " --regions");
    json without_list = b;
    without_list["regions"].erase("list");
    EXPECT_EQ(without_list, a);
    ASSERT_EQ(b["regions"]["list"].size(), f.count);
    EXPECT_EQ(b["regions"]["list"], regions_json_of(regions));
    std::size_t total = 0;
    for (const auto& r : b["regions"]["list"]) total += r["size"].get<std::size_t>();
    EXPECT_EQ(total, 2 * d.size() - 2 - hull.size());  // every Delaunay triangle once
  }
}

TEST_F(Cli, AnalyzeRegionsOfHandMadeSets) {
  const std::string hex = quote(data("regions-hexagon.xyz"));
  json j = run_json("analyze " + hex + " --k 1 --regions");
  EXPECT_EQ(j["regions"]["count"], 2);
  EXPECT_EQ(j["regions"]["list"], json::parse(R"([
      {"boundary":[3,4,5,0,6],"size":3,"components":[]},
      {"boundary":[3,6,0,1,2],"size":3,"components":[]}])"));
  j = run_json("analyze " + hex + " --k 4 --regions");
  EXPECT_EQ(j["regions"], json::parse(R"({"count":1,"avg_size":6.0,"max_size":6,
      "avg_components":1.0,"max_components":1,"list":[{"boundary":[3,4,5,0,1,2],"size":6,
      "components":[{"vertices":[6],"edges":[]}]}]})"));
  j = run_json("analyze " + quote(data("regions-nested.xyz")) + " --k 3 --regions");
  EXPECT_EQ(j["regions"]["list"], json::parse(R"([{"boundary":[3,4,5,0,1,2],"size":10,
      "components":[{"vertices":[7,8],"edges":[[7,8]]},{"vertices":[6],"edges":[]}]}])"));
  EXPECT_DOUBLE_EQ(j["regions"]["avg_components"].get<double>(), 2.0);
  // A polygon input: the regions (like every figure of analyze) are those of its vertex set.
  for (const std::string k : {"0", "2", "3", "6", "inf"}) {
    const CliRun xyz =
        run("analyze " + quote(data("regions-nested.xyz")) + " --k " + k + " --regions");
    const CliRun poly =
        run("analyze " + quote(data("regions-nested.poly")) + " --k " + k + " --regions");
    EXPECT_EQ(poly.status, 0) << poly.err;
    EXPECT_EQ(poly.out, xyz.out) << k;
  }
  // --pretty keeps it valid and indented.
  const CliRun pretty = run("analyze " + hex + " --k 4 --regions --pretty");
  EXPECT_EQ(pretty.status, 0);
  EXPECT_GT(lines_of(pretty.out).size(), 10u);
  EXPECT_EQ(json::parse(pretty.out), j = run_json("analyze " + hex + " --k 4 --regions"));
}

TEST_F(Cli, AnalyzeSvg) {
  const CliRun r = run("analyze " + quote(data("cli-kite.xyz")) + " --k 2 --format svg -o " +
                       quote(out_path("r.svg")));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "");
  const std::string svg = slurp(out_path("r.svg"));
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
  auto count = [&](const std::string& what) {
    std::size_t c = 0;
    for (std::size_t p = 0; (p = svg.find(what, p)) != std::string::npos; ++p) ++c;
    return c;
  };
  EXPECT_EQ(count("<line"), 10u);    // the 10 fixed edges (no component inside)
  EXPECT_EQ(count("<circle"), 6u);   // the points
  EXPECT_EQ(count("<polygon"), 1u);  // the largest region's boundary
  EXPECT_EQ(count("<path"), 1u);     // its triangles, shaded
  EXPECT_TRUE(Contains(svg,
                       "6 points, k = 2: 10 fixed edges, 5 regions; the largest (shaded): 2 "
                       "triangles, 0 components inside"));
  // The hexagon at k = 4: the centre is a component of the shaded region, marked.
  const CliRun h = run("analyze " + quote(data("regions-hexagon.xyz")) + " --k 4 --format svg");
  EXPECT_EQ(h.status, 0);
  EXPECT_TRUE(Contains(h.out, "the largest (shaded): 6 triangles, 1 component inside"));
  expect_error(
      run("analyze " + quote(data("cli-kite.xyz")) + " --k 2 --format png -o " + quote(out_path())),
      "hodt: error: --format: ", "bad format");
  // A larger set reads too (no points drawn above 20000, thin lines).
  const CliRun g = run("generate points --n 3000 --seed 4 -o " + quote(out_path("p.xyz")));
  ASSERT_EQ(g.status, 0);
  const CliRun big = run("analyze " + quote(out_path("p.xyz")) + " --k 6 --format svg");
  EXPECT_EQ(big.status, 0) << big.err;
  EXPECT_TRUE(Contains(big.out, "3000 points, k = 6: "));
}

// ---- hodt experiment --------------------------------------------------------------------

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::vector<std::string> split_on(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  std::istringstream in(s);
  while (std::getline(in, cur, sep)) out.push_back(cur);
  return out;
}

TEST_F(Cli, ExperimentTablesCsvAndSvg) {
  const std::string csv = out_path("e.csv"), svg = out_path("e.svg");
  const std::string args = "experiment --n 100,200 --k 1-3 --runs 3 --seed 7";
  const CliRun r = run(args + " --threads 2 --csv " + quote(csv) + " --svg " + quote(svg));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");  // no progress bar when stderr is not a terminal
  const auto lines = lines_of(r.out);
  ASSERT_EQ(lines.size(), 13u) << r.out;
  EXPECT_EQ(lines[0].rfind("Table 1: components per region", 0), 0u);
  EXPECT_EQ(lines[7].rfind("Table 2: region size in Delaunay triangles", 0), 0u);
  for (int t : {0, 7}) {
    EXPECT_EQ(lines[t + 1], "");
    EXPECT_EQ(lines[t + 2], "| n | k = 1 | k = 2 | k = 3 |");
    EXPECT_EQ(lines[t + 3], "|---|---|---|---|");
    EXPECT_EQ(lines[t + 4].rfind("| 100 | ", 0), 0u);
    EXPECT_EQ(lines[t + 5].rfind("| 200 | ", 0), 0u);
  }
  // k = 1: no components, regions of 1 or 2 triangles (triangles and quadrilaterals).
  EXPECT_EQ(lines[4].rfind("| 100 | 0.000 / 0.000 | ", 0), 0u);
  EXPECT_TRUE(Contains(lines[11], " / 2.00 | "));
  // The CSV: the header of the contract, one row per (n, k), in the order of the tables.
  const auto rows = lines_of(slurp(csv));
  ASSERT_EQ(rows.size(), 7u);
  EXPECT_EQ(rows[0], "n,k,runs,avg_components,max_components,avg_size,max_size");
  std::size_t i = 1;
  for (int n : {100, 200})
    for (int k = 1; k <= 3; ++k, ++i) {
      const auto cells = split_on(rows[i], ',');
      ASSERT_EQ(cells.size(), 7u) << rows[i];
      EXPECT_EQ(cells[0], std::to_string(n));
      EXPECT_EQ(cells[1], std::to_string(k));
      EXPECT_EQ(cells[2], "3");
      const double avg_size = std::stod(cells[5]), max_size = std::stod(cells[6]);
      EXPECT_GE(max_size, avg_size);
      EXPECT_GE(avg_size, 1.0);
      if (k == 1) {
        EXPECT_EQ(cells[3], "0");
        EXPECT_EQ(cells[4], "0");
        EXPECT_LE(max_size, 2.0);
      }
      // The table shows the same figures, rounded.
      char cell[64];
      std::snprintf(cell, sizeof cell, " %.2f / %.2f |", avg_size, max_size);
      EXPECT_TRUE(Contains(lines[9 + (n == 100 ? 2 : 3)], cell)) << cell;
    }
  // The plot: four panels, one line per n in each.
  const std::string plot = slurp(svg);
  EXPECT_EQ(plot.rfind("<?xml", 0), 0u);
  EXPECT_EQ(plot.substr(plot.size() - 7), "</svg>\n");
  std::size_t polylines = 0;
  for (std::size_t p = 0; (p = plot.find("<polyline", p)) != std::string::npos; ++p) ++polylines;
  EXPECT_EQ(polylines, 8u);
  EXPECT_TRUE(Contains(plot, "n = 200"));
  // The same figures with one thread.
  const std::string csv1 = out_path("e1.csv");
  const CliRun one = run(args + " --threads 1 --csv " + quote(csv1));
  EXPECT_EQ(one.status, 0) << one.err;
  EXPECT_EQ(one.out, r.out);
  EXPECT_EQ(slurp(csv1), slurp(csv));
  // Another seed, other point sets.
  EXPECT_NE(run("experiment --n 100,200 --k 1-3 --runs 3 --seed 8").out, r.out);
}

TEST_F(Cli, ExperimentAgreesWithTheLibrary) {
  // Run r of size n uses random_points(n, h(h(h(S) ^ n) ^ r)), h = splitmix64 (the help).
  const std::string csv = out_path("e.csv");
  const CliRun r = run("experiment --n 60,90 --k 0,2,5 --runs 2 --seed 11 --csv " + quote(csv));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = lines_of(slurp(csv));
  ASSERT_EQ(rows.size(), 7u);
  std::size_t i = 1;
  for (std::uint64_t n : {60u, 90u}) {
    std::vector<std::vector<hodt::RegionFigures>> runs;
    for (std::uint64_t run_index = 0; run_index < 2; ++run_index) {
      const auto p = hodt::random_points(n, splitmix64(splitmix64(splitmix64(11) ^ n) ^ run_index));
      const hodt::OrderK ok(p, 5);
      const hodt::FixedEdgePartition part(ok);
      runs.push_back({part.figures(0), part.figures(2), part.figures(5)});
    }
    for (std::size_t j = 0; j < 3; ++j, ++i) {
      const auto cells = split_on(rows[i], ',');
      ASSERT_EQ(cells.size(), 7u);
      const auto& a = runs[0][j];
      const auto& b = runs[1][j];
      EXPECT_EQ(std::stod(cells[3]), (a.avg_components + b.avg_components) / 2) << rows[i];
      EXPECT_EQ(
          std::stod(cells[4]),
          (static_cast<double>(a.max_components) + static_cast<double>(b.max_components)) / 2);
      EXPECT_EQ(std::stod(cells[5]), (a.avg_size + b.avg_size) / 2) << rows[i];
      EXPECT_EQ(std::stod(cells[6]),
                (static_cast<double>(a.max_size) + static_cast<double>(b.max_size)) / 2);
    }
  }
}

TEST_F(Cli, ExperimentInADiskAgreesWithTheLibrary) {
  // Run r of size n in the disk uses random_disk_points(n, h(h(h(S) ^ n) ^ r)); with both
  // domains the CSV has a first column domain, the square's rows those of --domain square.
  const std::string csv = out_path("e.csv"), csv_square = out_path("s.csv");
  const std::string svg = out_path("e.svg");
  const std::string args = "experiment --n 70,110 --k 1,3,6 --runs 3 --seed 13";
  const CliRun r =
      run(args + " --domain square,disk --threads 2 --csv " + quote(csv) + " --svg " + quote(svg));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = lines_of(slurp(csv));
  ASSERT_EQ(rows.size(), 13u);
  EXPECT_EQ(rows[0], "domain,n,k,runs,avg_components,max_components,avg_size,max_size");
  const CliRun sq = run(args + " --csv " + quote(csv_square));
  ASSERT_EQ(sq.status, 0) << sq.err;
  const auto square_rows = lines_of(slurp(csv_square));
  ASSERT_EQ(square_rows.size(), 7u);
  for (std::size_t i = 1; i < 7; ++i) EXPECT_EQ(rows[i], "square," + square_rows[i]);
  std::size_t i = 7;
  bool some_component = false;
  for (std::uint64_t n : {70u, 110u}) {
    std::vector<std::vector<hodt::RegionFigures>> runs;
    for (std::uint64_t run_index = 0; run_index < 3; ++run_index) {
      const auto p =
          hodt::random_disk_points(n, splitmix64(splitmix64(splitmix64(13) ^ n) ^ run_index));
      const hodt::OrderK ok(p, 6);
      const hodt::FixedEdgePartition part(ok);
      runs.push_back({part.figures(1), part.figures(3), part.figures(6)});
    }
    for (std::size_t j = 0; j < 3; ++j, ++i) {
      const auto cells = split_on(rows[i], ',');
      ASSERT_EQ(cells.size(), 8u);
      EXPECT_EQ(cells[0], "disk");
      EXPECT_EQ(cells[1], std::to_string(n));
      double avg_c = 0, max_c = 0, avg_s = 0, max_s = 0;
      for (const auto& per_run : runs) {  // summed in run order, as the command does
        avg_c += per_run[j].avg_components;
        max_c += static_cast<double>(per_run[j].max_components);
        avg_s += per_run[j].avg_size;
        max_s += static_cast<double>(per_run[j].max_size);
      }
      EXPECT_EQ(std::stod(cells[4]), avg_c / 3) << rows[i];
      EXPECT_EQ(std::stod(cells[5]), max_c / 3) << rows[i];
      EXPECT_EQ(std::stod(cells[6]), avg_s / 3) << rows[i];
      EXPECT_EQ(std::stod(cells[7]), max_s / 3) << rows[i];
      some_component = some_component || max_c > 0;
    }
  }
  EXPECT_TRUE(some_component);  // k = 6 has regions with components: not a trivial comparison
  // The tables: the square's two, then the disk's two, each naming its domain.
  const auto lines = lines_of(r.out);
  ASSERT_EQ(lines.size(), 27u) << r.out;
  EXPECT_EQ(lines[0].rfind("Table 1: components per region, points uniform in the unit square", 0),
            0u);
  EXPECT_EQ(lines[14].rfind("Table 1: components per region, points uniform in the unit disk", 0),
            0u);
  EXPECT_EQ(lines[21].rfind("Table 2: region size in Delaunay triangles, points uniform in the "
                            "unit disk",
                            0),
            0u);
  // The plot: both domains' lines (the disk's dashed) and a legend naming both.
  const std::string plot = slurp(svg);
  std::size_t polylines = 0, dashed = 0;
  for (std::size_t p = 0; (p = plot.find("<polyline", p)) != std::string::npos; ++p) {
    ++polylines;
    if (plot.substr(p, plot.find('>', p) - p).find("stroke-dasharray") != std::string::npos)
      ++dashed;
  }
  EXPECT_EQ(polylines, 16u);
  EXPECT_EQ(dashed, 8u);
  EXPECT_TRUE(Contains(plot, "unit square") && Contains(plot, "unit disk"));
  // Thread count and domain order change nothing in the disk's figures.
  const std::string csv1 = out_path("e1.csv");
  const CliRun one = run(args + " --domain disk --threads 1 --csv " + quote(csv1));
  ASSERT_EQ(one.status, 0) << one.err;
  const auto disk_rows = lines_of(slurp(csv1));
  ASSERT_EQ(disk_rows.size(), 7u);
  for (std::size_t q = 1; q < 7; ++q) EXPECT_EQ(disk_rows[q], rows[6 + q]);
  EXPECT_EQ(lines_of(one.out).size(), 13u);
  EXPECT_TRUE(Contains(one.out, "points uniform in the unit disk"));
}

TEST_F(Cli, ExperimentUsageErrors) {
  const std::string c = " --csv " + quote(out_path("e.csv"));
  for (const auto& [args, prefix] : std::vector<std::pair<std::string, std::string>>{
           {"experiment --k 5-2" + c, "hodt: error: --k: empty range '5-2'"},
           {"experiment --k 1-" + c, "hodt: error: --k: expected orders"},
           {"experiment --k a-3" + c, "hodt: error: --k: expected orders"},
           {"experiment --k 1,,3" + c, "hodt: error: --k: expected orders"},
           {"experiment --k ''" + c, "hodt: error: --k: expected orders"},
           {"experiment --k -1" + c, "hodt: error: --k: "},
           {"experiment --k 1-3,2" + c, "hodt: error: --k: order 2 is given twice"},
           {"experiment --k 1-2000" + c, "hodt: error: --k: orders up to 1000"},
           {"experiment --n 0" + c, "hodt: error: --n: a point set needs at least 3 points"},
           {"experiment --n 2" + c, "hodt: error: --n: a point set needs at least 3 points"},
           {"experiment --n 1000,,2000" + c, "hodt: error: --n: expected a comma-separated list"},
           {"experiment --n 1000,x" + c, "hodt: error: --n: expected a comma-separated list"},
           {"experiment --n 100,100" + c, "hodt: error: --n: 100 is given twice"},
           {"experiment --n 100000000" + c, "hodt: error: --n: 100000000 is too large"},
           {"experiment --runs 0" + c, "hodt: error: --runs: expected a positive integer, got '0'"},
           {"experiment --runs two" + c, "hodt: error: --runs: expected a positive integer"},
           {"experiment --threads 1.5" + c,
            "hodt: error: --threads: expected a non-negative integer, got '1.5'"},
           {"experiment --threads 2000" + c, "hodt: error: --threads: 2000 is too large"},
           {"experiment --seed x" + c, "hodt: error: --seed: expected a non-negative integer"},
           {"experiment --bogus" + c, "hodt: error: "},
           {"experiment --domain circle" + c,
            "hodt: error: --domain: unknown domain 'circle' (expected square, disk or "
            "square,disk)"},
           {"experiment --domain square,,disk" + c, "hodt: error: --domain: unknown domain ''"},
           {"experiment --domain disk,disk" + c, "hodt: error: --domain: disk is given twice"},
       }) {
    expect_error(run(args), prefix, args);
    EXPECT_FALSE(fs::exists(out_path("e.csv"))) << args;
  }
  const CliRun h = run("experiment --help");
  EXPECT_EQ(h.status, 0);
  for (const char* word : {"Example", "--csv", "--svg", "--threads", "--seed",
                           "n,k,runs,avg_components,max_components,avg_size,max_size"})
    EXPECT_TRUE(Contains(h.out, word)) << word;
}

}  // namespace
