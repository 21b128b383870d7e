// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of the polygon brute-force reference (on polygons worked out by hand); the generators'
// tests are in generate_test.cpp.

#include <gmpxx.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "hodt/delaunay.hpp"
#include "hodt/domain.hpp"
#include "hodt/error.hpp"
#include "hodt/generate.hpp"
#include "hodt/order_k.hpp"
#include "hodt/solve_polygon.hpp"
#include "reference/polygon_brute_force.hpp"
#include "test_util.hpp"

namespace {

using hodt::Point2;
using hodt::reference::BrutePolygon;
using hodt::reference::reference_measure;
using hodt::reference::reference_measures;
using hodt::reference::RefTriangle;

double tri_area(const std::vector<Point2>& p, const RefTriangle& t) {
  const Point2 &a = p[t.a], &b = p[t.b], &c = p[t.c];
  return ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x)) / 2;
}

// Checks every triangulation of the reference: n - 2 counter-clockwise empty triangles whose
// areas add up to the polygon's, all distinct as triangle sets.
void expect_well_formed(const BrutePolygon& b) {
  const auto& p = b.points();
  const double area = std::fabs(hodt::test::signed_area(p));
  std::set<std::vector<std::array<int, 3>>> seen;
  for (const auto& t : b.triangulations()) {
    ASSERT_EQ(t.size(), p.size() - 2);
    double s = 0;
    std::vector<std::array<int, 3>> key;
    for (const auto& x : t) {
      EXPECT_GT(tri_area(p, x), 0);
      EXPECT_TRUE(x.empty);
      s += tri_area(p, x);
      std::array<int, 3> k{x.a, x.b, x.c};
      std::sort(k.begin(), k.end());
      key.push_back(k);
    }
    EXPECT_NEAR(s, area, 1e-9 * std::max(1.0, area));
    std::sort(key.begin(), key.end());
    EXPECT_TRUE(seen.insert(key).second) << "a triangulation enumerated twice";
  }
}

std::vector<Point2> convex_polygon(int n) {
  // Vertices (i, i^2), i = 0..n-1, counter-clockwise: strictly convex, and no four
  // cocircular (four points of y = x^2 are cocircular only when their abscissae sum to 0).
  std::vector<Point2> p;
  for (int i = 0; i < n; ++i) p.push_back({static_cast<double>(i), static_cast<double>(i * i)});
  return p;
}

TEST(PolygonReferenceTest, ConvexPolygonsHaveCatalanManyTriangulations) {
  const std::size_t catalan[] = {1, 1, 2, 5, 14, 42, 132, 429, 1430};
  for (int n = 3; n <= 10; ++n) {
    BrutePolygon b(convex_polygon(n));
    EXPECT_EQ(b.triangulations().size(), catalan[n - 2]) << "n = " << n;
    expect_well_formed(b);
  }
  // Clockwise input: same count, triangles still counter-clockwise.
  auto p = convex_polygon(6);
  std::reverse(p.begin(), p.end());
  BrutePolygon b(p);
  EXPECT_EQ(b.triangulations().size(), 14u);
  expect_well_formed(b);
}

