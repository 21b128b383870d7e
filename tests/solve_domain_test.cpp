// SPDX-License-Identifier: GPL-3.0-or-later
// Properties of solve_domain on inputs too large for the brute force (tests/domain_oracle_test
// covers n <= 9 against it): the joined result is a valid triangulation of the whole hull with
// every point a vertex, every order <= k, the value recomputed from the triangles, never worse
// for a larger k, the same for any thread count; integer grids (cocircular, collinear) too.
#include "hodt/solve_domain.hpp"

#include <gtest/gtest.h>
#include <tbb/info.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <set>
#include <vector>

#include "hodt/domain.hpp"
#include "hodt/error.hpp"
#include "hodt/generate.hpp"
#include "hodt/measure.hpp"
#include "hodt/order_k.hpp"
#include "hodt/predicates.hpp"
#include "hodt/triangulation.hpp"

namespace {

std::vector<hodt::Point2> grid_subset(std::size_t n, int side, std::uint64_t seed) {
  std::set<std::pair<int, int>> cells;
  std::uint64_t x = seed * 0x9E3779B97F4A7C15ull + 1;
  while (cells.size() < n) {
    x ^= x << 13, x ^= x >> 7, x ^= x << 17;
    cells.insert({static_cast<int>(x % static_cast<std::uint64_t>(side)),
                  static_cast<int>((x >> 20) % static_cast<std::uint64_t>(side))});
  }
  std::vector<hodt::Point2> p;
  for (const auto& [a, b] : cells) p.push_back({double(a), double(b)});
  return p;
}

void check_all_k(const hodt::Domain& d, const char* measure, int max_k, std::size_t max_comp,
                 std::size_t& solved) {
  const hodt::Measure& m = hodt::decomposable_measure(measure);
  const hodt::OrderK ok(d.points(), max_k);
  double previous = 0;
  for (int k = 0; k <= max_k; ++k) {
    hodt::DomainSolveOptions opt;
    opt.max_components = max_comp;
    const hodt::DomainSolveResult r = hodt::solve_domain(d, ok, k, m, opt);
    if (r.status == hodt::DomainSolveResult::Status::TooManyComponents) continue;
    ASSERT_EQ(r.status, hodt::DomainSolveResult::Status::Found) << "k = " << k;
    const auto& t = r.result.triangulation;
    ASSERT_NO_THROW(hodt::validate_triangulation(d, t.triangles)) << "k = " << k;
    EXPECT_EQ(hodt::triangle_orders(d.points(), t.triangles), t.orders) << "k = " << k;
    EXPECT_LE(t.max_order, k);
    EXPECT_DOUBLE_EQ(hodt::measure_value(m, d, t), r.result.value);
    if (k > 0) {
      if (m.sense == hodt::Sense::Minimize)
        EXPECT_LE(r.result.value, previous * (1 + 1e-12) + 1e-12) << "k = " << k;
      else
        EXPECT_GE(r.result.value, previous * (1 - 1e-12) - 1e-12) << "k = " << k;
    }
    previous = r.result.value;
    ++solved;
  }
}

TEST(DomainSolver, RandomPointSetsAreValidAndMonotone) {
  std::size_t solved = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const std::size_t n = 20 + 23 * seed;
    const hodt::Domain d = hodt::Domain::point_set(hodt::random_points(n, seed));
    for (const char* m : {"min-weight", "max-min-angle"}) check_all_k(d, m, 4, 6, solved);
  }
  EXPECT_GE(solved, 100u);
}

TEST(DomainSolver, GridPointSetsAreValid) {
  std::size_t solved = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const hodt::Domain d = hodt::Domain::point_set(grid_subset(15 + 3 * seed, 8, seed));
    check_all_k(d, "min-weight", 3, 5, solved);
  }
  EXPECT_GE(solved, 15u);
}

TEST(DomainSolver, ThreadCountDoesNotChangeTheResult) {
  const hodt::Domain d = hodt::Domain::point_set(hodt::random_points(3000, 5));
  const hodt::OrderK ok(d.points(), 3);
  hodt::DomainSolveOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const auto a = hodt::solve_domain(d, ok, 3, hodt::decomposable_measure("min-weight"), one);
  const auto b = hodt::solve_domain(d, ok, 3, hodt::decomposable_measure("min-weight"), two);
  ASSERT_TRUE(a.result.found && b.result.found);
  EXPECT_EQ(a.result.triangulation.triangles, b.result.triangulation.triangles);
  EXPECT_EQ(a.result.value, b.result.value);
  EXPECT_GT(a.regions, 1000u);
}

