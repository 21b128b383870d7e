// SPDX-License-Identifier: GPL-3.0-or-later
// solve_domain_nondecomposable (min-max-degree and min-local-minima on point sets and on
// polygons with points inside) against the independent brute force of
// tests/reference/domain_brute_force (every triangulation of the domain) and the independent
// measure code of tests/reference/polygon_nd_reference.
//
// Checked per (domain, measure, k): a triangulation is found iff the brute force has an
// order-k one; the returned triangulation is valid (validate_triangulation, one of the brute
// force's), of order <= k, and its reference value is the returned value; the lower bound is
// at most the true optimum, the value at least; and a result said to be optimal has the
// optimum's value. Each case twice: the fast path alone (DomainSolveOptions::exact false),
// whose answers must nearly all be proven optimal (measured: every min-local-minima answer;
// min-max-degree 98 % on point sets, 92 % on polygons with points), so that a weaker bound
// fails them; and the default, exact (the coupled 0/1 program when the fast path is unproven),
// which must be proven optimal with the optimum's value on every case.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "hodt/domain.hpp"
#include "hodt/error.hpp"
#include "hodt/generate.hpp"
#include "hodt/nondecomposable.hpp"
#include "hodt/order_k.hpp"
#include "hodt/solve_domain.hpp"
#include "hodt/triangulation.hpp"
#include "reference/domain_brute_force.hpp"
#include "reference/polygon_nd_reference.hpp"

