// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of the polygon brute-force reference (on polygons worked out by hand) and of the
// seeded generators (simplicity, orientation, shape, determinism).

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

namespace {

using hodt::Point2;
using hodt::reference::BrutePolygon;
using hodt::reference::reference_measure;
using hodt::reference::reference_measures;
using hodt::reference::RefTriangle;

double signed_area(const std::vector<Point2>& p) {
  long double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Point2& u = p[i];
    const Point2& v = p[(i + 1) % p.size()];
    a += static_cast<long double>(u.x) * v.y - static_cast<long double>(u.y) * v.x;
  }
  return static_cast<double>(a / 2);
}

double tri_area(const std::vector<Point2>& p, const RefTriangle& t) {
  const Point2 &a = p[t.a], &b = p[t.b], &c = p[t.c];
  return ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x)) / 2;
}

// Checks every triangulation of the reference: n - 2 counter-clockwise empty triangles whose
// areas add up to the polygon's, all distinct as triangle sets.
void expect_well_formed(const BrutePolygon& b) {
  const auto& p = b.points();
  const double area = std::fabs(signed_area(p));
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

// ---- generators ----

// Kernel of a counter-clockwise polygon: intersection of the closed left half-planes of its
// edges, clipped exactly from a large box. True when it is not empty (star-shaped).
bool star_shaped(const std::vector<Point2>& p) {
  struct Q {
    mpq_class x, y;
  };
  std::vector<Q> k = {{-10, -10}, {10, -10}, {10, 10}, {-10, 10}};
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n && !k.empty(); ++i) {
    const Q a{p[i].x, p[i].y}, b{p[(i + 1) % n].x, p[(i + 1) % n].y};
    auto side = [&](const Q& q) -> mpq_class {
      return (b.x - a.x) * (q.y - a.y) - (b.y - a.y) * (q.x - a.x);
    };
    std::vector<Q> out;
    for (std::size_t j = 0; j < k.size(); ++j) {
      const Q& u = k[j];
      const Q& v = k[(j + 1) % k.size()];
      const mpq_class su = side(u), sv = side(v);
      if (sgn(su) >= 0) out.push_back(u);
      if ((sgn(su) > 0 && sgn(sv) < 0) || (sgn(su) < 0 && sgn(sv) > 0)) {
        const mpq_class t = su / (su - sv);
        out.push_back({u.x + t * (v.x - u.x), u.y + t * (v.y - u.y)});
      }
    }
    k = std::move(out);
  }
  return !k.empty();
}

void expect_simple_ccw(const std::vector<Point2>& p, const std::string& what) {
  try {
    const auto d = hodt::Domain::polygon(p);
    EXPECT_TRUE(d.is_simple_polygon()) << what;
  } catch (const hodt::InputError& e) {
    ADD_FAILURE() << what << ": " << e.what();
  }
  EXPECT_GT(signed_area(p), 0) << what << ": not counter-clockwise";
}

TEST(GenerateTest, RandomPointsDistinctInUnitSquare) {
  for (std::size_t n : {1u, 2u, 10u, 1000u, 100000u}) {
    const auto p = hodt::random_points(n, 7);
    ASSERT_EQ(p.size(), n);
    std::set<std::pair<double, double>> s;
    for (const auto& q : p) {
      EXPECT_TRUE(q.x >= 0 && q.x < 1 && q.y >= 0 && q.y < 1);
      s.insert({q.x, q.y});
    }
    EXPECT_EQ(s.size(), n);
  }
}

TEST(GenerateTest, SimplePolygonsAreSimpleAndCounterClockwise) {
  for (std::size_t n = 3; n <= 12; ++n)
    for (std::uint64_t seed = 0; seed < 150; ++seed)
      expect_simple_ccw(hodt::random_simple_polygon(n, seed),
                        "n " + std::to_string(n) + " seed " + std::to_string(seed));
  for (std::size_t n : {13u, 20u, 50u, 100u, 333u, 1000u, 2000u})
    for (std::uint64_t seed = 0; seed < 10; ++seed)
      expect_simple_ccw(hodt::random_simple_polygon(n, seed),
                        "n " + std::to_string(n) + " seed " + std::to_string(seed));
  expect_simple_ccw(hodt::random_simple_polygon(100000, 3), "n 100000");
}