// Large enough that the parallel steps (the partition's unions and lists in blocks, the join,
// the joined value) split the work; a grid subset has cocircular cells and collinear rows.
TEST(DomainSolver, ThreadCountDoesNotChangeTheResultOnLargerInputs) {
  // The solver clamps its threads to what the process may use: on one CPU both runs would
  // be one thread.
  if (tbb::info::default_concurrency() < 2) GTEST_SKIP() << "one CPU: nothing to compare";
  for (const auto& pts : {hodt::random_points(40000, 6), grid_subset(20000, 200, 3)}) {
    const hodt::Domain d = hodt::Domain::point_set(pts);
    const hodt::OrderK ok(d.points(), 2, 2);
    hodt::DomainSolveOptions one, three;
    one.threads = 1;
    three.threads = 3;
    const auto a = hodt::solve_domain(d, ok, 2, hodt::decomposable_measure("min-weight"), one);
    const auto b = hodt::solve_domain(d, ok, 2, hodt::decomposable_measure("min-weight"), three);
    ASSERT_TRUE(a.result.found && b.result.found);
    EXPECT_EQ(a.regions, b.regions);
    EXPECT_EQ(a.result.triangulation.triangles, b.result.triangulation.triangles);
    EXPECT_EQ(a.result.triangulation.orders, b.result.triangulation.orders);
    EXPECT_EQ(a.result.value, b.result.value);
    EXPECT_GT(a.regions, 4096u);  // more than one block of regions
  }
}

TEST(DomainSolver, TooManyComponentsNamesTheRegion) {
  // A 5 x 5 grid at k = 4: nothing but the hull is fixed, one region with 9 points inside.
  std::vector<hodt::Point2> g;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) g.push_back({double(i), double(j)});
  const hodt::Domain d = hodt::Domain::point_set(g);
  const hodt::OrderK ok(d.points(), 4);
  hodt::DomainSolveOptions opt;
  opt.max_components = 3;
  opt.region_solver = hodt::DomainSolveOptions::RegionSolver::Enumerate;
  const auto r = hodt::solve_domain(d, ok, 4, hodt::decomposable_measure("min-weight"), opt);
  EXPECT_EQ(r.status, hodt::DomainSolveResult::Status::TooManyComponents);
  EXPECT_EQ(r.culprit_components, 9u);
  EXPECT_EQ(r.culprit_boundary.size(), 16u);
  EXPECT_FALSE(r.result.found);
  // Under auto (the default) the region goes to the 0/1 program instead.
  opt.region_solver = hodt::DomainSolveOptions::RegionSolver::Auto;
  const auto a = hodt::solve_domain(d, ok, 4, hodt::decomposable_measure("min-weight"), opt);
  EXPECT_EQ(a.status, hodt::DomainSolveResult::Status::Found);
  EXPECT_EQ(a.milp_regions, 1u);
  EXPECT_TRUE(a.proven_optimal);
  opt.region_solver = hodt::DomainSolveOptions::RegionSolver::Milp;
  const auto e = hodt::solve_domain(d, ok, 4, hodt::decomposable_measure("min-weight"), opt);
  ASSERT_EQ(e.status, hodt::DomainSolveResult::Status::Found);
  EXPECT_EQ(a.result.value, e.result.value);
}

}  // namespace

// ---- inner cycles and holes (faces of the constraint graph) --------------------------------

#include "reference/domain_brute_force.hpp"

namespace {

struct CycleCase {
  std::vector<hodt::Point2> pts;
  std::vector<std::pair<int, int>> segments;  // the hexagon (0..5) and the inner triangle
  std::vector<int> boundary;
  std::vector<std::array<int, 2>> inner;  // the triangle's segments
};

/// An integer hexagon with an inner triangle (a cycle of segments) and up to 3 more points,
/// inside or outside the triangle: collinear and cocircular points are common.
std::optional<CycleCase> cycle_case(std::uint64_t seed) {
  CycleCase c;
  c.pts = {{2, 0}, {8, 0}, {10, 5}, {8, 10}, {2, 10}, {0, 5}};
  for (int i = 0; i < 6; ++i) {
    c.boundary.push_back(i);
    c.segments.emplace_back(i, (i + 1) % 6);
  }
  std::uint64_t x = seed * 0x9E3779B97F4A7C15ull + 7;
  const auto next = [&](int lo, int hi) {
    x ^= x << 13, x ^= x >> 7, x ^= x << 17;
    return lo + static_cast<int>(x % static_cast<std::uint64_t>(hi - lo + 1));
  };
  for (int i = 0; i < 3; ++i) c.pts.push_back({double(next(3, 7)), double(next(3, 7))});
  for (int i = 0; i < 3; ++i) c.inner.push_back({6 + i, 6 + (i + 1) % 3});
  for (const auto& e : c.inner) c.segments.emplace_back(e[0], e[1]);
  const int extra = next(0, 3);
  for (int i = 0; i < extra; ++i) c.pts.push_back({double(next(2, 8)), double(next(2, 8))});
  try {
    (void)hodt::Domain::from_segments(c.pts, {}, c.segments, {});
  } catch (const hodt::InputError&) {
    return std::nullopt;  // duplicate, collinear triangle, point on a segment...
  }
  return c;
}

}  // namespace

