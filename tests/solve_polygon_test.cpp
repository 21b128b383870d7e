// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of the polygon solvers (solve_polygon.hpp; the measures are in measure_test.cpp):
// the order-k DP of Theorem 1 against Klincsek's unrestricted DP (k >= n - 3) and against the
// exhaustive reference (small n), invariants on every result, monotonicity in k, hand-made
// polygons, and a polygon whose only order-k triangulations use a diagonal that is not a useful
// order-k edge of its vertex set.
#include "hodt/solve_polygon.hpp"

#include <gmpxx.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "hodt/domain.hpp"
#include "hodt/error.hpp"
#include "hodt/generate.hpp"
#include "hodt/measure.hpp"
#include "hodt/order_k.hpp"
#include "hodt/predicates.hpp"
#include "hodt/triangulation.hpp"
#include "reference/brute_force.hpp"
#include "reference/polygon_brute_force.hpp"
#include "test_util.hpp"

namespace {

using hodt::Domain;
using hodt::Measure;
using hodt::OrderK;
using hodt::Point2;
using hodt::SolveResult;

double unit(std::mt19937_64& g) {
  return static_cast<double>(g() >> 11) * 0x1p-53;
}

/// Star-shaped around the origin: sorted random angles, random radii in [0.2, 1].
std::vector<Point2> star_polygon(int n, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  std::vector<double> a(static_cast<std::size_t>(n));
  for (double& x : a) x = 2 * std::numbers::pi * unit(g);
  std::sort(a.begin(), a.end());
  std::vector<Point2> p;
  for (double x : a) {
    const double r = 0.2 + 0.8 * unit(g);
    p.push_back({r * std::cos(x), r * std::sin(x)});
  }
  return p;
}

/// Convex: random angles on the unit circle (nearly cocircular: orders are delicate).
std::vector<Point2> convex_polygon(int n, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  std::vector<double> a(static_cast<std::size_t>(n));
  for (double& x : a) x = 2 * std::numbers::pi * unit(g);
  std::sort(a.begin(), a.end());
  std::vector<Point2> p;
  for (double x : a) p.push_back({std::cos(x), std::sin(x)});
  return p;
}

/// A star-shaped polygon on an integer grid (collinear and cocircular vertices abound).
std::vector<Point2> grid_star_polygon(int n, int grid, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  std::set<std::pair<int, int>> used;
  while (static_cast<int>(used.size()) < n)
    used.insert({static_cast<int>(g() % static_cast<unsigned>(grid)),
                 static_cast<int>(g() % static_cast<unsigned>(grid))});
  const double cx = grid / 2.0 - 0.2371, cy = grid / 2.0 + 0.1189;  // on no grid line
  std::vector<Point2> p;
  for (const auto& [x, y] : used) p.push_back({double(x), double(y)});
  std::sort(p.begin(), p.end(), [&](const Point2& u, const Point2& v) {
    return std::atan2(u.y - cy, u.x - cx) < std::atan2(v.y - cy, v.x - cx);
  });
  return p;
}

struct Case {
  std::string name;
  std::vector<Point2> pts;
};

/// Seeded random polygons of every family, n <= max_n; invalid ones (rare) are skipped.
std::vector<Case> random_cases(int count_per_family, int min_n, int max_n, std::uint64_t seed) {
  std::vector<Case> out;
  std::mt19937_64 g(seed);
  for (int i = 0; i < count_per_family; ++i) {
    const int n = min_n + static_cast<int>(g() % static_cast<unsigned>(max_n - min_n + 1));
    const std::uint64_t s = g();
    const std::string tag = " n=" + std::to_string(n) + " seed=" + std::to_string(s);
    out.push_back({"star" + tag, star_polygon(n, s)});
    out.push_back({"convex" + tag, convex_polygon(n, s)});
    out.push_back({"grid-star" + tag, grid_star_polygon(n, 3 + n / 2, s)});
    out.push_back({"simple" + tag, hodt::random_simple_polygon(static_cast<std::size_t>(n), s)});
    out.push_back(
        {"grid-simple" + tag, hodt::random_grid_polygon(static_cast<std::size_t>(n),
                                                        static_cast<std::size_t>(3 + n / 2), s)});
  }
  return out;
}

bool close(double a, double b) {
  return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b));
}

