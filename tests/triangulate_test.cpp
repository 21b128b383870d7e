// SPDX-License-Identifier: GPL-3.0-or-later
// hodt::triangulate (the library's entry point) and the measure registry: on every kind of
// domain and every measure by name the entry point gives what the solver of that domain gives
// when called directly (the same triangles, orders and value), its result is a valid order-k
// triangulation whose value is recomputed from the triangles; user measures, no order limit,
// the lowest order, progress and cancel; the registry agrees with the measures it names.
#include "hodt/triangulate.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>
#include <vector>

#include "hodt/domain.hpp"
#include "hodt/error.hpp"
#include "hodt/generate.hpp"
#include "hodt/io.hpp"
#include "hodt/measure.hpp"
#include "hodt/nondecomposable.hpp"
#include "hodt/order_k.hpp"
#include "hodt/solve_domain.hpp"
#include "hodt/solve_polygon.hpp"
#include "hodt/triangulation.hpp"

namespace {

using hodt::TriangulateStatus;

hodt::Domain terrain_points(std::size_t n, std::uint64_t seed) {
  auto t = hodt::random_terrain(n, seed);
  return hodt::Domain::point_set(t.points, t.z);
}

hodt::Domain terrain_polygon(std::size_t n, std::uint64_t seed) {
  auto p = hodt::random_delaunay_polygon(n, seed);
  auto z = hodt::terrain_elevations(p, seed);
  return hodt::Domain::polygon(p, z);
}

/// A square with a few points and one segment inside.
hodt::Domain square_with_points() {
  std::vector<hodt::Point2> p{{0, 0}, {10, 0}, {10, 10}, {0, 10}, {3, 3},
                              {6, 4}, {4, 7},  {7, 7},   {2, 5}};
  std::vector<double> z{0, 1, 2, 3, 0.5, 1.5, 2.5, 0.25, 1.25};
  return hodt::Domain::from_segments(p, z, {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {5, 7}}, {});
}

/// What the solver of the domain's kind gives when called directly.
hodt::SolveResult direct(const hodt::Domain& d, int k, const hodt::MeasureInfo& m) {
  const int n = static_cast<int>(d.size());
  if (d.is_simple_polygon()) {
    if (k == hodt::kNoLimit && m.kind == hodt::MeasureKind::Decomposable)
      return hodt::solve_polygon_unrestricted(d, *m.decomposable);
    const int kk = k == hodt::kNoLimit ? std::max(0, n - 3) : k;
    const hodt::OrderK ok = hodt::polygon_order_k(d, kk, 1);
    return hodt::solve_polygon_by_name(d, ok, kk, m.name);
  }
  const int kk = k == hodt::kNoLimit ? std::max(0, n - 3) : k;
  const hodt::OrderK ok(d.points(), kk, 1);
  hodt::DomainSolveOptions o;
  o.threads = 1;
  return m.kind == hodt::MeasureKind::Decomposable
             ? hodt::solve_domain(d, ok, kk, *m.decomposable, o).result
             : hodt::solve_domain_nondecomposable(d, ok, kk, m.name, o).result;
}

void expect_same(const hodt::Domain& d, int k, const hodt::MeasureInfo& m) {
  SCOPED_TRACE(m.name + " k=" + (k == hodt::kNoLimit ? std::string("inf") : std::to_string(k)));
  hodt::TriangulateOptions opt;
  opt.threads = 2;
  const hodt::TriangulateResult r = hodt::triangulate(d, k, m.name, opt);
  const hodt::SolveResult s = direct(d, k, m);
  ASSERT_EQ(r.status == TriangulateStatus::Found, s.found);
  EXPECT_EQ(r.measure, m.name);
  EXPECT_EQ(r.k, k);
  if (!s.found) {
    EXPECT_EQ(r.lowest_order, s.lowest_order);
    return;
  }
  EXPECT_EQ(r.triangulation.triangles, s.triangulation.triangles);
  EXPECT_EQ(r.triangulation.orders, s.triangulation.orders);
  EXPECT_EQ(r.value, s.value);
  EXPECT_NO_THROW(hodt::validate_triangulation(d, r.triangulation.triangles));
  if (k != hodt::kNoLimit) EXPECT_LE(r.triangulation.max_order, k);
  const double v = hodt::measure_value(m, d, r.triangulation);
  EXPECT_NEAR(v, r.value, 1e-9 * std::max(1.0, std::fabs(v)));
  EXPECT_EQ(r.optimal, !r.bound.has_value());
  if (r.bound) {
    EXPECT_EQ(r.bound_is_upper, m.sense == hodt::Sense::Maximize);
    EXPECT_TRUE(r.bound_is_upper ? *r.bound >= r.value : *r.bound <= r.value);
  }
}

TEST(Triangulate, EveryMeasureOnAPolygonMatchesItsSolver) {
  const hodt::Domain d = terrain_polygon(24, 7);
  for (const hodt::MeasureInfo& m : hodt::measures())
    for (int k : {0, 1, 3}) expect_same(d, k, m);
}

TEST(Triangulate, EveryMeasureOnAPointSetMatchesItsSolver) {
  const hodt::Domain d = terrain_points(40, 3);
  for (const hodt::MeasureInfo& m : hodt::measures())
    for (int k : {0, 2}) expect_same(d, k, m);
}

TEST(Triangulate, EveryMeasureOnAPolygonWithPointsMatchesItsSolver) {
  const hodt::Domain d = square_with_points();
  for (const hodt::MeasureInfo& m : hodt::measures())
    for (int k : {0, 1, 2}) expect_same(d, k, m);
}

TEST(Triangulate, NoOrderLimit) {
  const hodt::Domain poly = terrain_polygon(12, 5);
  const hodt::Domain pts = terrain_points(9, 4);
  for (const char* name : {"min-weight", "max-min-angle", "min-max-degree", "min-local-minima"}) {
    expect_same(poly, hodt::kNoLimit, hodt::measure_info(name));
    expect_same(pts, hodt::kNoLimit, hodt::measure_info(name));
  }
}

TEST(Triangulate, UserMeasures) {
  const hodt::Domain d = terrain_points(30, 11);
  hodt::Measure squared;
  squared.name = "min-sum-squared-area";
  squared.combine = hodt::Combine::Sum;
  squared.cost = [](const hodt::TriangleView& t) {
    const double a = hodt::twice_signed_area(t.p(0), t.p(1), t.p(2));
    return a * a;
  };
  const hodt::TriangulateResult r = hodt::triangulate(d, 2, squared);
  ASSERT_EQ(r.status, TriangulateStatus::Found);
  EXPECT_EQ(r.measure, "min-sum-squared-area");
  const hodt::OrderK ok(d.points(), 2, 1);
  const auto s = hodt::solve_domain(d, ok, 2, squared);
  EXPECT_EQ(r.triangulation.triangles, s.result.triangulation.triangles);
  EXPECT_EQ(r.value, s.result.value);

  hodt::PairMeasure flips = hodt::pair_measure("min-max-area-ratio");
  flips.name = "my-ratio";
  const hodt::Domain poly = terrain_polygon(20, 2);
  const hodt::TriangulateResult p = hodt::triangulate(poly, 2, flips);
  ASSERT_EQ(p.status, TriangulateStatus::Found);
  const hodt::TriangulateResult q = hodt::triangulate(poly, 2, "min-max-area-ratio");
  EXPECT_EQ(p.triangulation.triangles, q.triangulation.triangles);
  EXPECT_EQ(p.value, q.value);
}

TEST(Triangulate, LowestOrderWhenNoneExists) {
  // A polygon with no order-0 triangulation (tests/data/README.md).
  const hodt::Domain d = hodt::read_domain(std::string(HODT_TEST_DATA_DIR) + "/cli-no-order0.poly");
  const hodt::TriangulateResult r = hodt::triangulate(d, 0, "min-weight");
  const hodt::OrderK all = hodt::polygon_order_k(d, 5, 1);
  const int lowest = hodt::lowest_order(d, all);
  ASSERT_GT(lowest, 0);
  EXPECT_EQ(r.status, TriangulateStatus::NoTriangulation);
  ASSERT_TRUE(r.lowest_order.has_value());
  EXPECT_EQ(*r.lowest_order, lowest);
  EXPECT_EQ(hodt::triangulate(d, lowest, "min-weight").status, TriangulateStatus::Found);
}

TEST(Triangulate, ProgressReportsStagesAndCancelStops) {
  const hodt::Domain d = terrain_points(300, 9);
  std::vector<std::string> stages;
  std::atomic<int> counts{0};
  hodt::TriangulateOptions opt;
  opt.progress = [&](std::string_view stage, std::size_t done, std::size_t total) {
    if (done == 0 && total == 0)
      stages.emplace_back(stage);
    else {
      ++counts;
      EXPECT_LE(done, total);
    }
    return true;
  };
  ASSERT_EQ(hodt::triangulate(d, 2, "min-weight", opt).status, TriangulateStatus::Found);
  EXPECT_EQ(stages, (std::vector<std::string>{"OrderK (k = 2)", "regions"}));
  EXPECT_GT(counts.load(), 0);

  // Cancel at the first call, and from inside the parallel regions.
  for (const bool in_regions : {false, true}) {
    opt.progress = [&](std::string_view, std::size_t done, std::size_t) {
      return in_regions ? done == 0 : false;
    };
    const hodt::TriangulateResult r = hodt::triangulate(d, 2, "min-weight", opt);
    EXPECT_EQ(r.status, TriangulateStatus::Cancelled) << in_regions;
    EXPECT_TRUE(r.triangulation.triangles.empty());
  }
  // A polygon's stages.
  stages.clear();
  opt.progress = [&](std::string_view stage, std::size_t, std::size_t) {
    stages.emplace_back(stage);
    return true;
  };
  ASSERT_EQ(hodt::triangulate(terrain_polygon(20, 1), 1, "min-weight", opt).status,
            TriangulateStatus::Found);
  EXPECT_EQ(stages, (std::vector<std::string>{"OrderK (k = 1)", "DP"}));
  stages.clear();
  ASSERT_EQ(hodt::triangulate(terrain_polygon(20, 1), hodt::kNoLimit, "min-weight", opt).status,
            TriangulateStatus::Found);
  EXPECT_EQ(stages, (std::vector<std::string>{"DP (no order limit)"}));
}

TEST(Triangulate, MilpProgressCarriesTheBoundAndCancelStopsIt) {
  // The issue-15 polygon (6 boundary vertices, 3 points and a segment inside), min-max-degree,
  // k = 3: the regions' bound (5) does not prove their triangulation (6), so the coupled 0/1
  // program runs. Its reports carry the bound; the stage "MILP" is announced; returning false
  // from the MILP callback cancels the run at once.
  const std::vector<hodt::Point2> p = {{7.75, 1.5}, {2.75, 8.5},   {-4, 4.5},
                                       {-7, -0.5},  {-2.75, -7.5}, {4.75, -6.5},
                                       {-4, 3},     {4, -3},       {1, 1}};
  std::vector<std::pair<int, int>> segs;
  for (int i = 0; i < 6; ++i) segs.emplace_back(i, (i + 1) % 6);
  segs.emplace_back(6, 7);
  const hodt::Domain d = hodt::Domain::from_segments(p, {}, segs, {});
  hodt::TriangulateOptions o;
  std::vector<std::string> stages;
  std::vector<double> bounds;
  o.progress = [&](std::string_view stage, std::size_t done, std::size_t all) {
    if (done == 0 && all == 0) stages.emplace_back(stage);
    return true;
  };
  o.milp_progress = [&](double incumbent, double bound) {
    (void)incumbent;
    bounds.push_back(bound);
    return true;
  };
  const auto r = hodt::triangulate(d, 3, "min-max-degree", o);
  ASSERT_EQ(r.status, hodt::TriangulateStatus::Found);
  EXPECT_TRUE(r.optimal);
  EXPECT_EQ(r.value, 5);
  ASSERT_FALSE(bounds.empty());
  EXPECT_EQ(bounds.front(), 5);  // the regions' bound
  EXPECT_NE(std::find(stages.begin(), stages.end(), "MILP"), stages.end());
  int calls = 0;
  o.milp_progress = [&](double, double) { return ++calls < 1; };
  const auto c = hodt::triangulate(d, 3, "min-max-degree", o);
  EXPECT_EQ(c.status, hodt::TriangulateStatus::Cancelled);
  EXPECT_EQ(calls, 1);
  // The main callback's false in the "MILP" stage cancels too.
  o.milp_progress = nullptr;
  o.progress = [](std::string_view stage, std::size_t, std::size_t) { return stage != "MILP"; };
  EXPECT_EQ(hodt::triangulate(d, 3, "min-max-degree", o).status,
            hodt::TriangulateStatus::Cancelled);
}

TEST(Triangulate, BadArguments) {
  const hodt::Domain flat = hodt::Domain::point_set({{0, 0}, {1, 0}, {0, 1}, {1, 1}});
  EXPECT_THROW(hodt::triangulate(flat, 1, "no-such-measure"), hodt::InputError);
  EXPECT_THROW(hodt::triangulate(flat, -1, "min-weight"), hodt::InputError);
  EXPECT_THROW(hodt::triangulate(flat, 1, "min-local-minima"), hodt::InputError);
  hodt::Measure empty;
  empty.name = "no-cost";
  EXPECT_THROW(hodt::triangulate(flat, 1, empty), hodt::InputError);
}

TEST(MeasureRegistry, ListsTheContractsMeasuresWithTheirProperties) {
  std::vector<std::string> names;
  for (const auto& m : hodt::measures()) names.push_back(m.name);
  std::vector<std::string> expect = hodt::decomposable_measure_names();
  for (const char* n :
       {"min-max-degree", "min-local-minima", "min-max-area-ratio", "max-convex-edges"})
    expect.push_back(n);
  EXPECT_EQ(names, expect);
  for (const auto& m : hodt::measures()) {
    SCOPED_TRACE(m.name);
    EXPECT_EQ(hodt::find_measure(m.name), &m);
    EXPECT_EQ(&hodt::measure_info(m.name), &m);
    EXPECT_FALSE(m.description.empty());
    EXPECT_EQ(m.decomposable != nullptr, m.kind == hodt::MeasureKind::Decomposable);
    EXPECT_EQ(m.pair != nullptr, m.kind == hodt::MeasureKind::Pair);
    if (m.decomposable) {
      EXPECT_EQ(m.decomposable, &hodt::decomposable_measure(m.name));
      EXPECT_EQ(m.sense, m.decomposable->sense);
      EXPECT_EQ(m.needs_z, m.decomposable->needs_z);
    }
    if (m.pair) {
      EXPECT_EQ(m.pair, &hodt::pair_measure(m.name));
      EXPECT_EQ(m.sense, m.pair->sense);
      EXPECT_EQ(m.needs_z, m.pair->needs_z);
      EXPECT_EQ(m.integral, m.pair->integral);
    }
  }
  // The properties the contract gives.
  const auto& info = [](const char* n) { return hodt::measure_info(n); };
  EXPECT_EQ(info("max-convex-edges").sense, hodt::Sense::Maximize);
  EXPECT_EQ(info("max-min-angle").sense, hodt::Sense::Maximize);
  EXPECT_EQ(info("min-max-degree").kind, hodt::MeasureKind::MaxDegree);
  EXPECT_EQ(info("min-local-minima").kind, hodt::MeasureKind::LocalMinima);
  for (const auto& m : hodt::measures()) {
    const bool z = m.name == "min-local-minima" || m.name == "max-convex-edges";
    const bool whole = z || m.name == "min-max-degree" || m.name == "min-max-order";
    EXPECT_EQ(m.needs_z, z) << m.name;
    EXPECT_EQ(m.integral, whole) << m.name;
  }
  EXPECT_EQ(hodt::find_measure("min-weights"), nullptr);
  try {
    hodt::measure_info("min-weights");
    ADD_FAILURE() << "no error";
  } catch (const hodt::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("min-weight, min-max-edge"), std::string::npos);
  }
}

}  // namespace
