// SPDX-License-Identifier: GPL-3.0-or-later
// The non-decomposable polygon solvers (include/hodt/nondecomposable.hpp: min-local-minima,
// min-max-degree, pair measures, complete_polygon) against the independent brute force of
// tests/reference/polygon_nd_reference (every triangulation of BrutePolygon evaluated from the
// contract's definitions, exact on GMP rationals), on seeded random simple polygons with
// n <= 10, Delaunay-peeled polygons and integer-grid polygons (cocircular and collinear
// vertices), with elevations that tie and that do not, for k = 0..4 and k = inf.
//
// Checked per (polygon, z, measure, k): the same found / not found; when not found, the same
// lowest order; when found, the same optimum (exact for counts and degrees, 1e-9 relative for
// real values), and the returned triangulation is one of the brute force's (so: valid), with
// its orders, all <= k, counter-clockwise, and its value as the reference computes it equals
// the optimum; the library's own recomputation (local_minima, max_vertex_degree,
// pair_measure_value, nondecomposable_value) on it equals the reference's. Triangulations may
// differ when optimal values tie.

#include <gmpxx.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "hodt/domain.hpp"
#include "hodt/error.hpp"
#include "hodt/generate.hpp"
#include "hodt/measure.hpp"
#include "hodt/nondecomposable.hpp"
#include "hodt/order_k.hpp"
#include "hodt/solve_polygon.hpp"
#include "hodt/triangulation.hpp"
#include "reference/polygon_brute_force.hpp"
#include "reference/polygon_nd_reference.hpp"
#include "test_util.hpp"

