// SPDX-License-Identifier: GPL-3.0-or-later
// solve_domain (point sets; polygons with points and segments inside) against the independent
// brute force of tests/reference/domain_brute_force, for every decomposable measure of the
// contract and k = 0..4, on seeded random point sets (n = 4..9), integer-grid point sets
// (collinear and cocircular points), points on a circle, and random / grid polygons with 1-3
// points strictly inside, some with one interior segment.
//
// Checked per (domain, measure, k): status Found iff the brute force has an order-k
// triangulation; when not found and lowest_order is set, the same lowest order; when found,
// values equal within 1e-9 relative, and the returned triangulation is one of the brute
// force's (so: valid, inside the domain, every constraint an edge), validate_triangulation
// accepts it, its triangles are counter-clockwise with orders as the brute force computes
// them, all <= k, and its brute-force value equals the optimum and the returned value.
// Triangulations may differ when optimal values tie.
//
// The first tests check the reference itself: hand-made domains with known triangulation
// counts, agreement with the other references (brute_order_k for point sets, BrutePolygon for
// polygons without points inside), a polygon equal to the convex hull against the point set,
// and segments against filtering by the segment's edge.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "hodt/domain.hpp"
#include "hodt/generate.hpp"
#include "hodt/measure.hpp"
#include "hodt/order_k.hpp"
#include "hodt/solve_domain.hpp"
#include "hodt/solve_polygon.hpp"
#include "hodt/triangulation.hpp"
#include "reference/brute_force.hpp"
#include "reference/domain_brute_force.hpp"
#include "reference/polygon_brute_force.hpp"
#include "test_util.hpp"

