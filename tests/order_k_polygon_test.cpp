// SPDX-License-Identifier: GPL-3.0-or-later
// The restricted OrderK of a simple polygon (OrderK::for_polygon, polygon_order_k) against the
// full OrderK of its vertex set: every stored edge is the root edge or a diagonal (checked by a
// brute-force O(n) segment test written here, not the oracle of the library) and has exactly
// the full build's third points and useful order; the stored pairs are the closure, from the
// root edge and the Delaunay diagonals, over the full build's triangles; the polygon DP gives
// the same answers on both (also for the cycle given from another vertex); the structure is the
// same for every thread count and either cycle orientation.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "hodt/domain.hpp"
#include "hodt/error.hpp"
#include "hodt/generate.hpp"
#include "hodt/measure.hpp"
#include "hodt/nondecomposable.hpp"
#include "hodt/order_k.hpp"
#include "hodt/predicates.hpp"
#include "hodt/solve_domain.hpp"
#include "hodt/solve_polygon.hpp"
#include "test_util.hpp"

namespace {

using hodt::Domain;
using hodt::OrderK;
using hodt::Point2;
using hodt::Sign;

// Brute-force segment test on a polygon given by its cycle (either orientation): O(n) per
// query, exact predicates.
class BruteSegments {
 public:
  BruteSegments(const std::vector<Point2>& pts, const std::vector<int>& cycle)
      : pts_(pts), cyc_(cycle), pos_(pts.size(), -1) {
    for (std::size_t i = 0; i < cycle.size(); ++i)
      pos_[static_cast<std::size_t>(cycle[i])] = static_cast<int>(i);
    // Orientation: the turn at the lowest (then leftmost) vertex, a strictly convex one, by
    // the exact predicate (a signed area in doubles vanishes at extreme scales).
    std::size_t lo = 0;
    for (std::size_t i = 1; i < cycle.size(); ++i) {
      const Point2 &p = P(cycle[i]), &q = P(cycle[lo]);
      if (p.y < q.y || (p.y == q.y && p.x < q.x)) lo = i;
    }
    const std::size_t m = cycle.size();
    ccw_ = hodt::orientation(P(cycle[(lo + m - 1) % m]), P(cycle[lo]), P(cycle[(lo + 1) % m])) ==
           Sign::Positive;
  }
  bool boundary_edge(int a, int b) const {
    const int n = static_cast<int>(cyc_.size());
    const int d = (pos_[static_cast<std::size_t>(a)] - pos_[static_cast<std::size_t>(b)] + n) % n;
    return d == 1 || d == n - 1;
  }
  // Segment ab (a != b) is a diagonal: no vertex on its relative interior, crosses no boundary
  // edge, and leaves a into the polygon's interior.
  bool diagonal(int a, int b) const {
    if (boundary_edge(a, b)) return false;
    const Point2 &pa = P(a), &pb = P(b);
    for (std::size_t i = 0; i < pts_.size(); ++i) {
      const int v = static_cast<int>(i);
      if (v == a || v == b) continue;
      if (hodt::orientation(pa, pb, P(v)) == Sign::Zero && hodt::on_segment(pa, pb, P(v)))
        return false;
    }
    const std::size_t n = cyc_.size();
    for (std::size_t i = 0; i < n; ++i) {
      const int u = cyc_[i], w = cyc_[(i + 1) % n];
      if (u == a || u == b || w == a || w == b) continue;
      const int o1 = static_cast<int>(hodt::orientation(pa, pb, P(u)));
      const int o2 = static_cast<int>(hodt::orientation(pa, pb, P(w)));
      const int o3 = static_cast<int>(hodt::orientation(P(u), P(w), pa));
      const int o4 = static_cast<int>(hodt::orientation(P(u), P(w), pb));
      if (o1 * o2 < 0 && o3 * o4 < 0) return false;  // proper crossing
    }
    // In the cone of the interior at a (O'Rourke's InCone, counter-clockwise order).
    const int i = pos_[static_cast<std::size_t>(a)];
    int prev = cyc_[(i + n - 1) % n], next = cyc_[(i + 1) % n];
    if (!ccw_) std::swap(prev, next);
    const auto left = [&](int x, int y, int z) {
      return hodt::orientation(P(x), P(y), P(z)) == Sign::Positive;
    };
    const auto left_on = [&](int x, int y, int z) {
      return hodt::orientation(P(x), P(y), P(z)) != Sign::Negative;
    };
    if (left_on(prev, a, next)) return left(a, b, prev) && left(b, a, next);
    return !(left_on(a, b, next) && left_on(b, a, prev));
  }
  bool inside(int a, int b) const { return boundary_edge(a, b) || diagonal(a, b); }
  // The inner side of a chord (u, v) as the solvers read it: the sub-polygon between u and v
  // along the cycle (away from the root edge; the whole polygon for the root edge). x is on it
  // when strictly between u and v; inner_side is its side as third_points numbers them for
  // the edge (u, v), u < v (0: left of u -> v): the sub-polygon p_s, ..., p_t (s < t) turns
  // like the cycle, so it lies right of p_s -> p_t on a counter-clockwise cycle.
  bool between(int u, int v, int x) const {
    const int pu = pos_[static_cast<std::size_t>(u)], pv = pos_[static_cast<std::size_t>(v)];
    const int px = pos_[static_cast<std::size_t>(x)];
    return std::min(pu, pv) < px && px < std::max(pu, pv);
  }
  int inner_side(int u, int v) const {
    return (pos_[static_cast<std::size_t>(u)] < pos_[static_cast<std::size_t>(v)]) == ccw_ ? 1 : 0;
  }