namespace {

using hodt::Point2;
using hodt::reference::BrutePolygon;
using hodt::reference::polygon_as_code;
using hodt::reference::RefCompletion;
using hodt::reference::RefOptimum;
using hodt::reference::RefPairCombine;
using hodt::reference::RefPairMeasure;
using hodt::reference::RefQuad;
using hodt::reference::RefTriangle;
using hodt::reference::RefTriangulation;
namespace ref = hodt::reference;

// ------------------------------------------------------------------------------------------
// Reference-only checks on hand-made polygons (these need nothing from the library's solvers).

RefTriangulation find_with_edge(const BrutePolygon& b, int u, int v) {
  for (const auto& t : b.triangulations())
    if (ref::ref_has_edge(t, u, v)) return t;
  ADD_FAILURE() << "no triangulation with edge " << u << "-" << v;
  return {};
}

TEST(PolygonNdReferenceTest, ConvexQuadrilateralWithHeights) {
  // Square 0 (0,0), 1 (2,0), 2 (2,2), 3 (0,2); z: the diagonal 0-2 low, 1 and 3 high.
  const std::vector<Point2> p = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  const std::vector<double> z = {0, 1, 0, 1};
  const BrutePolygon b(p);
  ASSERT_EQ(b.triangulations().size(), 2u);
  const auto t02 = find_with_edge(b, 0, 2), t13 = find_with_edge(b, 1, 3);
  // Diagonal 0-2: every vertex has a neighbour at most as high (0 and 2 see each other).
  EXPECT_EQ(ref::ref_local_minima(z, t02), std::vector<int>{});
  // Diagonal 1-3: 0 and 2 see only 1 and 3.
  EXPECT_EQ(ref::ref_local_minima(z, t13), (std::vector<int>{0, 2}));
  EXPECT_EQ(ref::ref_max_degree(4, t02), 3);
  EXPECT_EQ(ref::ref_max_degree(4, t13), 3);
  EXPECT_EQ(ref::ref_degrees(4, t02), (std::vector<int>{3, 2, 3, 2}));
  // Convex edges: over 0-2 the plane through 0, 2, 3 has height -1 at 1 (z = 1): not below.
  // Over 1-3 the plane through 1, 3, 0 has height 2 at 2 (z = 0): below.
  EXPECT_EQ(ref::ref_convex_edges(p, z, t02), 0);
  EXPECT_EQ(ref::ref_convex_edges(p, z, t13), 1);
  EXPECT_TRUE(ref::ref_lifted_below(p, z, 1, 3, 0, 2));
  EXPECT_TRUE(ref::ref_lifted_below(p, z, 3, 1, 2, 0));  // symmetric
  EXPECT_FALSE(ref::ref_lifted_below(p, z, 0, 2, 3, 1));
  EXPECT_FALSE(ref::ref_lifted_below(p, z, 2, 0, 1, 3));
  EXPECT_EQ(ref::ref_max_area_ratio(p, t02), 1.0);
  EXPECT_EQ(ref::ref_max_area_ratio(p, t13), 1.0);
  const auto q = ref::ref_interior_quads(t02);
  ASSERT_EQ(q.size(), 1u);
  EXPECT_EQ(q[0].a, 0);
  EXPECT_EQ(q[0].b, 2);
  EXPECT_EQ(q[0].c, 3);  // left of 0->2
  EXPECT_EQ(q[0].d, 1);
  EXPECT_EQ(ref::ref_edges(t02).size(), 5u);

  // Optima: min-local-minima 0 (0-2), max-convex-edges 1 (1-3); both k = 0 (cocircular).
  for (const auto& [name, want] :
       std::vector<std::pair<std::string, double>>{{"min-local-minima", 0},
                                                   {"max-convex-edges", 1},
                                                   {"min-max-degree", 3},
                                                   {"min-max-area-ratio", 1}}) {
    const auto v = ref::ref_all_values(b, [&, name = name](const RefTriangulation& t) {
      return ref::ref_nd_value(name, p, z, t);
    });
    const RefOptimum o = ref::ref_optimum(b, v, ref::ref_nd_maximise(name), 0);
    ASSERT_TRUE(o.found) << name;
    EXPECT_EQ(o.value, want) << name;
    EXPECT_EQ(o.eligible, 2u);
  }
  // Equal heights: nobody is strictly lower than a neighbour; no minimum at all.
  EXPECT_EQ(ref::ref_local_minima({5, 5, 5, 5}, t02), std::vector<int>{});
  // One strictly lowest vertex is a minimum in every triangulation.
  EXPECT_EQ(ref::ref_local_minima({1, 0, 1, 2}, t02), std::vector<int>{1});
  EXPECT_EQ(ref::ref_local_minima({1, 0, 1, 2}, t13), std::vector<int>{1});
}

TEST(PolygonNdReferenceTest, AreaRatio) {
  // 0 (0,0), 1 (3,0), 2 (2,2), 3 (0,1): area 4.
  const std::vector<Point2> p = {{0, 0}, {3, 0}, {2, 2}, {0, 1}};
  const BrutePolygon b(p);
  // 0-2: areas 3 and 1, ratio 3. 1-3: areas 2.5 and 1.5, ratio 5/3.
  EXPECT_EQ(ref::ref_max_area_ratio(p, find_with_edge(b, 0, 2)), 3.0);
  EXPECT_DOUBLE_EQ(ref::ref_max_area_ratio(p, find_with_edge(b, 1, 3)), 5.0 / 3.0);
  // A triangle: no interior edge, value 1.
  const std::vector<Point2> tri = {{0, 0}, {1, 0}, {0, 7}};
  const BrutePolygon bt(tri);
  ASSERT_EQ(bt.triangulations().size(), 1u);
  EXPECT_EQ(ref::ref_max_area_ratio(tri, bt.triangulations()[0]), 1.0);
  EXPECT_EQ(ref::ref_convex_edges(tri, {0, 1, 2}, bt.triangulations()[0]), 0);
  EXPECT_EQ(ref::ref_max_degree(3, bt.triangulations()[0]), 2);
  EXPECT_EQ(ref::ref_local_minima({0, 1, 2}, bt.triangulations()[0]), std::vector<int>{0});
  EXPECT_EQ(ref::ref_local_minima({0, 0, 2}, bt.triangulations()[0]), std::vector<int>{});
}

TEST(PolygonNdReferenceTest, ParaboloidLiftAndPlanes) {
  // z = x^2 + y^2: the lifted d is strictly below the plane through lifted a, b, c exactly when
  // d is strictly inside the circle through a, b, c. Cocircular square: coplanar, no convex
  // edge either way.
  const std::vector<Point2> sq = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const std::vector<double> zsq = {0, 1, 2, 1};
  const BrutePolygon bs(sq);
  for (const auto& t : bs.triangulations()) EXPECT_EQ(ref::ref_convex_edges(sq, zsq, t), 0);
  // Non-cocircular convex quad: the Delaunay diagonal (order 0) has no convex edge, the other
  // diagonal (order 1) has one.
  const std::vector<Point2> p = {{0, 0}, {4, 0}, {4, 1}, {0, 3}};
  std::vector<double> z;
  for (const auto& v : p) z.push_back(v.x * v.x + v.y * v.y);
  const BrutePolygon b(p);
  ASSERT_EQ(b.triangulations().size(), 2u);
  for (const auto& t : b.triangulations())
    EXPECT_EQ(ref::ref_convex_edges(p, z, t), ref::ref_max_order(t) == 0 ? 0 : 1);
  // A plane z = 2x - y + 1: every lifted quad is flat, no convex edge, ever.
  const std::vector<Point2> g = {{0, 0}, {3, 0}, {3, 2}, {2, 1}, {1, 3}, {0, 2}};
  std::vector<double> zg;
  for (const auto& v : g) zg.push_back(2 * v.x - v.y + 1);
  const BrutePolygon bg(g);
  for (const auto& t : bg.triangulations()) EXPECT_EQ(ref::ref_convex_edges(g, zg, t), 0);
  // A tiny dent below the plane is seen exactly: lower vertex 3 by 2^-40. An edge whose far
  // corner is 3 becomes convex (3 lies below the plane through the other three, still flat).
  zg[3] -= std::ldexp(1.0, -40);
  bool some = false;
  for (const auto& t : bg.triangulations()) {
    const int c = ref::ref_convex_edges(g, zg, t);
    int far3 = 0;
    for (const auto& q : ref::ref_interior_quads(t)) far3 += q.c == 3 || q.d == 3;
    EXPECT_GE(c, far3);
    EXPECT_LE(c, static_cast<int>(g.size()) - 3);
    some = some || c > 0;
  }
  EXPECT_TRUE(some);
  // Raised instead: those edges are not convex.
  zg[3] += std::ldexp(1.0, -39);
  for (const auto& t : bg.triangulations())
    for (const auto& q : ref::ref_interior_quads(t))
      if (q.c == 3) {
        EXPECT_FALSE(ref::ref_lifted_below(g, zg, q.a, q.b, q.c, q.d));
      }
}

TEST(PolygonNdReferenceTest, CompletionForcedAndImpossible) {
  // Dart: 1 is reflex; 1-3 is the only diagonal, 0-2 passes outside.
  const std::vector<Point2> dart = {{0, 0}, {2, 1}, {4, 0}, {2, 3}};
  const BrutePolygon bd(dart);
  ASSERT_EQ(bd.triangulations().size(), 1u);
  RefCompletion c = ref::ref_completion(bd, {});
  EXPECT_TRUE(c.found);
  EXPECT_EQ(c.order, bd.lowest_order());
  c = ref::ref_completion(bd, {{3, 1}});
  EXPECT_TRUE(c.found);
  EXPECT_EQ(c.count, 1u);
  c = ref::ref_completion(bd, {{0, 2}});
  EXPECT_FALSE(c.found);
  EXPECT_EQ(c.not_diagonal, std::vector<int>{0});
  EXPECT_TRUE(c.crossing.empty());

  // Convex hexagon on a circle-free layout: a fan at 0 is forced by 0-2, 0-3, 0-4.
  const std::vector<Point2> hex = {{0, 0}, {4, 0}, {6, 2}, {5, 5}, {1, 6}, {-2, 3}};
  const BrutePolygon bh(hex);
  ASSERT_EQ(bh.triangulations().size(), 14u);
  c = ref::ref_completion(bh, {{0, 2}, {3, 0}, {0, 4}});
  ASSERT_TRUE(c.found);
  EXPECT_EQ(c.count, 1u);
  EXPECT_EQ(c.order, ref::ref_max_order(bh.triangulations()[c.best]));
  for (auto [u, v] : std::vector<std::pair<int, int>>{{0, 2}, {0, 3}, {0, 4}})
    EXPECT_TRUE(ref::ref_has_edge(bh.triangulations()[c.best], u, v));
  // One diagonal: its completion's order is the lowest order of the triangulations with it.
  c = ref::ref_completion(bh, {{1, 4}});
  ASSERT_TRUE(c.found);
  int lo = 1 << 30;
  std::size_t cnt = 0;
  for (const auto& t : bh.triangulations())
    if (ref::ref_has_edge(t, 1, 4)) lo = std::min(lo, ref::ref_max_order(t)), ++cnt;
  EXPECT_EQ(c.order, lo);
  EXPECT_EQ(c.count, cnt);
  EXPECT_EQ(cnt, 4u);  // 2 x 2 (two quadrilaterals)
  EXPECT_GE(c.order, bh.lowest_order());
  // Crossing: 0-3 and 1-4 (positions 1 and 2); 0-2 is compatible with both.
  c = ref::ref_completion(bh, {{0, 2}, {0, 3}, {2, 5}});
  EXPECT_FALSE(c.found);
  EXPECT_TRUE(c.not_diagonal.empty());
  ASSERT_EQ(c.crossing.size(), 1u);
  EXPECT_EQ(c.crossing[0], (std::array<int, 2>{1, 2}));
  // 1-4 crosses both 0-2 and 0-3.
  c = ref::ref_completion(bh, {{0, 2}, {0, 3}, {4, 1}});
  EXPECT_FALSE(c.found);
  EXPECT_EQ(c.crossing, (std::vector<std::array<int, 2>>{{0, 2}, {1, 2}}));
  // A polygon edge is no diagonal to the reference (the library rejects it as input).
  c = ref::ref_completion(bh, {{0, 1}});
  EXPECT_FALSE(c.found);
  EXPECT_EQ(c.not_diagonal, std::vector<int>{0});
}

TEST(PolygonNdReferenceTest, PairValueCombines) {
  const std::vector<Point2> hex = {{0, 0}, {4, 0}, {6, 2}, {5, 5}, {1, 6}, {-2, 3}};
  const BrutePolygon b(hex);
  RefPairMeasure one{
      "count", RefPairCombine::Sum, false, 7,
      [](const std::vector<Point2>&, const std::vector<double>&, const RefQuad&) { return 1.0; }};
  RefPairMeasure idx{"maxidx", RefPairCombine::Max, false, 7,
                     [](const std::vector<Point2>&, const std::vector<double>&, const RefQuad& q) {
                       return double(std::max(q.a, q.b));
                     }};
  for (const auto& t : b.triangulations()) {
    EXPECT_EQ(ref::ref_pair_value(one, hex, {}, t), 3.0);  // n - 3 interior edges
    EXPECT_EQ(ref::ref_interior_quads(t).size(), 3u);
    EXPECT_EQ(ref::ref_edges(t).size(), 9u);  // 2n - 3
    int sum = 0;
    for (int d : ref::ref_degrees(6, t)) sum += d;
    EXPECT_EQ(sum, 18);
    EXPECT_GE(ref::ref_pair_value(idx, hex, {}, t), 2.0);
  }
  const std::vector<Point2> tri = {{0, 0}, {1, 0}, {0, 1}};
  EXPECT_EQ(ref::ref_pair_value(one, tri, {}, BrutePolygon(tri).triangulations()[0]), 7.0);
}

// ------------------------------------------------------------------------------------------
// Comparison with the library.

using Key = std::vector<std::array<int, 3>>;

/// Seed counts times HODT_ND_COMPARE_SCALE (default 1; larger for a long bug hunt).
std::uint64_t scaled(std::uint64_t count) {
  static const std::uint64_t s = [] {
    const char* e = std::getenv("HODT_ND_COMPARE_SCALE");
    const long v = e ? std::atol(e) : 1;
    return static_cast<std::uint64_t>(v > 0 ? v : 1);
  }();
  return count * s;
}

Key key_of(std::vector<std::array<int, 3>> t) {
  for (auto& x : t) std::sort(x.begin(), x.end());
  std::sort(t.begin(), t.end());
  return t;
}
Key key_of(const RefTriangulation& t) {
  std::vector<std::array<int, 3>> w;
  for (const auto& x : t) w.push_back({x.a, x.b, x.c});
  return key_of(w);
}

bool close(double a, double b) {
  return std::fabs(a - b) <= 1e-9 * std::max({1.0, std::fabs(a), std::fabs(b)});
}

/// What the inputs exercised (so that a generator change cannot make the test vacuous).
struct Coverage {
  std::size_t cases = 0, found = 0, not_found = 0, ties = 0, other_optimum = 0, max_n = 0;
  std::size_t z_ties = 0;  ///< (polygon, z) inputs with two equal elevations
  std::size_t inputs = 0;
  std::map<std::string, std::set<double>> values;  ///< distinct optima per measure
};

struct Failure {
  std::size_t n;
  std::string text;
};

std::string z_as_code(const std::vector<double>& z) {
  std::string s = "{";
  char buf[64];
  for (std::size_t i = 0; i < z.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%s%a", i ? ", " : "", z[i]);
    s += buf;
  }
  return s + "}";
}

using hodt::test::describe;

std::string describe(const RefTriangulation& t) {
  std::ostringstream s;
  for (const auto& x : t) s << " (" << x.a << "," << x.b << "," << x.c << ")o" << x.order;
  return s.str();
}

std::string describe(const BrutePolygon& b, const RefOptimum& r) {
  std::ostringstream s;
  s.precision(17);
  if (!r.found) {
    s << "none, lowest order " << r.lowest_order;
  } else {
    s << "value " << r.value << " (" << r.optimal_count << " optimal of " << r.eligible
      << "), triangles" << describe(b.triangulations()[r.best]);
  }
  return s.str();
}

/// One input: a polygon and its elevations (maybe empty).
struct Input {
  std::vector<Point2> p;
  std::vector<double> z;
  std::string label;
};

/// Everything built once per input.
struct Prepared {
  Input in;
  BrutePolygon brute;
  std::map<Key, std::size_t> index;
  hodt::Domain domain;
  hodt::OrderK ok4, okinf;