TEST(GenerateTest, SimplePolygonUsesTheRandomPoints) {
  const auto pts = hodt::random_points(500, 11);
  auto poly = hodt::random_simple_polygon(500, 11);
  auto key = [](const Point2& a, const Point2& b) {
    return a.x < b.x || (a.x == b.x && a.y < b.y);
  };
  auto sorted = pts;
  std::sort(sorted.begin(), sorted.end(), key);
  std::sort(poly.begin(), poly.end(), key);
  EXPECT_EQ(sorted, poly);
}

TEST(GenerateTest, GridPolygonsAreSimpleWithDegenerateVertices) {
  std::size_t with_collinear = 0, total = 0;
  for (std::size_t n = 3; n <= 12; ++n)
    for (std::size_t grid : {3u, 4u, 5u, 8u})
      for (std::uint64_t seed = 0; seed < 40; ++seed) {
        if (n > grid * grid) continue;
        const auto p = hodt::random_grid_polygon(n, grid, seed);
        ASSERT_EQ(p.size(), n);
        std::set<std::pair<double, double>> s;
        for (const auto& q : p) {
          EXPECT_EQ(q.x, std::floor(q.x));
          EXPECT_TRUE(q.x >= 0 && q.x < grid && q.y >= 0 && q.y < grid);
          s.insert({q.x, q.y});
        }
        EXPECT_EQ(s.size(), n);
        expect_simple_ccw(p, "grid n " + std::to_string(n) + " g " + std::to_string(grid) +
                                 " seed " + std::to_string(seed));
        ++total;
        for (std::size_t i = 0; i < n; ++i)
          for (std::size_t j = i + 1; j < n; ++j)
            for (std::size_t l = j + 1; l < n; ++l)
              if ((p[j].x - p[i].x) * (p[l].y - p[i].y) == (p[j].y - p[i].y) * (p[l].x - p[i].x)) {
                ++with_collinear;
                i = j = n;
                break;
              }
      }
  EXPECT_GT(with_collinear, total / 2);
  // Larger grids and sizes.
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    expect_simple_ccw(hodt::random_grid_polygon(2000, 60, seed), "grid 2000/60");
    expect_simple_ccw(hodt::random_grid_polygon(1000, 1000, seed), "grid 1000/1000");
  }
  // A full grid.
  expect_simple_ccw(hodt::random_grid_polygon(16, 4, 1), "full 4x4 grid");
}

TEST(GenerateTest, PolygonsAreNotAllStarShaped) {
  int not_star = 0;
  for (std::uint64_t seed = 0; seed < 100; ++seed)
    if (!star_shaped(hodt::random_simple_polygon(20, seed))) ++not_star;
  EXPECT_GT(not_star, 20);
  int grid_not_star = 0;
  for (std::uint64_t seed = 0; seed < 100; ++seed)
    if (!star_shaped(hodt::random_grid_polygon(20, 8, seed))) ++grid_not_star;
  EXPECT_GT(grid_not_star, 10);
  // The kernel test itself: a convex polygon is star-shaped, the comb is not.
  EXPECT_TRUE(star_shaped({{0, 0}, {1, 0}, {1, 1}, {0, 1}}));
  EXPECT_FALSE(star_shaped({{0, 0}, {6, 0}, {6, 1}, {5, 4}, {4, 1}, {2, 1}, {1, 4}, {0, 1}}));
}

// ---- random_delaunay_polygon ----------------------------------------------------------------