 private:
  const Point2& P(int v) const { return pts_[static_cast<std::size_t>(v)]; }
  const std::vector<Point2>& pts_;
  const std::vector<int>& cyc_;
  std::vector<int> pos_;
  bool ccw_ = true;
};

// Every query answer of the two structures is the same.
void expect_identical(const OrderK& want, const OrderK& got, const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_EQ(want.max_k(), got.max_k());
  ASSERT_EQ(want.edge_count(), got.edge_count());
  EXPECT_EQ(want.stats().triangles, got.stats().triangles);
  for (std::size_t e = 0; e < want.edge_count(); ++e) {
    ASSERT_EQ(want.edge(e), got.edge(e)) << "edge " << e;
    if (!want.restricted()) ASSERT_EQ(want.useful_order(e), got.useful_order(e)) << "edge " << e;
    for (int side = 0; side < 2; ++side) {
      const auto w = want.third_points(e, side), g = got.third_points(e, side);
      ASSERT_EQ(w.size(), g.size()) << "edge " << e << " side " << side;
      for (std::size_t i = 0; i < w.size(); ++i) {
        ASSERT_EQ(w[i].c, g[i].c) << "edge " << e << " side " << side << " #" << i;
        ASSERT_EQ(w[i].order, g[i].order) << "edge " << e << " side " << side << " #" << i;
      }
    }
  }
}

// The restricted build `r` of `poly` against the full build `full` (same K).
void expect_restriction(const Domain& poly, const OrderK& full, const OrderK& r,
                        const BruteSegments& seg, const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_TRUE(r.restricted());
  ASSERT_FALSE(full.restricted());
  ASSERT_EQ(full.max_k(), r.max_k());
  ASSERT_EQ(full.size(), r.size());
  ASSERT_LE(r.edge_count(), full.edge_count());
  const std::vector<int>& bnd = poly.boundary();
  const std::array<int, 2> root{std::min(bnd.front(), bnd.back()),
                                std::max(bnd.front(), bnd.back())};
  // Stored edges: the root edge or diagonals, and the third points of their inner side as in
  // the full build (at least one); none on the other side.
  for (std::size_t e = 0; e < r.edge_count(); ++e) {
    const auto [a, b] = r.edge(e);
    ASSERT_TRUE(seg.diagonal(a, b) || r.edge(e) == root)
        << "stored edge " << a << "-" << b << " is neither the root edge nor a diagonal";
    ASSERT_EQ(r.find_edge(a, b), e);
    ASSERT_EQ(r.find_edge(b, a), e);
    const auto fe = full.find_edge(a, b);
    ASSERT_TRUE(fe.has_value()) << "edge " << a << "-" << b << " not in the full build";
    hodt::test::input_error([&] { (void)r.useful_order(e); });
    ASSERT_FALSE(r.is_fixed(e, r.max_k()));
    ASSERT_FALSE(r.third_points(e, seg.inner_side(a, b)).empty()) << a << "-" << b;
    for (int side = 0; side < 2; ++side) {
      const auto w = side == seg.inner_side(a, b) ? full.third_points(*fe, side)
                                                  : std::span<const hodt::ThirdPoint>();
      const auto g = r.third_points(e, side);
      ASSERT_EQ(w.size(), g.size()) << a << "-" << b << " side " << side;
      for (std::size_t i = 0; i < w.size(); ++i) {
        ASSERT_EQ(w[i].c, g[i].c) << a << "-" << b << " side " << side << " #" << i;
        ASSERT_EQ(w[i].order, g[i].order) << a << "-" << b << " side " << side << " #" << i;
      }
    }
  }
  // The closure, by brute force over the full build: from the root edge and the Delaunay edges
  // that are diagonals, through every triangle on a chord's inner side, to its sides that are
  // diagonals (or the root edge). The restricted build stores exactly the closure's pairs with
  // a triangle on their inner side.
  {
    std::set<std::array<int, 2>> seen;
    std::vector<std::array<int, 2>> todo;
    const auto offer = [&](int u, int v) {
      const std::array<int, 2> p{std::min(u, v), std::max(u, v)};
      if (!seen.count(p) && (p == root || seg.diagonal(p[0], p[1]))) {
        seen.insert(p);
        todo.push_back(p);
      }
    };
    offer(root[0], root[1]);
    const hodt::DelaunayTriangulation& dt = full.delaunay();
    for (int v = 0; v + 1 < static_cast<int>(dt.adjacency_begin.size()); ++v)
      for (int q = dt.adjacency_begin[v]; q < dt.adjacency_begin[v + 1]; ++q)
        offer(v, dt.adjacency[q]);
    std::set<std::array<int, 2>> want;
    while (!todo.empty()) {
      const auto [a, b] = todo.back();
      todo.pop_back();
      const auto fe = full.find_edge(a, b);
      if (!fe || full.third_points(*fe, seg.inner_side(a, b)).empty()) continue;
      want.insert({a, b});
      for (const auto& tp : full.third_points(*fe, seg.inner_side(a, b))) {
        if (!seg.between(a, b, tp.c)) continue;
        offer(a, tp.c);
        offer(b, tp.c);
      }
    }
    std::set<std::array<int, 2>> got;
    for (std::size_t e = 0; e < r.edge_count(); ++e) got.insert(r.edge(e));
    ASSERT_EQ(want.size(), got.size());
    ASSERT_TRUE(want == got) << "the stored pairs are not the closure";
  }
  // Every empty order-<=K triangle of the full build whose three sides are boundary edges or
  // diagonals and that lies on the inner side of a stored side is listed, and its diagonal
  // sides (the solvers' lookups) are stored iff they have a triangle on their inner side.
  const int K = full.max_k();
  const auto rt = r.triangles(K);
  const std::set<hodt::OrderKTriangle> rset(rt.begin(), rt.end());
  ASSERT_EQ(rset.size(), rt.size()) << "a triangle listed twice";
  for (const auto& t : rt) {
    ASSERT_EQ(full.triangle_order(t.a, t.b, t.c), t.order) << t.a << "," << t.b << "," << t.c;
    ASSERT_EQ(r.triangle_order(t.a, t.b, t.c), t.order);
  }
  for (const auto& t : full.triangles(K)) {
    if (!seg.inside(t.a, t.b) || !seg.inside(t.b, t.c) || !seg.inside(t.a, t.c)) continue;
    const std::array<std::array<int, 2>, 3> sides{{{t.a, t.b}, {t.b, t.c}, {t.a, t.c}}};
    const int third[3] = {t.c, t.a, t.b};  // the vertex opposite each side
    bool any = false;
    for (int i = 0; i < 3; ++i)
      any = any || (r.find_edge(sides[i][0], sides[i][1]).has_value() &&
                    seg.between(sides[i][0], sides[i][1], third[i]));
    if (!any) continue;
    ASSERT_TRUE(rset.count(t)) << "triangle " << t.a << "," << t.b << "," << t.c << " (order "
                               << t.order << ") missing from the restricted build";
    for (const auto& [u, v] : sides) {
      if (!seg.diagonal(u, v)) continue;
      const auto fe = full.find_edge(u, v);
      const bool usable =
          fe && !full.third_points(*fe, seg.inner_side(std::min(u, v), std::max(u, v))).empty();
      ASSERT_EQ(usable, r.find_edge(u, v).has_value()) << "side " << u << "-" << v;
    }
  }
  // Every polygon with n >= 3 is triangulable (every triangle of order <= n - 3): its root
  // edge bounds one, so it is stored.
  if (K >= static_cast<int>(poly.size()) - 3)
    ASSERT_TRUE(r.find_edge(root[0], root[1]).has_value());
  // Counts of a k < K: the same filter.
  if (K > 0) {
    const auto low = r.triangles(K - 1);
    for (const auto& t : low) ASSERT_LE(t.order, K - 1);
  }
  // The queries a restricted structure does not answer.
  hodt::test::input_error([&] { (void)r.useful_edges(0); });
  hodt::test::input_error([&] { (void)r.fixed_edges(0); });
  hodt::test::input_error([&] { (void)r.useful_triangles(0); });
  EXPECT_EQ(r.delaunay().triangles.size(), full.delaunay().triangles.size());
}

// solve_polygon on both structures, for every k <= K and two measures.
void expect_same_solutions(const Domain& poly, const OrderK& full, const OrderK& r,
                           const std::string& what) {
  SCOPED_TRACE(what);
  for (const char* name : {"min-weight", "max-min-angle"}) {
    const hodt::Measure& m = hodt::decomposable_measure(name);
    for (int k = 0; k <= full.max_k(); ++k) {
      const hodt::SolveResult a = hodt::solve_polygon(poly, full, k, m);
      const hodt::SolveResult b = hodt::solve_polygon(poly, r, k, m);
      ASSERT_EQ(a.found, b.found) << name << " k=" << k;
      ASSERT_EQ(hodt::test::describe(a), hodt::test::describe(b)) << name << " k=" << k;
      if (a.found) {
        ASSERT_EQ(a.value, b.value);
        ASSERT_EQ(a.triangulation.triangles, b.triangulation.triangles);
        ASSERT_EQ(a.triangulation.orders, b.triangulation.orders);
      }
    }
  }
}

void check_polygon(const std::vector<Point2>& vertices, const std::string& name, int maxK) {
  const Domain poly = Domain::polygon(vertices);
  const BruteSegments seg(poly.points(), poly.boundary());
  for (int K = 0; K <= maxK; ++K) {
    const std::string what = name + " K=" + std::to_string(K);
    const OrderK full(poly.points(), K);
    const OrderK r = hodt::polygon_order_k(poly, K);
    expect_restriction(poly, full, r, seg, what);
    if (::testing::Test::HasFatalFailure()) return;
    expect_same_solutions(poly, full, r, what);
    if (::testing::Test::HasFatalFailure()) return;
    // The brute-force test as the diagonal predicate, the cycle clockwise, 3 threads (chunks
    // of a few points: many rounds): the same structure.
    std::vector<int> cw(poly.boundary().rbegin(), poly.boundary().rend());
    std::atomic<long> calls{0};
    const OrderK r2 = OrderK::for_polygon(
        poly.points(), cw,
        [&](int u, int v) {
          ++calls;
          EXPECT_FALSE(seg.boundary_edge(u, v)) << "predicate asked about a boundary edge";
          return seg.diagonal(u, v);
        },
        K, 3);
    expect_identical(r, r2, what + " (brute predicate, clockwise, 3 threads)");
    if (::testing::Test::HasFatalFailure()) return;
  }
}

TEST(OrderKPolygonTest, RandomSimplePolygons) {
  for (std::uint64_t seed = 1; seed <= 12; ++seed)
    for (std::size_t n : {5, 9, 17, 30}) {
      check_polygon(
          hodt::random_simple_polygon(n, seed),
          "random_simple_polygon(" + std::to_string(n) + ", " + std::to_string(seed) + ")", 5);
      if (HasFatalFailure()) return;
    }
}

TEST(OrderKPolygonTest, RandomDelaunayPolygons) {
  for (std::uint64_t seed = 1; seed <= 12; ++seed)
    for (std::size_t n : {6, 13, 25, 40}) {
      check_polygon(
          hodt::random_delaunay_polygon(n, seed),
          "random_delaunay_polygon(" + std::to_string(n) + ", " + std::to_string(seed) + ")", 5);
      if (HasFatalFailure()) return;
    }
}

// Integer grid vertices: cocircular and collinear vertices, edges along grid lines, diagonals
// through other vertices.
TEST(OrderKPolygonTest, IntegerGridPolygons) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed)
    for (const auto [n, g] :
         {std::array<std::size_t, 2>{8, 4}, {12, 4}, {16, 4}, {20, 6}, {30, 8}}) {
      check_polygon(hodt::random_grid_polygon(n, g, seed),
                    "random_grid_polygon(" + std::to_string(n) + ", " + std::to_string(g) + ", " +
                        std::to_string(seed) + ")",
                    5);
      if (HasFatalFailure()) return;
    }
}