namespace {

using hodt::Point2;
using hodt::reference::BruteDomain;

struct Tally {
  std::size_t cases = 0, found = 0, proven = 0, multi_region = 0, gap = 0;
  std::size_t proven_degree = 0, proven_minima = 0;
  std::size_t coupled = 0;       // exact answers that needed the coupled program
  std::size_t from_scratch = 0;  // max_components 0: answers by the coupled program alone
};

std::string code(const std::vector<Point2>& p, const std::vector<double>& z,
                 const std::vector<int>& boundary) {
  std::ostringstream s;
  s.precision(17);
  s << "points {";
  for (std::size_t i = 0; i < p.size(); ++i)
    s << (i ? ", " : "") << "{" << p[i].x << ", " << p[i].y << "}";
  s << "} z {";
  for (std::size_t i = 0; i < z.size(); ++i) s << (i ? ", " : "") << z[i];
  s << "} boundary {";
  for (std::size_t i = 0; i < boundary.size(); ++i) s << (i ? ", " : "") << boundary[i];
  return s.str() + "}";
}

/// Compares one domain for both measures and k = 0..4.
void compare(const std::vector<Point2>& p, const std::vector<double>& z,
             const std::vector<int>& boundary, Tally& tally) {
  const BruteDomain brute(p, boundary);
  hodt::Domain domain;
  if (boundary.empty()) {
    domain = hodt::Domain::point_set(p, z);
  } else {
    std::vector<std::pair<int, int>> segs;
    for (std::size_t i = 0; i < boundary.size(); ++i)
      segs.emplace_back(boundary[i], boundary[(i + 1) % boundary.size()]);
    domain = hodt::Domain::from_segments(p, z, segs, {});
  }
  const int n = static_cast<int>(p.size());
  const hodt::OrderK ok(p, 4);
  for (const std::string measure : {"min-max-degree", "min-local-minima"}) {
    for (int k = 0; k <= 4; ++k) {
      const int kk = std::min(k, n - 3);
      SCOPED_TRACE(code(p, z, boundary) + " measure " + measure + " k " + std::to_string(k));
      bool any = false;
      double opt = 0;
      for (std::size_t i = 0; i < brute.triangulations().size(); ++i) {
        if (brute.max_order(i) > kk) continue;
        const double v = hodt::reference::ref_nd_value(measure, p, z, brute.triangulations()[i]);
        if (!any || v < opt) opt = v;
        any = true;
      }
      // Modes: 0 the fast path alone; 1 exact; 2 exact with max_components 0, so that a
      // region with any component goes to the coupled program from scratch (what a region
      // beyond the enumeration gets).
      for (const int mode : {0, 1, 2}) {
        const bool exact = mode > 0;
        SCOPED_TRACE(mode == 0   ? "fast path only"
                     : mode == 1 ? "exact (the coupled program when unproven)"
                                 : "exact, every region with components in the coupled program");
        hodt::DomainSolveOptions options;
        options.threads = 1;
        options.exact = exact;
        if (mode == 2) options.max_components = 0;
        const hodt::DomainSolveResult r =
            hodt::solve_domain_nondecomposable(domain, ok, k, measure, options);
        if (mode == 1) ++tally.cases;
        if (mode == 1) tally.multi_region += r.regions > 1;
        ASSERT_EQ(r.status == hodt::DomainSolveResult::Status::Found, any);
        if (!any) continue;
        const auto& t = r.result.triangulation;
        ASSERT_NO_THROW(hodt::validate_triangulation(domain, t.triangles));
        const auto idx = brute.find(t.triangles);
        ASSERT_TRUE(idx.has_value()) << "not one of the brute force's triangulations";
        EXPECT_LE(brute.max_order(*idx), kk);
        EXPECT_EQ(t.max_order, brute.max_order(*idx));
        const double v = hodt::reference::ref_nd_value(measure, p, z, brute.triangulations()[*idx]);
        EXPECT_EQ(v, r.result.value);
        EXPECT_LE(r.lower_bound, opt) << "the lower bound is above the optimum";
        EXPECT_GE(r.result.value, opt);
        if (r.proven_optimal) {
          EXPECT_EQ(r.result.value, opt) << "said optimal, but the optimum is " << opt;
          EXPECT_EQ(r.lower_bound, r.result.value);
        } else {
          EXPECT_LT(r.lower_bound, r.result.value);
        }
        if (exact) {
          // Every answer proven optimal.
          EXPECT_TRUE(r.proven_optimal);
          EXPECT_EQ(r.result.value, opt);
          if (mode == 1) ++tally.found;
          if (mode == 1) tally.coupled += r.milp_regions > 0;
          if (mode == 2) tally.from_scratch += r.milp_regions > 0;
        } else {
          tally.proven += r.proven_optimal;
          if (r.proven_optimal)
            ++(measure == std::string("min-max-degree") ? tally.proven_degree
                                                        : tally.proven_minima);
          tally.gap += r.result.value != opt;
        }
      }
    }
  }
}

std::vector<double> elevations(std::size_t n, std::uint64_t seed) {
  // Small integers: many ties (a neighbour as high does not leave a vertex a minimum).
  std::mt19937_64 rng(seed);
  std::vector<double> z(n);
  for (auto& v : z) v = static_cast<double>(rng() % 4);
  return z;
}

void report(const char* what, const Tally& t) {
  std::printf(
      "[domain nd] %s: %zu cases, %zu found, fast path: %zu proven optimal (%zu degree, %zu "
      "minima), %zu not optimal; %zu in several regions, %zu solved by the coupled program; "
      "%zu by it from scratch\n",
      what, t.cases, t.found, t.proven, t.proven_degree, t.proven_minima, t.gap, t.multi_region,
      t.coupled, t.from_scratch);
}

TEST(DomainNdTest, RandomPointSets) {
  Tally tally;
  for (std::uint64_t seed = 0; seed < 160; ++seed) {
    const std::size_t n = 5 + seed % 5;  // 5..9
    const auto p = hodt::random_points(n, 7000 + seed);
    const auto z = seed % 2 ? elevations(n, seed) : hodt::terrain_elevations(p, seed);
    compare(p, z, {}, tally);
  }
  report("random point sets", tally);
  EXPECT_GT(tally.multi_region, tally.cases / 4);
  EXPECT_GT(tally.from_scratch, tally.cases / 40);  // measured: 70 of 1600
  EXPECT_GT(tally.proven, tally.found * 19 / 20);
}

TEST(DomainNdTest, GridPointSets) {
  Tally tally;
  for (std::uint64_t seed = 0; seed < 120; ++seed) {
    std::vector<Point2> cells;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) cells.push_back({double(i), double(j)});
    std::mt19937_64 rng(seed);
    for (std::size_t i = cells.size(); i > 1; --i) std::swap(cells[i - 1], cells[rng() % i]);
    cells.resize(5 + seed % 5);
    bool collinear = true;
    for (std::size_t c = 2; c < cells.size() && collinear; ++c)
      collinear = hodt::orientation(cells[0], cells[1], cells[c]) == hodt::Sign::Zero;
    if (collinear) continue;
    compare(cells, elevations(cells.size(), seed), {}, tally);
  }
  report("grid point sets", tally);
  EXPECT_GT(tally.multi_region, tally.cases / 5);
  EXPECT_GT(tally.proven, tally.found * 19 / 20);
}

