// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of triangulation.hpp: triangle orders against a scan of every point, and
// validate_triangulation on valid and broken triangulations of point sets and polygons.
#include "hodt/triangulation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "hodt/delaunay.hpp"
#include "hodt/domain.hpp"
#include "hodt/error.hpp"
#include "test_util.hpp"

namespace hodt {
namespace {

using Tris = std::vector<std::array<int, 3>>;

/// Order by scanning all points (the definition).
int brute_order(const std::vector<Point2>& pts, const std::array<int, 3>& t) {
  int inside = 0;
  for (const auto& p : pts)
    if (in_circle(pts[t[0]], pts[t[1]], pts[t[2]], p) == Sign::Positive) ++inside;
  return inside;
}

std::vector<Point2> random_points(std::mt19937& rng, int n, int grid) {
  // grid > 0: distinct integer points in [0, grid)^2 (many cocircular quadruples).
  std::vector<Point2> pts;
  std::set<std::pair<double, double>> seen;
  std::uniform_real_distribution<double> u(0, 1);
  std::uniform_int_distribution<int> g(0, std::max(grid - 1, 0));
  while (static_cast<int>(pts.size()) < n) {
    Point2 p = grid > 0 ? Point2{double(g(rng)), double(g(rng))} : Point2{u(rng), u(rng)};
    if (seen.insert({p.x, p.y}).second) pts.push_back(p);
  }
  return pts;
}

/// Flips random flippable interior edges of a valid triangulation (keeps it valid).
void random_flips(const std::vector<Point2>& pts, Tris& tris, std::mt19937& rng, int flips) {
  for (int f = 0; f < flips; ++f) {
    std::uniform_int_distribution<std::size_t> pick(0, tris.size() - 1);
    const std::size_t i = pick(rng);
    const int j = static_cast<int>(rng() % 3);
    const int a = tris[i][j], b = tris[i][(j + 1) % 3], c = tris[i][(j + 2) % 3];
    for (std::size_t o = 0; o < tris.size(); ++o) {
      if (o == i) continue;
      for (int q = 0; q < 3; ++q) {
        if (tris[o][q] != b || tris[o][(q + 1) % 3] != a) continue;
        const int d = tris[o][(q + 2) % 3];
        // (a, b, c) and (b, a, d) become (a, d, c) and (d, b, c) when both stay ccw.
        if (orientation(pts[a], pts[d], pts[c]) == Sign::Positive &&
            orientation(pts[d], pts[b], pts[c]) == Sign::Positive) {
          tris[i] = {a, d, c};
          tris[o] = {d, b, c};
        }
        q = 3;
        o = tris.size();
      }
    }
  }
}

::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << text << "' does not contain '" << part << "'";
}

std::string validation_error(const Domain& d, const Tris& tris) {
  try {
    validate_triangulation(d, tris);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(TriangleOrders, HandWorkedKite) {
  // Hull 0, 4, 1, 5 (a kite), inner points 2 and 3 on the axis x = 5.
  const std::vector<Point2> pts = {{0, 0}, {10, 0}, {5, 1}, {5, -1}, {5, -4}, {5, 4}};
  const Tris tris = {{0, 1, 2}, {1, 5, 2}, {5, 0, 2}, {0, 3, 1}, {0, 4, 3}, {4, 1, 3}};
  // (0,1,2): centre (5,-12), r^2 169: 3 (dist^2 121) and 4 (64) inside, 5 (256) not -> 2.
  // (0,3,1): the mirror image -> 2. The four small triangles have r^2 10.66 and hold nothing.
  EXPECT_EQ(triangle_orders(pts, tris), (std::vector<int>{2, 0, 0, 2, 0, 0}));
  const Triangulation t = make_triangulation(pts, tris);
  EXPECT_EQ(t.max_order, 2);
  EXPECT_EQ(t.triangles, tris);
  EXPECT_NO_THROW(validate_triangulation(Domain::point_set(pts), tris));
}

TEST(TriangleOrders, PointOnTheCircleIsNotInside) {
  const std::vector<Point2> square = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  EXPECT_EQ(triangle_orders(square, {{0, 1, 2}, {0, 2, 3}}), (std::vector<int>{0, 0}));
  // Clockwise input is fine for orders.
  EXPECT_EQ(triangle_orders(square, {{0, 2, 1}}), (std::vector<int>{0}));
}

TEST(TriangleOrders, RejectsBadTriangles) {
  const std::vector<Point2> pts = {{0, 0}, {1, 0}, {2, 0}, {0, 1}};
  EXPECT_THROW(triangle_orders(pts, {{0, 1, 4}}), InputError);
  EXPECT_THROW(triangle_orders(pts, {{0, 1, 1}}), InputError);
  EXPECT_THROW(triangle_orders(pts, {{0, 1, 2}}), InputError);  // collinear
  EXPECT_EQ(triangle_orders(pts, {}), std::vector<int>{});
}

TEST(TriangleOrders, MatchesScanOnRandomAndGridInputs) {
  std::mt19937 rng(12345);
  for (int run = 0; run < 60; ++run) {
    const int n = 5 + static_cast<int>(rng() % 120);
    const int grid = run % 3 == 0 ? 0 : (run % 3 == 1 ? 6 : 12);
    if (grid > 0 && n > grid * grid) continue;
    const auto pts = random_points(rng, n, grid);
    if (std::all_of(pts.begin(), pts.end(),
                    [&](const Point2& p) { return orientation(pts[0], pts[1], p) == Sign::Zero; }))
      continue;
    Tris tris;
    while (tris.size() < 200) {
      std::array<int, 3> t = {int(rng() % n), int(rng() % n), int(rng() % n)};
      if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
      if (orientation(pts[t[0]], pts[t[1]], pts[t[2]]) == Sign::Zero) continue;
      tris.push_back(t);
    }
    // Delaunay triangles and their flips too (small orders, many on-circle points on grids).
    const auto dt = delaunay(pts);
    Tris flipped = dt.triangles;
    random_flips(pts, flipped, rng, 3 * n);
    tris.insert(tris.end(), dt.triangles.begin(), dt.triangles.end());
    tris.insert(tris.end(), flipped.begin(), flipped.end());
    const auto orders = triangle_orders(pts, tris);
    ASSERT_EQ(orders.size(), tris.size());
    for (std::size_t i = 0; i < tris.size(); ++i)
      ASSERT_EQ(orders[i], brute_order(pts, tris[i]))
          << "run " << run << " triangle " << tris[i][0] << " " << tris[i][1] << " " << tris[i][2];
    for (std::size_t i = 0; i < dt.triangles.size(); ++i)
      ASSERT_EQ(orders[200 + i], 0);  // Delaunay triangles are empty circles
  }
}

TEST(ConvexHull, KeepsCollinearPoints) {
  std::vector<Point2> grid;
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) grid.push_back({double(x), double(y)});
  const auto hull = convex_hull_with_collinear(grid);
  EXPECT_EQ(hull, (std::vector<int>{0, 1, 2, 3, 7, 11, 15, 14, 13, 12, 8, 4}));
  const std::vector<Point2> tri = {{0, 0}, {1, 1}, {2, 2}, {2, 0}, {1, 0.25}};
  EXPECT_EQ(convex_hull_with_collinear(tri), (std::vector<int>{0, 3, 2, 1}));
}

TEST(ValidateTriangulation, AcceptsDelaunayAndFlippedTriangulations) {
  std::mt19937 rng(7);
  for (int run = 0; run < 40; ++run) {
    const int grid = run % 2 == 0 ? 0 : 7;
    const auto pts = random_points(rng, 4 + static_cast<int>(rng() % 40), grid);
    if (std::all_of(pts.begin(), pts.end(),
                    [&](const Point2& p) { return orientation(pts[0], pts[1], p) == Sign::Zero; }))
      continue;
    const Domain d = Domain::point_set(pts);
    Tris tris = delaunay(pts).triangles;
    ASSERT_EQ(validation_error(d, tris), "") << "run " << run;
    random_flips(pts, tris, rng, 200);
    ASSERT_EQ(validation_error(d, tris), "") << "run " << run;
    std::shuffle(tris.begin(), tris.end(), rng);
    for (auto& t : tris) std::rotate(t.begin(), t.begin() + rng() % 3, t.end());
    ASSERT_EQ(validation_error(d, tris), "") << "run " << run;
  }
}

TEST(ValidateTriangulation, RejectsEveryMutation) {
  // Dropping a triangle, or moving one corner of one triangle to another vertex, never leaves
  // a triangulation of the same domain (the other triangles pin the region the changed one
  // must cover).
  std::mt19937 rng(99);
  int rejected = 0;
  for (int run = 0; run < 30; ++run) {
    const auto pts = random_points(rng, 5 + static_cast<int>(rng() % 25), run % 2 ? 6 : 0);
    if (std::all_of(pts.begin(), pts.end(),
                    [&](const Point2& p) { return orientation(pts[0], pts[1], p) == Sign::Zero; }))
      continue;
    const Domain d = Domain::point_set(pts);
    Tris tris = delaunay(pts).triangles;
    random_flips(pts, tris, rng, 50);
    for (int m = 0; m < 40; ++m) {
      Tris bad = tris;
      const std::size_t i = rng() % bad.size();
      if (m % 4 == 0) {
        bad.erase(bad.begin() + static_cast<long>(i));
      } else {
        const int j = static_cast<int>(rng() % 3);
        const int v = static_cast<int>(rng() % pts.size());
        if (v == bad[i][j]) continue;
        bad[i][j] = v;
        orient_counter_clockwise(pts, bad);
      }
      ASSERT_NE(validation_error(d, bad), "") << "run " << run << " mutation " << m;
      ++rejected;
    }
  }
  EXPECT_GT(rejected, 500);
}

// A square with a point inside: 0..3 the corners, 4 near the centre.
const std::vector<Point2> kSquare = {{0, 0}, {4, 0}, {4, 4}, {0, 4}, {1, 2}};
const Tris kSquareTris = {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};

TEST(ValidateTriangulation, NamesWhatIsWrong) {
  const Domain d = Domain::point_set(kSquare);
  EXPECT_EQ(validation_error(d, kSquareTris), "");

  auto err = [&](Tris t) { return validation_error(d, t); };
  EXPECT_TRUE(Contains(err({}), "no triangle"));
  EXPECT_TRUE(Contains(err({{0, 1, 5}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}}),
                       "triangle 0 (0, 1, 5): vertex "
                       "index 5 out of range"));
  EXPECT_TRUE(Contains(err({{0, 1, 4}, {1, 2, 4}, {2, 2, 4}, {3, 0, 4}}),
                       "triangle 2 (2, 2, 4): "
                       "repeated vertex"));
  EXPECT_TRUE(Contains(err({{0, 1, 4}, {1, 4, 2}, {2, 3, 4}, {3, 0, 4}}),
                       "triangle 1 (1, 4, 2): "
                       "clockwise"));
  // A triangle missing: a gap next to its edges.
  EXPECT_TRUE(Contains(err({{0, 1, 4}, {1, 2, 4}, {2, 3, 4}}), "is in no other triangle"));
  // The corners alone: vertex 4 unused (the two triangles cover the square).
  EXPECT_TRUE(Contains(err({{0, 1, 2}, {0, 2, 3}}), "vertex 4 is in no triangle"));
  // A triangle twice, and an edge in three triangles.
  EXPECT_TRUE(Contains(err({{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}, {4, 0, 1}}), "overlap"));
  EXPECT_NE(err({{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}, {4, 0, 2}}), "");
  EXPECT_TRUE(Contains(err({{0, 1, 4}, {0, 1, 2}, {0, 1, 3}}), "edge (0, 1) is in 3 triangles"));
  // Two layers: the fan and the two big triangles together.
  EXPECT_NE(err({{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}, {0, 1, 2}, {0, 2, 3}}), "");
}

TEST(ValidateTriangulation, CollinearHullPointsMustBeVertices) {
  // 0 (0,0), 1 (2,0), 2 (1,0) on the bottom edge, 3 (1,2) on top.
  const std::vector<Point2> pts = {{0, 0}, {2, 0}, {1, 0}, {1, 2}};
  const Domain d = Domain::point_set(pts);
  EXPECT_EQ(validation_error(d, {{0, 2, 3}, {2, 1, 3}}), "");
  // (0, 1, 3) covers the hull but skips vertex 2 lying on its edge.
  EXPECT_NE(validation_error(d, {{0, 1, 3}}), "");
}

TEST(ValidateTriangulation, Polygon) {
  // An L-shaped hexagon, counter-clockwise; its convex hull triangulation is not valid.
  const std::vector<Point2> pts = {{0, 0}, {4, 0}, {4, 2}, {2, 2}, {2, 4}, {0, 4}};
  const Domain d = Domain::polygon(pts);
  const Tris good = {{0, 1, 2}, {0, 2, 3}, {0, 3, 5}, {3, 4, 5}};
  EXPECT_EQ(validation_error(d, good), "");
  // Uses the chord 2-4 outside the polygon.
  const Tris outside = {{0, 1, 2}, {0, 2, 4}, {0, 4, 5}, {2, 4, 3}};
  EXPECT_TRUE(Contains(validation_error(d, outside), "outside the domain"));
  // A triangle missing.
  EXPECT_NE(validation_error(d, {{0, 1, 2}, {0, 2, 3}, {0, 3, 5}}), "");
  // The polygon given clockwise is the same domain: the same triangles (renumbered) are valid.
  std::vector<Point2> rev(pts.rbegin(), pts.rend());
  const Domain dr = Domain::polygon(rev);
  Tris good_rev;
  for (auto t : good) good_rev.push_back({5 - t[0], 5 - t[1], 5 - t[2]});
  EXPECT_EQ(validation_error(dr, good_rev), "");
}

// tests/data/polygon-with-hole.poly: the square 0..3 of side 4, a square hole 4..7 around
// (2, 2), and the interior point 8 (0.5, 3.5), which lies on the line through 3 and 7.
const std::vector<Point2> kHolePts = {{0, 0},     {4, 0},     {4, 4},     {0, 4},    {1.5, 1.5},
                                      {2.5, 1.5}, {2.5, 2.5}, {1.5, 2.5}, {0.5, 3.5}};
const Tris kAnnulus = {{0, 1, 5}, {0, 5, 4}, {1, 2, 6}, {1, 6, 5}, {2, 3, 8},
                       {2, 8, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 8}, {4, 7, 8}};

Domain hole_domain(bool with_hole) {
  std::vector<std::pair<int, int>> segs = {{0, 1}, {1, 2}, {2, 3}, {3, 0},
                                           {4, 5}, {5, 6}, {6, 7}, {7, 4}};
  std::vector<Point2> holes;
  if (with_hole) holes.push_back({2, 2});
  return Domain::from_segments(kHolePts, {}, segs, holes);
}

TEST(ValidateTriangulation, PolygonWithHole) {
  const Domain d = hole_domain(true);
  EXPECT_EQ(validation_error(d, kAnnulus), "");
  Tris filled = kAnnulus;
  filled.push_back({4, 5, 6});
  filled.push_back({4, 6, 7});
  EXPECT_TRUE(Contains(validation_error(d, filled), "covers hole point 0"));
  // Without the hole point the square hole must be triangulated, with its edges as edges.
  const Domain no_hole = hole_domain(false);
  EXPECT_TRUE(Contains(validation_error(no_hole, kAnnulus), "is in no other triangle"));
  EXPECT_EQ(validation_error(no_hole, filled), "");
  // Triangles that ignore the hole and the segments.
  EXPECT_NE(validation_error(d, {{0, 1, 2}, {0, 2, 3}}), "");
  // Dropping a triangle next to the hole leaves a gap.
  Tris gap = kAnnulus;
  gap.erase(gap.begin());
  EXPECT_NE(validation_error(d, gap), "");
}

// tests/data/hole-island.poly and bad-hole-ring.poly: the square 0..10 with the segment squares
// [2,8]^2 (vertices 4-7) and [4,6]^2 (vertices 8-11); a hole point in the annulus between the
// inner squares (an island in a lake) or in the outer ring.
const std::vector<Point2> kNestPts = {{0, 0}, {10, 0}, {10, 10}, {0, 10}, {2, 2}, {8, 2},
                                      {8, 8}, {2, 8},  {4, 4},   {6, 4},  {6, 6}, {4, 6}};
const Tris kOuterRing = {{0, 1, 5}, {0, 5, 4}, {1, 2, 6}, {1, 6, 5},
                         {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
const Tris kMiddleRing = {{4, 5, 9},  {4, 9, 8},   {5, 6, 10}, {5, 10, 9},
                          {6, 7, 11}, {6, 11, 10}, {7, 4, 8},  {7, 8, 11}};
const Tris kIsland = {{8, 9, 10}, {8, 10, 11}};

Domain nest_domain(Point2 hole) {
  std::vector<std::pair<int, int>> segs = {{0, 1}, {1, 2}, {2, 3}, {3, 0},  {4, 5},   {5, 6},
                                           {6, 7}, {7, 4}, {8, 9}, {9, 10}, {10, 11}, {11, 8}};
  return Domain::from_segments(kNestPts, {}, segs, {hole});
}

Tris join(std::initializer_list<const Tris*> parts) {
  Tris out;
  for (const Tris* p : parts) out.insert(out.end(), p->begin(), p->end());
  return out;
}

TEST(ValidateTriangulation, AnIslandInALake) {
  // The hole removes the annulus between the inner squares only (Triangle's semantics).
  const Domain d = nest_domain({3, 3});
  EXPECT_EQ(validation_error(d, join({&kOuterRing, &kIsland})), "");
  EXPECT_TRUE(Contains(validation_error(d, kOuterRing), "vertex 8 is in no triangle"));
  EXPECT_TRUE(Contains(validation_error(d, kIsland),
                       "boundary edge (0, 1) of the domain is in no "
                       "triangle"));
  EXPECT_TRUE(Contains(validation_error(d, join({&kOuterRing, &kMiddleRing, &kIsland})),
                       "covers hole point 0"));
  // Part of the annulus, away from the hole point.
  Tris part = join({&kOuterRing, &kIsland});
  part.push_back({6, 7, 11});
  EXPECT_TRUE(Contains(validation_error(d, part), "is in no other triangle"));
}

TEST(ValidateTriangulation, AHoleInTheOuterRing) {
  // The hole would remove the ring between the boundary and [2,8]^2, leaving the boundary's
  // corners in no triangle: the domain itself is bad input (every input point is a vertex).
  const hodt::InputError e = hodt::test::input_error([] { (void)nest_domain({1, 1}); });
  EXPECT_TRUE(Contains(e.what(), "vertex 0 (0, 0) is on the boundary and hole 0 (1, 1) removes"))
      << e.what();
}

TEST(ValidateTriangulation, SourceLinesInMessages) {
  const Domain d = Domain::point_set(kSquare);
  TriangulationSource src;
  src.file = "mesh.ele";
  src.triangle_line = {2, 3, 4, 5};
  src.end_line = 5;
  try {
    validate_triangulation(d, {{0, 1, 4}, {1, 4, 2}, {2, 3, 4}, {3, 0, 4}}, src);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("mesh.ele:3: triangle 1", 0), 0u) << e.what();
  }
}

TEST(OrientCounterClockwise, TurnsClockwiseTriangles) {
  Tris t = {{0, 1, 4}, {1, 4, 2}, {9, 1, 2}};
  EXPECT_EQ(orient_counter_clockwise(kSquare, t), 1u);
  EXPECT_EQ(t, (Tris{{0, 1, 4}, {1, 2, 4}, {9, 1, 2}}));
}

}  // namespace
}  // namespace hodt