// Polygons at extreme scales (vertices of size 1e-160 and 1e200: products of coordinate
// differences underflow or overflow), integer-grid ones among them.
TEST(OrderKPolygonTest, ExtremeScalePolygons) {
  const auto scaled = [](std::vector<hodt::Point2> p, int e) {
    for (auto& q : p) q = {std::ldexp(q.x, e), std::ldexp(q.y, e)};
    return p;
  };
  for (std::uint64_t seed = 1; seed <= 4; ++seed)
    for (const int e : {-530, -1000, 660}) {
      const std::string at = ", " + std::to_string(seed) + ") scaled by 2^" + std::to_string(e);
      check_polygon(scaled(hodt::random_simple_polygon(17, seed), e),
                    "random_simple_polygon(17" + at, 5);
      if (HasFatalFailure()) return;
      check_polygon(scaled(hodt::random_grid_polygon(16, 4, seed), e),
                    "random_grid_polygon(16, 4" + at, 5);
      if (HasFatalFailure()) return;
    }
}

// A few hand-made polygons: a convex polygon on a circle (every triangle cocircular), a
// rectangle of grid points with collinear boundary vertices, a comb.
TEST(OrderKPolygonTest, HandMadePolygons) {
  std::vector<Point2> octagon = {{5, 0},  {4, 3},   {0, 5},  {-3, 4},
                                 {-5, 0}, {-4, -3}, {0, -5}, {3, -4}};
  check_polygon(octagon, "cocircular octagon", 5);
  if (HasFatalFailure()) return;
  std::vector<Point2> rect;
  for (int x = 0; x <= 4; ++x) rect.push_back({double(x), 0});
  for (int y = 1; y <= 2; ++y) rect.push_back({4, double(y)});
  for (int x = 3; x >= 0; --x) rect.push_back({double(x), 2});
  rect.push_back({0, 1});
  check_polygon(rect, "grid rectangle", 5);
  if (HasFatalFailure()) return;
  std::vector<Point2> comb;
  for (int i = 0; i < 6; ++i) {
    comb.push_back({2.0 * i, 0});
    comb.push_back({2.0 * i + 1, 5});
  }
  comb.push_back({11, -1});
  comb.push_back({0, -1});
  check_polygon(comb, "comb", 5);
}