bool strictly_convex_or_straight(const std::vector<Point2>& p) {  // no reflex vertex
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point2 &a = p[(i + n - 1) % n], &b = p[i], &c = p[(i + 1) % n];
    if ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x) < 0) return false;
  }
  return true;
}

// Every polygon edge is an edge of the Delaunay triangulation of the vertices: then the simple
// polygon is a union of Delaunay triangles (they subdivide the hull and its boundary runs
// along their edges), which are an order-0 triangulation of it.
void expect_delaunay_edges(const std::vector<Point2>& p, const std::string& what) {
  const hodt::DelaunayTriangulation dt = hodt::delaunay(p);
  std::set<std::pair<int, int>> edges;
  for (const auto& t : dt.triangles)
    for (int i = 0; i < 3; ++i) edges.insert({t[i], t[(i + 1) % 3]});
  for (std::size_t i = 0; i < p.size(); ++i) {
    const int a = static_cast<int>(i), b = static_cast<int>((i + 1) % p.size());
    if (!edges.count({a, b})) {  // counter-clockwise: the inside is to the left, as in dt
      ADD_FAILURE() << what << ": edge " << a << " " << b << " is not a Delaunay edge";
      return;
    }
  }
}

TEST(GenerateTest, DelaunayPolygonsAreSimpleAndCounterClockwise) {
  for (std::size_t n = 3; n <= 12; ++n)
    for (std::uint64_t seed = 0; seed < 150; ++seed) {
      const auto p = hodt::random_delaunay_polygon(n, seed);
      ASSERT_EQ(p.size(), n);
      const std::string what = "delaunay n " + std::to_string(n) + " seed " + std::to_string(seed);
      expect_simple_ccw(p, what);
      expect_delaunay_edges(p, what);
    }
  for (std::size_t n : {13u, 20u, 50u, 100u, 333u, 1000u, 2000u})
    for (std::uint64_t seed = 0; seed < 10; ++seed) {
      const auto p = hodt::random_delaunay_polygon(n, seed);
      ASSERT_EQ(p.size(), n);
      const std::string what = "delaunay n " + std::to_string(n) + " seed " + std::to_string(seed);
      expect_simple_ccw(p, what);
      expect_delaunay_edges(p, what);
    }
  const auto big = hodt::random_delaunay_polygon(100000, 3);
  ASSERT_EQ(big.size(), 100000u);
  expect_simple_ccw(big, "delaunay n 100000");
  expect_delaunay_edges(big, "delaunay n 100000");
  EXPECT_THROW(hodt::random_delaunay_polygon(2, 1), hodt::InputError);
}

TEST(GenerateTest, BadArgumentsAreInputErrors) {
  for (std::size_t n : {0u, 1u, 2u}) {
    EXPECT_THROW(hodt::random_simple_polygon(n, 1), hodt::InputError) << n;
    EXPECT_THROW(hodt::random_delaunay_polygon(n, 1), hodt::InputError) << n;
    EXPECT_THROW(hodt::random_grid_polygon(n, 4, 1), hodt::InputError) << n;
  }
  EXPECT_THROW(hodt::random_grid_polygon(4, 1, 1), hodt::InputError);   // grid < 2
  EXPECT_THROW(hodt::random_grid_polygon(17, 4, 1), hodt::InputError);  // n > grid^2
  try {
    hodt::random_simple_polygon(2, 7);
    ADD_FAILURE() << "no exception";
  } catch (const hodt::InputError& e) {
    EXPECT_STREQ(e.what(), "random_simple_polygon: n must be at least 3");
  }
  EXPECT_EQ(hodt::random_grid_polygon(16, 4, 1).size(), 16u);  // a full grid is fine
  EXPECT_EQ(hodt::random_simple_polygon(3, 1).size(), 3u);
}

