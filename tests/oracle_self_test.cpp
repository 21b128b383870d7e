// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of the brute-force order-k reference itself, on cases worked out by hand.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "reference/brute_force.hpp"

namespace {

using hodt::OrderKTriangle;
using hodt::Point2;
using hodt::reference::brute_order_k;
using hodt::reference::BruteOrderK;
using Edges = std::vector<std::array<int, 2>>;
using Tris = std::vector<OrderKTriangle>;

void expect_self_consistent(const BruteOrderK& r) {
  // Fixed edges (derived from crossings) = edges of every triangulation (from the enumeration).
  EXPECT_EQ(r.fixed_edges, r.edges_in_every_triangulation);
}

// (-2,0), (0,-1), (2,0), (0,1): convex, not cocircular. Circle through 0,1,2 has centre
// (0,1.5), radius 2.5, holding point 3; circle through 0,1,3 has centre (-0.75,0), radius
// 1.25, not holding point 2. So 013 and 123 have order 0, 012 and 023 order 1.
TEST(ReferenceTest, ConvexQuadrilateral) {
  std::vector<Point2> p = {{-2, 0}, {0, -1}, {2, 0}, {0, 1}};
  const Edges sides = {{0, 1}, {0, 3}, {1, 2}, {2, 3}};

  auto r0 = brute_order_k(p, 0);
  EXPECT_EQ(r0.triangulation_count, 1u);
  EXPECT_EQ(r0.useful_edges, (Edges{{0, 1}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}));
  EXPECT_EQ(r0.fixed_edges, r0.useful_edges);
  EXPECT_EQ(r0.triangles, (Tris{{0, 1, 3, 0}, {1, 2, 3, 0}}));
  EXPECT_EQ(r0.useful_triangles, r0.triangles);
  expect_self_consistent(r0);

  auto r1 = brute_order_k(p, 1);
  EXPECT_EQ(r1.triangulation_count, 2u);
  EXPECT_EQ(r1.useful_edges, (Edges{{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}));
  EXPECT_EQ(r1.fixed_edges, sides);
  EXPECT_EQ(r1.triangles, (Tris{{0, 1, 2, 1}, {0, 1, 3, 0}, {0, 2, 3, 1}, {1, 2, 3, 0}}));
  EXPECT_EQ(r1.useful_triangles, r1.triangles);
  expect_self_consistent(r1);
}

// Unit square: all four points cocircular, every triangle has order 0.
TEST(ReferenceTest, UnitSquareCocircular) {
  std::vector<Point2> p = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  auto r = brute_order_k(p, 0);
  EXPECT_EQ(r.triangulation_count, 2u);
  EXPECT_EQ(r.useful_edges, (Edges{{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}));
  EXPECT_EQ(r.fixed_edges, (Edges{{0, 1}, {0, 3}, {1, 2}, {2, 3}}));
  EXPECT_EQ(r.triangles, (Tris{{0, 1, 2, 0}, {0, 1, 3, 0}, {0, 2, 3, 0}, {1, 2, 3, 0}}));
  EXPECT_EQ(r.useful_triangles, r.triangles);
  expect_self_consistent(r);
}

// (0,0), (4,0), (0,4) and (1,1) inside: the only triangulation is the star of point 3.
// Circles: 013 centre (2,-1) r^2 5; 023 centre (-1,2) r^2 5; 123 centre (3.5,3.5) r^2 12.5:
// all order 0. Triangle 012 holds point 3, so it is not empty.
TEST(ReferenceTest, TriangleWithInteriorPoint) {
  std::vector<Point2> p = {{0, 0}, {4, 0}, {0, 4}, {1, 1}};
  for (int k = 0; k <= 3; ++k) {
    SCOPED_TRACE(k);
    auto r = brute_order_k(p, k);
    EXPECT_EQ(r.triangulation_count, 1u);
    Edges all = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
    EXPECT_EQ(r.useful_edges, all);
    EXPECT_EQ(r.fixed_edges, all);
    EXPECT_EQ(r.triangles, (Tris{{0, 1, 3, 0}, {0, 2, 3, 0}, {1, 2, 3, 0}}));
    EXPECT_EQ(r.useful_triangles, r.triangles);
    expect_self_consistent(r);
  }
}

// 3x3 integer grid, index 3*y + x. Order 0: the 16 unit right triangles (each unit square
// has four cocircular corners), each square split either way: 2^4 triangulations; the 12
// unit sides are fixed, the 8 unit diagonals are useful but crossed.
TEST(ReferenceTest, Grid3x3) {
  std::vector<Point2> p;
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 3; ++x) p.push_back({double(x), double(y)});
  auto id = [](int x, int y) { return 3 * y + x; };
  auto edge = [](int a, int b) { return std::array<int, 2>{std::min(a, b), std::max(a, b)}; };

  auto r = brute_order_k(p, 0);
  EXPECT_EQ(r.triangulation_count, 16u);
  Edges sides, diagonals;
  Tris tris;
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 3; ++x) {
      if (x < 2) sides.push_back(edge(id(x, y), id(x + 1, y)));
      if (y < 2) sides.push_back(edge(id(x, y), id(x, y + 1)));
      if (x < 2 && y < 2) {
        diagonals.push_back(edge(id(x, y), id(x + 1, y + 1)));
        diagonals.push_back(edge(id(x + 1, y), id(x, y + 1)));
        int c[4] = {id(x, y), id(x + 1, y), id(x + 1, y + 1), id(x, y + 1)};
        for (int skip = 0; skip < 4; ++skip) {
          std::vector<int> t;
          for (int i = 0; i < 4; ++i)
            if (i != skip) t.push_back(c[i]);
          std::sort(t.begin(), t.end());
          tris.push_back({t[0], t[1], t[2], 0});
        }
      }
    }
  Edges useful = sides;
  useful.insert(useful.end(), diagonals.begin(), diagonals.end());
  std::sort(useful.begin(), useful.end());
  std::sort(sides.begin(), sides.end());
  std::sort(tris.begin(), tris.end());
  EXPECT_EQ(r.useful_edges, useful);
  EXPECT_EQ(r.fixed_edges, sides);
  EXPECT_EQ(r.triangles, tris);
  EXPECT_EQ(r.useful_triangles, tris);
  expect_self_consistent(r);

  // (0,0), (1,1), (2,1): circle centre (1.5,-0.5), r^2 2.5, strictly holds (1,0) and (2,0).
  auto r2 = brute_order_k(p, 2);
  OrderKTriangle t{id(0, 0), id(1, 1), id(2, 1), 2};
  EXPECT_TRUE(std::binary_search(r2.triangles.begin(), r2.triangles.end(), t));
  expect_self_consistent(r2);

  // Without a bound on the order: all triangulations of the 3x3 grid (known to be 64).
  auto rall = brute_order_k(p, 6);
  EXPECT_EQ(rall.triangulation_count, 64u);
  expect_self_consistent(rall);
}

// (-2,0), (0,0), (2,0) collinear on the hull, (1,2), (-1,2). Triangles 012, 023, 024 are
// not triangles / not empty. Orders (by hand): 014, 123, 134: 0; 013, 124: 1 (hold 4 / 3);
// 034, 234: 1 (hold 1 / 1; 034's circle passes through 2, which is not inside).
// k = 0: the fan from 1; k >= 1: three triangulations (fans from 1, 3, 4).
TEST(ReferenceTest, CollinearOnHull) {
  std::vector<Point2> p = {{-2, 0}, {0, 0}, {2, 0}, {1, 2}, {-1, 2}};
  const Edges sides = {{0, 1}, {0, 4}, {1, 2}, {2, 3}, {3, 4}};

  auto r0 = brute_order_k(p, 0);
  EXPECT_EQ(r0.triangulation_count, 1u);
  EXPECT_EQ(r0.useful_edges, (Edges{{0, 1}, {0, 4}, {1, 2}, {1, 3}, {1, 4}, {2, 3}, {3, 4}}));
  EXPECT_EQ(r0.fixed_edges, r0.useful_edges);
  EXPECT_EQ(r0.triangles, (Tris{{0, 1, 4, 0}, {1, 2, 3, 0}, {1, 3, 4, 0}}));
  EXPECT_EQ(r0.useful_triangles, r0.triangles);
  expect_self_consistent(r0);

  for (int k = 1; k <= 2; ++k) {
    SCOPED_TRACE(k);
    auto r = brute_order_k(p, k);
    EXPECT_EQ(r.triangulation_count, 3u);
    EXPECT_EQ(r.useful_edges,
              (Edges{{0, 1}, {0, 3}, {0, 4}, {1, 2}, {1, 3}, {1, 4}, {2, 3}, {2, 4}, {3, 4}}));
    EXPECT_EQ(r.fixed_edges, sides);
    Tris all = {{0, 1, 3, 1}, {0, 1, 4, 0}, {0, 3, 4, 1}, {1, 2, 3, 0},
                {1, 2, 4, 1}, {1, 3, 4, 0}, {2, 3, 4, 1}};
    EXPECT_EQ(r.triangles, all);
    EXPECT_EQ(r.useful_triangles, all);
    expect_self_consistent(r);
  }
}

// Convex position, all triangles allowed (k = n - 3): Catalan(n - 2) triangulations.
TEST(ReferenceTest, ConvexPositionCatalan) {
  const std::uint64_t catalan[] = {1, 1, 2, 5, 14, 42, 132, 429, 1430};
  for (int n = 3; n <= 10; ++n) {
    std::vector<Point2> p;
    for (int i = 0; i < n; ++i) p.push_back({double(i), double(i * i)});
    auto r = brute_order_k(p, n - 3);
    EXPECT_EQ(r.triangulation_count, catalan[n - 2]) << n;
    EXPECT_EQ(r.triangles.size(), std::size_t(n * (n - 1) * (n - 2) / 6));
  }
}

// A 2x3 strip of lattice points (1x2 unit squares): C(4,2) = 6 triangulations in all.
TEST(ReferenceTest, StripAllTriangulations) {
  std::vector<Point2> p = {{0, 0}, {1, 0}, {2, 0}, {0, 1}, {1, 1}, {2, 1}};
  EXPECT_EQ(brute_order_k(p, 3).triangulation_count, 6u);
  // Order 0: each unit square either way.
  EXPECT_EQ(brute_order_k(p, 0).triangulation_count, 4u);
}

TEST(ReferenceTest, RejectsBadInput) {
  EXPECT_THROW(brute_order_k({{0, 0}, {1, 1}, {2, 2}}, 0), std::invalid_argument);
  EXPECT_THROW(brute_order_k({{0, 0}, {1, 0}, {0, 1}, {1, 0}}, 0), std::invalid_argument);
  EXPECT_THROW(brute_order_k({{0, 0}, {1, 0}}, 0), std::invalid_argument);
}

// Random sets: the two ways of getting the fixed edges agree, answers grow with k, and
// there is always an order-0 triangulation.
TEST(ReferenceTest, RandomSelfConsistency) {
  std::mt19937 rng(12345);
  for (int iter = 0; iter < 60; ++iter) {
    int n = 4 + iter % 9;
    std::vector<Point2> p;
    std::uniform_int_distribution<int> coord(0, 4);
    while (static_cast<int>(p.size()) < n) {
      Point2 q{double(coord(rng)), double(coord(rng))};
      if (std::find(p.begin(), p.end(), q) == p.end()) p.push_back(q);
    }
    bool collinear = true;
    for (int i = 2; i < n; ++i)
      if (hodt::reference::exact_orientation(p[0], p[1], p[i]) != 0) collinear = false;
    if (collinear) continue;
    auto all = hodt::reference::brute_order_k_all(p, 5);
    for (int k = 0; k <= 5; ++k) {
      SCOPED_TRACE(k);
      EXPECT_GE(all[k].triangulation_count, 1u);
      expect_self_consistent(all[k]);
      if (k > 0) {
        EXPECT_GE(all[k].triangulation_count, all[k - 1].triangulation_count);
        EXPECT_TRUE(std::includes(all[k].useful_edges.begin(), all[k].useful_edges.end(),
                                  all[k - 1].useful_edges.begin(), all[k - 1].useful_edges.end()));
      }
    }
  }
}

// A second, differently built enumeration for small integer sets: an order-k triangulation is
// a set of allowed triangles (empty, order <= k), pairwise with disjoint interiors, whose
// twice-areas add up to the hull's. For empty triangles, interiors overlap iff the triangles
// are equal or an edge of one properly crosses an edge of the other (a vertex of one inside
// the other would make it non-empty). Compares counts, union and intersection of edges.
struct SmallEnum {
  const std::vector<Point2>& p;
  std::vector<OrderKTriangle> tris;
  std::int64_t hull2 = 0;  // twice the hull area
  std::uint64_t count = 0;
  std::vector<int> uni, inter;
  std::vector<int> chosen;
  int n;