// Every polygon solver (decomposable, non-decomposable, min-max-order) and lowest_order give
// the same answers on the restricted structure -- built for the polygon's own cycle, for the
// cycle rotated (another root edge: the solvers build the polygon's own structure) and
// reversed (the same root edge) -- as on the full build; random simple, Delaunay and integer
// grid polygons, elevations with ties.
TEST(OrderKPolygonTest, EverySolverAndRootAgreeWithTheFullBuild) {
  std::vector<std::string> names{"min-weight", "max-min-angle", "min-max-order", "min-max-edge"};
  for (const auto& nm : hodt::nondecomposable_measure_names()) names.push_back(nm);
  int compared = 0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed)
    for (int kind = 0; kind < 3; ++kind)
      for (std::size_t n : {8, 15, 26}) {
        const std::vector<Point2> v = kind == 0   ? hodt::random_simple_polygon(n, seed)
                                      : kind == 1 ? hodt::random_delaunay_polygon(n, seed)
                                                  : hodt::random_grid_polygon(n, 6, seed);
        std::vector<double> z(v.size());
        for (std::size_t i = 0; i < z.size(); ++i) z[i] = double((i * 7 + seed) % 4);
        const Domain poly = Domain::polygon(v, z);
        const std::vector<int>& cyc = poly.boundary();
        std::vector<int> rot(cyc.begin() + 3, cyc.end());
        rot.insert(rot.end(), cyc.begin(), cyc.begin() + 3);
        const std::vector<int> rev(cyc.rbegin(), cyc.rend());
        const BruteSegments seg(poly.points(), cyc);
        const auto diagonal = [&seg](int a, int b) { return seg.diagonal(a, b); };
        for (int K : {0, 2, 3}) {
          const std::string what = "kind " + std::to_string(kind) + " n=" + std::to_string(n) +
                                   " seed=" + std::to_string(seed) + " K=" + std::to_string(K);
          SCOPED_TRACE(what);
          const OrderK full(poly.points(), K);
          const OrderK own = hodt::polygon_order_k(poly, K);
          const OrderK rotated = OrderK::for_polygon(poly.points(), rot, diagonal, K, 2);
          const OrderK reversed = OrderK::for_polygon(poly.points(), rev, diagonal, K);
          const OrderK* rs[3] = {&own, &rotated, &reversed};
          for (const std::string& name : names)
            for (int k = 0; k <= K; ++k) {
              const std::string want =
                  hodt::test::describe(hodt::solve_polygon_by_name(poly, full, k, name));
              for (int i = 0; i < 3; ++i) {
                ASSERT_EQ(want,
                          hodt::test::describe(hodt::solve_polygon_by_name(poly, *rs[i], k, name)))
                    << name << " k=" << k << " structure #" << i << " (own, rotated, reversed)";
                ++compared;
              }
            }
          const int lowest = hodt::lowest_order(poly, full);
          for (const OrderK* r : rs) ASSERT_EQ(lowest, hodt::lowest_order(poly, *r));
        }
      }
  EXPECT_GT(compared, 1000);
}

