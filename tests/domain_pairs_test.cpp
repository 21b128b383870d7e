// SPDX-License-Identifier: GPL-3.0-or-later
// Pair measures (Theorem 4: min-max-area-ratio, max-convex-edges, a user PairMeasure) on point
// sets and on polygons with points inside (solve_domain_pairs, through
// solve_domain_nondecomposable for the built-ins), against the independent brute force of
// tests/reference/domain_brute_force (every triangulation of the domain).
//
// The brute force's values are computed here from its triangles (ref_interior_quads): the
// convex-edge count by the reference's exact test (ref_convex_edges), the area ratio by this
// file's own double formula, cross-checked against the reference's exact rationals
// (ref_max_area_ratio), the user measure by this file. Checked per (domain, measure, k): a
// triangulation is found iff the brute force has an order-k one; it is valid, one of the brute
// force's, of order <= k, and its value here is the returned value; the bound is on the right
// side of the optimum (below for a minimised measure, above for max-convex-edges) and the value
// on the other; a result said to be optimal has the optimum's value. Floors on the proven
// fraction and on the answers that are optimal make a weaker bound or a worse search fail.
// Measured when written (k = 0..4, three measures): random point sets 1328 of 1350 answers
// proven optimal (ratio 441/450, convex 447/450, jump 440/450), 7 not optimal; grid point sets
// 1348 of 1350, 2 not optimal; polygons with 1-3 points inside (some with a segment) 291 of
// 291.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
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
using hodt::reference::RefTriangulation;

/// A user pair measure: the total elevation jump across the interior edges, minimised (a Sum
/// with Sense::Minimize, which neither built-in is). Integer z: exact sums.
const hodt::PairMeasure& jump_measure() {
  static const hodt::PairMeasure m = [] {
    hodt::PairMeasure p;
    p.name = "min-total-jump";
    p.combine = hodt::Combine::Sum;
    p.sense = hodt::Sense::Minimize;
    p.needs_z = true;
    p.no_edge_value = 0;
    p.cost = [](const hodt::QuadView& q) { return std::fabs(q.height(q.c) - q.height(q.d)); };
    return p;
  }();
  return m;
}