  explicit Prepared(const Input& i)
      : in(i),
        brute(i.p),
        domain(hodt::Domain::polygon(i.p, i.z)),
        ok4(i.p, 4),
        okinf(i.p, std::max(0, static_cast<int>(i.p.size()) - 3)) {
    for (std::size_t t = 0; t < brute.triangulations().size(); ++t)
      index.emplace(key_of(brute.triangulations()[t]), t);
  }
  int n() const { return static_cast<int>(in.p.size()); }
};

/// Checks the triangles of a library triangulation against the brute force: one of its
/// triangulations, counter-clockwise, with its orders, max_order right. Returns the index in
/// triangulations() or an explanation.
std::optional<std::size_t> check_triangulation(const Prepared& pr, const hodt::Triangulation& t,
                                               std::string& why) {
  const auto it = pr.index.find(key_of(t.triangles));
  if (it == pr.index.end()) {
    why = "returned triangles are not a triangulation of the polygon";
    return std::nullopt;
  }
  const auto& bt = pr.brute.triangulations()[it->second];
  const auto& p = pr.in.p;
  if (t.orders.size() != t.triangles.size()) {
    why = "orders missing";
    return std::nullopt;
  }
  for (std::size_t i = 0; i < t.triangles.size(); ++i) {
    const auto& x = t.triangles[i];
    const mpq_class cr = (mpq_class(p[x[1]].x) - p[x[0]].x) * (mpq_class(p[x[2]].y) - p[x[0]].y) -
                         (mpq_class(p[x[1]].y) - p[x[0]].y) * (mpq_class(p[x[2]].x) - p[x[0]].x);
    if (sgn(cr) <= 0) {
      why = "triangle not counter-clockwise";
      return std::nullopt;
    }
    for (const auto& y : bt) {
      std::array<int, 3> a{y.a, y.b, y.c}, b = x;
      std::sort(a.begin(), a.end());
      std::sort(b.begin(), b.end());
      if (a == b && t.orders[i] != y.order) {
        why = "triangle order differs";
        return std::nullopt;
      }
    }
  }
  if (t.max_order != ref::ref_max_order(bt)) {
    why = "max_order differs";
    return std::nullopt;
  }
  return it->second;
}

/// What a solver is compared with: the reference evaluator and the library's recomputations.
struct Subject {
  std::string name;
  bool exact;  ///< integer values: compare exactly
  bool maximise;
  std::function<double(const RefTriangulation&)> ref_value;
  std::function<hodt::SolveResult(const hodt::OrderK&, int)> solve;
  /// The same with find_lowest_order = false (may be empty).
  std::function<hodt::SolveResult(const hodt::OrderK&, int)> solve_no_lowest;
  /// The library's recomputations on a triangulation, each compared with ref_value (or the
  /// extra check returning an explanation when it disagrees).
  std::function<std::string(const hodt::Triangulation&, const RefTriangulation&)> recompute;
};

void compare_subject(const Prepared& pr, const Subject& s, const std::vector<double>& values,
                     std::vector<Failure>& fails, Coverage& cov, std::uint64_t salt) {
  const int n = pr.n();
  for (int kk = 0; kk <= 5; ++kk) {
    const std::optional<int> k = kk <= 4 ? std::optional<int>(kk) : std::nullopt;
    // k = inf: k = n - 3 or larger, on an OrderK with max_k = n - 3.
    const int kpass = k ? *k : std::max(0, n - 3) + static_cast<int>((salt + kk) % 3);
    const hodt::OrderK& ok = k ? pr.ok4 : pr.okinf;
    const RefOptimum want = ref::ref_optimum(pr.brute, values, s.maximise, k);
    ++cov.cases;
    ++(want.found ? cov.found : cov.not_found);
    if (want.found) {
      cov.values[s.name].insert(want.value);
      if (want.optimal_count > 1) ++cov.ties;
    }
    hodt::SolveResult got;
    std::string why;
    try {
      got = s.solve(ok, kpass);
    } catch (const std::exception& e) {
      why = std::string("threw: ") + e.what();
    }
    const auto same = [&](double a, double b) { return s.exact ? a == b : close(a, b); };
    if (why.empty()) {
      if (got.found != want.found) {
        why = "found differs";
      } else if (!got.found) {
        if (!got.lowest_order || *got.lowest_order != want.lowest_order)
          why = "lowest order differs";
        if (why.empty() && s.solve_no_lowest) {
          const hodt::SolveResult q = s.solve_no_lowest(ok, kpass);
          if (q.found || q.lowest_order)
            why = "find_lowest_order = false: found or lowest order set";
        }
      } else if (!same(got.value, want.value)) {
        why = "value differs";
      } else if (const auto ti = check_triangulation(pr, got.triangulation, why)) {
        const auto& bt = pr.brute.triangulations()[*ti];
        const double v = s.ref_value(bt);
        if (*ti != want.best && key_of(bt) != key_of(pr.brute.triangulations()[want.best]))
          ++cov.other_optimum;
        if (k && ref::ref_max_order(bt) > *k)
          why = "returned triangulation has order " + std::to_string(ref::ref_max_order(bt));
        else if (v != want.value && !(s.exact ? false : close(v, want.value)))
          why = "returned triangulation is not optimal (reference value " + std::to_string(v) + ")";
        else if (!same(v, got.value))
          why = "value is not the returned triangulation's";
        else
          why = s.recompute(got.triangulation, bt);
      }
    }
    if (!why.empty()) {
      std::ostringstream o;
      o.precision(17);
      o << pr.in.label << " n=" << n << " measure " << s.name
        << " k=" << (k ? std::to_string(*k) : "inf (passed " + std::to_string(kpass) + ")") << ": "
        << why << "\n  polygon: " << polygon_as_code(pr.in.p) << "\n  z: " << z_as_code(pr.in.z)
        << "\n  solver:    " << describe(got) << "\n  reference: " << describe(pr.brute, want);
      fails.push_back({static_cast<std::size_t>(n), o.str()});
    }
  }
}

// ---- custom pair measures: one cost function, seen by the library and by the reference ----

using Cost = std::function<double(const std::vector<Point2>&, const std::vector<double>&, int, int,
                                  int, int)>;

struct Custom {
  hodt::PairMeasure lib;
  RefPairMeasure refm;
};

Custom make_custom(const std::string& name, hodt::Combine c, hodt::Sense s, bool needs_z,
                   double no_edge, Cost cost) {
  Custom r;
  r.lib.name = name;
  r.lib.combine = c;
  r.lib.sense = s;
  r.lib.needs_z = needs_z;
  r.lib.no_edge_value = no_edge;
  r.lib.cost = [cost](const hodt::QuadView& q) {
    static const std::vector<double> none;
    return cost(*q.points, q.z ? *q.z : none, q.a, q.b, q.c, q.d);
  };
  r.refm.name = name;
  r.refm.combine = c == hodt::Combine::Sum   ? RefPairCombine::Sum
                   : c == hodt::Combine::Max ? RefPairCombine::Max
                                             : RefPairCombine::Min;
  r.refm.maximise = s == hodt::Sense::Maximize;
  r.refm.no_edge_value = no_edge;
  r.refm.cost = [cost](const std::vector<Point2>& p, const std::vector<double>& z,
                       const RefQuad& q) { return cost(p, z, q.a, q.b, q.c, q.d); };
  return r;
}

bool obtuse(const std::vector<Point2>& p, int a, int b, int c) {
  const int v[3] = {a, b, c};
  for (int i = 0; i < 3; ++i) {
    const Point2 &o = p[v[i]], &u = p[v[(i + 1) % 3]], &w = p[v[(i + 2) % 3]];
    // Exact: the sign of the dot product.
    const mpq_class d = (mpq_class(u.x) - o.x) * (mpq_class(w.x) - o.x) +
                        (mpq_class(u.y) - o.y) * (mpq_class(w.y) - o.y);
    if (sgn(d) < 0) return true;
  }
  return false;
}

double dist(const Point2& u, const Point2& v) {
  return std::hypot(u.x - v.x, u.y - v.y);
}

/// Area of a triangle computed from its corners in ascending index order (so the same
/// triangle always gives the same double).
double canon_area(const std::vector<Point2>& p, int a, int b, int c) {
  int v[3] = {a, b, c};
  std::sort(v, v + 3);
  const Point2 &x = p[v[0]], &y = p[v[1]], &w = p[v[2]];
  return std::fabs((y.x - x.x) * (w.y - x.y) - (y.y - x.y) * (w.x - x.x)) / 2;
}

int orient_q(const Point2& a, const Point2& b, const Point2& c) {
  return sgn((mpq_class(b.x) - a.x) * (mpq_class(c.y) - a.y) -
             (mpq_class(b.y) - a.y) * (mpq_class(c.x) - a.x));
}

const std::vector<Custom>& customs() {
  static const std::vector<Custom> c = {
      // Count of interior edges whose two triangles are both obtuse (maximise).
      make_custom("max-both-obtuse", hodt::Combine::Sum, hodt::Sense::Maximize, false, 0,
                  [](const std::vector<Point2>& p, const std::vector<double>&, int a, int b, int cc,
                     int d) { return obtuse(p, a, b, cc) && obtuse(p, b, a, d) ? 1.0 : 0.0; }),
      // Largest perimeter of the quadrilateral a c b d (minimise).
      make_custom("min-max-quad-perimeter", hodt::Combine::Max, hodt::Sense::Minimize, false, 0,
                  [](const std::vector<Point2>& p, const std::vector<double>&, int a, int b, int cc,
                     int d) {
                    return (dist(p[a], p[cc]) + dist(p[b], p[d])) +
                           (dist(p[cc], p[b]) + dist(p[d], p[a]));
                  }),
      // Smallest (smaller area / larger area) (maximise); 1 without interior edge.
      make_custom("max-min-area-balance", hodt::Combine::Min, hodt::Sense::Maximize, false, 1,
                  [](const std::vector<Point2>& p, const std::vector<double>&, int a, int b, int cc,
                     int d) {
                    const double s = canon_area(p, a, b, cc), t = canon_area(p, a, b, d);
                    return std::min(s, t) / std::max(s, t);
                  }),
      // Number of interior edges whose quadrilateral is not strictly convex (minimise).
      make_custom("min-reflex-quads", hodt::Combine::Sum, hodt::Sense::Minimize, false, 0,
                  [](const std::vector<Point2>& p, const std::vector<double>&, int a, int b, int cc,
                     int d) {
                    const int s = orient_q(p[cc], p[d], p[a]), t = orient_q(p[cc], p[d], p[b]);
                    return s * t < 0 ? 0.0 : 1.0;
                  }),
      // Number of interior edges whose ends are both strictly lower than both far corners:
      // needs z (maximise).
      make_custom("max-valley-edges", hodt::Combine::Sum, hodt::Sense::Maximize, true, 0,
                  [](const std::vector<Point2>&, const std::vector<double>& z, int a, int b, int cc,
                     int d) { return std::max(z[a], z[b]) < std::min(z[cc], z[d]) ? 1.0 : 0.0; }),
  };
  return c;
}

/// All comparisons for one input.
void compare_input(const Input& in, std::vector<Failure>& fails, Coverage& cov, std::uint64_t salt,
                   bool with_customs = true) {
  const Prepared pr(in);
  cov.max_n = std::max(cov.max_n, in.p.size());
  ++cov.inputs;
  {
    std::vector<double> zs = in.z;
    std::sort(zs.begin(), zs.end());
    if (std::adjacent_find(zs.begin(), zs.end()) != zs.end()) ++cov.z_ties;
  }
  const auto& p = in.p;
  const auto& z = in.z;
  const hodt::Domain& dom = pr.domain;
  const std::size_t n = p.size();
  const bool has_z = !z.empty();

  for (const auto& name : ref::ref_nd_names()) {
    if (!has_z && hodt::nondecomposable_needs_z(name)) continue;
    const bool maximise = ref::ref_nd_maximise(name);
    const auto ref_value = [&, name](const RefTriangulation& t) {
      return ref::ref_nd_value(name, p, z, t);
    };
    const std::vector<double> values = ref::ref_all_values(pr.brute, ref_value);
    const bool exact = name != "min-max-area-ratio";
    // The library's recomputation of the named value, and the specific one.
    const auto recompute = [&, name](const hodt::Triangulation& t,
                                     const RefTriangulation& bt) -> std::string {
      std::ostringstream o;
      o.precision(17);
      const double r = ref::ref_nd_value(name, p, z, bt);
      const double nv = hodt::nondecomposable_value(name, dom, t);
      if (exact ? nv != r : !close(nv, r))
        o << "nondecomposable_value " << nv << " != reference " << r << "; ";
      if (name == "min-local-minima") {
        const auto lm = hodt::local_minima(dom, t), rm = ref::ref_local_minima(z, bt);
        if (lm != rm) o << "local_minima differ (" << lm.size() << " vs " << rm.size() << "); ";
      } else if (name == "min-max-degree") {
        const int d = hodt::max_vertex_degree(dom, t);
        if (d != ref::ref_max_degree(n, bt)) o << "max_vertex_degree " << d << "; ";
      } else {
        const double pv = hodt::pair_measure_value(hodt::pair_measure(name), dom, t);
        if (exact ? pv != r : !close(pv, r)) o << "pair_measure_value " << pv << "; ";
      }
      return o.str();
    };
    std::function<hodt::SolveResult(const hodt::OrderK&, int, bool)> direct;
    if (name == "min-local-minima")
      direct = [&](const hodt::OrderK& ok, int k, bool lo) {
        return hodt::solve_polygon_local_minima(dom, ok, k, lo);
      };
    else if (name == "min-max-degree")
      direct = [&](const hodt::OrderK& ok, int k, bool lo) {
        return hodt::solve_polygon_max_degree(dom, ok, k, lo);
      };
    else
      direct = [&, name](const hodt::OrderK& ok, int k, bool lo) {
        return hodt::solve_polygon_pairs(dom, ok, k, hodt::pair_measure(name), lo);
      };
    compare_subject(
        pr,
        {name, exact, maximise, ref_value,
         [&](const hodt::OrderK& ok, int k) { return direct(ok, k, true); },
         [&](const hodt::OrderK& ok, int k) { return direct(ok, k, false); }, recompute},
        values, fails, cov, salt);
    compare_subject(pr,
                    {name + " (by name)", exact, maximise, ref_value,
                     [&, name](const hodt::OrderK& ok, int k) {
                       return hodt::solve_polygon_by_name(dom, ok, k, name);
                     },
                     [&, name](const hodt::OrderK& ok, int k) {
                       return hodt::solve_polygon_by_name(dom, ok, k, name, false);
                     },
                     recompute},
                    values, fails, cov, salt + 1);
  }

  if (!with_customs) return;
  for (const auto& c : customs()) {
    if (!has_z && c.lib.needs_z) continue;
    const auto ref_value = [&](const RefTriangulation& t) {
      return ref::ref_pair_value(c.refm, p, z, t);
    };
    const std::vector<double> values = ref::ref_all_values(pr.brute, ref_value);
    const bool exact =
        c.lib.combine == hodt::Combine::Sum && c.lib.name != "min-max-quad-perimeter";
    compare_subject(pr,
                    {c.lib.name,
                     exact,
                     c.refm.maximise,
                     ref_value,
                     [&](const hodt::OrderK& ok, int k) {
                       return hodt::solve_polygon_pairs(dom, ok, k, c.lib);
                     },
                     {},
                     [&](const hodt::Triangulation& t, const RefTriangulation& bt) -> std::string {
                       const double pv = hodt::pair_measure_value(c.lib, dom, t);
                       const double r = ref::ref_pair_value(c.refm, p, z, bt);
                       if (!close(pv, r))
                         return "pair_measure_value " + std::to_string(pv) +
                                " != " + std::to_string(r);
                       return {};
                     }},
                    values, fails, cov, salt + 2);
  }

  // Dispatch of a decomposable name through solve_polygon_by_name.
  {
    const auto& rm = ref::reference_measure("min-weight");
    const auto values = ref::ref_all_values(
        pr.brute, [&](const RefTriangulation& t) { return pr.brute.value(rm, t); });
    compare_subject(
        pr,
        {"min-weight (by name)",
         false,
         false,
         [&](const RefTriangulation& t) { return pr.brute.value(rm, t); },
         [&](const hodt::OrderK& ok, int k) {
           return hodt::solve_polygon_by_name(dom, ok, k, "min-weight");
         },
         {},
         [](const hodt::Triangulation&, const RefTriangulation&) { return std::string(); }},
        values, fails, cov, salt + 3);
  }
}

void report(std::vector<Failure>& fails, const Coverage& cov, const char* what) {
  std::printf(
      "%s: %zu inputs (%zu with tied z), %zu (input, measure, k) cases: %zu found, %zu "
      "not found, %zu with tied optima, %zu returned another optimum; %zu disagreements\n",
      what, cov.inputs, cov.z_ties, cov.cases, cov.found, cov.not_found, cov.ties,
      cov.other_optimum, fails.size());
  if (fails.empty()) return;
  std::stable_sort(fails.begin(), fails.end(),
                   [](const Failure& a, const Failure& b) { return a.n < b.n; });
  std::ostringstream s;
  s << fails.size() << " disagreements; the smallest polygons first:\n";
  for (std::size_t i = 0; i < std::min<std::size_t>(fails.size(), 12); ++i)
    s << fails[i].text << "\n";
  ADD_FAILURE() << s.str();
}

/// Elevations: small integers {0..3} (ties), or distinct reals (no ties).
std::vector<double> tied_z(std::size_t n, std::mt19937_64& g) {
  std::vector<double> z(n);
  for (auto& v : z) v = static_cast<double>(g() >> 62);
  return z;
}
std::vector<double> distinct_z(std::size_t n, std::mt19937_64& g) {
  std::vector<double> z(n);
  for (auto& v : z) v = static_cast<double>(g() >> 11) * 0x1p-53;
  return z;
}

void expect_nontrivial(const Coverage& cov) {
  EXPECT_GT(cov.found, cov.cases / 3);
  EXPECT_GT(cov.ties, cov.cases / 20) << "too few tied optima";
  EXPECT_GT(cov.z_ties, cov.inputs / 3) << "too few inputs with tied elevations";
  EXPECT_LT(cov.z_ties, cov.inputs) << "no input with distinct elevations";
  for (const auto& name : ref::ref_nd_names())
    EXPECT_GE(cov.values.count(name) ? cov.values.at(name).size() : 0u, 3u)
        << name << ": too few distinct optima";
}

TEST(PolygonNdCompareTest, RandomSimplePolygons) {
  std::vector<Failure> fails;
  Coverage cov;
  std::mt19937_64 g(20240611);
  for (std::uint64_t seed = 0; seed < scaled(400); ++seed) {
    const std::size_t n = 3 + seed % 8;  // 3..10
    auto p = hodt::random_simple_polygon(n, 5000 + seed);
    std::string label =
        "random_simple_polygon(" + std::to_string(n) + ", " + std::to_string(5000 + seed) + ")";
    if (seed % 4 == 1) {  // clockwise input, indices as given
      std::reverse(p.begin(), p.end());
      label += " reversed";
    } else if (seed % 4 == 3) {  // another first vertex
      std::rotate(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(seed % n), p.end());
      label += " rotated by " + std::to_string(seed % n);
    }
    compare_input({p, tied_z(n, g), label + " tied z"}, fails, cov, seed);
    compare_input({p, distinct_z(n, g), label + " distinct z"}, fails, cov, seed, seed % 2 == 0);
  }
  report(fails, cov, "random simple polygons");
  EXPECT_EQ(cov.max_n, 10u);
  EXPECT_GT(cov.not_found, cov.cases / 40) << "too few polygons without an order-k triangulation";
  expect_nontrivial(cov);
}

TEST(PolygonNdCompareTest, DelaunayPolygons) {
  std::vector<Failure> fails;
  Coverage cov;
  std::mt19937_64 g(77);
  for (std::uint64_t seed = 0; seed < scaled(240); ++seed) {
    const std::size_t n = 3 + seed % 8;
    const auto p = hodt::random_delaunay_polygon(n, 9000 + seed);
    const std::string label =
        "random_delaunay_polygon(" + std::to_string(n) + ", " + std::to_string(9000 + seed) + ")";
    compare_input({p, tied_z(n, g), label + " tied z"}, fails, cov, seed);
    compare_input({p, distinct_z(n, g), label + " distinct z"}, fails, cov, seed, seed % 2 == 1);
  }
  report(fails, cov, "Delaunay polygons");
  EXPECT_EQ(cov.max_n, 10u);
  expect_nontrivial(cov);
}

TEST(PolygonNdCompareTest, IntegerGridPolygons) {
  std::vector<Failure> fails;
  Coverage cov;
  std::mt19937_64 g(4242);
  const std::size_t grids[] = {3, 4, 5, 6};
  for (std::uint64_t seed = 0; seed < scaled(480); ++seed) {
    const std::size_t gr = grids[seed % 4];
    const std::size_t n = std::min<std::size_t>(3 + (seed / 4) % 8, gr * gr);
    const auto p = hodt::random_grid_polygon(n, gr, seed);
    const std::string label = "random_grid_polygon(" + std::to_string(n) + ", " +
                              std::to_string(gr) + ", " + std::to_string(seed) + ")";
    std::vector<double> z;
    std::string zl;
    switch (seed % 4) {
      case 0:
        z = tied_z(n, g), zl = " tied z";
        break;
      case 1:
        z = distinct_z(n, g), zl = " distinct z";
        break;
      case 2:  // lifted to the paraboloid: cocircular points are coplanar
        for (const auto& v : p) z.push_back(v.x * v.x + v.y * v.y);
        zl = " z = x^2 + y^2";
        break;
      default:  // a plane: every lifted quadrilateral is flat
        for (const auto& v : p) z.push_back(2 * v.x - v.y + 1);
        zl = " z = 2x - y + 1";
        break;
    }
    compare_input({p, z, label + zl}, fails, cov, seed, seed % 3 != 2);
  }
  report(fails, cov, "integer-grid polygons");
  EXPECT_EQ(cov.max_n, 10u);
  EXPECT_GT(cov.ties, cov.cases / 5) << "grid polygons should have many tied optima";
  EXPECT_GT(cov.other_optimum, 0u);
  expect_nontrivial(cov);
}

TEST(PolygonNdCompareTest, LargerPolygonsForBugHunts) {
  // n = 11..12; only with HODT_ND_COMPARE_SCALE > 1 (slow: thousands of triangulations each).
  if (scaled(1) == 1) GTEST_SKIP() << "set HODT_ND_COMPARE_SCALE > 1 to run";
  std::vector<Failure> fails;
  Coverage cov;
  std::mt19937_64 g(31337);
  for (std::uint64_t seed = 0; seed < scaled(4); ++seed) {
    const std::size_t n = 11 + seed % 2;
    std::vector<Point2> p;
    std::string label;
    if (seed % 3 == 0) {
      p = hodt::random_simple_polygon(n, 600 + seed);
      label =
          "random_simple_polygon(" + std::to_string(n) + ", " + std::to_string(600 + seed) + ")";
    } else if (seed % 3 == 1) {
      p = hodt::random_grid_polygon(n, 5, 600 + seed);
      label =
          "random_grid_polygon(" + std::to_string(n) + ", 5, " + std::to_string(600 + seed) + ")";
    } else {
      p = hodt::random_delaunay_polygon(n, 600 + seed);
      label =
          "random_delaunay_polygon(" + std::to_string(n) + ", " + std::to_string(600 + seed) + ")";
    }
    compare_input({p, seed % 2 ? tied_z(n, g) : distinct_z(n, g), label}, fails, cov, seed);
  }
  report(fails, cov, "larger polygons");
}

TEST(PolygonNdCompareTest, HandMadePolygons) {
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
      {{0, 0}, {3, 0}, {2, 2}, {0, 1}},                                  // area ratios 3, 5/3
      {{0, 0}, {4, 0}, {6, 2}, {5, 5}, {1, 6}, {-2, 3}},                 // convex hexagon
  };
  for (std::size_t i = 0; i < polys.size(); ++i) {
    const auto& p = polys[i];
    std::vector<double> zq, zc, zf;
    for (std::size_t j = 0; j < p.size(); ++j) {
      zq.push_back(p[j].x * p[j].x + p[j].y * p[j].y);
      zc.push_back(static_cast<double>(j % 2));  // alternating: heavy ties
      zf.push_back(7);                           // flat: no minimum anywhere
    }
    compare_input({p, zq, "hand-made " + std::to_string(i) + " paraboloid"}, fails, cov, i);
    compare_input({p, zc, "hand-made " + std::to_string(i) + " alternating"}, fails, cov, i);
    compare_input({p, zf, "hand-made " + std::to_string(i) + " flat"}, fails, cov, i, false);
  }
  report(fails, cov, "hand-made polygons");
}