  static std::int64_t area2(const Point2& a, const Point2& b, const Point2& c) {
    std::int64_t v = std::int64_t(b.x - a.x) * std::int64_t(c.y - a.y) -
                     std::int64_t(b.y - a.y) * std::int64_t(c.x - a.x);
    return v < 0 ? -v : v;
  }
  std::vector<int> orient;     // orientation table
  std::vector<char> overlaps;  // overlaps[i * tris.size() + j]
  bool cross(int a, int b, int c, int d) const {
    auto o = [&](int i, int j, int k) { return orient[(i * n + j) * n + k]; };
    return o(a, b, c) * o(a, b, d) < 0 && o(c, d, a) * o(c, d, b) < 0;
  }
  bool overlap(const OrderKTriangle& s, const OrderKTriangle& t) const {
    if (s == t) return true;
    int se[3][2] = {{s.a, s.b}, {s.b, s.c}, {s.a, s.c}};
    int te[3][2] = {{t.a, t.b}, {t.b, t.c}, {t.a, t.c}};
    for (auto& e : se)
      for (auto& f : te)
        if (cross(e[0], e[1], f[0], f[1])) return true;
    return false;
  }
  void rec(std::size_t from, std::int64_t area) {
    if (area == hull2) {
      ++count;
      std::vector<int> here(n * n, 0);
      for (int i : chosen) {
        const auto& t = tris[i];
        here[t.a * n + t.b] = here[t.b * n + t.c] = here[t.a * n + t.c] = 1;
      }
      for (int i = 0; i < n * n; ++i) {
        uni[i] |= here[i];
        inter[i] &= here[i];
      }
      return;
    }
    for (std::size_t i = from; i < tris.size(); ++i) {
      std::int64_t a = area2(p[tris[i].a], p[tris[i].b], p[tris[i].c]);
      if (area + a > hull2) continue;
      bool ok = true;
      for (int j : chosen)
        if (overlaps[j * tris.size() + i]) {
          ok = false;
          break;
        }
      if (!ok) continue;
      chosen.push_back(static_cast<int>(i));
      rec(i + 1, area + a);
      chosen.pop_back();
    }
  }
  SmallEnum(const std::vector<Point2>& pts, const std::vector<OrderKTriangle>& allowed)
      : p(pts), tris(allowed), n(static_cast<int>(pts.size())) {
    // Hull area: Andrew's monotone chain on the integer coordinates, then the shoelace sum.
    std::vector<std::array<std::int64_t, 2>> q;
    for (const auto& pt : p) q.push_back({std::int64_t(pt.x), std::int64_t(pt.y)});
    std::sort(q.begin(), q.end());
    auto cr = [](const auto& o, const auto& a, const auto& b) {
      return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
    };
    std::vector<std::array<std::int64_t, 2>> h(2 * q.size());
    std::size_t m = 0;
    for (std::size_t i = 0; i < q.size(); ++i) {
      while (m >= 2 && cr(h[m - 2], h[m - 1], q[i]) <= 0) --m;
      h[m++] = q[i];
    }
    for (std::size_t i = q.size() - 1, lo = m + 1; i-- > 0;) {
      while (m >= lo && cr(h[m - 2], h[m - 1], q[i]) <= 0) --m;
      h[m++] = q[i];
    }
    h.resize(m - 1);
    std::int64_t s = 0;
    for (std::size_t i = 0; i < h.size(); ++i) {
      const auto& a = h[i];
      const auto& b = h[(i + 1) % h.size()];
      s += a[0] * b[1] - b[0] * a[1];
    }
    hull2 = s < 0 ? -s : s;
    orient.assign(n * n * n, 0);
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b)
        for (int c = 0; c < n; ++c)
          if (a != b && b != c && a != c)
            orient[(a * n + b) * n + c] = hodt::reference::exact_orientation(p[a], p[b], p[c]);
    overlaps.assign(tris.size() * tris.size(), 0);
    for (std::size_t i = 0; i < tris.size(); ++i)
      for (std::size_t j = 0; j < tris.size(); ++j)
        overlaps[i * tris.size() + j] = overlap(tris[i], tris[j]);
    uni.assign(n * n, 0);
    inter.assign(n * n, 1);
    rec(0, 0);
  }
};

