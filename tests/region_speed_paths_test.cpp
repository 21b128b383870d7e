// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of the fast paths of the region phase (small_walk_dp.cpp, regions.cpp) against the
// general code they shortcut:
// - the direct small-walk DP (solve_small_walk) against the walk-graph DP (build_walk_graph +
//   optimum_on_graph + reconstruct): same status, bitwise the same value, the same triangles in
//   the same order, on many random and grid point sets, with components, and on polygons with
//   points inside;
// - the inline orientation filter against hodt::orientation, near degeneracies too;
// - FixedEdgePartition over ok.delaunay() (the trusted path, no copy) against the same
//   triangulation passed explicitly (the checked path).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "../src/detail/orientation.hpp"
#include "../src/solve/domain_regions.hpp"
#include "hodt/domain.hpp"
#include "hodt/generate.hpp"
#include "hodt/measure.hpp"
#include "hodt/order_k.hpp"
#include "hodt/regions.hpp"
#include "hodt/solve_domain.hpp"

namespace {

using hodt::Point2;

hodt::DomainSolveResult solve(const hodt::Domain& d, const hodt::OrderK& ok, int k,
                              const std::string& measure, bool graph) {
  hodt::DomainSolveOptions opt;
  opt.threads = 1;
  opt.max_components = 6;
  opt.find_lowest_order = false;
  hodt::detail::InternalOptions internal;
  internal.force_walk_graph = graph;
  return hodt::detail::solve_domain(d, ok, k, hodt::decomposable_measure(measure), opt, internal);
}

/// Both solvers on one domain, every k up to max_k, a few measures.
void compare_paths(const hodt::Domain& d, int max_k, const std::string& what, int& found) {
  const hodt::OrderK ok(d.points(), max_k);
  for (int k = 0; k <= max_k; ++k)
    for (const char* m : {"min-weight", "max-min-angle", "min-max-edge", "min-max-order"}) {
      const auto fast = solve(d, ok, k, m, false);
      const auto slow = solve(d, ok, k, m, true);
      const std::string at = what + " k=" + std::to_string(k) + " " + m;
      ASSERT_EQ(fast.status, slow.status) << at;
      ASSERT_EQ(fast.result.found, slow.result.found) << at;
      if (!fast.result.found) continue;
      ++found;
      EXPECT_EQ(fast.result.value, slow.result.value) << at;  // bitwise
      EXPECT_EQ(fast.result.triangulation.triangles, slow.result.triangulation.triangles) << at;
      EXPECT_EQ(fast.result.triangulation.orders, slow.result.triangulation.orders) << at;
      EXPECT_EQ(fast.result.triangulation.max_order, slow.result.triangulation.max_order) << at;
      // The joined value is measure_value's.
      EXPECT_EQ(fast.result.value,
                hodt::measure_value(hodt::decomposable_measure(m), d, fast.result.triangulation))
          << at;
    }
}

TEST(RegionSpeedPaths, SmallWalkDpEqualsWalkGraphOnRandomPointSets) {
  int found = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const std::size_t n = 12 + (seed * 37) % 150;
    compare_paths(hodt::Domain::point_set(hodt::random_points(n, seed)), 5,
                  "random_points(" + std::to_string(n) + ", " + std::to_string(seed) + ")", found);
  }
  EXPECT_GT(found, 500);
}

TEST(RegionSpeedPaths, SmallWalkDpEqualsWalkGraphOnGridPointSets) {
  // Small integer coordinates: collinear and cocircular points, straight angles, ties.
  int found = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    std::mt19937_64 rng(seed);
    const int g = 4 + static_cast<int>(seed % 4);
    std::vector<Point2> all;
    for (int x = 0; x < g; ++x)
      for (int y = 0; y < g; ++y) all.push_back({double(x), double(y)});
    std::shuffle(all.begin(), all.end(), rng);
    const std::size_t n = std::max<std::size_t>(5, all.size() * (40 + seed % 60) / 100);
    all.resize(n);
    bool collinear = true;
    for (std::size_t i = 2; i < n && collinear; ++i)
      collinear = hodt::orientation(all[0], all[1], all[i]) == hodt::Sign::Zero;
    if (collinear) continue;
    compare_paths(hodt::Domain::point_set(all), 4, "grid seed " + std::to_string(seed), found);
  }
  EXPECT_GT(found, 200);
}