TEST(PolygonNdCompareTest, WithoutElevations) {
  // min-max-degree and min-max-area-ratio need no z; the z measures must refuse.
  std::vector<Failure> fails;
  Coverage cov;
  for (std::uint64_t seed = 0; seed < scaled(80); ++seed) {
    const std::size_t n = 3 + seed % 8;
    const auto p = seed % 2 ? hodt::random_simple_polygon(n, 300 + seed)
                            : hodt::random_grid_polygon(n, 4 + seed % 3, 300 + seed);
    compare_input({p, {}, "no z, seed " + std::to_string(seed)}, fails, cov, seed);
    const hodt::Domain d = hodt::Domain::polygon(p);
    const hodt::OrderK ok(p, 4);
    EXPECT_THROW(hodt::solve_polygon_local_minima(d, ok, 2), hodt::InputError);
    EXPECT_THROW(hodt::solve_polygon_pairs(d, ok, 2, hodt::pair_measure("max-convex-edges")),
                 hodt::InputError);
    EXPECT_THROW(hodt::solve_polygon_pairs(d, ok, 2, customs().back().lib), hodt::InputError);
    EXPECT_THROW(hodt::solve_polygon_by_name(d, ok, 2, "min-local-minima"), hodt::InputError);
    EXPECT_THROW(hodt::solve_polygon_by_name(d, ok, 2, "max-convex-edges"), hodt::InputError);
    EXPECT_THROW(hodt::solve_polygon_by_name(d, ok, 2, "no-such-measure"), hodt::InputError);
    const BrutePolygon b(p);
    const auto t = hodt::make_triangulation(p, [&] {
      std::vector<std::array<int, 3>> w;
      for (const auto& x : b.triangulations()[0]) w.push_back({x.a, x.b, x.c});
      return w;
    }());
    EXPECT_THROW(hodt::local_minima(d, t), hodt::InputError);
    EXPECT_THROW(hodt::nondecomposable_value("min-local-minima", d, t), hodt::InputError);
    EXPECT_THROW(hodt::pair_measure_value(hodt::pair_measure("max-convex-edges"), d, t),
                 hodt::InputError);
    EXPECT_EQ(hodt::max_vertex_degree(d, t), ref::ref_max_degree(n, b.triangulations()[0]));
  }
  report(fails, cov, "polygons without z");
  EXPECT_GT(cov.found, cov.cases / 3);
}