TEST(ReferenceTest, AgreesWithSecondEnumeration) {
  std::mt19937 rng(777);
  int checked = 0;
  for (int iter = 0; iter < 180; ++iter) {
    int n = 4 + iter % 6;  // 4..9
    int range = iter % 2 == 0 ? 3 : 12;
    std::uniform_int_distribution<int> coord(0, range);
    std::vector<Point2> p;
    while (static_cast<int>(p.size()) < n) {
      Point2 q{double(coord(rng)), double(coord(rng))};
      if (std::find(p.begin(), p.end(), q) == p.end()) p.push_back(q);
    }
    bool collinear = true;
    for (int i = 2; i < n; ++i)
      if (hodt::reference::exact_orientation(p[0], p[1], p[i]) != 0) collinear = false;
    if (collinear) continue;
    auto all = hodt::reference::brute_order_k_all(p, 3);
    for (int k = 0; k <= 3; ++k) {
      SCOPED_TRACE(::testing::Message() << "iter " << iter << " k " << k);
      SmallEnum se(p, all[k].triangles);
      EXPECT_EQ(all[k].triangulation_count, se.count);
      Edges uni, inter;
      for (int a = 0; a < n; ++a)
        for (int b = a + 1; b < n; ++b) {
          if (se.uni[a * n + b]) uni.push_back({a, b});
          if (se.count > 0 && se.inter[a * n + b]) inter.push_back({a, b});
        }
      EXPECT_EQ(all[k].useful_edges, uni);
      EXPECT_EQ(all[k].edges_in_every_triangulation, inter);
      ++checked;
    }
  }
  EXPECT_GT(checked, 400);
}

}  // namespace