TEST(DomainNdTest, HullPolygonsWithPointsInside) {
  // The convex hull as the boundary of a polygon, the other points inside it (strictly: the
  // points on the hull's sides are boundary vertices).
  Tally tally;
  for (std::uint64_t seed = 0; seed < 80; ++seed) {
    const std::size_t n = 5 + seed % 4;
    const auto p = hodt::random_points(n, 9100 + seed);
    const std::vector<int> hull = hodt::convex_hull_with_collinear(p);
    if (hull.size() == p.size()) continue;
    compare(p, elevations(n, seed), hull, tally);
  }
  report("hull polygons with points", tally);
  EXPECT_GT(tally.cases, 100u);
  EXPECT_GT(tally.proven, tally.found * 9 / 10);
}

/// Every non-decomposable measure of the contract on one polygon with points and segments
/// inside, k = 0..4, exact (the default): the brute force's existence, and its optimum proven
/// (within 1e-12 relative for min-max-area-ratio, whose reference computes the ratio in its own
/// way). Adds the cases to `cases`, and those the coupled program decided to `coupled`.
void compare_all_measures(const std::vector<Point2>& p, const std::vector<double>& z,
                          const std::vector<int>& boundary,
                          const std::vector<std::array<int, 2>>& inner, std::size_t& cases,
                          std::size_t& coupled) {
  const BruteDomain brute(p, boundary, inner);
  std::vector<std::pair<int, int>> segs;
  for (std::size_t i = 0; i < boundary.size(); ++i)
    segs.emplace_back(boundary[i], boundary[(i + 1) % boundary.size()]);
  for (const auto& e : inner) segs.emplace_back(e[0], e[1]);
  const hodt::Domain domain = hodt::Domain::from_segments(p, z, segs, {});
  const int n = static_cast<int>(p.size());
  const hodt::OrderK ok(p, 4);
  for (const std::string& measure : hodt::reference::ref_nd_names()) {
    const bool maximise = hodt::reference::ref_nd_maximise(measure);
    for (int k = 0; k <= 4; ++k) {
      const int kk = std::min(k, n - 3);
      SCOPED_TRACE(code(p, z, boundary) + " segments " + std::to_string(inner.size()) +
                   " measure " + measure + " k " + std::to_string(k));
      bool any = false;
      double opt = 0;
      for (std::size_t i = 0; i < brute.triangulations().size(); ++i) {
        if (brute.max_order(i) > kk) continue;
        const double v = hodt::reference::ref_nd_value(measure, p, z, brute.triangulations()[i]);
        if (!any || (maximise ? v > opt : v < opt)) opt = v;
        any = true;
      }
      hodt::DomainSolveOptions options;
      options.threads = 1;
      options.find_lowest_order = false;
      const auto r = hodt::solve_domain_nondecomposable(domain, ok, k, measure, options);
      ++cases;
      ASSERT_EQ(r.status == hodt::DomainSolveResult::Status::Found, any);
      if (!any) continue;
      const auto& t = r.result.triangulation;
      ASSERT_NO_THROW(hodt::validate_triangulation(domain, t.triangles));
      ASSERT_TRUE(brute.find(t.triangles).has_value());
      EXPECT_LE(t.max_order, kk);
      EXPECT_TRUE(r.proven_optimal);
      EXPECT_EQ(r.lower_bound, r.result.value);
      EXPECT_EQ(r.result.value, hodt::nondecomposable_value(measure, domain, t));
      EXPECT_LE(std::fabs(r.result.value - opt), 1e-12 * std::max(1.0, std::fabs(opt)))
          << "value " << r.result.value << " optimum " << opt;
      coupled += r.milp_regions > 0;
    }
  }
}