TEST(PolygonNdCompareTest, SolverBadInput) {
  const auto p = hodt::random_simple_polygon(10, 17);
  const std::vector<double> z(p.size(), 1.0);
  const hodt::Domain d = hodt::Domain::polygon(p, z);
  const hodt::OrderK ok2(p, 2);
  const hodt::OrderK other(hodt::random_simple_polygon(9, 17), 2);
  const hodt::Domain ps = hodt::Domain::point_set(p, z);
  const auto& ar = hodt::pair_measure("min-max-area-ratio");
  const std::vector<std::function<void(const hodt::Domain&, const hodt::OrderK&, int)>> solvers = {
      [](const hodt::Domain& dd, const hodt::OrderK& ok, int k) {
        hodt::solve_polygon_local_minima(dd, ok, k);
      },
      [](const hodt::Domain& dd, const hodt::OrderK& ok, int k) {
        hodt::solve_polygon_max_degree(dd, ok, k);
      },
      [&](const hodt::Domain& dd, const hodt::OrderK& ok, int k) {
        hodt::solve_polygon_pairs(dd, ok, k, ar);
      },
      [](const hodt::Domain& dd, const hodt::OrderK& ok, int k) {
        hodt::solve_polygon_by_name(dd, ok, k, "min-max-degree");
      },
  };
  for (std::size_t i = 0; i < solvers.size(); ++i) {
    EXPECT_THROW(solvers[i](d, ok2, -1), hodt::InputError) << i << ": k < 0";
    EXPECT_THROW(solvers[i](d, ok2, 5), hodt::InputError) << i << ": max_k too small";
    EXPECT_THROW(solvers[i](d, other, 1), hodt::InputError) << i << ": OrderK of another size";
    EXPECT_THROW(solvers[i](ps, ok2, 1), hodt::InputError) << i << ": not a polygon";
    EXPECT_NO_THROW(solvers[i](d, ok2, 2)) << i;
  }
}

