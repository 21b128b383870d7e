// SPDX-License-Identifier: GPL-3.0-or-later
// The seeded generators: random_disk_points (uniform in the unit disk) and the square's
// random_points it sits beside; the polygons (simplicity, orientation, shape, determinism) and
// the terrain.
#include "hodt/generate.hpp"

#include <gmpxx.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "hodt/delaunay.hpp"
#include "hodt/domain.hpp"
#include "hodt/error.hpp"
#include "hodt/order_k.hpp"
#include "hodt/solve_polygon.hpp"
#include "test_util.hpp"

namespace {

using hodt::Point2;

/// FNV-1a over the bits of the coordinates, in order: a golden value for a point list.
std::uint64_t fingerprint(const std::vector<Point2>& p) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const Point2& q : p)
    for (double v : {q.x, q.y}) {
      std::uint64_t bits = 0;
      std::memcpy(&bits, &v, sizeof bits);
      for (int b = 0; b < 8; ++b) {
        h ^= (bits >> (8 * b)) & 0xff;
        h *= 0x100000001b3ULL;
      }
    }
  return h;
}

/// The integer X with v = X * 2^-52, or false when v is not such a multiple in (-1, 1).
bool grid_coordinate(double v, std::int64_t& x) {
  if (!(v > -1 && v < 1)) return false;
  const double s = std::ldexp(v, 52);  // exact: a power-of-two scaling
  if (s != std::floor(s)) return false;
  x = static_cast<std::int64_t>(s);
  return true;
}

/// Pearson's chi-square of counts against equal expectations.
double chi_square(const std::vector<double>& counts) {
  double total = 0;
  for (double c : counts) total += c;
  const double e = total / static_cast<double>(counts.size());
  double x2 = 0;
  for (double c : counts) x2 += (c - e) * (c - e) / e;
  return x2;
}

/// Counts of the points in `rings` rings of equal area (r^2 in [i / rings, (i + 1) / rings)).
std::vector<double> ring_counts(const std::vector<Point2>& p, int rings) {
  std::vector<double> c(static_cast<std::size_t>(rings), 0.0);
  for (const Point2& q : p) {
    const double r2 = q.x * q.x + q.y * q.y;
    const int i = std::min(rings - 1, static_cast<int>(r2 * rings));
    c[static_cast<std::size_t>(i)] += 1;
  }
  return c;
}

/// Counts of the points in `sectors` equal angular sectors.
std::vector<double> sector_counts(const std::vector<Point2>& p, int sectors) {
  std::vector<double> c(static_cast<std::size_t>(sectors), 0.0);
  const double pi = std::acos(-1.0);
  for (const Point2& q : p) {
    const double a = std::atan2(q.y, q.x) + pi;  // [0, 2 pi]
    const int i = std::min(sectors - 1, static_cast<int>(a / (2 * pi) * sectors));
    c[static_cast<std::size_t>(i)] += 1;
  }
  return c;
}

TEST(GenerateDisk, EveryPointInsideTheOpenUnitDiskDistinctOnTheGrid) {
  for (std::size_t n : {3u, 10u, 100u, 1000u, 20000u})
    for (std::uint64_t seed : {0u, 1u, 2u, 17u, 123456789u}) {
      const auto p = hodt::random_disk_points(n, seed);
      ASSERT_EQ(p.size(), n);
      std::set<std::pair<std::int64_t, std::int64_t>> seen;
      for (const Point2& q : p) {
        std::int64_t x = 0, y = 0;
        ASSERT_TRUE(grid_coordinate(q.x, x) && grid_coordinate(q.y, y)) << q.x << " " << q.y;
        // Exactly: X^2 + Y^2 < 2^104, i.e. x^2 + y^2 < 1 (a point on the circle is outside).
        const __int128 r2 = static_cast<__int128>(x) * x + static_cast<__int128>(y) * y;
        EXPECT_LT(r2, static_cast<__int128>(1) << 104) << q.x << " " << q.y;
        EXPECT_TRUE(seen.insert({x, y}).second) << "repeated point " << q.x << " " << q.y;
      }
    }
}