double twice_area(const Point2& a, const Point2& b, const Point2& c) {
  return std::fabs((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
}

/// The measure's value on a brute-force triangulation, computed here.
double value_here(const std::string& name, const std::vector<Point2>& p,
                  const std::vector<double>& z, const RefTriangulation& t) {
  const auto quads = hodt::reference::ref_interior_quads(t);
  if (name == "max-convex-edges") return hodt::reference::ref_convex_edges(p, z, t);
  if (name == "min-total-jump") {
    double s = 0;
    for (const auto& q : quads)
      s += std::fabs(z[static_cast<std::size_t>(q.c)] - z[static_cast<std::size_t>(q.d)]);
    return s;
  }
  double worst = 1;
  for (const auto& q : quads) {
    const auto P = [&](int v) -> const Point2& { return p[static_cast<std::size_t>(v)]; };
    const double s = twice_area(P(q.a), P(q.b), P(q.c)), u = twice_area(P(q.b), P(q.a), P(q.d));
    worst = std::max(worst, std::max(s, u) / std::min(s, u));
  }
  const double exact = hodt::reference::ref_max_area_ratio(p, t);
  EXPECT_LE(std::fabs(worst - exact), 1e-12 * exact) << "the area ratio formula here is off";
  return worst;
}

struct Tally {
  std::size_t cases = 0, found = 0, proven = 0, multi_region = 0, not_optimal = 0;
  std::size_t from_scratch = 0;  // max_components 0: answers by the coupled program alone
  std::size_t per_found[3] = {0, 0, 0}, per_proven[3] = {0, 0, 0};
  double worst_gap[3] = {0, 0, 0};  // value vs optimum (ratio: relative)
};

std::string code(const std::vector<Point2>& p, const std::vector<double>& z,
                 const std::vector<int>& boundary, const std::vector<std::array<int, 2>>& segs) {
  std::ostringstream s;
  s << hodt::reference::domain_as_code(p, boundary, segs) << " z {";
  for (std::size_t i = 0; i < z.size(); ++i) s << (i ? ", " : "") << z[i];
  return s.str() + "}";
}

void compare(const std::vector<Point2>& p, const std::vector<double>& z,
             const std::vector<int>& boundary, const std::vector<std::array<int, 2>>& segs,
             Tally& tally) {
  const BruteDomain brute(p, boundary, segs);
  hodt::Domain domain;
  if (boundary.empty()) {
    domain = hodt::Domain::point_set(p, z);
  } else {
    std::vector<std::pair<int, int>> s;
    for (std::size_t i = 0; i < boundary.size(); ++i)
      s.emplace_back(boundary[i], boundary[(i + 1) % boundary.size()]);
    for (const auto& e : segs) s.emplace_back(e[0], e[1]);
    domain = hodt::Domain::from_segments(p, z, s, {});
  }
  const int n = static_cast<int>(p.size());
  const hodt::OrderK ok(p, 4);
  const std::vector<std::string> names{"min-max-area-ratio", "max-convex-edges", "min-total-jump"};
  std::vector<std::vector<double>> values(names.size());
  for (std::size_t mi = 0; mi < names.size(); ++mi)
    for (const auto& t : brute.triangulations())
      values[mi].push_back(value_here(names[mi], p, z, t));
  for (std::size_t mi = 0; mi < names.size(); ++mi) {
    const std::string& name = names[mi];
    const bool maximise = name == "max-convex-edges";
    const bool ratio = name == "min-max-area-ratio";
    // The area ratio is a quotient of doubles that the library and this file round apart
    // (the triangle's corners in another order): equal up to a few units in the last place.
    const auto tol = [&](double v) { return ratio ? 1e-12 * std::fabs(v) : 0.0; };
    for (int k = 0; k <= 4; ++k) {
      const int kk = std::min(k, n - 3);
      SCOPED_TRACE(code(p, z, boundary, segs) + " measure " + name + " k " + std::to_string(k));
      bool any = false;
      double opt = 0;
      for (std::size_t i = 0; i < brute.triangulations().size(); ++i) {
        if (brute.max_order(i) > kk) continue;
        const double v = values[mi][i];
        if (!any || (maximise ? v > opt : v < opt)) opt = v;
        any = true;
      }
      hodt::DomainSolveOptions options;
      options.threads = 1;
      const hodt::DomainSolveResult r =
          name == "min-total-jump"
              ? hodt::solve_domain_pairs(domain, ok, k, jump_measure(), options)
              : hodt::solve_domain_nondecomposable(domain, ok, k, name, options);
      ++tally.cases;
      tally.multi_region += r.regions > 1;
      ASSERT_EQ(r.status == hodt::DomainSolveResult::Status::Found, any);
      {
        // With max_components 0 a region with any component sends the domain to the coupled
        // program from scratch (what a region beyond the enumeration gets): proven optimal.
        hodt::DomainSolveOptions scratch = options;
        scratch.max_components = 0;
        const hodt::DomainSolveResult r2 =
            name == "min-total-jump"
                ? hodt::solve_domain_pairs(domain, ok, k, jump_measure(), scratch)
                : hodt::solve_domain_nondecomposable(domain, ok, k, name, scratch);
        ASSERT_EQ(r2.status == hodt::DomainSolveResult::Status::Found, any);
        if (any) {
          ASSERT_NO_THROW(hodt::validate_triangulation(domain, r2.result.triangulation.triangles));
          const auto i2 = brute.find(r2.result.triangulation.triangles);
          ASSERT_TRUE(i2.has_value()) << "not one of the brute force's triangulations";
          EXPECT_LE(brute.max_order(*i2), kk);
          EXPECT_LE(std::fabs(values[mi][*i2] - opt), tol(opt)) << "from scratch, not the optimum";
          EXPECT_LE(std::fabs(values[mi][*i2] - r2.result.value), tol(opt));
          EXPECT_TRUE(r2.proven_optimal);
          tally.from_scratch += r2.milp_regions > 0;
        }
      }
      if (!any) continue;
      ++tally.found;
      ++tally.per_found[mi];
      const auto& t = r.result.triangulation;
      ASSERT_NO_THROW(hodt::validate_triangulation(domain, t.triangles));
      const auto idx = brute.find(t.triangles);
      ASSERT_TRUE(idx.has_value()) << "not one of the brute force's triangulations";
      EXPECT_LE(brute.max_order(*idx), kk);
      EXPECT_EQ(t.max_order, brute.max_order(*idx));
      const double v = values[mi][*idx];
      EXPECT_LE(std::fabs(v - r.result.value), tol(v))
          << "the reported value is not the triangulation's";
      if (maximise) {
        EXPECT_GE(r.lower_bound, opt) << "the bound is below the optimum";
        EXPECT_LE(v, opt);
      } else {
        EXPECT_LE(r.lower_bound, opt + tol(opt)) << "the bound is above the optimum";
        EXPECT_GE(v, opt);
      }
      if (r.proven_optimal) {
        ++tally.proven;
        ++tally.per_proven[mi];
        EXPECT_LE(std::fabs(v - opt), tol(opt)) << "said optimal, but the optimum is " << opt;
        EXPECT_EQ(r.lower_bound, r.result.value);
      } else {
        EXPECT_NE(r.lower_bound, r.result.value);
      }
      if (std::fabs(v - opt) > tol(opt)) {
        ++tally.not_optimal;
        const double gap = ratio ? v / opt - 1 : std::fabs(v - opt);
        tally.worst_gap[mi] = std::max(tally.worst_gap[mi], gap);
      }
    }
  }
}

std::vector<double> small_elevations(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<double> z(n);
  for (auto& v : z) v = static_cast<double>(rng() % 5);
  return z;
}

void report(const char* what, const Tally& t) {
  std::printf(
      "[domain pairs] %s: %zu cases, %zu found, %zu proven optimal (ratio %zu/%zu, "
      "convex %zu/%zu, jump %zu/%zu), %zu in several regions, %zu not optimal (worst "
      "gaps: ratio %.3g relative, convex %g, jump %g)\n",
      what, t.cases, t.found, t.proven, t.per_proven[0], t.per_found[0], t.per_proven[1],
      t.per_found[1], t.per_proven[2], t.per_found[2], t.multi_region, t.not_optimal,
      t.worst_gap[0], t.worst_gap[1], t.worst_gap[2]);
}

TEST(DomainPairsTest, RandomPointSets) {
  Tally tally;
  for (std::uint64_t seed = 0; seed < 90; ++seed) {
    const std::size_t n = 5 + seed % 5;  // 5..9
    const auto p = hodt::random_points(n, 5100 + seed);
    compare(p, small_elevations(n, seed), {}, {}, tally);
  }
  report("random point sets", tally);
  EXPECT_GT(tally.multi_region, tally.cases / 4);
  EXPECT_GT(tally.from_scratch, 0u);
  EXPECT_GE(tally.proven, tally.found * 97 / 100);
  EXPECT_LE(tally.not_optimal, tally.found / 100);
}

TEST(DomainPairsTest, GridPointSets) {
  Tally tally;
  for (std::uint64_t seed = 0; seed < 90; ++seed) {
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
    compare(cells, small_elevations(cells.size(), 77 + seed), {}, {}, tally);
  }
  report("grid point sets", tally);
  EXPECT_GT(tally.multi_region, tally.cases / 5);
  EXPECT_GE(tally.proven, tally.found * 99 / 100);
  EXPECT_LE(tally.not_optimal, tally.found / 200);
}

TEST(DomainPairsTest, PolygonsWithPointsInside) {
  // The convex hull as a polygon's boundary, 1-3 points strictly inside, every other domain
  // with a segment between two of them.
  Tally tally;
  std::size_t with_segment = 0;
  for (std::uint64_t seed = 0; seed < 160 && tally.cases < 300; ++seed) {
    const std::size_t n = 5 + seed % 5;
    const auto p = hodt::random_points(n, 9300 + seed);
    const std::vector<int> hull = hodt::convex_hull_with_collinear(p);
    const std::size_t inside = p.size() - hull.size();
    if (inside < 1 || inside > 3) continue;
    std::vector<std::array<int, 2>> segs;
    if (seed % 2 && inside >= 2) {
      std::vector<int> in;
      for (int v = 0; v < static_cast<int>(n); ++v)
        if (std::find(hull.begin(), hull.end(), v) == hull.end()) in.push_back(v);
      bool clear = true;
      for (int v = 0; v < static_cast<int>(n); ++v)
        if (v != in[0] && v != in[1] &&
            hodt::reference::exact_on_segment(p[static_cast<std::size_t>(in[0])],
                                              p[static_cast<std::size_t>(in[1])],
                                              p[static_cast<std::size_t>(v)]))
          clear = false;
      if (clear) segs.push_back({in[0], in[1]});
    }
    with_segment += !segs.empty();
    compare(p, small_elevations(n, 300 + seed), hull, segs, tally);
  }
  report("hull polygons with points", tally);
  EXPECT_GT(tally.cases, 150u);
  EXPECT_GT(with_segment, 5u);
  EXPECT_GE(tally.proven, tally.found * 98 / 100);
}

TEST(DomainPairsTest, SimplePolygonsAndOneTriangle) {
  const auto poly = hodt::random_delaunay_polygon(12, 5);
  const hodt::Domain d = hodt::Domain::polygon(poly, small_elevations(poly.size(), 5));
  const hodt::OrderK ok(d.points(), 3);
  for (const std::string m : {"min-max-area-ratio", "max-convex-edges"}) {
    const auto r = hodt::solve_domain_nondecomposable(d, ok, 2, m);
    ASSERT_EQ(r.status, hodt::DomainSolveResult::Status::Found);
    EXPECT_TRUE(r.proven_optimal);
    EXPECT_EQ(r.result.value, hodt::solve_polygon_pairs(d, ok, 2, hodt::pair_measure(m)).value);
  }
  // Three points: one triangle, no interior edge, the value is no_edge_value and proven.
  const std::vector<Point2> tri{{0, 0}, {2, 0}, {0, 1}};
  const hodt::Domain t = hodt::Domain::point_set(tri, {0, 1, 2});
  const hodt::OrderK tok(tri, 0);
  for (const std::string m : {"min-max-area-ratio", "max-convex-edges"}) {
    const auto r = hodt::solve_domain_nondecomposable(t, tok, 0, m);
    ASSERT_EQ(r.status, hodt::DomainSolveResult::Status::Found);
    EXPECT_EQ(r.result.value, hodt::pair_measure(m).no_edge_value);
    EXPECT_TRUE(r.proven_optimal);
  }
  // Errors: no z for max-convex-edges, no cost.
  const hodt::Domain noz = hodt::Domain::point_set(hodt::random_points(8, 1));
  const hodt::OrderK nok(noz.points(), 2);
  EXPECT_THROW(hodt::solve_domain_nondecomposable(noz, nok, 2, "max-convex-edges"),
               hodt::InputError);
  hodt::PairMeasure none;
  none.name = "nothing";
  EXPECT_THROW(hodt::solve_domain_pairs(noz, nok, 2, none), hodt::InputError);
}

TEST(DomainPairsTest, TerrainBoundAndValue) {
  // A larger terrain: the value is the returned triangulation's, the triangulation valid and
  // of order <= k, the bound on the right side of the value.
  const auto p = hodt::random_points(600, 21);
  const auto z = hodt::terrain_elevations(p, 21);
  const hodt::Domain d = hodt::Domain::point_set(p, z);
  const hodt::OrderK ok(p, 3);
  for (const std::string m : {"min-max-area-ratio", "max-convex-edges"}) {
    const auto r = hodt::solve_domain_nondecomposable(d, ok, 3, m);
    ASSERT_EQ(r.status, hodt::DomainSolveResult::Status::Found);
    EXPECT_GT(r.regions, 10u);
    ASSERT_NO_THROW(hodt::validate_triangulation(d, r.result.triangulation.triangles));
    EXPECT_LE(r.result.triangulation.max_order, 3);
    EXPECT_EQ(r.result.value, hodt::nondecomposable_value(m, d, r.result.triangulation));
    if (m == "max-convex-edges")
      EXPECT_GE(r.lower_bound, r.result.value);
    else
      EXPECT_LE(r.lower_bound, r.result.value);
    std::printf("[domain pairs] terrain 600, k 3, %s: value %.17g, bound %.17g, %zu regions\n",
                m.c_str(), r.result.value, r.lower_bound, r.regions);
  }
}

/// n points in 6 clusters (squares of side 0.1 around random centres in the unit square),
/// from the seeded 64-bit Mersenne twister (the same on every machine: exact arithmetic on
/// multiples of 2^-53, then one rounding per coordinate).
std::vector<hodt::Point2> clustered_points(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const auto unit = [&] { return static_cast<double>(rng() >> 11) * 0x1p-53; };
  std::vector<hodt::Point2> centres;
  for (int c = 0; c < 6; ++c) {
    const double x = unit(), y = unit();
    centres.push_back({x, y});
  }
  std::vector<hodt::Point2> p;
  while (p.size() < n) {
    const hodt::Point2 c = centres[rng() % centres.size()];
    const double dx = (unit() - 0.5) * 0.1, dy = (unit() - 0.5) * 0.1;
    p.push_back({c.x + dx, c.y + dy});
  }
  return p;
}

TEST(DomainPairsTest, IssueFifteenConvexEdgesOnAClusteredSet) {
  // Issue 15: max-convex-edges on 120 clustered points, k = 1. Seed 8: the regions'
  // triangulation has 178 convex edges and their (Lagrangian) bound is 179 (measured when
  // pinned); the exact answer must have 179 and be proven: the fast path's own bound certifies
  // it independently of the 0/1 program. Seed 70 the other way: 177 with bound 178, where the
  // program proves 177 optimal.
  for (const auto& [seed, want] : {std::pair<std::uint64_t, double>{8, 179}, {70, 177}}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const auto p = clustered_points(120, seed);
    const hodt::Domain d = hodt::Domain::point_set(p, hodt::terrain_elevations(p, seed));
    const hodt::OrderK ok(p, 1);
    const hodt::PairMeasure& m = hodt::pair_measure("max-convex-edges");
    hodt::DomainSolveOptions fast;
    fast.exact = false;
    const auto f = hodt::solve_domain_pairs(d, ok, 1, m, fast);
    const auto r = hodt::solve_domain_pairs(d, ok, 1, m);
    ASSERT_EQ(r.status, hodt::DomainSolveResult::Status::Found);
    EXPECT_TRUE(r.proven_optimal);
    EXPECT_EQ(r.result.value, want);
    EXPECT_EQ(r.lower_bound, want);
    EXPECT_NO_THROW(hodt::validate_triangulation(d, r.result.triangulation.triangles));
    EXPECT_LE(r.result.triangulation.max_order, 1);
    EXPECT_EQ(hodt::pair_measure_value(m, d, r.result.triangulation), want);
    EXPECT_GE(r.result.value, f.result.value);
    EXPECT_LE(r.result.value, f.lower_bound);
    std::printf("[domain pairs] issue 15 clustered seed %llu: fast path %g (bound %g), exact %g\n",
                static_cast<unsigned long long>(seed), f.result.value, f.lower_bound,
                r.result.value);
  }
}

}  // namespace