/// Invariants of every result: a valid triangulation, orders right and <= k, value recomputed.
void check_result(const Domain& d, const Measure& m, const SolveResult& r, int k,
                  const std::string& what) {
  ASSERT_TRUE(r.found) << what;
  const auto& t = r.triangulation;
  ASSERT_EQ(t.triangles.size(), d.size() - 2) << what;
  EXPECT_NO_THROW(hodt::validate_triangulation(d, t.triangles)) << what;
  ASSERT_EQ(t.orders, hodt::triangle_orders(d.points(), t.triangles)) << what;
  EXPECT_EQ(t.max_order, *std::max_element(t.orders.begin(), t.orders.end())) << what;
  EXPECT_LE(t.max_order, k) << what;
  EXPECT_EQ(hodt::measure_value(m, d, t), r.value) << what;
}

/// The Domain of a case; nullopt (skipped) when the generator made no simple polygon (a star
/// whose angles span less than a half turn).
std::optional<Domain> make_domain(const Case& c) {
  try {
    return Domain::polygon(c.pts);
  } catch (const hodt::InputError&) {
    return std::nullopt;
  }
}

}  // namespace

TEST(PolygonDpTest, UnlimitedOrderEqualsKlincsek) {
  for (const Case& c : random_cases(20, 3, 40, 11)) {
    const auto dom = make_domain(c);
    if (!dom) continue;
    const Domain& d = *dom;
    const int n = static_cast<int>(d.size());
    const OrderK ok(d.points(), n);
    for (const auto& name : hodt::decomposable_measure_names()) {
      const Measure& m = hodt::decomposable_measure(name);
      const std::string what = c.name + " " + name;
      const SolveResult u = hodt::solve_polygon_unrestricted(d, m);
      check_result(d, m, u, n, what + " (Klincsek)");
      const SolveResult r = hodt::solve_polygon(d, ok, n, m);
      check_result(d, m, r, n, what);
      EXPECT_TRUE(close(r.value, u.value)) << what << ": " << r.value << " vs " << u.value;
    }
  }
}

// k = 0..4: never better than the unrestricted optimum, monotone in k, found exactly from the
// lowest order on, invariants on every result.
TEST(PolygonDpTest, LowOrdersBoundedAndMonotone) {
  for (const Case& c : random_cases(20, 4, 40, 22)) {
    const auto dom = make_domain(c);
    if (!dom) continue;
    const Domain& d = *dom;
    const OrderK ok(d.points(), 4);
    const int lowest = static_cast<int>(
        hodt::solve_polygon_unrestricted(d, hodt::decomposable_measure("min-max-order")).value);
    EXPECT_EQ(hodt::lowest_order(d, ok), lowest) << c.name;
    for (const auto& name : hodt::decomposable_measure_names()) {
      const Measure& m = hodt::decomposable_measure(name);
      const SolveResult u = hodt::solve_polygon_unrestricted(d, m);
      bool prev_found = false;
      double prev = 0;
      for (int k = 0; k <= 4; ++k) {
        const std::string what = c.name + " " + name + " k=" + std::to_string(k);
        const SolveResult r = hodt::solve_polygon(d, ok, k, m);
        ASSERT_EQ(r.found, k >= lowest) << what;
        if (!r.found) {
          ASSERT_TRUE(r.lowest_order.has_value()) << what;
          EXPECT_EQ(*r.lowest_order, lowest) << what;
          continue;
        }
        check_result(d, m, r, k, what);
        EXPECT_FALSE(hodt::better(m, r.value, u.value) && !close(r.value, u.value)) << what;
        if (prev_found)
          EXPECT_FALSE(hodt::better(m, prev, r.value) && !close(prev, r.value)) << what;
        if (name == "min-max-order") EXPECT_EQ(r.value, lowest) << what;
        prev_found = true;
        prev = r.value;
      }
    }
  }
}

// Small polygons against the exhaustive reference (independent predicates and measures).
TEST(PolygonDpTest, AgreesWithBruteForce) {
  for (const Case& c : random_cases(60, 3, 9, 33)) {
    const auto dom = make_domain(c);
    if (!dom) continue;
    const Domain& d = *dom;
    const hodt::reference::BrutePolygon brute(c.pts);
    const OrderK ok(d.points(), 4);
    EXPECT_EQ(hodt::lowest_order(d, ok), brute.lowest_order()) << c.name;
    for (const auto& name : hodt::decomposable_measure_names()) {
      const Measure& m = hodt::decomposable_measure(name);
      const auto& rm = hodt::reference::reference_measure(name);
      for (int k = 0; k <= 4; ++k) {
        const std::string what = c.name + " " + name + " k=" + std::to_string(k);
        const SolveResult r = hodt::solve_polygon(d, ok, k, m);
        const auto b = brute.optimum(rm, k);
        ASSERT_EQ(r.found, b.found) << what;
        if (!r.found) continue;
        check_result(d, m, r, k, what);
        EXPECT_TRUE(close(r.value, b.value)) << what << ": " << r.value << " vs " << b.value;
      }
    }
  }
}