TEST(DomainSolver, InnerCyclesAgreeWithTheBruteForce) {
  std::size_t cases = 0, with_inside = 0;
  for (std::uint64_t seed = 1; cases < 60 && seed < 400; ++seed) {
    const auto c = cycle_case(seed);
    if (!c) continue;
    const hodt::Domain d = hodt::Domain::from_segments(c->pts, {}, c->segments, {});
    hodt::reference::BruteDomain brute(c->pts, c->boundary, c->inner);
    const hodt::OrderK ok(d.points(), 4);
    ++cases;
    for (const char* name : {"min-weight", "max-min-angle", "min-max-edge"})
      for (int k = 0; k <= 4; ++k) {
        const auto ref = brute.optimum(hodt::reference::reference_measure(name), k);
        const auto r = hodt::solve_domain(d, ok, k, hodt::decomposable_measure(name));
        ASSERT_EQ(r.result.found, ref.found) << "seed " << seed << " " << name << " k " << k;
        if (!ref.found) {
          ASSERT_TRUE(r.result.lowest_order.has_value());
          EXPECT_EQ(*r.result.lowest_order, brute.lowest_order()) << "seed " << seed;
          continue;
        }
        EXPECT_NEAR(r.result.value, ref.value, 1e-9 * std::max(1.0, std::fabs(ref.value)))
            << "seed " << seed << " " << name << " k " << k;
        EXPECT_TRUE(brute.find(r.result.triangulation.triangles).has_value()) << "seed " << seed;
        EXPECT_NO_THROW(hodt::validate_triangulation(d, r.result.triangulation.triangles));
        if (r.regions > 1) ++with_inside;
      }
  }
  EXPECT_GE(cases, 40u);
  EXPECT_GT(with_inside, 0u);  // the inner face is its own region
}

TEST(DomainSolver, AHoleLeavesItsFaceOutAndTheRestUnchanged) {
  std::size_t cases = 0;
  for (std::uint64_t seed = 1; cases < 30 && seed < 400; ++seed) {
    const auto c = cycle_case(seed);
    if (!c) continue;
    // The hole point: the centroid of the inner triangle (inside it, on no segment unless a
    // point sits there: then the Domain refuses it and the case is skipped).
    const hodt::Point2 h{(c->pts[6].x + c->pts[7].x + c->pts[8].x) / 3,
                         (c->pts[6].y + c->pts[7].y + c->pts[8].y) / 3};
    std::optional<hodt::Domain> holed;
    try {
      holed = hodt::Domain::from_segments(c->pts, {}, c->segments, {h});
    } catch (const hodt::InputError&) {
      continue;
    }
    const hodt::Domain whole = hodt::Domain::from_segments(c->pts, {}, c->segments, {});
    const hodt::OrderK ok(whole.points(), 3);
    ++cases;
    for (int k = 0; k <= 3; ++k) {
      const auto a = hodt::solve_domain(*holed, ok, k, hodt::decomposable_measure("min-max-edge"));
      const auto b = hodt::solve_domain(whole, ok, k, hodt::decomposable_measure("min-max-edge"));
      // Without the hole its face must be triangulated too: found there implies found here.
      if (b.result.found) ASSERT_TRUE(a.result.found) << "seed " << seed << " k " << k;
      if (!a.result.found || !b.result.found) continue;
      ASSERT_NO_THROW(hodt::validate_triangulation(*holed, a.result.triangulation.triangles));
      // The holed result is the whole result without the triangles inside the triangle cycle
      // (the regions are solved independently).
      std::set<std::array<int, 3>> ta, tb;
      const auto key = [](std::array<int, 3> t) {
        std::sort(t.begin(), t.end());
        return t;
      };
      for (const auto& t : a.result.triangulation.triangles) ta.insert(key(t));
      for (const auto& t : b.result.triangulation.triangles) {
        const hodt::Point2 g{(c->pts[t[0]].x + c->pts[t[1]].x + c->pts[t[2]].x) / 3,
                             (c->pts[t[0]].y + c->pts[t[1]].y + c->pts[t[2]].y) / 3};
        const bool inside = hodt::orientation(c->pts[6], c->pts[7], g) ==
                                hodt::orientation(c->pts[7], c->pts[8], g) &&
                            hodt::orientation(c->pts[7], c->pts[8], g) ==
                                hodt::orientation(c->pts[8], c->pts[6], g);
        if (!inside) tb.insert(key(t));
      }
      EXPECT_EQ(ta, tb) << "seed " << seed << " k " << k;
    }
  }
  EXPECT_GE(cases, 20u);
}