TEST(PolygonReferenceTest, ConvexQuadrilateralOrdersAndMeasures) {
  // (-2,0), (0,-1), (2,0), (0,1): triangles 013, 123 have order 0; 012, 023 have order 1.
  BrutePolygon b({{-2, 0}, {0, -1}, {2, 0}, {0, 1}});
  ASSERT_EQ(b.triangulations().size(), 2u);
  EXPECT_EQ(b.lowest_order(), 0);
  EXPECT_TRUE(b.is_edge_or_diagonal(1, 3));
  EXPECT_TRUE(b.is_edge_or_diagonal(0, 2));
  for (const auto& t : b.triangulations()) {
    const bool uses13 =
        (t[0].a == 1 || t[0].b == 1 || t[0].c == 1) && (t[0].a == 3 || t[0].b == 3 || t[0].c == 3);
    for (const auto& x : t) EXPECT_EQ(x.order, uses13 ? 0 : 1);
  }
  // min-weight: perimeter 4 sqrt(5) plus the diagonal (2 for 13, 4 for 02).
  const auto w = b.optimum(reference_measure("min-weight"), std::nullopt);
  ASSERT_TRUE(w.found);
  EXPECT_NEAR(w.value, 4 * std::sqrt(5.0) + 2, 1e-12);
  const auto wmax = b.optimum(reference_measure("min-max-edge"), std::nullopt);
  EXPECT_NEAR(wmax.value, std::sqrt(5.0), 1e-12);
  // Order 0: only the 13 triangulation.
  const auto w0 = b.optimum(reference_measure("max-min-edge"), 0);
  ASSERT_TRUE(w0.found);
  EXPECT_NEAR(w0.value, 2, 1e-12);
  const auto winf = b.optimum(reference_measure("max-min-edge"), std::nullopt);
  EXPECT_NEAR(winf.value, std::sqrt(5.0), 1e-12);  // the 02 diagonal (4) is longer than sides
  // Areas: 13 splits into two triangles of area 2; 02 into two of area 2 as well.
  EXPECT_NEAR(b.optimum(reference_measure("min-max-area"), std::nullopt).value, 2, 1e-12);
  // min-max-order: 0; max-min-angle with k = inf is the Delaunay one (order 0).
  EXPECT_EQ(b.optimum(reference_measure("min-max-order"), std::nullopt).value, 0);
  EXPECT_EQ(b.optimum(reference_measure("max-min-angle"), std::nullopt).value,
            b.optimum(reference_measure("max-min-angle"), 0).value);
  // Angles: triangle (0,1,3) has angles 2 atan(1/2) at 0 and (180 - that) / 2 at 1 and 3.
  const double a0 = 2 * std::atan(0.5) * 180 / M_PI;
  EXPECT_NEAR(b.optimum(reference_measure("max-min-angle"), 0).value, a0, 1e-9);
  EXPECT_NEAR(b.optimum(reference_measure("min-max-angle"), 0).value, (180 - a0) / 2, 1e-9);
}

TEST(PolygonReferenceTest, DartHasOneTriangulation) {
  // Reflex vertex 1: the only diagonal is 1-3.
  BrutePolygon b({{0, 0}, {2, 1}, {4, 0}, {2, 3}});
  ASSERT_EQ(b.triangulations().size(), 1u);
  EXPECT_FALSE(b.is_edge_or_diagonal(0, 2));
  EXPECT_TRUE(b.is_edge_or_diagonal(1, 3));
  expect_well_formed(b);
  // A comb: a rectangle base with two spikes; each spike's tip sees only its own base.
  //   0 (0,0), 1 (6,0), 2 (6,1), 3 (5,4), 4 (4,1), 5 (2,1), 6 (1,4), 7 (0,1)
  BrutePolygon c({{0, 0}, {6, 0}, {6, 1}, {5, 4}, {4, 1}, {2, 1}, {1, 4}, {0, 1}});
  expect_well_formed(c);
  EXPECT_FALSE(c.is_edge_or_diagonal(3, 6));
  EXPECT_TRUE(c.is_edge_or_diagonal(2, 4));
  EXPECT_FALSE(c.is_edge_or_diagonal(0, 3));
  EXPECT_GE(c.triangulations().size(), 1u);
}

TEST(PolygonReferenceTest, NonConvexUniqueTriangulation) {
  // A "zig-zag" whose reflex vertices force every diagonal:
  //   0 (0,0), 1 (3,0), 2 (1,1), 3 (3,2), 4 (0,3). Vertex 2 is reflex; diagonals 0-2, 2-4.
  BrutePolygon b({{0, 0}, {3, 0}, {1, 1}, {3, 2}, {0, 3}});
  expect_well_formed(b);
  ASSERT_EQ(b.triangulations().size(), 1u);
  EXPECT_TRUE(b.is_edge_or_diagonal(0, 2));
  EXPECT_TRUE(b.is_edge_or_diagonal(2, 4));
  EXPECT_FALSE(b.is_edge_or_diagonal(1, 3));
  EXPECT_FALSE(b.is_edge_or_diagonal(0, 3));
  EXPECT_FALSE(b.is_edge_or_diagonal(1, 4));
}