TEST(PolygonNdCompareTest, NamesAndSenses) {
  EXPECT_EQ(hodt::nondecomposable_measure_names(), ref::ref_nd_names());
  for (const auto& name : ref::ref_nd_names()) {
    EXPECT_EQ(hodt::nondecomposable_sense(name) == hodt::Sense::Maximize,
              ref::ref_nd_maximise(name))
        << name;
    EXPECT_EQ(hodt::nondecomposable_needs_z(name),
              name == "min-local-minima" || name == "max-convex-edges")
        << name;
  }
  auto pn = hodt::pair_measure_names();
  std::sort(pn.begin(), pn.end());
  EXPECT_EQ(pn, (std::vector<std::string>{"max-convex-edges", "min-max-area-ratio"}));
  EXPECT_THROW(hodt::pair_measure("min-max-degree"), hodt::InputError);
  EXPECT_EQ(hodt::pair_measure("max-convex-edges").sense, hodt::Sense::Maximize);
  EXPECT_TRUE(hodt::pair_measure("max-convex-edges").needs_z);
  EXPECT_EQ(hodt::pair_measure("min-max-area-ratio").sense, hodt::Sense::Minimize);
  EXPECT_FALSE(hodt::pair_measure("min-max-area-ratio").needs_z);
  EXPECT_EQ(hodt::pair_measure("min-max-area-ratio").no_edge_value, 1.0);
}

