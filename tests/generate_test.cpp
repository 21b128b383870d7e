// SPDX-License-Identifier: GPL-3.0-or-later
// The seeded point generators: random_disk_points (uniform in the unit disk) and the square's
// random_points it sits beside.
#include "hodt/generate.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <set>
#include <utility>
#include <vector>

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

}  // namespace