// The same structure on 1, 2 and 4 threads, on polygons of 10^4 vertices (the spiky
// random_simple_polygon needs many rounds across chunks).
TEST(OrderKPolygonTest, ThreadCountIndependence) {
  for (int which = 0; which < 2; ++which) {
    const Domain poly = Domain::polygon(which == 0 ? hodt::random_delaunay_polygon(10000, 3)
                                                   : hodt::random_simple_polygon(10000, 3));
    const OrderK one = hodt::polygon_order_k(poly, 3, 1);
    ASSERT_EQ(one.stats().rounds, 1u);
    // The Delaunay polygon: at least its own triangulation's diagonals (Delaunay edges, useful
    // at order 0) and the root edge (also one).
    if (which == 0) ASSERT_GE(one.edge_count(), poly.size() - 2);
    for (unsigned t : {2u, 4u}) {
      const OrderK many = hodt::polygon_order_k(poly, 3, t);
      expect_identical(one, many,
                       std::string(which == 0 ? "delaunay" : "simple") +
                           " polygon, threads=" + std::to_string(t));
      if (HasFatalFailure()) return;
    }
  }
}

// A larger polygon: the DP's answers on the restricted and the full structure.
TEST(OrderKPolygonTest, LargePolygonSolutions) {
  const Domain poly = Domain::polygon(hodt::random_delaunay_polygon(20000, 7));
  const int K = 3;
  const OrderK full(poly.points(), K);
  const OrderK r = hodt::polygon_order_k(poly, K, 2);
  EXPECT_LT(r.edge_count(), full.edge_count());
  for (const char* name : {"min-weight", "max-min-angle"}) {
    const hodt::Measure& m = hodt::decomposable_measure(name);
    for (int k : {0, 1, 3}) {
      const hodt::SolveResult a = hodt::solve_polygon(poly, full, k, m);
      const hodt::SolveResult b = hodt::solve_polygon(poly, r, k, m);
      ASSERT_TRUE(a.found) << name << " k=" << k;
      ASSERT_EQ(a.found, b.found) << name << " k=" << k;
      ASSERT_EQ(a.value, b.value) << name << " k=" << k;
      ASSERT_EQ(a.triangulation.triangles, b.triangulation.triangles) << name << " k=" << k;
      ASSERT_EQ(a.triangulation.orders, b.triangulation.orders) << name << " k=" << k;
    }
  }
  // Stored edges and the third points of their inner side as in the full build, none on the
  // other side (sampled: every 7th edge).
  const BruteSegments seg(poly.points(), poly.boundary());
  for (std::size_t e = 0; e < r.edge_count(); e += 7) {
    const auto [a, b] = r.edge(e);
    const auto fe = full.find_edge(a, b);
    ASSERT_TRUE(fe.has_value());
    const int inner = seg.inner_side(a, b);
    for (int side = 0; side < 2; ++side) {
      const auto w =
          side == inner ? full.third_points(*fe, side) : std::span<const hodt::ThirdPoint>();
      const auto g = r.third_points(e, side);
      ASSERT_TRUE(std::equal(w.begin(), w.end(), g.begin(), g.end(),
                             [](const hodt::ThirdPoint& p, const hodt::ThirdPoint& q) {
                               return p.c == q.c && p.order == q.order;
                             }));
    }
  }
}