TEST(RegionSpeedPaths, SmallWalkDpEqualsWalkGraphOnPolygonsWithPoints) {
  // A square with a few points inside: one region with components (connection edges, face
  // walks) and, through the constraint faces, the small-walk DP on their walks.
  int found = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.5, 9.5);
    std::vector<Point2> pts = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
    const int inside = 1 + static_cast<int>(seed % 4);
    for (int i = 0; i < inside; ++i) pts.push_back({u(rng), u(rng)});
    std::vector<std::pair<int, int>> segs = {{0, 1}, {1, 2}, {2, 3}, {3, 0}};
    if (inside >= 2 && seed % 2 == 0) segs.push_back({4, 5});  // an interior segment
    const hodt::Domain d = hodt::Domain::from_segments(pts, {}, segs, {});
    compare_paths(d, 4, "square seed " + std::to_string(seed), found);
  }
  EXPECT_GT(found, 50);
}

TEST(RegionSpeedPaths, OrientationFilterIsExact) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  const auto check = [](const Point2& a, const Point2& b, const Point2& c) {
    ASSERT_EQ(hodt::detail::orient(a, b, c), hodt::orientation(a, b, c))
        << a.x << "," << a.y << " " << b.x << "," << b.y << " " << c.x << "," << c.y;
  };
  for (int i = 0; i < 200000; ++i) check({u(rng), u(rng)}, {u(rng), u(rng)}, {u(rng), u(rng)});
  // Nearly collinear: c on the line ab, perturbed by a few ulps.
  for (int i = 0; i < 200000; ++i) {
    const Point2 a{u(rng), u(rng)}, b{u(rng), u(rng)};
    const double t = u(rng);
    Point2 c{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
    for (int s = 0; s < i % 4; ++s) c.x = std::nextafter(c.x, i % 2 ? 2.0 : -2.0);
    check(a, b, c);
    check(b, c, a);
  }
  // Exactly collinear integer points, tiny and huge scales (underflow and overflow of the
  // products; the coordinates themselves stay finite, as a validated domain's: |g| <= 20, so
  // the largest scale is 8e306, not 1.7e308, whose multiples are infinite and trip CGAL's
  // assertion "Creating an Mpzf from infinity or NaN" in debug builds).
  for (const double scale : {1.0, 1e-160, 1e-300, 1e-310, 4.9e-324, 1e150, 1e300, 8e306}) {
    for (int i = 0; i < 20000; ++i) {
      std::uniform_int_distribution<int> g(-20, 20);
      const Point2 a{g(rng) * scale, g(rng) * scale}, b{g(rng) * scale, g(rng) * scale},
          c{g(rng) * scale, g(rng) * scale};
      check(a, b, c);
    }
    for (int i = 0; i < 20000; ++i)
      check({u(rng) * scale, u(rng) * scale}, {u(rng) * scale, u(rng) * scale},
            {u(rng) * scale, u(rng) * scale});
  }
}

TEST(RegionSpeedPaths, TrustedPartitionEqualsCheckedPartition) {
  for (std::uint64_t seed = 1; seed <= 14; ++seed) {
    // Random points, and integer grids (cocircular cells: CGAL's choice of diagonals).
    std::vector<hodt::Point2> pts;
    if (seed <= 12) {
      pts = hodt::random_points(50 + 40 * seed, seed);
    } else {
      for (int x = 0; x < 5 + 7 * static_cast<int>(seed - 12); ++x)
        for (int y = 0; y < 9; ++y) pts.push_back({double(x), double(y)});
    }
    const hodt::OrderK ok(pts, 6);
    const hodt::FixedEdgePartition trusted(ok);
    const hodt::FixedEdgePartition checked(ok, ok.delaunay());
    EXPECT_EQ(&trusted.delaunay(), &ok.delaunay());
    EXPECT_EQ(checked.delaunay().triangles, ok.delaunay().triangles);
    const hodt::FixedEdgePartition copy = trusted;  // still reads ok's triangulation
    for (int k = 0; k <= 6; ++k) {
      std::vector<int> tr, tc;
      const auto a = trusted.regions(k, &tr);
      const auto b = checked.regions(k, &tc);
      EXPECT_EQ(a, b) << "seed " << seed << " k " << k;
      EXPECT_EQ(tr, tc) << "seed " << seed << " k " << k;
      EXPECT_EQ(copy.regions(k), a);
      const auto fa = trusted.figures(k), fb = hodt::figures_of(b);
      EXPECT_EQ(fa.count, fb.count);
      EXPECT_EQ(fa.max_size, fb.max_size);
      EXPECT_EQ(fa.max_components, fb.max_components);
    }
  }
}

}  // namespace
