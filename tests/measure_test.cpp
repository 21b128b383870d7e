// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of the decomposable measures (measure.hpp): names, values on hand-made triangulations,
// extreme scales, and a sliver whose area comes from the exact determinant.
#include "hodt/measure.hpp"

#include <gmpxx.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "hodt/domain.hpp"
#include "hodt/error.hpp"
#include "hodt/predicates.hpp"
#include "hodt/triangulation.hpp"
#include "test_util.hpp"

namespace {

using hodt::Domain;
using hodt::Measure;
using hodt::Point2;

}  // namespace

TEST(MeasureTest, NamesAndUnknown) {
  const auto names = hodt::decomposable_measure_names();
  ASSERT_EQ(names.size(), 11u);
  EXPECT_EQ(names.front(), "min-weight");
  EXPECT_EQ(names.back(), "min-max-order");
  for (const auto& n : names) EXPECT_EQ(hodt::decomposable_measure(n).name, n);
  const auto e = hodt::test::input_error([] { hodt::decomposable_measure("max-weight"); });
  EXPECT_NE(std::string(e.what()).find("max-weight"), std::string::npos);
  EXPECT_NE(std::string(e.what()).find("min-max-radius-edge"), std::string::npos);
}

TEST(MeasureTest, ValuesOnARightTriangleAndASquare) {
  // Square (0,0),(2,0),(2,2),(0,2) split by the diagonal 0-2.
  const Domain d = Domain::polygon({{0, 0}, {2, 0}, {2, 2}, {0, 2}});
  const auto t = hodt::make_triangulation(d.points(), {{0, 1, 2}, {0, 2, 3}});
  const auto v = [&](const char* name) {
    return hodt::measure_value(hodt::decomposable_measure(name), d, t);
  };
  const double diag = std::sqrt(8.0);
  EXPECT_DOUBLE_EQ(v("min-weight"), 8 + diag);
  EXPECT_DOUBLE_EQ(v("min-max-edge"), diag);
  EXPECT_DOUBLE_EQ(v("max-min-edge"), 2);
  EXPECT_DOUBLE_EQ(v("max-min-angle"), 45);
  EXPECT_DOUBLE_EQ(v("min-max-angle"), 90);
  EXPECT_DOUBLE_EQ(v("min-max-area"), 2);
  EXPECT_DOUBLE_EQ(v("max-min-area"), 2);
  EXPECT_DOUBLE_EQ(v("min-max-circumradius"), diag / 2);
  EXPECT_DOUBLE_EQ(v("max-min-circumradius"), diag / 2);
  EXPECT_DOUBLE_EQ(v("min-max-radius-edge"), diag / 4);
  EXPECT_EQ(v("min-max-order"), 0);  // cocircular: a point on the circle is not inside
}

// The same square at extreme scales (2^-530 ~ 1e-160, 2^660 ~ 1e199): lengths scale by 2^e,
// areas by 2^2e, angles and ratios not at all (the plain products would underflow to 0 or
// overflow to infinity).
TEST(MeasureTest, ValuesAtExtremeScales) {
  for (const int e : {-530, -1000, 660}) {
    SCOPED_TRACE("scaled by 2^" + std::to_string(e));
    const auto at = [e](double x, double y) { return Point2{std::ldexp(x, e), std::ldexp(y, e)}; };
    const Domain d = Domain::polygon({at(0, 0), at(2, 0), at(2, 2), at(0, 2)});
    const auto t = hodt::make_triangulation(d.points(), {{0, 1, 2}, {0, 2, 3}});
    const auto v = [&](const char* name) {
      return hodt::measure_value(hodt::decomposable_measure(name), d, t);
    };
    const double diag = std::sqrt(8.0);
    EXPECT_DOUBLE_EQ(v("min-weight"), std::ldexp(8 + diag, e));
    EXPECT_DOUBLE_EQ(v("max-min-angle"), 45);
    EXPECT_DOUBLE_EQ(v("min-max-angle"), 90);
    EXPECT_DOUBLE_EQ(v("min-max-area"), std::ldexp(2.0, 2 * e));  // 0 below the doubles
    EXPECT_DOUBLE_EQ(v("min-max-circumradius"), std::ldexp(diag / 2, e));
    EXPECT_DOUBLE_EQ(v("min-max-radius-edge"), diag / 4);
  }
}

// A sliver whose doubled area the plain formula rounds to 0 (exactly 2.58...e-17 here): the
// area, circumradius and angles come from the exact determinant, so they are finite and close
// to the exact values (computed with rationals).
TEST(MeasureTest, SliverFromTheExactDeterminant) {
  const std::vector<Point2> p = {
      {0.9482052553993453, 0.7659087172659377}, {0.7143730964944683, 0.5770317965121795}, {0, 0}};
  const double plain =
      (p[1].x - p[0].x) * (p[2].y - p[0].y) - (p[1].y - p[0].y) * (p[2].x - p[0].x);
  const double a2 = std::abs(hodt::twice_signed_area(p[0], p[1], p[2]));
  const mpq_class ax(p[0].x), ay(p[0].y), bx(p[1].x), by(p[1].y), cx(p[2].x), cy(p[2].y);
  const mpq_class det = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
  const double exact = mpq_class(abs(det)).get_d();
  EXPECT_GT(exact, 0);
  EXPECT_NE(std::abs(plain), exact);  // the plain formula is off here (the point of the test)
  EXPECT_DOUBLE_EQ(a2, exact);
  const Domain d = Domain::polygon(p);
  const auto t = hodt::make_triangulation(d.points(), {{0, 1, 2}});
  const auto v = [&](const char* name) {
    return hodt::measure_value(hodt::decomposable_measure(name), d, t);
  };
  EXPECT_DOUBLE_EQ(v("max-min-area"), exact / 2);
  const double l01 = std::hypot(p[0].x - p[1].x, p[0].y - p[1].y);
  const double l12 = std::hypot(p[1].x - p[2].x, p[1].y - p[2].y);
  const double l20 = std::hypot(p[2].x - p[0].x, p[2].y - p[0].y);
  EXPECT_NEAR(v("min-max-circumradius") / (l01 * l12 * l20 / (2 * exact)), 1.0, 1e-12);
  EXPECT_GT(v("max-min-angle"), 0);
  EXPECT_LT(v("max-min-angle"), 1e-12);
}

// k >= n - 3: the order-k DP is Klincsek's DP; every result passes the invariants.
