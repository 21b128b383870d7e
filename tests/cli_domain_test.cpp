// SPDX-License-Identifier: GPL-3.0-or-later
// Command-line tests of `hodt triangulate` on point sets (fixed-edge regions) and on polygons
// with points and segments inside (Theorem 5): the binary against the library, the validity
// of the joined result, independence from the thread count, exit 3 with the lowest order.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <set>
#include <string>
#include <vector>

#include "cli_fixture.hpp"
#include "hodt/domain.hpp"
#include "hodt/io.hpp"
#include "hodt/measure.hpp"
#include "hodt/nondecomposable.hpp"
#include "hodt/order_k.hpp"
#include "hodt/solve_domain.hpp"
#include "hodt/triangulation.hpp"

using namespace hodt_cli_test;

namespace {

class CliDomain : public Cli {};

std::vector<std::array<int, 3>> triangles_of(const json& j) {
  std::vector<std::array<int, 3>> t;
  for (const auto& x : j["triangles"])
    t.push_back({x[0].get<int>(), x[1].get<int>(), x[2].get<int>()});
  return t;
}

TEST_F(CliDomain, PointSetAgreesWithTheLibrary) {
  const std::string file = data("cli-random-30.csv");
  const hodt::Domain d = hodt::read_domain(file);
  ASSERT_TRUE(d.is_point_set());
  const hodt::OrderK ok(d.points(), 4);
  double previous = 1e300;
  for (const char* m : {"min-weight", "max-min-angle", "min-max-edge"})
    for (int k = 0; k <= 4; ++k) {
      const std::string args =
          "triangulate " + quote(file) + " --k " + std::to_string(k) + " --measure " + m;
      const json j = run_json(args);
      ASSERT_TRUE(j.is_object()) << args;
      const hodt::DomainSolveResult lib =
          hodt::solve_domain(d, ok, k, hodt::decomposable_measure(m));
      ASSERT_EQ(lib.status, hodt::DomainSolveResult::Status::Found) << args;
      EXPECT_EQ(j["value"].get<double>(), lib.result.value) << args;
      const hodt::Triangulation t = hodt::make_triangulation(d.points(), triangles_of(j));
      EXPECT_NO_THROW(hodt::validate_triangulation(d, t.triangles)) << args;
      EXPECT_LE(t.max_order, k) << args;
      EXPECT_EQ(j["max_order"], t.max_order);
      EXPECT_EQ(t.triangles.size(), lib.result.triangulation.triangles.size());
      if (std::string(m) == "min-weight") {
        // A larger k allows more triangulations: never worse.
        EXPECT_LE(j["value"].get<double>(), previous + 1e-9) << args;
        previous = j["value"].get<double>();
      }
    }
}

TEST_F(CliDomain, NonDecomposableMeasuresOnATerrainPointSet) {
  // The binary against solve_domain_nondecomposable: the same value, proven optimal (no bound,
  // no note on stderr), at least as good as the fast path's (DomainSolveOptions::exact false)
  // and within its bound; the file has cases where the fast path alone is unproven (the
  // coupled 0/1 program decides them).
  const std::string file = data("terrain-150.xyz");
  const hodt::Domain d = hodt::read_domain(file);
  ASSERT_TRUE(d.is_point_set() && d.has_z());
  const hodt::OrderK ok(d.points(), 3);
  std::size_t unproven = 0;
  for (const char* m : {"min-max-degree", "min-local-minima"})
    for (int k = 0; k <= 3; ++k) {
      const std::string args =
          "triangulate " + quote(file) + " --k " + std::to_string(k) + " --measure " + m;
      const CliRun r = run(args);
      ASSERT_EQ(r.status, 0) << args << ": " << r.err;
      const json j = json::parse(r.out);
      const hodt::DomainSolveResult lib = hodt::solve_domain_nondecomposable(d, ok, k, m);
      ASSERT_EQ(lib.status, hodt::DomainSolveResult::Status::Found) << args;
      EXPECT_TRUE(lib.proven_optimal) << args;
      EXPECT_EQ(j["value"].get<double>(), lib.result.value) << args;
      const hodt::Triangulation t = hodt::make_triangulation(d.points(), triangles_of(j));
      EXPECT_NO_THROW(hodt::validate_triangulation(d, t.triangles)) << args;
      EXPECT_LE(t.max_order, k) << args;
      EXPECT_EQ(j["value"].get<double>(), hodt::nondecomposable_value(m, d, t)) << args;
      EXPECT_FALSE(j.contains("lower_bound")) << args;
      EXPECT_EQ(j["optimal"], true) << args;
      EXPECT_FALSE(Contains(r.err, "is not proven optimal")) << args;
      hodt::DomainSolveOptions fast;
      fast.exact = false;
      const hodt::DomainSolveResult f = hodt::solve_domain_nondecomposable(d, ok, k, m, fast);
      EXPECT_LE(lib.result.value, f.result.value) << args;
      EXPECT_GE(lib.result.value, f.lower_bound) << args;
      unproven += !f.proven_optimal;
    }
  EXPECT_GT(unproven, 0u) << "this file has cases the fast path cannot prove";
}

TEST_F(CliDomain, PairMeasuresOnATerrainPointSetAndAPolygonWithPoints) {
  // The measures of adjacent triangles on a point set and on a polygon with points and
  // segments: exit 0, a valid order-k triangulation whose recomputed value is the JSON's, the
  // library's answer, proven optimal (no bound, no note), on the right side of the fast
  // path's bound.
  for (const std::string name : {"terrain-150.xyz", "interior-segments.poly"}) {
    const std::string file = data(name);
    const hodt::Domain d = hodt::read_domain(file);
    ASSERT_TRUE(d.has_z());
    const hodt::OrderK ok(d.points(), 3);
    for (const std::string m : {"max-convex-edges", "min-max-area-ratio"})
      for (int k = 1; k <= 3; k += 2) {
        const std::string args =
            "triangulate " + quote(file) + " --k " + std::to_string(k) + " --measure " + m;
        const CliRun r = run(args);
        ASSERT_EQ(r.status, 0) << args << ": " << r.err;
        const json j = json::parse(r.out);
        const hodt::Triangulation t = hodt::make_triangulation(d.points(), triangles_of(j));
        EXPECT_NO_THROW(hodt::validate_triangulation(d, t.triangles)) << args;
        EXPECT_LE(t.max_order, k) << args;
        EXPECT_EQ(j["value"].get<double>(), hodt::nondecomposable_value(m, d, t)) << args;
        const hodt::DomainSolveResult lib = hodt::solve_domain_nondecomposable(d, ok, k, m);
        ASSERT_EQ(lib.status, hodt::DomainSolveResult::Status::Found) << args;
        EXPECT_TRUE(lib.proven_optimal) << args;
        EXPECT_EQ(j["value"].get<double>(), lib.result.value) << args;
        EXPECT_FALSE(j.contains("lower_bound") || j.contains("upper_bound")) << args;
        EXPECT_EQ(j["optimal"], true) << args;
        EXPECT_FALSE(Contains(r.err, "is not proven optimal")) << args;
        hodt::DomainSolveOptions fast;
        fast.exact = false;
        const hodt::DomainSolveResult f = hodt::solve_domain_nondecomposable(d, ok, k, m, fast);
        if (m == "max-convex-edges") {
          EXPECT_GE(lib.result.value, f.result.value) << args;
          EXPECT_LE(lib.result.value, f.lower_bound) << args;
        } else {
          EXPECT_LE(lib.result.value, f.result.value) << args;
          EXPECT_GE(lib.result.value, f.lower_bound) << args;
        }
      }
  }
}

TEST_F(CliDomain, ThreadsDoNotChangeTheResult) {
  const std::string file = data("cli-random-30.csv");
  const std::string base = "triangulate " + quote(file) + " --k 3 --measure min-weight";
  const CliRun one = run(base + " --threads 1");
  const CliRun two = run(base + " --threads 2");
  ASSERT_EQ(one.status, 0) << one.err;
  ASSERT_EQ(two.status, 0) << two.err;
  EXPECT_EQ(one.out, two.out);
}

TEST_F(CliDomain, PolygonWithSegmentsAndPointsInside) {
  const std::string file = data("interior-segments.poly");
  const hodt::Domain d = hodt::read_domain(file);
  for (int k = 0; k <= 3; ++k) {
    const json j = run_json("triangulate " + quote(file) + " --k " + std::to_string(k) +
                            " --measure min-weight");
    ASSERT_TRUE(j.is_object());
    const auto t = triangles_of(j);
    EXPECT_NO_THROW(hodt::validate_triangulation(d, t)) << "k = " << k;  // segments are edges
    std::set<std::array<int, 2>> edges;
    for (const auto& x : t)
      for (int i = 0; i < 3; ++i) {
        const int a = x[static_cast<std::size_t>(i)], b = x[static_cast<std::size_t>((i + 1) % 3)];
        edges.insert({std::min(a, b), std::max(a, b)});
      }
    EXPECT_TRUE(edges.count({6, 7}) && edges.count({7, 8}));
    EXPECT_EQ(j["vertices"][0].size(), 3u);  // z kept
  }
}

TEST_F(CliDomain, HolesAreLeftOut) {
  const std::string file = data("polygon-with-hole.poly");
  const hodt::Domain d = hodt::read_domain(file);
  ASSERT_EQ(d.holes().size(), 1u);
  for (int k = 0; k <= 2; ++k) {
    const json j = run_json("triangulate " + quote(file) + " --k " + std::to_string(k) +
                            " --measure min-weight");
    ASSERT_TRUE(j.is_object());
    const auto t = triangles_of(j);
    // A triangulation of exactly the domain: the hole (the square 4-7) uncovered.
    EXPECT_NO_THROW(hodt::validate_triangulation(d, t)) << "k = " << k;
    for (const auto& x : t) {
      std::array<int, 3> s = x;
      std::sort(s.begin(), s.end());
      EXPECT_FALSE(s[0] >= 4 && s[2] <= 7) << "a triangle of the hole";
    }
  }
  // The SVG draws the hole's sides with the domain's boundary.
  const std::string svg = out_path("hole.svg");
  ASSERT_EQ(run("triangulate " + quote(file) + " --k 1 --measure min-weight --format svg -o " +
                quote(svg))
                .status,
            0);
  EXPECT_NE(slurp(svg).find("class=\"domain-boundary\""), std::string::npos);
}

// Holes in nested cycles, as in Triangle: a hole point removes the face of the segments around
// it only. tests/data/hole-island.poly (an island in a lake: the annulus between [2,8]^2 and
// [4,6]^2 removed; with the hole in the outer ring instead, its corners would be in no
// triangle: bad-hole-ring.poly, a bad input). The solver's result
// passes its own check (the CLI self-check of the test build) and `hodt order`'s, and covers
// exactly the kept faces.
TEST_F(CliDomain, HolesInNestedCyclesRemoveTheirFaceOnly) {
  struct Case {
    const char* file;
    double area;                // of the kept faces
    std::set<int> unused;       // vertices in no triangle (the corners of a removed ring)
    std::array<double, 4> out;  // a box no triangle may enter: x0, y0, x1, y1
  };
  const Case cases[] = {
      {"hole-island.poly", 100 - 36 + 4, {}, {2, 2, 8, 4}},  // the annulus's lower side
  };
  for (const Case& c : cases) {
    const std::string file = data(c.file);
    const hodt::Domain d = hodt::read_domain(file);
    for (const char* k : {"1", "2", "3"}) {
      SCOPED_TRACE(std::string(c.file) + " k " + k);
      const std::string out = out_path();
      const CliRun r = run("triangulate " + quote(file) + " --k " + k +
                           " --measure min-weight -o " + quote(out));
      ASSERT_EQ(r.status, 0) << r.err;
      EXPECT_EQ(r.err, "");
      const json o = run_json("order " + quote(file) + " --triangulation " + quote(out));
      ASSERT_TRUE(o.is_object());
      const json j = json::parse(slurp(out));
      const auto t = triangles_of(j);
      EXPECT_EQ(o["triangles"], j["triangles"]);
      EXPECT_NO_THROW(hodt::validate_triangulation(d, t));
      double area = 0;
      std::set<int> used;
      for (const auto& x : t) {
        const hodt::Point2 &a = d.point(x[0]), &b = d.point(x[1]), &e = d.point(x[2]);
        area += ((b.x - a.x) * (e.y - a.y) - (b.y - a.y) * (e.x - a.x)) / 2;
        used.insert(x.begin(), x.end());
        const double cx = (a.x + b.x + e.x) / 3, cy = (a.y + b.y + e.y) / 3;
        EXPECT_FALSE(cx > c.out[0] && cx < c.out[2] && cy > c.out[1] && cy < c.out[3])
            << "a triangle in the hole: " << x[0] << " " << x[1] << " " << x[2];
      }
      EXPECT_EQ(area, c.area);
      for (int v = 0; v < static_cast<int>(d.size()); ++v)
        EXPECT_EQ(used.count(v) == 0, c.unused.count(v) == 1) << "vertex " << v;
    }
  }
}

TEST_F(CliDomain, NoOrderKTriangulationNamesTheLowestOrder) {
  const std::string file = data("cli-u-with-point.poly");
  for (int k : {0, 2, 4}) {
    const std::string o = out_path();
    const CliRun r = run("triangulate " + quote(file) + " --k " + std::to_string(k) +
                         " --measure min-weight -o " + quote(o));
    EXPECT_EQ(r.status, 3) << r.err;
    EXPECT_EQ(r.err, "hodt: no order-" + std::to_string(k) + " triangulation of " + file +
                         " exists; the lowest order with one is 5\n");
    EXPECT_FALSE(fs::exists(o));
  }
  const json j = run_json("triangulate " + quote(file) + " --k 5 --measure min-max-order");
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j["value"], 5);
  EXPECT_NO_THROW(hodt::validate_triangulation(hodt::read_domain(file), triangles_of(j)));
}

}  // namespace