namespace {

using hodt::Point2;
using hodt::reference::BruteDomain;
using hodt::reference::domain_as_code;
using hodt::reference::DomainOptimum;
using hodt::reference::reference_measure;
using hodt::reference::reference_measures;
using hodt::reference::RefTriangle;
using Seg = std::array<int, 2>;
using Key = std::vector<std::array<int, 3>>;

Key key_of(std::vector<std::array<int, 3>> t) {
  for (auto& x : t) std::sort(x.begin(), x.end());
  std::sort(t.begin(), t.end());
  return t;
}

Key key_of(const std::vector<RefTriangle>& t) {
  std::vector<std::array<int, 3>> w;
  for (const auto& x : t) w.push_back({x.a, x.b, x.c});
  return key_of(w);
}

bool close(double a, double b) {
  if (a == b) return true;
  return std::fabs(a - b) <= 1e-9 * std::max({1.0, std::fabs(a), std::fabs(b)});
}

bool has_edge(const std::vector<RefTriangle>& t, int a, int b) {
  for (const auto& x : t) {
    const int c[3] = {x.a, x.b, x.c};
    for (int i = 0; i < 3; ++i)
      if ((c[i] == a && c[(i + 1) % 3] == b) || (c[i] == b && c[(i + 1) % 3] == a)) return true;
  }
  return false;
}

// ---------------------------------------------------------------------------------------------
// Inputs.

struct Input {
  std::string label;
  std::vector<Point2> points;
  std::vector<int> boundary;  // empty: a point set
  std::vector<Seg> segments;  // interior segments (polygon only)
};

std::string code_of(const Input& in) {
  return domain_as_code(in.points, in.boundary, in.segments);
}

hodt::Domain make_domain(const Input& in) {
  if (in.boundary.empty()) return hodt::Domain::point_set(in.points);
  std::vector<std::pair<int, int>> segs;
  const std::size_t h = in.boundary.size();
  for (std::size_t i = 0; i < h; ++i) segs.emplace_back(in.boundary[i], in.boundary[(i + 1) % h]);
  for (const auto& s : in.segments) segs.emplace_back(s[0], s[1]);
  return hodt::Domain::from_segments(in.points, {}, segs, {});
}

/// Polygon `poly` (its vertices become points 0..h-1, boundary in that order) plus `want`
/// interior points drawn from `pool` (strictly inside, not a vertex, exact tests), and up to
/// `segments` interior segments between them forming a forest (no other point on a segment, no
/// polygon edge met, segments meeting only at shared endpoints); nullopt when the pool does
/// not allow it.
std::optional<Input> polygon_with_points(const std::string& label, const std::vector<Point2>& poly,
                                         const std::vector<Point2>& pool, std::size_t want,
                                         std::size_t segments) {
  Input in;
  in.label = label;
  in.points = poly;
  for (std::size_t i = 0; i < poly.size(); ++i) in.boundary.push_back(static_cast<int>(i));
  for (const auto& p : pool) {
    if (in.points.size() - poly.size() >= want) break;
    if (std::find(in.points.begin(), in.points.end(), p) != in.points.end()) continue;
    if (hodt::reference::exact_point_in_polygon(poly, p) != 1) continue;
    in.points.push_back(p);
  }
  if (in.points.size() - poly.size() < want) return std::nullopt;
  const int h = static_cast<int>(poly.size()), n = static_cast<int>(in.points.size());
  auto P = [&](int i) -> const Point2& { return in.points[static_cast<std::size_t>(i)]; };
  std::vector<int> comp(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) comp[static_cast<std::size_t>(i)] = i;
  for (int a = h; a < n && in.segments.size() < segments; ++a)
    for (int b = a + 1; b < n && in.segments.size() < segments; ++b) {
      if (comp[static_cast<std::size_t>(a)] == comp[static_cast<std::size_t>(b)])
        continue;  // no cycle
      bool ok = true;
      for (int c = 0; c < n && ok; ++c)
        if (c != a && c != b && hodt::reference::exact_on_segment(P(a), P(b), P(c))) ok = false;
      for (int i = 0; i < h && ok; ++i)
        if (hodt::reference::exact_segments_meet(P(a), P(b), P(i), P((i + 1) % h))) ok = false;
      for (const auto& s : in.segments)
        if (ok && s[0] != a && s[0] != b && s[1] != a && s[1] != b &&
            hodt::reference::exact_segments_meet(P(a), P(b), P(s[0]), P(s[1])))
          ok = false;
      if (!ok) continue;
      in.segments.push_back({a, b});
      const int from = comp[static_cast<std::size_t>(b)], to = comp[static_cast<std::size_t>(a)];
      for (auto& c : comp)
        if (c == from) c = to;
    }
  if (in.segments.size() < segments) return std::nullopt;
  return in;
}

/// Half-integer grid points of [0, g - 1]^2 in a seeded random order.
std::vector<Point2> half_grid_pool(std::size_t g, std::uint64_t seed) {
  std::vector<Point2> pool;
  for (std::size_t i = 0; i <= 2 * (g - 1); ++i)
    for (std::size_t j = 0; j <= 2 * (g - 1); ++j) pool.push_back({i / 2.0, j / 2.0});
  std::mt19937_64 rng(seed);
  for (std::size_t i = pool.size(); i > 1; --i) std::swap(pool[i - 1], pool[rng() % i]);
  return pool;
}

/// n distinct cells of the g x g integer grid (seeded).
std::vector<Point2> grid_points(std::size_t n, std::size_t g, std::uint64_t seed) {
  std::vector<Point2> cells;
  for (std::size_t i = 0; i < g; ++i)
    for (std::size_t j = 0; j < g; ++j) cells.push_back({double(i), double(j)});
  std::mt19937_64 rng(seed);
  for (std::size_t i = cells.size(); i > 1; --i) std::swap(cells[i - 1], cells[rng() % i]);
  cells.resize(n);
  return cells;
}

bool all_collinear(const std::vector<Point2>& p) {
  for (std::size_t c = 2; c < p.size(); ++c)
    if (hodt::reference::exact_orientation(p[0], p[1], p[c]) != 0) return false;
  return true;
}

// ---------------------------------------------------------------------------------------------
// Comparison.

/// What the inputs exercised (so that a generator change cannot make the test vacuous).
struct Coverage {
  std::size_t inputs = 0, cases = 0, found = 0, not_found = 0, lowest_compared = 0;
  std::size_t interior_cases = 0;  // cases whose domain has a point that is no boundary vertex
  std::size_t segment_cases = 0, tree_cases = 0, ties = 0, multi_optimal = 0, max_n = 0,
              max_triangulations = 0;
  std::size_t multi_region = 0, max_regions = 0, max_components = 0;  // as solve_domain reports
};

struct Failure {
  std::size_t n;
  std::string text;
};

std::string describe(const hodt::DomainSolveResult& d) {
  std::ostringstream s;
  s.precision(17);
  const auto& r = d.result;
  if (d.status == hodt::DomainSolveResult::Status::TooManyComponents) {
    s << "TooManyComponents (" << d.culprit_components << " components)";
  } else {
    s << hodt::test::describe(r);
  }
  s << " [regions " << d.regions << ", max components " << d.max_components << "]";
  return s.str();
}

std::string describe(const DomainOptimum& r) {
  std::ostringstream s;
  s.precision(17);
  if (!r.found) {
    s << "none, lowest order " << r.lowest_order;
  } else {
    s << "value " << r.value << ", triangles";
    for (const auto& t : r.triangulation)
      s << " (" << t.a << "," << t.b << "," << t.c << ")o" << t.order;
    s << " (" << r.optimal_count << " optimal of " << r.order_k_count << " order-k)";
  }
  return s.str();
}

/// Compares one domain for every measure and k = 0..4; appends the disagreements.
void compare_domain(const Input& in, std::vector<Failure>& fails, Coverage& cov) {
  const std::size_t n = in.points.size();
  auto fail = [&](const std::string& what) {
    fails.push_back(
        {n, in.label + " n=" + std::to_string(n) + ": " + what + "\n  input: " + code_of(in)});
  };
  const BruteDomain brute(in.points, in.boundary, in.segments);
  ++cov.inputs;
  cov.max_n = std::max(cov.max_n, n);
  cov.max_triangulations = std::max(cov.max_triangulations, brute.triangulations().size());
  const bool interior =
      in.boundary.empty() ? brute.outer_edges().size() < n : in.boundary.size() < n;

  hodt::Domain domain;
  try {
    domain = make_domain(in);
  } catch (const std::exception& e) {
    fail(std::string("Domain construction threw: ") + e.what());
    return;
  }
  // The library's validator accepts the reference's triangulations (checks the inputs too).
  try {
    std::vector<std::array<int, 3>> t;
    for (const auto& x : brute.triangulations().front()) t.push_back({x.a, x.b, x.c});
    hodt::validate_triangulation(domain, t);
  } catch (const std::exception& e) {
    fail(std::string("validate_triangulation rejects a brute-force triangulation: ") + e.what());
  }
  const hodt::OrderK ok(domain.points(), 4);

  for (const auto& rm : reference_measures()) {
    const hodt::Measure& m = hodt::decomposable_measure(rm.name);
    for (int k = 0; k <= 4; ++k) {
      const DomainOptimum want = brute.optimum(rm, k);
      ++cov.cases;
      ++(want.found ? cov.found : cov.not_found);
      if (interior) ++cov.interior_cases;
      if (!in.segments.empty()) ++cov.segment_cases;
      if (in.segments.size() > 1) ++cov.tree_cases;
      if (want.optimal_count > 1) ++cov.multi_optimal;
      if (in.boundary.empty() && !want.found) {
        fail("reference: a point set without an order-" + std::to_string(k) + " triangulation");
        continue;
      }
      hodt::DomainSolveResult got;
      std::string error;
      try {
        got = hodt::solve_domain(domain, ok, k, m);
      } catch (const std::exception& e) {
        error = std::string("threw: ") + e.what();
      }
      std::string why = error;
      const auto& r = got.result;
      if (error.empty()) {
        if (got.regions > 1) ++cov.multi_region;
        cov.max_regions = std::max(cov.max_regions, got.regions);
        cov.max_components = std::max(cov.max_components, got.max_components);
      }
      const bool got_found = got.status == hodt::DomainSolveResult::Status::Found;
      if (why.empty()) {
        if (got.status == hodt::DomainSolveResult::Status::TooManyComponents) {
          why = "refused: TooManyComponents";
        } else if (got_found != r.found) {
          why = "status and result.found disagree";
        } else if (got_found != want.found) {
          why = "found differs";
        } else if (!got_found) {
          if (r.lowest_order) {
            ++cov.lowest_compared;
            if (*r.lowest_order != want.lowest_order) why = "lowest order differs";
          }
        } else if (!close(r.value, want.value)) {
          why = "value differs";
        } else {
          const auto idx = brute.find(r.triangulation.triangles);
          if (!idx) {
            why = "returned triangles are not a triangulation of the domain";
            try {
              hodt::validate_triangulation(domain, r.triangulation.triangles);
              why += " (validate_triangulation accepts them)";
            } catch (const std::exception& e) {
              why += std::string(" (validate_triangulation: ") + e.what() + ")";
            }
          } else {
            const auto& bt = brute.triangulations()[*idx];
            const double v = brute.value(rm, bt);
            if (key_of(r.triangulation.triangles) != key_of(want.triangulation)) ++cov.ties;
            if (brute.max_order(*idx) > k)
              why = "returned triangulation has order " + std::to_string(brute.max_order(*idx));
            else if (!close(v, want.value))
              why = "returned triangulation is not optimal (its value " + std::to_string(v) + ")";
            else if (!close(v, r.value))
              why = "value is not the returned triangulation's";
            else if (r.triangulation.orders.size() != r.triangulation.triangles.size())
              why = "orders missing";
            else if (r.triangulation.max_order != brute.max_order(*idx))
              why = "max_order differs";
            for (std::size_t i = 0; why.empty() && i < r.triangulation.triangles.size(); ++i) {
              const auto& t = r.triangulation.triangles[i];
              if (hodt::reference::exact_orientation(in.points[static_cast<std::size_t>(t[0])],
                                                     in.points[static_cast<std::size_t>(t[1])],
                                                     in.points[static_cast<std::size_t>(t[2])]) <=
                  0)
                why = "triangle not counter-clockwise";
              std::array<int, 3> b = t;
              std::sort(b.begin(), b.end());
              for (const auto& x : bt) {
                std::array<int, 3> a{x.a, x.b, x.c};
                std::sort(a.begin(), a.end());
                if (a == b && r.triangulation.orders[i] != x.order) why = "triangle order differs";
              }
            }
            if (why.empty()) {
              try {
                hodt::validate_triangulation(domain, r.triangulation.triangles);
              } catch (const std::exception& e) {
                why = std::string("validate_triangulation threw: ") + e.what();
              }
            }
          }
        }
      }
      if (!why.empty()) {
        std::ostringstream s;
        s << "measure " << rm.name << " k=" << k << ": " << why
          << "\n  solve_domain: " << (error.empty() ? describe(got) : error)
          << "\n  brute force:  " << describe(want);
        fail(s.str());
      }
    }
  }
}

void report(const char* what, std::vector<Failure>& fails, const Coverage& cov, double seconds) {
  std::printf(
      "%s: %zu inputs (max n %zu, up to %zu triangulations), %zu (domain, measure, k) "
      "cases: %zu found, %zu not found (%zu lowest orders compared), %zu with interior "
      "points, %zu with a segment (%zu with a tree of 2), %zu with several optima, %zu optimal "
      "ties taken; solve_domain: %zu cases with several regions, at most %zu regions and %zu "
      "components; %zu disagreements; %.1f s\n",
      what, cov.inputs, cov.max_n, cov.max_triangulations, cov.cases, cov.found, cov.not_found,
      cov.lowest_compared, cov.interior_cases, cov.segment_cases, cov.tree_cases, cov.multi_optimal,
      cov.ties, cov.multi_region, cov.max_regions, cov.max_components, fails.size(), seconds);
  if (fails.empty()) return;
  std::stable_sort(fails.begin(), fails.end(),
                   [](const Failure& a, const Failure& b) { return a.n < b.n; });
  std::ostringstream s;
  s << fails.size() << " disagreements; the smallest domains first:\n";
  for (std::size_t i = 0; i < std::min<std::size_t>(fails.size(), 12); ++i)
    s << fails[i].text << "\n";
  ADD_FAILURE() << s.str();
}

struct Timer {
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
};

// ---------------------------------------------------------------------------------------------
// The reference itself.

TEST(DomainReferenceTest, HandMadeCounts) {
  // Square with its centre: the fan of 4 triangles is the only triangulation, all order 0.
  {
    const BruteDomain b({{0, 0}, {2, 0}, {2, 2}, {0, 2}, {1, 1}});
    ASSERT_EQ(b.triangulations().size(), 1u);
    EXPECT_EQ(b.triangulations()[0].size(), 4u);
    EXPECT_EQ(b.lowest_order(), 0);
    EXPECT_EQ(b.max_order(0), 0);
    EXPECT_EQ(b.outer_edges().size(), 4u);
  }
  // 4 cocircular points: both diagonals, both order 0.
  {
    const BruteDomain b({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
    ASSERT_EQ(b.triangulations().size(), 2u);
    EXPECT_EQ(b.max_order(0), 0);
    EXPECT_EQ(b.max_order(1), 0);
  }
  // A non-cocircular convex quadrilateral: one diagonal order 0, the other order 1.
  {
    const BruteDomain b({{0, 0}, {4, 0}, {4, 1}, {0, 1.5}});
    ASSERT_EQ(b.triangulations().size(), 2u);
    EXPECT_EQ(std::min(b.max_order(0), b.max_order(1)), 0);
    EXPECT_EQ(std::max(b.max_order(0), b.max_order(1)), 1);
    EXPECT_FALSE(b.optimum(reference_measure("min-weight"), 0).optimal_count > 1);
    EXPECT_EQ(b.optimum(reference_measure("min-weight"), 0).order_k_count, 1u);
    EXPECT_EQ(b.optimum(reference_measure("min-weight"), 1).order_k_count, 2u);
  }
  // Convex position (points on a parabola, input order shuffled): Catalan numbers.
  {
    const std::size_t catalan[] = {1, 1, 2, 5, 14, 42, 132, 429};
    for (std::size_t n = 3; n <= 9; ++n) {
      std::vector<Point2> p;
      for (std::size_t i = 0; i < n; ++i) {
        const double x = double((i * 11) % n);
        p.push_back({x, x * x});
      }
      const BruteDomain b(p);
      EXPECT_EQ(b.triangulations().size(), catalan[n - 2]) << n;
      // As a polygon (its hull, counter-clockwise by x), the same.
      std::vector<int> hull(n);
      for (std::size_t i = 0; i < n; ++i) hull[(i * 11) % n] = static_cast<int>(i);
      const BruteDomain bp(p, hull);
      EXPECT_EQ(bp.triangulations().size(), catalan[n - 2]) << n;
    }
  }
  // Collinear hull points: {(0,0), (1,0), (2,0), (1,1)} has one triangulation; min-weight
  // counts the 4 hull edges and the inner edge once each.
  {
    const BruteDomain b({{0, 0}, {1, 0}, {2, 0}, {1, 1}});
    ASSERT_EQ(b.triangulations().size(), 1u);
    EXPECT_EQ(b.outer_edges().size(), 4u);
    const DomainOptimum o = b.optimum(reference_measure("min-weight"), 0);
    ASSERT_TRUE(o.found);
    EXPECT_NEAR(o.value, 3 + 2 * std::sqrt(2.0), 1e-12);
  }
  // Square with an off-centre point: the fan, or one diagonal plus 3 edges to the point.
  {
    const std::vector<Point2> p = {{0, 0}, {4, 0}, {4, 4}, {0, 4}, {1, 2}};
    EXPECT_EQ(BruteDomain(p).triangulations().size(), 3u);
    EXPECT_EQ(BruteDomain(p, {0, 1, 2, 3}).triangulations().size(), 3u);
    EXPECT_EQ(BruteDomain(p, {3, 2, 1, 0}).triangulations().size(), 3u);  // clockwise given
  }
  // Triangle with a point inside: the fan only.
  EXPECT_EQ(BruteDomain({{0, 0}, {4, 0}, {0, 4}, {1, 1}}, {0, 1, 2}).triangulations().size(), 1u);
  // Dart (reflex vertex 1) with a point in the left half: with diagonal 1-3 (one way), or
  // with the edge from the point to vertex 2 crossing it (one way).
  {
    const std::vector<Point2> p = {{0, 0}, {2, 1}, {4, 0}, {2, 4}, {1.5, 2}};
    const BruteDomain b(p, {0, 1, 2, 3});
    ASSERT_EQ(b.triangulations().size(), 2u);
    for (const auto& t : b.triangulations()) {
      EXPECT_EQ(t.size(), 4u);
      EXPECT_FALSE(has_edge(t, 0, 2));  // outside the polygon
    }
    // The point set (the triangle 0, 2, 3 with 1 and 4 inside): 5 triangles, edge 1-4 always.
    const BruteDomain all(p);
    for (const auto& t : all.triangulations()) {
      EXPECT_EQ(t.size(), 5u);
      EXPECT_TRUE(has_edge(t, 1, 4));
    }
  }
  // Square with a horizontal interior segment: every triangulation uses it, and they are
  // exactly the triangulations without the segment that contain its edge.
  {
    const std::vector<Point2> p = {{0, 0}, {4, 0}, {4, 4}, {0, 4}, {1, 2}, {3, 2.5}};
    const BruteDomain with(p, {0, 1, 2, 3}, {{4, 5}});
    const BruteDomain without(p, {0, 1, 2, 3});
    std::set<Key> a, b;
    for (const auto& t : with.triangulations()) {
      EXPECT_TRUE(has_edge(t, 4, 5));
      EXPECT_EQ(t.size(), 6u);
      a.insert(key_of(t));
    }
    for (const auto& t : without.triangulations())
      if (has_edge(t, 4, 5)) b.insert(key_of(t));
    EXPECT_TRUE(a == b) << a.size() << " vs " << b.size();
    EXPECT_GT(without.triangulations().size(), with.triangulations().size());
  }
  // Bad inputs.
  EXPECT_THROW(BruteDomain({{0, 0}, {1, 1}, {2, 2}}), std::invalid_argument);
  EXPECT_THROW(BruteDomain({{0, 0}, {1, 0}, {0, 1}, {5, 5}}, {0, 1, 2}), std::invalid_argument);
  EXPECT_THROW(BruteDomain({{0, 0}, {4, 0}, {0, 4}, {1, 1}, {2, 1}, {1.5, 1}}, {0, 1, 2}, {{3, 4}}),
               std::invalid_argument);
}

TEST(DomainReferenceTest, AgreesWithOtherReferences) {
  std::size_t checked = 0;
  for (std::uint64_t seed = 0; seed < 60; ++seed) {
    // Point sets: the number of order-k triangulations of brute_order_k, for every k.
    const std::size_t n = 4 + seed % 5;  // 4..8
    const auto p =
        seed % 2 ? hodt::random_points(n, 300 + seed) : grid_points(n, 3 + seed % 2, seed);
    if (all_collinear(p)) continue;
    const BruteDomain b(p);
    const auto all = hodt::reference::brute_order_k_all(p, static_cast<int>(n) - 3);
    for (int k = 0; k <= static_cast<int>(n) - 3; ++k) {
      std::size_t count = 0;
      for (std::size_t i = 0; i < b.triangulations().size(); ++i) count += b.max_order(i) <= k;
      EXPECT_EQ(count, all[static_cast<std::size_t>(k)].triangulation_count)
          << "k=" << k << " " << domain_as_code(p, {}, {});
    }
    // Simple polygons: the same triangulations as BrutePolygon.
    const auto poly = seed % 2 ? hodt::random_simple_polygon(n + 1, 700 + seed)
                               : hodt::random_grid_polygon(n + 1, 4, 700 + seed);
    std::vector<int> bnd(poly.size());
    for (std::size_t i = 0; i < poly.size(); ++i) bnd[i] = static_cast<int>(i);
    const BruteDomain bd(poly, bnd);
    const hodt::reference::BrutePolygon bp(poly);
    std::set<Key> a, c;
    for (const auto& t : bd.triangulations()) a.insert(key_of(t));
    for (const auto& t : bp.triangulations()) c.insert(key_of(t));
    EXPECT_TRUE(a == c) << a.size() << " vs " << c.size() << " "
                        << hodt::reference::polygon_as_code(poly);
    EXPECT_EQ(bd.lowest_order(), bp.lowest_order());
    ++checked;
  }
  EXPECT_GT(checked, 40u);
}

TEST(DomainReferenceTest, HullPolygonEqualsPointSet) {
  // A point set whose hull has no collinear points, as the polygon of its hull with the other
  // points inside: the same triangulations.
  std::size_t checked = 0;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    const auto p = hodt::random_points(5 + seed % 4, 900 + seed);
    const BruteDomain b(p);
    // outer_edges are not in cycle order: walk them.
    std::map<int, int> next;
    for (const auto& e : b.outer_edges()) next[e[0]] = e[1];
    std::vector<int> hull(1, b.outer_edges()[0][0]);
    while (next[hull.back()] != hull[0]) hull.push_back(next[hull.back()]);
    if (hull.size() == p.size()) continue;
    const BruteDomain bp(p, hull);
    std::set<Key> x, y;
    for (const auto& t : b.triangulations()) x.insert(key_of(t));
    for (const auto& t : bp.triangulations()) y.insert(key_of(t));
    EXPECT_TRUE(x == y) << x.size() << " vs " << y.size() << " " << domain_as_code(p, hull, {});
    for (const auto& rm : reference_measures())
      for (int k = 0; k <= 2; ++k) {
        const auto o1 = b.optimum(rm, k), o2 = bp.optimum(rm, k);
        EXPECT_EQ(o1.found, o2.found);
        EXPECT_TRUE(close(o1.value, o2.value)) << rm.name;
      }
    ++checked;
  }
  EXPECT_GT(checked, 20u);
}

TEST(DomainReferenceTest, SegmentsFilterTriangulations) {
  std::size_t checked = 0;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    const auto poly = hodt::random_grid_polygon(4 + seed % 3, 4, 40 + seed);
    const auto in =
        polygon_with_points("", poly, half_grid_pool(4, seed), 2 + seed % 2, 1 + seed % 2);
    if (!in) continue;
    const BruteDomain with(in->points, in->boundary, in->segments);
    const BruteDomain without(in->points, in->boundary);
    std::set<Key> a, b;
    for (const auto& t : with.triangulations()) a.insert(key_of(t));
    for (const auto& t : without.triangulations()) {
      bool all = true;
      for (const auto& s : in->segments) all = all && has_edge(t, s[0], s[1]);
      if (all) b.insert(key_of(t));
    }
    EXPECT_EQ(a.size(), b.size()) << code_of(*in);
    EXPECT_TRUE(a == b) << code_of(*in);
    ++checked;
  }
  EXPECT_GT(checked, 20u);
}

TEST(DomainReferenceTest, MeasureNamesMatch) {
  std::vector<std::string> names;
  for (const auto& m : reference_measures()) names.push_back(m.name);
  EXPECT_EQ(names, hodt::decomposable_measure_names());
}

// ---------------------------------------------------------------------------------------------
// solve_domain against the reference.

TEST(DomainCompareTest, RandomPointSets) {
  Timer timer;
  std::vector<Failure> fails;
  Coverage cov;
  for (std::uint64_t seed = 0; seed < 600; ++seed) {
    const std::size_t n = 4 + seed % 6;  // 4..9
    Input in{"random_points(" + std::to_string(n) + ", " + std::to_string(5000 + seed) + ")",
             hodt::random_points(n, 5000 + seed),
             {},
             {}};
    compare_domain(in, fails, cov);
  }
  report("random point sets", fails, cov, timer.seconds());
  EXPECT_EQ(cov.max_n, 9u);
  EXPECT_EQ(cov.not_found, 0u);
  EXPECT_GT(cov.interior_cases, cov.cases / 2);
  EXPECT_GT(cov.multi_region, cov.cases / 4) << "fixed edges should split point sets into regions";
}

TEST(DomainCompareTest, GridPointSets) {
  Timer timer;
  std::vector<Failure> fails;
  Coverage cov;
  for (std::uint64_t seed = 0; seed < 400; ++seed) {
    const std::size_t g = 3 + seed % 2;  // 3x3 and 4x4 grids
    const std::size_t n = std::min<std::size_t>(4 + (seed / 2) % 6, g * g);
    auto p = grid_points(n, g, seed);
    if (all_collinear(p)) continue;
    Input in{"grid_points(" + std::to_string(n) + ", " + std::to_string(g) + ", " +
                 std::to_string(seed) + ")",
             std::move(p),
             {},
             {}};
    compare_domain(in, fails, cov);
  }
  report("grid point sets", fails, cov, timer.seconds());
  EXPECT_EQ(cov.max_n, 9u);
  EXPECT_GT(cov.multi_optimal, cov.cases / 10) << "grid points should have tied optima";
  EXPECT_GT(cov.interior_cases, cov.cases / 4);
}

TEST(DomainCompareTest, CirclePointSets) {
  Timer timer;
  std::vector<Failure> fails;
  Coverage cov;
  // The 12 integer points of the circle of radius 5 about the origin.
  const std::vector<Point2> circle = {{5, 0},  {4, 3},   {3, 4},   {0, 5},  {-3, 4}, {-4, 3},
                                      {-5, 0}, {-4, -3}, {-3, -4}, {0, -5}, {3, -4}, {4, -3}};
  const std::vector<Point2> inner = {{0, 0}, {1, 1}, {-2, 1}, {1, -3}};
  for (std::uint64_t seed = 0; seed < 150; ++seed) {
    std::mt19937_64 rng(seed);
    std::vector<Point2> c = circle;
    for (std::size_t i = c.size(); i > 1; --i) std::swap(c[i - 1], c[rng() % i]);
    const std::size_t on = 4 + seed % 5;          // 4..8 on the circle
    const std::size_t in_count = (seed / 5) % 3;  // 0..2 inside
    std::vector<Point2> p(c.begin(), c.begin() + static_cast<long>(on));
    for (std::size_t i = 0; i < in_count && p.size() < 9; ++i)
      p.push_back(inner[(seed + i) % inner.size()]);
    Input in{"circle points (seed " + std::to_string(seed) + ")", p, {}, {}};
    compare_domain(in, fails, cov);
  }
  report("circle point sets", fails, cov, timer.seconds());
  EXPECT_GT(cov.multi_optimal, cov.cases / 5);
  EXPECT_GT(cov.interior_cases, cov.cases / 3);
}

TEST(DomainCompareTest, PointSetsWithFewFixedEdges) {
  // Many points inside few hull points, or cocircular hull points (whose chords are all order
  // 0) around points spread inside: regions with several components inside.
  Timer timer;
  std::vector<Failure> fails;
  Coverage cov;
  const std::vector<Point2> circle = {{5, 0},  {4, 3},   {3, 4},   {0, 5},  {-3, 4}, {-4, 3},
                                      {-5, 0}, {-4, -3}, {-3, -4}, {0, -5}, {3, -4}, {4, -3}};
  const std::vector<Point2> inner = {{0, 0},   {2, 2}, {-2, 2}, {2, -2},
                                     {-2, -2}, {0, 3}, {3, 0},  {-3, 0}};
  for (std::uint64_t seed = 0; seed < 160; ++seed) {
    std::vector<Point2> p;
    std::string label;
    std::mt19937_64 rng(seed);
    if (seed % 2) {
      const std::size_t m = 3 + seed % 5;  // 3..7 inside a triangle, n = 6..10
      p = {{0, 0}, {1, 0}, {0.5, 1}};
      for (const auto& q : hodt::random_points(64, 12000 + seed)) {
        if (p.size() >= 3 + m) break;
        if (hodt::reference::exact_point_in_polygon({{0, 0}, {1, 0}, {0.5, 1}}, q) == 1)
          p.push_back(q);
      }
      label = "triangle + " + std::to_string(p.size() - 3) + " of random_points(64, " +
              std::to_string(12000 + seed) + ")";
    } else {
      std::vector<Point2> c = circle, in = inner;
      for (std::size_t i = c.size(); i > 1; --i) std::swap(c[i - 1], c[rng() % i]);
      for (std::size_t i = in.size(); i > 1; --i) std::swap(in[i - 1], in[rng() % i]);
      const std::size_t on = 5 + (seed / 2) % 3, m = 3 + (seed / 6) % 3;  // n <= 10
      p.assign(c.begin(), c.begin() + static_cast<long>(on));
      for (std::size_t i = 0; i < m && p.size() < 10; ++i) p.push_back(in[i]);
      label = "circle points + inner points (seed " + std::to_string(seed) + ")";
    }
    compare_domain(Input{label, p, {}, {}}, fails, cov);
  }
  report("point sets with few fixed edges", fails, cov, timer.seconds());
  EXPECT_EQ(cov.max_n, 10u);
  EXPECT_GE(cov.max_components, 3u);
}

TEST(DomainCompareTest, RandomPolygonsWithPoints) {
  Timer timer;
  std::vector<Failure> fails;
  Coverage cov;
  for (std::uint64_t seed = 0; seed < 500; ++seed) {
    const std::size_t h = 4 + seed % 4;        // 4..7 polygon vertices
    const std::size_t m = 1 + (seed / 4) % 3;  // 1..3 points inside
    const auto poly = hodt::random_simple_polygon(h, 2000 + seed);
    const auto in = polygon_with_points("random_simple_polygon(" + std::to_string(h) + ", " +
                                            std::to_string(2000 + seed) + ") + " +
                                            std::to_string(m) + " points",
                                        poly, hodt::random_points(64, 9000 + seed), m, 0);
    if (in) compare_domain(*in, fails, cov);
  }
  report("random polygons with points", fails, cov, timer.seconds());
  EXPECT_GT(cov.inputs, 400u);
  EXPECT_EQ(cov.max_n, 10u);
  EXPECT_GT(cov.not_found, cov.cases / 50) << "too few domains without an order-k triangulation";
  EXPECT_GT(cov.found, cov.cases / 3);
}

TEST(DomainCompareTest, GridPolygonsWithPoints) {
  Timer timer;
  std::vector<Failure> fails;
  Coverage cov;
  for (std::uint64_t seed = 0; seed < 400; ++seed) {
    const std::size_t g = 3 + seed % 3;  // 3..5
    const std::size_t h = std::min<std::size_t>(4 + (seed / 3) % 4, g * g);
    const std::size_t m = 1 + (seed / 12) % 3;
    const auto poly = hodt::random_grid_polygon(h, g, seed);
    const auto in = polygon_with_points("random_grid_polygon(" + std::to_string(h) + ", " +
                                            std::to_string(g) + ", " + std::to_string(seed) +
                                            ") + " + std::to_string(m) + " half-grid points",
                                        poly, half_grid_pool(g, 77 + seed), m, 0);
    if (in) compare_domain(*in, fails, cov);
  }
  report("grid polygons with points", fails, cov, timer.seconds());
  EXPECT_GT(cov.inputs, 300u);
  EXPECT_GT(cov.multi_optimal, 0u);
  EXPECT_GT(cov.not_found, 0u);
}

TEST(DomainCompareTest, PolygonsWithSegments) {
  Timer timer;
  std::vector<Failure> fails;
  Coverage cov;
  for (std::uint64_t seed = 0; seed < 240; ++seed) {
    const std::size_t h = 4 + seed % 4;
    const std::size_t m = 2 + (seed / 4) % 2;           // 2 or 3 points inside
    const std::size_t segs = 1 + (seed / 8) % (m - 1);  // 1 segment, or a path of 2 on 3 points
    const std::string tail =
        " + " + std::to_string(m) + " points, " + std::to_string(segs) + " segments";
    std::optional<Input> in;
    if (seed % 2) {
      in = polygon_with_points("random_simple_polygon(" + std::to_string(h) + ", " +
                                   std::to_string(3000 + seed) + ")" + tail,
                               hodt::random_simple_polygon(h, 3000 + seed),
                               hodt::random_points(64, 8000 + seed), m, segs);
    } else {
      const std::size_t g = 4 + seed % 3;
      in = polygon_with_points("random_grid_polygon(" + std::to_string(h) + ", " +
                                   std::to_string(g) + ", " + std::to_string(seed) + ")" + tail,
                               hodt::random_grid_polygon(h, g, seed), half_grid_pool(g, 55 + seed),
                               m, segs);
    }
    if (in) compare_domain(*in, fails, cov);
  }
  report("polygons with segments", fails, cov, timer.seconds());
  EXPECT_GT(cov.inputs, 150u);
  EXPECT_EQ(cov.segment_cases, cov.cases);
  EXPECT_GT(cov.tree_cases, 0u);
  EXPECT_GT(cov.found, cov.cases / 3);
  EXPECT_GT(cov.not_found, 0u);
}

TEST(DomainCompareTest, HandMadeDomains) {
  std::vector<Failure> fails;
  Coverage cov;
  const std::vector<Input> inputs = {
      {"square with centre", {{0, 0}, {2, 0}, {2, 2}, {0, 2}, {1, 1}}, {}, {}},
      {"cocircular square", {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {}, {}},
      {"collinear hull", {{0, 0}, {1, 0}, {2, 0}, {1, 1}}, {}, {}},
      {"3x3 grid",
       {{0, 0}, {1, 0}, {2, 0}, {0, 1}, {1, 1}, {2, 1}, {0, 2}, {1, 2}, {2, 2}},
       {},
       {}},
      {"square polygon with centre", {{0, 0}, {2, 0}, {2, 2}, {0, 2}, {1, 1}}, {0, 1, 2, 3}, {}},
      {"square polygon, off-centre point",
       {{0, 0}, {4, 0}, {4, 4}, {0, 4}, {1, 2}},
       {0, 1, 2, 3},
       {}},
      {"dart with a point", {{0, 0}, {2, 1}, {4, 0}, {2, 4}, {1.5, 2}}, {0, 1, 2, 3}, {}},
      {"square with a segment",
       {{0, 0}, {4, 0}, {4, 4}, {0, 4}, {1, 2}, {3, 2.5}},
       {0, 1, 2, 3},
       {{4, 5}}},
      {"square with a path of two segments",
       {{0, 0}, {4, 0}, {4, 4}, {0, 4}, {1, 1}, {2, 3}, {3, 1}},
       {0, 1, 2, 3},
       {{4, 5}, {5, 6}}},
      {"L with two points",
       {{0, 0}, {4, 0}, {4, 2}, {2, 2}, {2, 4}, {0, 4}, {1, 1}, {3, 1}},
       {0, 1, 2, 3, 4, 5},
       {}},
      {"L with a segment tree edge",
       {{0, 0}, {4, 0}, {4, 2}, {2, 2}, {2, 4}, {0, 4}, {1, 1}, {1, 3}},
       {0, 1, 2, 3, 4, 5},
       {{6, 7}}},
  };
  for (const auto& in : inputs) compare_domain(in, fails, cov);
  report("hand-made domains", fails, cov, 0);
}

}  // namespace