TEST(PolygonDpTest, ConvexQuadrilateral) {
  // Kite: diagonal 1-3 (length 2) gives two Delaunay triangles; diagonal 0-2 (length 4) gives
  // two triangles of order 1 (the circle through 0, 1, 2 holds 3, and vice versa).
  const Domain d = Domain::polygon({{0, 0}, {2, -1}, {4, 0}, {2, 1}});
  const OrderK ok(d.points(), 1);
  const auto has_diagonal = [](const SolveResult& r, int a, int b) {
    for (const auto& t : r.triangulation.triangles) {
      const bool ha = std::find(t.begin(), t.end(), a) != t.end();
      const bool hb = std::find(t.begin(), t.end(), b) != t.end();
      if (!(ha && hb)) return false;
    }
    return true;
  };
  const Measure& w = hodt::decomposable_measure("min-weight");
  const double perimeter = 4 * std::sqrt(5.0);
  for (int k = 0; k <= 1; ++k) {
    const SolveResult r = hodt::solve_polygon(d, ok, k, w);
    check_result(d, w, r, k, "min-weight");
    EXPECT_DOUBLE_EQ(r.value, perimeter + 2);
    EXPECT_TRUE(has_diagonal(r, 1, 3));
    EXPECT_EQ(r.triangulation.max_order, 0);
  }
  const Measure& e = hodt::decomposable_measure("max-min-edge");
  const SolveResult r0 = hodt::solve_polygon(d, ok, 0, e);
  EXPECT_DOUBLE_EQ(r0.value, 2);
  EXPECT_TRUE(has_diagonal(r0, 1, 3));
  const SolveResult r1 = hodt::solve_polygon(d, ok, 1, e);
  check_result(d, e, r1, 1, "max-min-edge");
  EXPECT_DOUBLE_EQ(r1.value, std::sqrt(5.0));
  EXPECT_TRUE(has_diagonal(r1, 0, 2));
  EXPECT_EQ(r1.triangulation.orders, (std::vector<int>{1, 1}));
}

TEST(PolygonDpTest, NoOrderZeroTriangulation) {
  // Counter-clockwise, vertex 1 reflex. The triangle on polygon edge 2-3 is (1, 2, 3), whose
  // circle (centre (5, 3/2), r^2 = 65/4) holds vertex 0, or (2, 3, 4), whose circle holds 0
  // and 1; (0, 2, 3) is not available: 0-2 runs right of edge 1-2, outside. Lowest order: 1.
  const std::vector<Point2> pts{{2, 1}, {1, 1}, {3, 5}, {1, 2}, {0, 0}};
  const Domain d = Domain::polygon(pts);
  const hodt::reference::BrutePolygon brute(pts);
  EXPECT_EQ(brute.lowest_order(), 1);
  for (int K : {0, 1, 2}) {
    const OrderK ok(d.points(), K);
    EXPECT_EQ(hodt::lowest_order(d, ok), 1);  // K = 0 rebuilds a larger OrderK internally
    for (const auto& name : hodt::decomposable_measure_names()) {
      const Measure& m = hodt::decomposable_measure(name);
      const SolveResult r0 = hodt::solve_polygon(d, ok, 0, m);
      EXPECT_FALSE(r0.found) << name;
      ASSERT_TRUE(r0.lowest_order.has_value());
      EXPECT_EQ(*r0.lowest_order, 1);
      if (K >= 1) check_result(d, m, hodt::solve_polygon(d, ok, 1, m), 1, name);
    }
  }
}