TEST(PolygonNdCompareTest, LocalMinimaNeverAboveMinWeightsCount) {
  // Property: the fewest local minima over the order-k triangulations is at most the number of
  // local minima of the min-weight order-k triangulation (the reference counts them).
  std::mt19937_64 g(99);
  std::size_t checked = 0, strictly = 0;
  for (std::uint64_t seed = 0; seed < scaled(200); ++seed) {
    const std::size_t n = 3 + seed % 8;
    const auto p = seed % 3 == 0   ? hodt::random_grid_polygon(n, 5, seed)
                   : seed % 3 == 1 ? hodt::random_delaunay_polygon(n, seed)
                                   : hodt::random_simple_polygon(n, seed);
    const auto z = seed % 2 ? tied_z(n, g) : distinct_z(n, g);
    const hodt::Domain d = hodt::Domain::polygon(p, z);
    const hodt::OrderK ok(p, 4);
    const BrutePolygon b(p);
    std::map<Key, std::size_t> index;
    for (std::size_t i = 0; i < b.triangulations().size(); ++i)
      index.emplace(key_of(b.triangulations()[i]), i);
    for (int k = 0; k <= 4; ++k) {
      const auto mw = hodt::solve_polygon(d, ok, k, hodt::decomposable_measure("min-weight"));
      const auto lm = hodt::solve_polygon_local_minima(d, ok, k);
      ASSERT_EQ(mw.found, lm.found) << polygon_as_code(p) << " z " << z_as_code(z) << " k " << k;
      if (!mw.found) continue;
      const auto it = index.find(key_of(mw.triangulation.triangles));
      ASSERT_NE(it, index.end()) << polygon_as_code(p) << " k " << k;
      const double c =
          static_cast<double>(ref::ref_local_minima(z, b.triangulations()[it->second]).size());
      EXPECT_LE(lm.value, c) << polygon_as_code(p) << " z " << z_as_code(z) << " k " << k;
      ++checked;
      if (lm.value < c) ++strictly;
    }
  }
  std::printf("local minima vs min-weight: %zu cases, %zu strictly fewer\n", checked, strictly);
  EXPECT_GT(checked, 300u);
  EXPECT_GT(strictly, 0u);
}

// ---- completion ----

/// Exact proper crossing of the open segments ab and cd (for culprits the reference does not
/// classify: pairs one of which is not a diagonal).
bool segments_cross(const std::vector<Point2>& p, std::array<int, 2> s, std::array<int, 2> t) {
  const int o1 = orient_q(p[s[0]], p[s[1]], p[t[0]]), o2 = orient_q(p[s[0]], p[s[1]], p[t[1]]);
  const int o3 = orient_q(p[t[0]], p[t[1]], p[s[0]]), o4 = orient_q(p[t[0]], p[t[1]], p[s[1]]);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  // Collinear overlap also counts as crossing.
  if (o1 == 0 && o2 == 0) {
    const mpq_class dx = mpq_class(p[s[1]].x) - p[s[0]].x, dy = mpq_class(p[s[1]].y) - p[s[0]].y;
    const auto along = [&](const Point2& v) -> mpq_class {
      return (mpq_class(v.x) - p[s[0]].x) * dx + (mpq_class(v.y) - p[s[0]].y) * dy;
    };
    mpq_class a0 = along(p[s[0]]), a1 = along(p[s[1]]), b0 = along(p[t[0]]), b1 = along(p[t[1]]);
    if (b0 > b1) std::swap(b0, b1);
    return std::max(a0, b0) < std::min(a1, b1);
  }
  return false;
}

struct CompletionCoverage {
  std::size_t cases = 0, found = 0, crossing = 0, not_diagonal = 0, forced_up = 0, ties = 0,
              nonempty_found = 0;
};