TEST(OrderKPolygonTest, BadInput) {
  const std::vector<Point2> pts = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const auto never = [](int, int) { return false; };
  hodt::test::input_error([&] { (void)OrderK::for_polygon(pts, {0, 1}, never, 1); });
  hodt::test::input_error([&] { (void)OrderK::for_polygon(pts, {0, 1, 2, 1}, never, 1); });
  hodt::test::input_error([&] { (void)OrderK::for_polygon(pts, {0, 1, 7}, never, 1); });
  hodt::test::input_error([&] { (void)OrderK::for_polygon(pts, {0, 1, 2, 3}, nullptr, 1); });
  const Domain set = Domain::point_set(pts);
  hodt::test::input_error([&] { (void)hodt::polygon_order_k(set, 1); });
  // A square: its two diagonals both cocircular (order 0), both stored, with the root edge.
  const Domain sq = Domain::polygon(pts);
  const OrderK r = hodt::polygon_order_k(sq, 1);
  EXPECT_TRUE(r.restricted());
  EXPECT_EQ(r.edge_count(), 3u);
  EXPECT_TRUE(r.find_edge(sq.boundary().front(), sq.boundary().back()).has_value());
  EXPECT_TRUE(r.find_edge(0, 2).has_value());
  EXPECT_TRUE(r.find_edge(1, 3).has_value());
  // Solvers take it for the same cycle (any rotation or direction: from another vertex, with
  // another root edge, they build the polygon's own first) and refuse another polygon on the
  // same points (its diagonals were never tested).
  const hodt::Measure& mw = hodt::decomposable_measure("min-weight");
  EXPECT_EQ(r.polygon_boundary(), sq.boundary());
  EXPECT_TRUE(OrderK(pts, 1).polygon_boundary().empty());
  EXPECT_TRUE(hodt::solve_polygon(sq, r, 1, mw).found);
  const auto all = [](int, int) { return true; };
  EXPECT_TRUE(hodt::solve_polygon(sq, OrderK::for_polygon(pts, {2, 3, 0, 1}, all, 1), 1, mw).found);
  EXPECT_TRUE(hodt::solve_polygon(sq, OrderK::for_polygon(pts, {1, 0, 3, 2}, all, 1), 1, mw).found);
  hodt::test::input_error([&] {
    (void)hodt::solve_polygon(sq, OrderK::for_polygon(pts, {0, 2, 1, 3}, all, 1), 1, mw);
  });
  // A point set needs the full build (fixed edges, every pair).
  hodt::test::input_error([&] { (void)hodt::solve_domain(set, r, 1, mw); });
  EXPECT_EQ(hodt::solve_domain(sq, r, 1, mw).status, hodt::DomainSolveResult::Status::Found);
}

}  // namespace