TEST(DomainNdTest, PolygonsWithPointsAndSegmentsEveryMeasure) {
  // Convex, concave and random Delaunay outlines (4-8 vertices) with 1-4 points inside (on an
  // integer grid: collinear and cocircular points) and up to two segments between them.
  const std::vector<std::vector<Point2>> outlines = {
      {{0, 0}, {8, 0}, {8, 8}, {0, 8}},
      {{0, 0}, {10, 0}, {10, 10}, {5, 4}, {0, 10}},
      {{0, 0}, {6, 0}, {9, 4}, {6, 8}, {0, 8}, {-3, 4}},
      {{0, 0}, {4, 2}, {8, 0}, {7, 5}, {8, 9}, {4, 7}, {0, 9}, {1, 5}},
  };
  std::mt19937_64 rng(1515);
  std::size_t cases = 0, coupled = 0, with_segments = 0;
  for (int i = 0; i < 160; ++i) {
    const auto& poly = outlines[static_cast<std::size_t>(i) % outlines.size()];
    std::vector<Point2> p = poly;
    const std::size_t want = poly.size() + 1 + static_cast<std::size_t>(i / 4 % 4);
    std::uniform_int_distribution<int> d(0, 9);
    for (int tries = 0; tries < 400 && p.size() < std::min<std::size_t>(want, 10); ++tries) {
      const Point2 q{static_cast<double>(d(rng)), static_cast<double>(d(rng))};
      if (std::find(p.begin(), p.end(), q) != p.end()) continue;
      if (hodt::reference::exact_point_in_polygon(poly, q) != 1) continue;
      p.push_back(q);
    }
    const int h = static_cast<int>(poly.size()), n = static_cast<int>(p.size());
    std::vector<int> boundary(static_cast<std::size_t>(h));
    std::iota(boundary.begin(), boundary.end(), 0);
    // Segments between inner points (interior segments may not touch the boundary), when
    // clean.
    std::vector<std::array<int, 2>> inner;
    for (int a = h; a + 1 < n && inner.size() < static_cast<std::size_t>(i % 3); ++a) {
      const int b = a + 1;
      bool ok = true;
      for (int v = 0; v < n && ok; ++v)
        if (v != a && v != b &&
            hodt::reference::exact_on_segment(p[static_cast<std::size_t>(a)],
                                              p[static_cast<std::size_t>(b)],
                                              p[static_cast<std::size_t>(v)]))
          ok = false;
      for (int j = 0; j < h && ok; ++j)
        if (hodt::reference::exact_segments_meet(
                p[static_cast<std::size_t>(a)], p[static_cast<std::size_t>(b)],
                poly[static_cast<std::size_t>(j)], poly[static_cast<std::size_t>((j + 1) % h)]))
          ok = false;
      for (const auto& e : inner)
        if (ok && e[0] != a && e[1] != a && e[0] != b && e[1] != b &&
            hodt::reference::exact_segments_meet(
                p[static_cast<std::size_t>(a)], p[static_cast<std::size_t>(b)],
                p[static_cast<std::size_t>(e[0])], p[static_cast<std::size_t>(e[1])]))
          ok = false;
      if (ok) inner.push_back({std::min(a, b), std::max(a, b)});
    }
    with_segments += !inner.empty();
    const auto z = elevations(p.size(), 50 + static_cast<std::uint64_t>(i));
    compare_all_measures(p, z, boundary, inner, cases, coupled);
    if (HasFatalFailure()) return;
  }
  std::printf(
      "[domain nd] polygons with points and segments, every measure: %zu cases, %zu by "
      "the coupled program, %zu inputs with segments\n",
      cases, coupled, with_segments);
  EXPECT_GT(cases, 3000u);
  EXPECT_GT(coupled, 15u);
  EXPECT_GT(with_segments, 60u);
}