TEST(GenerateTest, DelaunayPolygonUsesTheRandomPoints) {
  // Small n: usually exactly random_points(n, seed); larger: distinct points of the unit square.
  auto key = [](const Point2& a, const Point2& b) {
    return a.x < b.x || (a.x == b.x && a.y < b.y);
  };
  int exact = 0;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    auto pts = hodt::random_points(8, seed);
    auto poly = hodt::random_delaunay_polygon(8, seed);
    std::sort(pts.begin(), pts.end(), key);
    std::sort(poly.begin(), poly.end(), key);
    if (pts == poly) ++exact;
  }
  EXPECT_GT(exact, 15);
  const auto p = hodt::random_delaunay_polygon(5000, 2);
  std::set<std::pair<double, double>> s;
  for (const auto& q : p) {
    EXPECT_TRUE(q.x >= 0 && q.x < 1 && q.y >= 0 && q.y < 1);
    s.insert({q.x, q.y});
  }
  EXPECT_EQ(s.size(), 5000u);
}

TEST(GenerateTest, DelaunayPolygonsHaveAnOrderZeroTriangulation) {
  // The solver agrees: order 0 exists (the space-partitioning polygons need far more).
  int partition_high = 0;
  for (std::uint64_t seed = 0; seed < 8; ++seed) {
    for (std::size_t n : {10u, 60u, 200u}) {
      const auto p = hodt::random_delaunay_polygon(n, seed);
      const auto d = hodt::Domain::polygon(p);
      const hodt::OrderK ok(d.points(), 0);
      EXPECT_EQ(hodt::lowest_order(d, ok), 0) << "n " << n << " seed " << seed;
    }
    const auto q = hodt::Domain::polygon(hodt::random_simple_polygon(60, seed));
    if (hodt::lowest_order(q, hodt::OrderK(q.points(), 0)) > 5) ++partition_high;
  }
  EXPECT_GT(partition_high, 4);
}

TEST(GenerateTest, DelaunayPolygonsAreNotConvexNorStarShaped) {
  int not_convex = 0, not_star = 0;
  for (std::uint64_t seed = 0; seed < 100; ++seed) {
    const auto p = hodt::random_delaunay_polygon(30, seed);
    if (!strictly_convex_or_straight(p)) ++not_convex;
    if (!star_shaped(p)) ++not_star;
  }
  EXPECT_GT(not_convex, 90);
  EXPECT_GT(not_star, 20);
  // Large ones are far from convex: many reflex vertices.
  const auto p = hodt::random_delaunay_polygon(2000, 4);
  int reflex = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Point2 &a = p[(i + p.size() - 1) % p.size()], &b = p[i], &c = p[(i + 1) % p.size()];
    if ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x) < 0) ++reflex;
  }
  EXPECT_GT(reflex, 200);
}

TEST(GenerateTest, DelaunayPolygonDeterministic) {
  EXPECT_EQ(hodt::random_delaunay_polygon(1000, 5), hodt::random_delaunay_polygon(1000, 5));
  EXPECT_NE(hodt::random_delaunay_polygon(1000, 5), hodt::random_delaunay_polygon(1000, 6));
  // The same points, another order than the space-partitioning polygon.
  EXPECT_NE(hodt::random_delaunay_polygon(1000, 5), hodt::random_simple_polygon(1000, 5));
}

TEST(GenerateTest, Deterministic) {
  EXPECT_EQ(hodt::random_points(1000, 5), hodt::random_points(1000, 5));
  EXPECT_NE(hodt::random_points(1000, 5), hodt::random_points(1000, 6));
  EXPECT_EQ(hodt::random_simple_polygon(1000, 5), hodt::random_simple_polygon(1000, 5));
  EXPECT_NE(hodt::random_simple_polygon(1000, 5), hodt::random_simple_polygon(1000, 6));
  EXPECT_EQ(hodt::random_grid_polygon(50, 10, 5), hodt::random_grid_polygon(50, 10, 5));
  const auto t1 = hodt::random_terrain(1000, 5), t2 = hodt::random_terrain(1000, 5);
  EXPECT_EQ(t1.points, t2.points);
  EXPECT_EQ(t1.z, t2.z);
}