// The candidate rule: diagonals are OrderK edges that are polygon diagonals, NOT useful edges of
// the vertex set. In this polygon (found by a seeded search over grid polygons) every order-1
// triangulation uses a diagonal that lies in no order-1 triangulation of the vertex set. The
// count of such diagonals, minimised by the DP through a custom measure, is >= 1, and so is
// the count over all triangulations enumerated by the reference, with the useful edges from the
// point-set reference.
TEST(PolygonDpTest, DiagonalNeedNotBeUsefulForTheVertexSet) {
  const std::vector<Point2> pts{{1, 3}, {1, 4}, {3, 0}, {3, 1}, {3, 2}, {3, 4}, {4, 5}, {0, 5}};
  const Domain d = Domain::polygon(pts);
  const int k = 1;
  const auto ref = hodt::reference::brute_order_k(pts, k);
  std::set<std::pair<int, int>> useful;
  for (const auto& e : ref.useful_edges) useful.insert({e[0], e[1]});
  const OrderK ok(d.points(), k);
  EXPECT_EQ(ok.useful_edges(k), ref.useful_edges);
  const auto non_useful = [&](int a, int b) {
    return useful.count({std::min(a, b), std::max(a, b)}) == 0;
  };
  Measure count;
  count.name = "non-useful-diagonals";
  count.combine = hodt::Combine::Sum;
  count.sense = hodt::Sense::Minimize;
  count.cost = [&](const hodt::TriangleView& t) {
    const int v[3] = {t.a, t.b, t.c};
    double c = 0;
    for (int i = 0; i < 3; ++i)
      if (!t.boundary_edge[i] && non_useful(v[i], v[(i + 1) % 3])) c += 0.5;
    return c;
  };
  const SolveResult r = hodt::solve_polygon(d, ok, k, count);
  check_result(d, count, r, k, "non-useful");
  EXPECT_GE(r.value, 1);
  // Reference: every triangulation of order <= 1 has a non-useful diagonal, and there is one.
  const hodt::reference::BrutePolygon brute(pts);
  int order_k_triangulations = 0;
  for (const auto& tri : brute.triangulations()) {
    int max_order = 0, bad = 0;
    for (const auto& t : tri) {
      max_order = std::max(max_order, t.order);
      const int v[3] = {t.a, t.b, t.c};
      for (int i = 0; i < 3; ++i)
        if (!t.boundary_edge[i] && non_useful(v[i], v[(i + 1) % 3])) ++bad;
    }
    if (max_order > k) continue;
    ++order_k_triangulations;
    EXPECT_GE(bad, 2);  // each interior edge is seen from both of its triangles
  }
  EXPECT_GE(order_k_triangulations, 1);
  // And every measure still finds an order-1 triangulation.
  for (const auto& name : hodt::decomposable_measure_names())
    check_result(d, hodt::decomposable_measure(name),
                 hodt::solve_polygon(d, ok, k, hodt::decomposable_measure(name)), k, name);
}

TEST(PolygonDpTest, BadInput) {
  const Domain d = Domain::polygon({{0, 0}, {1, 0}, {1, 1}, {0.5, 2}, {0, 1}});
  const OrderK ok(d.points(), 1);
  const Measure& w = hodt::decomposable_measure("min-weight");
  hodt::test::input_error([&] { hodt::solve_polygon(d, ok, 2, w); });   // k > max_k
  hodt::test::input_error([&] { hodt::solve_polygon(d, ok, -1, w); });  // negative k
  const Domain pset = Domain::point_set({{0, 0}, {1, 0}, {0, 1}, {1, 1}});
  const OrderK ok4(pset.points(), 1);
  hodt::test::input_error([&] { hodt::solve_polygon(pset, ok4, 1, w); });
  hodt::test::input_error([&] { hodt::solve_polygon_unrestricted(pset, w); });
  Measure needs_z = w;
  needs_z.needs_z = true;
  hodt::test::input_error([&] { hodt::solve_polygon(d, ok, 1, needs_z); });
}

// A triangle and a long convex fan: trivial sizes and many vertices on one edge's sides.
TEST(PolygonDpTest, TriangleAndLargeConvexPolygon) {
  const Domain tri = Domain::polygon({{0, 0}, {1, 0}, {0, 1}});
  const OrderK ok3(tri.points(), 0);
  for (const auto& name : hodt::decomposable_measure_names()) {
    const Measure& m = hodt::decomposable_measure(name);
    check_result(tri, m, hodt::solve_polygon(tri, ok3, 0, m), 0, name);
  }
  // 300 vertices of a star polygon: the DP at k <= 3 is not comparable with Klincsek, but it
  // must be valid and never better than Klincsek.
  const Domain big = Domain::polygon(star_polygon(300, 7));
  const OrderK ok(big.points(), 3);
  const Measure& w = hodt::decomposable_measure("min-weight");
  const SolveResult u = hodt::solve_polygon_unrestricted(big, w);
  for (int k = 0; k <= 3; ++k) {
    const SolveResult r = hodt::solve_polygon(big, ok, k, w);
    if (!r.found) continue;
    check_result(big, w, r, k, "star 300 k=" + std::to_string(k));
    EXPECT_GE(r.value, u.value * (1 - 1e-12));
  }
}