TEST(GenerateDisk, SameSeedSamePointsOtherSeedOthers) {
  EXPECT_EQ(hodt::random_disk_points(500, 7), hodt::random_disk_points(500, 7));
  EXPECT_NE(hodt::random_disk_points(500, 7), hodt::random_disk_points(500, 8));
  // A prefix: the first points do not depend on n (drawn in order; repeats practically never).
  const auto a = hodt::random_disk_points(100, 7), b = hodt::random_disk_points(500, 7);
  EXPECT_TRUE(std::equal(a.begin(), a.end(), b.begin()));
  // Not the square's points moved: its own random stream.
  const auto sq = hodt::random_points(100, 7);
  for (std::size_t i = 0; i < 10; ++i) EXPECT_NE(a[i].x, 2 * sq[i].x - 1);
}

TEST(GenerateDisk, GoldenPointsForASeed) {
  // The same points on every machine and compiler: mt19937_64's raw outputs only.
  const auto p = hodt::random_disk_points(1000, 42);
  EXPECT_EQ(fingerprint(p), 0x92423080720c544eULL);
  EXPECT_EQ(p[0].x, -0x1.898a4aa6f150ap-1);
  EXPECT_EQ(p[0].y, -0x1.63a4a86a53438p-3);
  EXPECT_EQ(fingerprint(hodt::random_disk_points(5, 1)), 0x09faf649dd8c081dULL);
}

TEST(GenerateSquare, GoldenPointsForASeed) {
  // random_points is unchanged by the disk's arrival (experiment and generate outputs too).
  // (Values taken from the build before random_disk_points was added.)
  const auto p = hodt::random_points(1000, 42);
  EXPECT_EQ(fingerprint(p), 0x43a2f3cfac3f67daULL);
  EXPECT_EQ(p[0].x, 0x1.1e0c5b02ab5d0p-3);
  EXPECT_EQ(p[0].y, 0x1.f04ac971d9e1ep-1);
  EXPECT_EQ(fingerprint(hodt::random_points(5, 1)), 0xe4403e567797c379ULL);
}

TEST(GenerateDisk, UniformInAreaChiSquareOnRingsAndSectors) {
  // 10^5 points, fixed seed: deterministic. Rings of equal area each expect a tenth of the
  // points; chi-square with 9 degrees of freedom: P(X^2 > 27.88) = 0.001 for a uniform sample.
  const auto p = hodt::random_disk_points(100000, 2026);
  const double rings = chi_square(ring_counts(p, 10));
  EXPECT_LT(rings, 27.88) << rings;
  // 16 sectors, 15 degrees of freedom: P(X^2 > 37.70) = 0.001.
  const double sectors = chi_square(sector_counts(p, 16));
  EXPECT_LT(sectors, 37.70) << sectors;
  std::printf("rings: chi-square %.2f (9 df), sectors: %.2f (15 df)\n", rings, sectors);
  // The test can fail: radii uniform in length (r = u instead of sqrt(u)), i.e. the same
  // points moved to radius r^2, crowd the centre and are refused by far.
  std::vector<Point2> biased = p;
  for (Point2& q : biased) {
    const double r = std::sqrt(q.x * q.x + q.y * q.y);
    q = {q.x * r, q.y * r};
  }
  EXPECT_GT(chi_square(ring_counts(biased, 10)), 1000.0);
  // And so are the square's points scaled into [-1, 1)^2 and clipped to the disk: the disk's
  // figures, not a square's.
  std::vector<Point2> square;
  for (const Point2& q : hodt::random_points(100000, 2026)) {
    const Point2 s{2 * q.x - 1, 2 * q.y - 1};
    square.push_back(s);  // corners included (r^2 up to 2): the last ring overflows
  }
  EXPECT_GT(chi_square(ring_counts(square, 10)), 1000.0);
}

// ---- polygons ----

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
  EXPECT_GT(hodt::test::signed_area(p), 0) << what << ": not counter-clockwise";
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