TEST(GenerateTest, GoldenValues) {
  // Fixed outputs: the same on every machine (mt19937_64 raw output, no std distributions).
  const auto p = hodt::random_points(3, 1);
  const auto q = hodt::random_simple_polygon(5, 1);
  const auto g = hodt::random_grid_polygon(6, 4, 1);
  const auto t = hodt::random_terrain(2, 1);
  EXPECT_EQ(p[0].x, 0x1.109f48cd2b63p-1);
  EXPECT_EQ(p[0].y, 0x1.c90fc93c4f5b7p-1);
  EXPECT_EQ(p[2].y, 0x1.d82229379b39p-3);
  EXPECT_EQ(q[0].x, 0x1.c7ef13b35fb6cp-1);
  EXPECT_EQ(q[1].y, 0x1.c90fc93c4f5b7p-1);
  EXPECT_EQ(g[0], (Point2{0, 1}));
  EXPECT_EQ(g[1], (Point2{3, 2}));
  EXPECT_NEAR(t.z[0], 0x1.940e760285d06p-2, 1e-12);  // libm floor/ldexp only: exact in practice
  EXPECT_NEAR(t.z[1], 0x1.f7abaa358974dp-2, 1e-12);
}

TEST(GenerateTest, TerrainLooksLikeATerrain) {
  const auto t = hodt::random_terrain(20000, 9);
  ASSERT_EQ(t.points.size(), 20000u);
  ASSERT_EQ(t.z.size(), 20000u);
  double lo = 1, hi = 0, mean = 0;
  for (double z : t.z) {
    EXPECT_TRUE(z >= 0 && z < 1);
    lo = std::min(lo, z);
    hi = std::max(hi, z);
    mean += z;
  }
  mean /= t.z.size();
  EXPECT_GT(hi - lo, 0.3);  // relief
  // Spatially coherent: nearby points differ much less than random pairs.
  const auto d = hodt::Domain::point_set(t.points, t.z);  // valid as input
  EXPECT_TRUE(d.has_z());
  double near = 0, far = 0;
  int nn = 0;
  for (std::size_t i = 0; i + 1 < t.points.size(); ++i) {
    const auto& a = t.points[i];
    const auto& b = t.points[i + 1];
    far += std::fabs(t.z[i] - t.z[i + 1]);
    // Pairs closer than 0.01: sample a point displaced a little by re-evaluating at a neighbour.
    if (std::hypot(a.x - b.x, a.y - b.y) < 0.02) {
      near += std::fabs(t.z[i] - t.z[i + 1]);
      ++nn;
    }
  }
  far /= (t.points.size() - 1);
  // Random consecutive pairs are far apart on average; collect near pairs from a sorted order.
  std::vector<std::size_t> ord(t.points.size());
  for (std::size_t i = 0; i < ord.size(); ++i) ord[i] = i;
  std::sort(ord.begin(), ord.end(), [&](std::size_t a, std::size_t b) {
    const int ca = static_cast<int>(t.points[a].x * 100),
              cb = static_cast<int>(t.points[b].x * 100);
    return ca != cb ? ca < cb : t.points[a].y < t.points[b].y;
  });
  near = 0;
  nn = 0;
  for (std::size_t i = 0; i + 1 < ord.size(); ++i) {
    const auto& a = t.points[ord[i]];
    const auto& b = t.points[ord[i + 1]];
    if (std::hypot(a.x - b.x, a.y - b.y) < 0.01) {
      near += std::fabs(t.z[ord[i]] - t.z[ord[i + 1]]);
      ++nn;
    }
  }
  ASSERT_GT(nn, 1000);
  near /= nn;
  EXPECT_LT(near, far / 4) << "near " << near << " far " << far << " mean " << mean;
}

}  // namespace