TEST(PolygonReferenceTest, CocircularGridVertices) {
  // Unit square: both triangulations have order 0 (the fourth corner is on the circle).
  BrutePolygon sq({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  ASSERT_EQ(sq.triangulations().size(), 2u);
  for (const auto& t : sq.triangulations())
    for (const auto& x : t) EXPECT_EQ(x.order, 0);
  EXPECT_NEAR(sq.optimum(reference_measure("min-weight"), 0).value, 4 + std::sqrt(2.0), 1e-12);
  // Six integer points of the circle x^2 + y^2 = 25: 14 triangulations, every order 0.
  BrutePolygon h({{5, 0}, {3, 4}, {0, 5}, {-4, 3}, {-5, 0}, {0, -5}});
  ASSERT_EQ(h.triangulations().size(), 14u);
  for (const auto& t : h.triangulations())
    for (const auto& x : t) EXPECT_EQ(x.order, 0);
  expect_well_formed(h);
  EXPECT_TRUE(h.optimum(reference_measure("min-max-order"), 0).found);
  // A 3 x 3 grid square with the middle of two sides as vertices (collinear boundary): the
  // 180-degree vertices admit no degenerate triangle.
  //   0 (0,0), 1 (1,0), 2 (2,0), 3 (2,2), 4 (0,2)... plus (0,1): 6 vertices.
  BrutePolygon g({{0, 0}, {1, 0}, {2, 0}, {2, 2}, {0, 2}, {0, 1}});
  expect_well_formed(g);
  EXPECT_FALSE(g.is_edge_or_diagonal(0, 2));
  EXPECT_FALSE(g.is_edge_or_diagonal(4, 0));
  for (const auto& t : g.triangulations())
    for (const auto& x : t) EXPECT_GT(tri_area(g.points(), x), 0);
}

TEST(PolygonReferenceTest, RectangleWithStraightVertex) {
  // A(0,0) B(1,0) C(2,0) D(2,1) E(0,1): AC holds B, so 3 of the pentagon's 5 triangulations.
  BrutePolygon b({{0, 0}, {1, 0}, {2, 0}, {2, 1}, {0, 1}});
  EXPECT_EQ(b.triangulations().size(), 3u);
  EXPECT_FALSE(b.is_edge_or_diagonal(0, 2));
  expect_well_formed(b);
}

TEST(PolygonReferenceTest, MeasureValuesAgreeWithDirectDefinitions) {
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const auto p = hodt::random_simple_polygon(3 + seed % 6, seed);
    BrutePolygon b(p);
    const auto& m = reference_measure("min-weight");
    for (const auto& t : b.triangulations()) {
      std::set<std::pair<int, int>> edges;
      for (const auto& x : t)
        for (auto [u, v] : {std::pair{x.a, x.b}, {x.b, x.c}, {x.c, x.a}})
          edges.insert({std::min(u, v), std::max(u, v)});
      ASSERT_EQ(edges.size(), 2 * p.size() - 3);
      double w = 0;
      for (auto [u, v] : edges) w += std::hypot(p[u].x - p[v].x, p[u].y - p[v].y);
      EXPECT_NEAR(b.value(m, t), w, 1e-12 * w);
    }
    // min-max-order's optimum is the lowest order, found at k = lowest and not below.
    const auto r = b.optimum(reference_measure("min-max-order"), std::nullopt);
    EXPECT_EQ(r.value, b.lowest_order());
    EXPECT_TRUE(b.optimum(reference_measure("min-max-area"), b.lowest_order()).found);
    if (b.lowest_order() > 0) {
      const auto none = b.optimum(reference_measure("min-max-area"), b.lowest_order() - 1);
      EXPECT_FALSE(none.found);
      EXPECT_EQ(none.lowest_order, b.lowest_order());
    }
  }
}

TEST(PolygonReferenceTest, DelaunayMaximisesMinAngleOnConvexPolygons) {
  // For a convex polygon the triangulations are those of its vertex set, and the Delaunay
  // triangulation (order 0) maximises the smallest angle among all of them.
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    // Convex position: random angles on an ellipse-like curve, rounded to doubles.
    const auto r = hodt::random_points(8, seed);
    std::vector<std::pair<double, Point2>> ang;
    for (const auto& q : r) {
      const double t = q.x * 2 * M_PI;
      ang.push_back({t, {std::cos(t) * 3, std::sin(t) * 2}});
    }
    std::sort(ang.begin(), ang.end(), [](auto& a, auto& b) { return a.first < b.first; });
    std::vector<Point2> p;
    for (auto& a : ang) p.push_back(a.second);
    BrutePolygon b(p);
    EXPECT_EQ(b.lowest_order(), 0);
    const auto& m = reference_measure("max-min-angle");
    EXPECT_EQ(b.optimum(m, std::nullopt).value, b.optimum(m, 0).value) << "seed " << seed;
  }
}

}  // namespace
