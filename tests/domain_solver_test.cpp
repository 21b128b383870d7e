// Properties of solve_domain on inputs too large for the brute force (tests/domain_compare_test
// covers n <= 9 against it): the joined result is a valid triangulation of the whole hull with
// every point a vertex, every order <= k, the value recomputed from the triangles, never worse
// for a larger k, the same for any thread count; integer grids (cocircular, collinear) too.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <set>
#include <vector>

#include "hodt/domain.hpp"
#include "hodt/generate.hpp"
#include "hodt/measure.hpp"
#include "hodt/order_k.hpp"
#include "hodt/solve_domain.hpp"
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

TEST(DomainSolver, TooManyComponentsNamesTheRegion) {
  // A 5 x 5 grid at k = 4: nothing but the hull is fixed, one region with 9 points inside.
  std::vector<hodt::Point2> g;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) g.push_back({double(i), double(j)});
  const hodt::Domain d = hodt::Domain::point_set(g);
  const hodt::OrderK ok(d.points(), 4);
  hodt::DomainSolveOptions opt;
  opt.max_components = 3;
  const auto r = hodt::solve_domain(d, ok, 4, hodt::decomposable_measure("min-weight"), opt);
  EXPECT_EQ(r.status, hodt::DomainSolveResult::Status::TooManyComponents);
  EXPECT_EQ(r.culprit_components, 9u);
  EXPECT_EQ(r.culprit_boundary.size(), 16u);
  EXPECT_FALSE(r.result.found);
}

}  // namespace
