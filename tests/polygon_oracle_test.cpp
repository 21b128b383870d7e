// SPDX-License-Identifier: GPL-3.0-or-later
// The polygon solvers (solve_polygon for k = 0..4, solve_polygon_unrestricted for k = inf)
// against the independent brute force of tests/reference/polygon_brute_force, on seeded random
// simple polygons with n <= 10 and on integer-grid polygons (cocircular and collinear
// vertices), for every decomposable measure of the contract.
//
// Checked per (polygon, measure, k): the same found / not found; when not found, the same
// lowest order; when found, values equal within 1e-9 relative, and the returned triangulation
// is one of the brute force's (so: valid, inside the polygon), with orders as the brute force
// computes them, all <= k, and its brute-force value equal to the optimum. Triangulations may
// differ when optimal values tie.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "hodt/domain.hpp"
#include "hodt/generate.hpp"
#include "hodt/measure.hpp"
#include "hodt/order_k.hpp"
#include "hodt/solve_polygon.hpp"
#include "hodt/triangulation.hpp"
#include "reference/polygon_brute_force.hpp"
#include "test_util.hpp"

namespace {

using hodt::Point2;
using hodt::reference::BrutePolygon;
using hodt::reference::BruteResult;
using hodt::reference::polygon_as_code;
using hodt::reference::reference_measures;
using hodt::reference::RefTriangle;

using Key = std::vector<std::array<int, 3>>;

Key key_of(std::vector<std::array<int, 3>> t) {
  for (auto& x : t) std::sort(x.begin(), x.end());
  std::sort(t.begin(), t.end());
  return t;
}

bool close(double a, double b) {
  return std::fabs(a - b) <= 1e-9 * std::max({1.0, std::fabs(a), std::fabs(b)});
}

/// What the inputs exercised (so that a generator change cannot make the test vacuous).
struct Coverage {
  std::size_t cases = 0, not_found = 0, found = 0, max_n = 0, ties = 0;
};

struct Failure {
  std::size_t n;
  std::string text;
};

using hodt::test::describe;

std::string describe(const BruteResult& r) {
  std::ostringstream s;
  s.precision(17);
  if (!r.found) {
    s << "none, lowest order " << r.lowest_order;
  } else {
    s << "value " << r.value << ", triangles";
    for (const auto& t : r.triangulation)
      s << " (" << t.a << "," << t.b << "," << t.c << ")o" << t.order;
  }
  return s.str();
}

/// Compares one polygon for every measure and k; appends the disagreements.
void compare_polygon(const std::vector<Point2>& p, const std::string& label,
                     std::vector<Failure>& fails, Coverage& cov) {
  cov.max_n = std::max(cov.max_n, p.size());
  BrutePolygon brute(p);
  std::map<Key, std::size_t> index;  // brute-force triangulation by its triangle set
  for (std::size_t i = 0; i < brute.triangulations().size(); ++i) {
    std::vector<std::array<int, 3>> t;
    for (const auto& x : brute.triangulations()[i]) t.push_back({x.a, x.b, x.c});
    index.emplace(key_of(t), i);
  }
  const hodt::Domain domain = hodt::Domain::polygon(p);
  const hodt::OrderK ok(p, 4);

  for (const auto& rm : reference_measures()) {
    const hodt::Measure& m = hodt::decomposable_measure(rm.name);
    for (int kk = 0; kk <= 5; ++kk) {
      const std::optional<int> k = kk <= 4 ? std::optional<int>(kk) : std::nullopt;
      const BruteResult want = brute.optimum(rm, k);
      ++cov.cases;
      ++(want.found ? cov.found : cov.not_found);
      hodt::SolveResult got;
      std::string error;
      try {
        got = k ? hodt::solve_polygon(domain, ok, *k, m)
                : hodt::solve_polygon_unrestricted(domain, m);
      } catch (const std::exception& e) {
        error = std::string("threw: ") + e.what();
      }
      std::string why = error;
      if (why.empty()) {
        if (got.found != want.found) {
          why = "found differs";
        } else if (!got.found) {
          if (!got.lowest_order || *got.lowest_order != want.lowest_order)
            why = "lowest order differs";
        } else if (!close(got.value, want.value)) {
          why = "value differs";
        } else {
          // The returned triangulation: one of the brute force's, order <= k, optimal.
          const auto it = index.find(key_of(got.triangulation.triangles));
          if (it == index.end()) {
            why = "returned triangles are not a triangulation of the polygon";
          } else {
            const auto& bt = brute.triangulations()[it->second];
            const double v = brute.value(rm, bt);
            int mo = 0;
            for (const auto& x : bt) mo = std::max(mo, x.order);
            if (key_of(got.triangulation.triangles) != [&] {
                  std::vector<std::array<int, 3>> w;
                  for (const auto& x : want.triangulation) w.push_back({x.a, x.b, x.c});
                  return key_of(w);
                }())
              ++cov.ties;  // an equally good triangulation
            if (k && mo > *k)
              why = "returned triangulation has order " + std::to_string(mo);
            else if (!close(v, want.value))
              why = "returned triangulation is not optimal (" + std::to_string(v) + ")";
            else if (!close(v, got.value))
              why = "value is not the returned triangulation's";
            // Orders and orientation, triangle by triangle.
            for (std::size_t i = 0; why.empty() && i < got.triangulation.triangles.size(); ++i) {
              const auto& t = got.triangulation.triangles[i];
              const double cr = (p[t[1]].x - p[t[0]].x) * (p[t[2]].y - p[t[0]].y) -
                                (p[t[1]].y - p[t[0]].y) * (p[t[2]].x - p[t[0]].x);
              if (!(cr > 0)) why = "triangle not counter-clockwise";
              for (const auto& x : bt) {
                std::array<int, 3> a{x.a, x.b, x.c}, b = t;
                std::sort(a.begin(), a.end());
                std::sort(b.begin(), b.end());
                if (a == b && (i >= got.triangulation.orders.size() ||
                               got.triangulation.orders[i] != x.order))
                  why = "triangle order differs";
              }
            }
          }
        }
      }
      if (!why.empty()) {
        std::ostringstream s;
        s << label << " n=" << p.size() << " measure " << rm.name
          << " k=" << (k ? std::to_string(*k) : "inf") << ": " << why
          << "\n  polygon: " << polygon_as_code(p)
          << "\n  solver:      " << (error.empty() ? describe(got) : error)
          << "\n  brute force: " << describe(want);
        fails.push_back({p.size(), s.str()});
      }
    }
  }
}

void report(std::vector<Failure>& fails, const Coverage& cov) {
  std::printf(
      "compared %zu (polygon, measure, k) cases: %zu with an order-k triangulation, %zu "
      "without, %zu optimal ties; %zu disagreements\n",
      cov.cases, cov.found, cov.not_found, cov.ties, fails.size());
  if (fails.empty()) return;
  std::stable_sort(fails.begin(), fails.end(),
                   [](const Failure& a, const Failure& b) { return a.n < b.n; });
  std::ostringstream s;
  s << fails.size() << " disagreements; the smallest polygons first:\n";
  for (std::size_t i = 0; i < std::min<std::size_t>(fails.size(), 12); ++i)
    s << fails[i].text << "\n";
  ADD_FAILURE() << s.str();
}

TEST(PolygonCompareTest, RandomSimplePolygons) {
  std::vector<Failure> fails;
  Coverage cov;
  for (std::uint64_t seed = 0; seed < 600; ++seed) {
    const std::size_t n = 3 + seed % 8;  // 3..10
    compare_polygon(
        hodt::random_simple_polygon(n, 1000 + seed),
        "random_simple_polygon(" + std::to_string(n) + ", " + std::to_string(1000 + seed) + ")",
        fails, cov);
  }
  report(fails, cov);
  EXPECT_EQ(cov.max_n, 10u);
  EXPECT_GT(cov.not_found, cov.cases / 50) << "too few polygons without an order-k triangulation";
  EXPECT_GT(cov.found, cov.cases / 2);
}

TEST(PolygonCompareTest, IntegerGridPolygons) {
  std::vector<Failure> fails;
  Coverage cov;
  const std::size_t grids[] = {3, 4, 5, 6};
  for (std::uint64_t seed = 0; seed < 400; ++seed) {
    const std::size_t g = grids[seed % 4];
    const std::size_t n = std::min<std::size_t>(3 + (seed / 4) % 8, g * g);
    compare_polygon(hodt::random_grid_polygon(n, g, seed),
                    "random_grid_polygon(" + std::to_string(n) + ", " + std::to_string(g) + ", " +
                        std::to_string(seed) + ")",
                    fails, cov);
  }
  report(fails, cov);
  EXPECT_EQ(cov.max_n, 10u);
  EXPECT_GT(cov.ties, 0u) << "grid polygons should have tied optima";
}

TEST(PolygonCompareTest, HandMadePolygons) {
  std::vector<Failure> fails;
  Coverage cov;
  const std::vector<std::vector<Point2>> polys = {
      {{0, 0}, {1, 0}, {1, 1}, {0, 1}},                                  // cocircular square
      {{5, 0}, {3, 4}, {0, 5}, {-4, 3}, {-5, 0}, {0, -5}},               // six cocircular
      {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {0, 1}},                          // straight vertex
      {{0, 0}, {2, 1}, {4, 0}, {2, 3}},                                  // dart
      {{0, 0}, {6, 0}, {6, 1}, {5, 4}, {4, 1}, {2, 1}, {1, 4}, {0, 1}},  // comb
      {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {3, 1}, {2, 1}, {1, 1}, {0, 1}},  // 3x1 grid ladder
      {{0, 0}, {2, 0}, {2, 2}, {1, 2}, {1, 1}, {0, 1}},                  // L shape
  };
  for (std::size_t i = 0; i < polys.size(); ++i)
    compare_polygon(polys[i], "hand-made " + std::to_string(i), fails, cov);
  report(fails, cov);
}

}  // namespace
