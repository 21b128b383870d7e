// SPDX-License-Identifier: GPL-3.0-or-later
// hodt::OrderK built on several threads against the one-thread build: the structure must be
// identical (same edges in the same order, useful orders, fixed edges for every k, third points
// with their orders in the same order), whatever the number of chunks the points are split
// into. Small inputs with 2 and 3 threads have chunks of a few points, so that many pairs cross
// chunks and the repair pass of the parallel build has work.

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "hodt/order_k.hpp"

namespace {

using hodt::OrderK;
using hodt::Point2;

// Every query answer of `got` equals the one of `want`; the first difference is reported.
void expect_identical(const OrderK& want, const OrderK& got, const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_EQ(want.max_k(), got.max_k());
  ASSERT_EQ(want.edge_count(), got.edge_count());
  EXPECT_EQ(want.stats().triangles, got.stats().triangles);
  for (std::size_t e = 0; e < want.edge_count(); ++e) {
    ASSERT_EQ(want.edge(e), got.edge(e)) << "edge " << e;
    ASSERT_EQ(want.useful_order(e), got.useful_order(e)) << "edge " << e;
    for (int k = 0; k <= want.max_k(); ++k)
      ASSERT_EQ(want.is_fixed(e, k), got.is_fixed(e, k)) << "edge " << e << " k " << k;
    for (int side = 0; side < 2; ++side) {
      const auto w = want.third_points(e, side), g = got.third_points(e, side);
      ASSERT_EQ(w.size(), g.size()) << "edge " << e << " side " << side;
      for (std::size_t i = 0; i < w.size(); ++i) {
        ASSERT_EQ(w[i].c, g[i].c) << "edge " << e << " side " << side << " #" << i;
        ASSERT_EQ(w[i].order, g[i].order) << "edge " << e << " side " << side << " #" << i;
      }
    }
  }
}

// Builds with 1 thread and with each of `threads`, for every K of `ks`, and compares.
void check(const std::vector<Point2>& pts, const std::string& name, const std::vector<int>& ks,
           const std::vector<unsigned>& threads = {2, 3}) {
  for (int K : ks) {
    const OrderK one(pts, K);
    for (unsigned t : threads) {
      const OrderK many(pts, K, t);
      expect_identical(one, many,
                       name + " n=" + std::to_string(pts.size()) + " K=" + std::to_string(K) +
                           " threads=" + std::to_string(t));
      if (::testing::Test::HasFatalFailure()) return;
    }
  }
}

const std::vector<int> kOrders = {0, 1, 2, 3, 4, 5, 6};
// The same and a K beyond n - 3 (clamped: every triangle), for inputs of at most ~100 points.
const std::vector<int> kOrdersAll = {0, 1, 2, 3, 4, 5, 6, 1000};

// n distinct points, not all collinear, with integer coordinates in [0, range) (range small
// against n: many collinear and cocircular points).
std::vector<Point2> integer_points(std::mt19937_64& rng, int n, int range) {
  std::uniform_int_distribution<int> c(0, range - 1);
  for (;;) {
    std::set<std::pair<int, int>> s;
    while (static_cast<int>(s.size()) < n) s.insert({c(rng), c(rng)});
    std::vector<Point2> pts;
    for (const auto& [x, y] : s) pts.push_back({double(x), double(y)});
    std::shuffle(pts.begin(), pts.end(), rng);
    bool collinear = true;
    for (std::size_t i = 2; i < pts.size() && collinear; ++i)
      collinear = (pts[1].x - pts[0].x) * (pts[i].y - pts[0].y) ==
                  (pts[1].y - pts[0].y) * (pts[i].x - pts[0].x);
    if (!collinear) return pts;
  }
}

std::vector<Point2> uniform_points(std::mt19937_64& rng, int n) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Point2> pts(static_cast<std::size_t>(n));
  for (auto& p : pts) p = {u(rng), u(rng)};
  return pts;
}

TEST(OrderKParallelTest, SmallInputs) {
  std::mt19937_64 rng(11);
  for (int n = 3; n <= 12; ++n)
    for (int rep = 0; rep < 4; ++rep) {
      check(integer_points(rng, n, rep < 2 ? 4 : 50), "small", kOrdersAll, {2, 3, 5});
      check(uniform_points(rng, n), "small uniform", kOrdersAll, {2, 3, 5});
    }
}

TEST(OrderKParallelTest, RandomUniform) {
  for (unsigned seed = 1; seed <= 3; ++seed) {
    std::mt19937_64 rng(seed);
    check(uniform_points(rng, 40), "uniform", kOrdersAll);
    for (int n : {300, 2000}) check(uniform_points(rng, n), "uniform", kOrders);
  }
}

TEST(OrderKParallelTest, IntegerGrid) {
  std::vector<Point2> grid;
  for (int i = 0; i < 15; ++i)
    for (int j = 0; j < 15; ++j) grid.push_back({double(i), double(j)});
  check(grid, "grid 15x15", kOrders);
  std::mt19937_64 rng(5);
  std::shuffle(grid.begin(), grid.end(), rng);
  check(grid, "grid 15x15 shuffled", {0, 3, 6});
  for (int rep = 0; rep < 3; ++rep)
    check(integer_points(rng, 100, 16), "random grid points", kOrdersAll);
}

TEST(OrderKParallelTest, PointsOnCircleAndLines) {
  // Cocircular points (many ties in the sweep) plus points on a few lines.
  // The 36 integer points of the circle x^2 + y^2 = 65^2.
  std::vector<Point2> pts;
  for (int x = -65; x <= 65; ++x)
    for (int y = -65; y <= 65; ++y)
      if (x * x + y * y == 65 * 65) pts.push_back({double(x), double(y)});
  for (int i = -3; i <= 3; ++i) {
    pts.push_back({double(10 * i), 0.5});
    pts.push_back({double(7 * i), double(3 * i) + 1.25});
  }
  check(pts, "circle and lines", kOrdersAll, {2, 3, 4});
}

TEST(OrderKParallelTest, AllCores) {
  std::mt19937_64 rng(9);
  const auto pts = uniform_points(rng, 5000);
  const OrderK one(pts, 4);
  expect_identical(one, OrderK(pts, 4, 0), "threads=0");
  expect_identical(one, OrderK(pts, 4, 8), "threads=8");
}

}  // namespace