TEST(DomainNdTest, IssueFifteenDegreeOnAPolygonWithPointsAndASegment) {
  // Issue 15: min-max-degree on a 9-point polygon (6 boundary vertices) with 3 points and a
  // segment inside, k = 3. The regions' bound is 5 and their triangulation has degree 6
  // (measured when found); the optimum is 5 (the brute force), and the answer must be it,
  // proven.
  const std::vector<Point2> p = {{7.75, 1.5},  {2.75, 8.5}, {-4, 4.5}, {-7, -0.5}, {-2.75, -7.5},
                                 {4.75, -6.5}, {-4, 3},     {4, -3},   {1, 1}};
  std::vector<std::pair<int, int>> segs;
  std::vector<int> boundary;
  for (int i = 0; i < 6; ++i) {
    segs.emplace_back(i, (i + 1) % 6);
    boundary.push_back(i);
  }
  segs.emplace_back(6, 7);
  const hodt::Domain d = hodt::Domain::from_segments(p, {}, segs, {});
  const BruteDomain brute(p, boundary, {{6, 7}});
  double opt = 1e9;
  for (std::size_t i = 0; i < brute.triangulations().size(); ++i)
    if (brute.max_order(i) <= 3)
      opt = std::min(
          opt, hodt::reference::ref_nd_value("min-max-degree", p, {}, brute.triangulations()[i]));
  EXPECT_EQ(opt, 5);
  const hodt::OrderK ok(p, 3);
  const auto r = hodt::solve_domain_nondecomposable(d, ok, 3, "min-max-degree");
  ASSERT_EQ(r.status, hodt::DomainSolveResult::Status::Found);
  EXPECT_TRUE(r.proven_optimal);
  EXPECT_EQ(r.result.value, opt);
  EXPECT_EQ(r.lower_bound, opt);
  EXPECT_NO_THROW(hodt::validate_triangulation(d, r.result.triangulation.triangles));
  EXPECT_LE(r.result.triangulation.max_order, 3);
  EXPECT_EQ(hodt::max_vertex_degree(d, r.result.triangulation), 5);
  hodt::DomainSolveOptions fast;
  fast.exact = false;
  const auto f = hodt::solve_domain_nondecomposable(d, ok, 3, "min-max-degree", fast);
  std::printf("[domain nd] issue 15 polygon: fast path %g (bound %g), exact %g (%zu programs)\n",
              f.result.value, f.lower_bound, r.result.value, r.milp_regions);
  EXPECT_LE(f.lower_bound, opt);
}

TEST(DomainNdTest, SimplePolygonsAreExact) {
  const auto poly = hodt::random_delaunay_polygon(12, 3);
  const auto z = elevations(poly.size(), 3);
  const hodt::Domain d = hodt::Domain::polygon(poly, z);
  const hodt::OrderK ok(d.points(), 3);
  for (const std::string m : {"min-max-degree", "min-local-minima", "min-max-area-ratio"}) {
    const auto r = hodt::solve_domain_nondecomposable(d, ok, 2, m);
    ASSERT_EQ(r.status, hodt::DomainSolveResult::Status::Found);
    EXPECT_TRUE(r.proven_optimal);
    EXPECT_EQ(r.result.value, hodt::solve_polygon_by_name(d, ok, 2, m).value);
  }
}

TEST(DomainNdTest, BadMeasuresAreRefused) {
  // (The pair measures take point sets too: domain_pairs_test.cpp.)
  const auto p = hodt::random_points(8, 1);
  const hodt::Domain d = hodt::Domain::point_set(p);
  const hodt::OrderK ok(p, 2);
  EXPECT_THROW(hodt::solve_domain_nondecomposable(d, ok, 2, "min-local-minima"), hodt::InputError)
      << "no z";
  EXPECT_THROW(hodt::solve_domain_nondecomposable(d, ok, 2, "no-such-measure"), hodt::InputError);
}

}  // namespace