void compare_completion(const std::vector<Point2>& p, const std::string& label, std::mt19937_64& g,
                        int rounds, std::vector<Failure>& fails, CompletionCoverage& cov) {
  const Prepared pr(Input{p, {}, label});
  const BrutePolygon& b = pr.brute;
  const int n = static_cast<int>(p.size());
  const hodt::Domain& d = pr.domain;
  std::vector<std::array<int, 2>> diags, nondiags;
  for (int u = 0; u < n; ++u)
    for (int v = u + 1; v < n; ++v) {
      if ((u + 1) % n == v || (v + 1) % n == u) continue;
      (b.is_edge_or_diagonal(u, v) ? diags : nondiags).push_back({u, v});
    }
  const auto pick = [&](std::size_t m) { return static_cast<std::size_t>(g() % m); };
  for (int r = 0; r < rounds; ++r) {
    std::vector<std::array<int, 2>> set;
    const int mode = static_cast<int>(g() % 4);
    const std::size_t want = static_cast<std::size_t>(g() % 4);  // 0..3
    if (mode <= 1) {
      // Interior edges of a random triangulation: never crossing.
      const auto& t = b.triangulations()[pick(b.triangulations().size())];
      auto q = ref::ref_interior_quads(t);
      std::shuffle(q.begin(), q.end(), g);
      for (std::size_t i = 0; i < std::min(want, q.size()); ++i) set.push_back({q[i].a, q[i].b});
    } else if (!diags.empty()) {
      // Random diagonals: they may cross.
      std::vector<std::array<int, 2>> pool = diags;
      std::shuffle(pool.begin(), pool.end(), g);
      for (std::size_t i = 0; i < std::min(want, pool.size()); ++i) set.push_back(pool[i]);
    }
    if (mode == 3 && !nondiags.empty())  // and a pair that is no diagonal
      set.insert(set.begin() + static_cast<std::ptrdiff_t>(pick(set.size() + 1)),
                 nondiags[pick(nondiags.size())]);
    for (auto& s : set)
      if (g() % 2) std::swap(s[0], s[1]);

    const RefCompletion want_r = ref::ref_completion(b, set);
    ++cov.cases;
    if (want_r.found) {
      ++cov.found;
      if (!set.empty()) ++cov.nonempty_found;
      if (want_r.order > b.lowest_order()) ++cov.forced_up;
      if (want_r.optimal_count > 1) ++cov.ties;
    } else {
      if (!want_r.crossing.empty()) ++cov.crossing;
      if (!want_r.not_diagonal.empty()) ++cov.not_diagonal;
    }
    // Sanity of the reference: pairwise compatible diagonals always complete.
    if (want_r.found != (want_r.crossing.empty() && want_r.not_diagonal.empty()))
      ADD_FAILURE() << "reference inconsistent on " << label;

    hodt::CompletionResult got;
    std::string why;
    try {
      got = hodt::complete_polygon(d, set);
    } catch (const std::exception& e) {
      why = std::string("threw: ") + e.what();
    }
    using S = hodt::CompletionResult::Status;
    if (why.empty()) {
      if (want_r.found) {
        if (got.status != S::Found) {
          why = "status is not Found";
        } else if (got.order != want_r.order) {
          why = "order " + std::to_string(got.order) + " != reference " +
                std::to_string(want_r.order);
        } else if (const auto ti = check_triangulation(pr, got.triangulation, why)) {
          const auto& bt = b.triangulations()[*ti];
          for (const auto& s : set)
            if (!ref::ref_has_edge(bt, s[0], s[1]))
              why = "diagonal " + std::to_string(s[0]) + "-" + std::to_string(s[1]) + " missing";
          if (why.empty() && ref::ref_max_order(bt) != want_r.order)
            why = "triangulation's order is " + std::to_string(ref::ref_max_order(bt));
          if (why.empty() && got.triangulation.max_order != got.order) why = "max_order != order";
        }
      } else if (got.status == S::Found) {
        why = "Found, but the reference has no completion";
      } else if (got.status == S::NotDiagonal) {
        const int c = got.culprit[0];
        if (std::find(want_r.not_diagonal.begin(), want_r.not_diagonal.end(), c) ==
            want_r.not_diagonal.end())
          why = "NotDiagonal culprit " + std::to_string(c) + " is a diagonal (or out of range)";
      } else {
        std::array<int, 2> c = {std::min(got.culprit[0], got.culprit[1]),
                                std::max(got.culprit[0], got.culprit[1])};
        const auto bad = [&](int i) {
          return std::find(want_r.not_diagonal.begin(), want_r.not_diagonal.end(), i) !=
                 want_r.not_diagonal.end();
        };
        if (c[0] < 0 || c[1] >= static_cast<int>(set.size()) || c[0] == c[1]) {
          why = "Crossing culprits out of range";
        } else if (!bad(c[0]) && !bad(c[1])) {
          if (std::find(want_r.crossing.begin(), want_r.crossing.end(), c) == want_r.crossing.end())
            why = "Crossing culprits are compatible diagonals";
        } else if (!segments_cross(p, set[c[0]], set[c[1]])) {
          why = "Crossing culprits (one no diagonal) do not cross";
        }
      }
    }
    if (!why.empty()) {
      std::ostringstream o;
      o << label << " n=" << n << " complete_polygon {";
      for (const auto& s : set) o << "{" << s[0] << "," << s[1] << "}";
      o << "}: " << why << "\n  polygon: " << polygon_as_code(p) << "\n  library: status "
        << static_cast<int>(got.status) << " culprits " << got.culprit[0] << "," << got.culprit[1]
        << " order " << got.order << "\n  reference: found " << want_r.found << " order "
        << want_r.order << " not_diagonal " << want_r.not_diagonal.size() << " crossing "
        << want_r.crossing.size();
      fails.push_back({static_cast<std::size_t>(n), o.str()});
    }
  }
}

TEST(PolygonNdCompareTest, Completion) {
  std::vector<Failure> fails;
  CompletionCoverage cov;
  std::mt19937_64 g(1234);
  for (std::uint64_t seed = 0; seed < scaled(500); ++seed) {
    const std::size_t n = 3 + seed % 8;
    std::vector<Point2> p;
    std::string label;
    switch (seed % 3) {
      case 0:
        p = hodt::random_simple_polygon(n, 700 + seed);
        label =
            "random_simple_polygon(" + std::to_string(n) + ", " + std::to_string(700 + seed) + ")";
        if (seed % 2) {
          std::reverse(p.begin(), p.end());
          label += " reversed";
        }
        break;
      case 1:
        p = hodt::random_delaunay_polygon(n, 700 + seed);
        label = "random_delaunay_polygon(" + std::to_string(n) + ", " + std::to_string(700 + seed) +
                ")";
        break;
      default: {
        const std::size_t gr = 3 + seed % 4;
        const std::size_t m = std::min(n, gr * gr);
        p = hodt::random_grid_polygon(m, gr, 700 + seed);
        label = "random_grid_polygon(" + std::to_string(m) + ", " + std::to_string(gr) + ", " +
                std::to_string(700 + seed) + ")";
      }
    }
    compare_completion(p, label, g, 12, fails, cov);
  }
  std::printf(
      "completion: %zu cases, %zu found (%zu with diagonals, %zu above the lowest order, "
      "%zu tied), %zu with crossing, %zu with a non-diagonal; %zu disagreements\n",
      cov.cases, cov.found, cov.nonempty_found, cov.forced_up, cov.ties, cov.crossing,
      cov.not_diagonal, fails.size());
  if (!fails.empty()) {
    std::stable_sort(fails.begin(), fails.end(),
                     [](const Failure& a, const Failure& b) { return a.n < b.n; });
    std::ostringstream s;
    s << fails.size() << " disagreements; the smallest polygons first:\n";
    for (std::size_t i = 0; i < std::min<std::size_t>(fails.size(), 12); ++i)
      s << fails[i].text << "\n";
    ADD_FAILURE() << s.str();
  }
  EXPECT_GT(cov.nonempty_found, cov.cases / 4);
  EXPECT_GT(cov.forced_up, cov.cases / 20) << "too few completions forced above the lowest order";
  EXPECT_GT(cov.crossing, cov.cases / 20);
  EXPECT_GT(cov.not_diagonal, cov.cases / 20);
  EXPECT_GT(cov.ties, 0u);
}

TEST(PolygonNdCompareTest, CompletionBadInput) {
  const std::vector<Point2> p = {{0, 0}, {4, 0}, {6, 2}, {5, 5}, {1, 6}, {-2, 3}};
  const hodt::Domain d = hodt::Domain::polygon(p);
  using V = std::vector<std::array<int, 2>>;
  EXPECT_THROW(hodt::complete_polygon(d, V{{0, 6}}), hodt::InputError);
  EXPECT_THROW(hodt::complete_polygon(d, V{{-1, 2}}), hodt::InputError);
  EXPECT_THROW(hodt::complete_polygon(d, V{{2, 100}}), hodt::InputError);
  EXPECT_THROW(hodt::complete_polygon(d, V{{0, 2}, {0, 2}}), hodt::InputError);
  EXPECT_THROW(hodt::complete_polygon(d, V{{0, 2}, {1, 4}, {2, 0}}), hodt::InputError);
  EXPECT_THROW(hodt::complete_polygon(d, V{{0, 1}}), hodt::InputError);
  EXPECT_THROW(hodt::complete_polygon(d, V{{0, 3}, {2, 1}}), hodt::InputError);
  EXPECT_THROW(hodt::complete_polygon(d, V{{5, 0}}), hodt::InputError);
  EXPECT_THROW(hodt::complete_polygon(d, V{{0, 5}}), hodt::InputError);
  // A domain that is not a simple polygon.
  const hodt::Domain ps = hodt::Domain::point_set({{0, 0}, {1, 0}, {0, 1}, {1, 1}, {2, 3}});
  EXPECT_THROW(hodt::complete_polygon(ps, V{}), hodt::InputError);
  // Good input still works (and the empty list gives the lowest order).
  const auto r = hodt::complete_polygon(d, V{});
  EXPECT_EQ(r.status, hodt::CompletionResult::Status::Found);
  EXPECT_EQ(r.order, BrutePolygon(p).lowest_order());
}

}  // namespace
