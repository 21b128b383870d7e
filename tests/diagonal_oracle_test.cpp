// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of the diagonal oracle of the polygon DPs (src/solve/diagonal_oracle.hpp):
// every answer against a brute-force O(n) segment test written here (exact predicates), on
// random simple polygons, polygons made of Delaunay triangles (the constructor from a Delaunay
// triangulation), integer-grid polygons with collinear and cocircular vertices (segments
// through vertices and along edges), both orientations of the boundary, the free-segment
// constructor with extra points that are not vertices, and concurrent queries.
#include "../src/solve/diagonal_oracle.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <random>
#include <set>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "hodt/delaunay.hpp"
#include "hodt/domain.hpp"
#include "hodt/generate.hpp"
#include "hodt/predicates.hpp"

namespace {

using hodt::Point2;
using hodt::Sign;
using hodt::detail::DiagonalOracle;

/// The open segments ab and cd cross at one point interior to both.
bool proper_cross(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const Sign o1 = hodt::orientation(a, b, c), o2 = hodt::orientation(a, b, d);
  const Sign o3 = hodt::orientation(c, d, a), o4 = hodt::orientation(c, d, b);
  return o1 != Sign::Zero && o2 != Sign::Zero && o1 != o2 && o3 != Sign::Zero && o4 != Sign::Zero &&
         o3 != o4;
}

/// No point of `among` other than u and v on the closed segment uv.
bool through_no_point(const std::vector<Point2>& pts, const std::vector<int>& among, int u, int v) {
  for (const int w : among)
    if (w != u && w != v && hodt::on_segment(pts[u], pts[v], pts[w])) return false;
  return true;
}

/// Brute force: uv is a diagonal of the counter-clockwise polygon `ccw` (every point a vertex).
bool brute_diagonal(const std::vector<Point2>& pts, const std::vector<int>& ccw, int u, int v) {
  const std::size_t n = ccw.size();
  std::vector<int> at(pts.size());
  for (std::size_t i = 0; i < n; ++i) at[static_cast<std::size_t>(ccw[i])] = static_cast<int>(i);
  const int nx = ccw[(static_cast<std::size_t>(at[u]) + 1) % n];
  const int pv = ccw[(static_cast<std::size_t>(at[u]) + n - 1) % n];
  if (v == nx || v == pv) return false;  // a polygon edge
  if (!through_no_point(pts, ccw, u, v)) return false;
  for (std::size_t i = 0; i < n; ++i)
    if (proper_cross(pts[u], pts[v], pts[ccw[i]], pts[ccw[(i + 1) % n]])) return false;
  // Nothing crosses it: the open segment is inside or outside as it leaves u, strictly inside
  // the interior angle at u (from next counter-clockwise to previous).
  const Point2 &U = pts[u], &N = pts[nx], &P = pts[pv], &V = pts[v];
  const Sign turn = hodt::orientation(U, N, P);
  if (turn == Sign::Positive)  // convex corner
    return hodt::orientation(U, N, V) == Sign::Positive &&
           hodt::orientation(U, P, V) == Sign::Negative;
  if (turn == Sign::Zero)  // straight (P and N on opposite sides): the left of U -> N
    return hodt::orientation(U, N, V) == Sign::Positive;
  // Reflex: anything but the closed wedge from P counter-clockwise to N.
  return !(hodt::orientation(U, P, V) != Sign::Negative &&
           hodt::orientation(U, N, V) != Sign::Positive);
}

/// Brute force, free segments: no vertex on uv but u and v, no constraint crossed, not a
/// constraint itself.
bool brute_free(const std::vector<Point2>& pts, const std::vector<int>& verts,
                const std::vector<std::array<int, 2>>& cons, int u, int v) {
  if (!through_no_point(pts, verts, u, v)) return false;
  for (const auto& [a, b] : cons) {
    if ((a == u && b == v) || (a == v && b == u)) return false;
    if (proper_cross(pts[u], pts[v], pts[a], pts[b])) return false;
  }
  return true;
}

/// Checks every ordered pair of polygon vertices with both polygon constructors (the one from
/// a Delaunay triangulation too) and both orientations; counts in `from_dt` whether the
/// Delaunay triangulation has every boundary edge (the oracle then uses it).
void check_polygon(const hodt::Domain& poly, const std::string& what, int* from_dt = nullptr) {
  const std::vector<Point2>& pts = poly.points();
  const std::vector<int>& ccw = poly.boundary();
  std::vector<int> cw(ccw.rbegin(), ccw.rend());
  const hodt::DelaunayTriangulation dt = hodt::delaunay(pts);
  const DiagonalOracle cdt_ccw(pts, ccw), cdt_cw(pts, cw), dt_ccw(pts, ccw, dt), dt_cw(pts, cw, dt);
  const int n = static_cast<int>(ccw.size());
  int diagonals = 0;
  for (int u = 0; u < n; ++u)
    for (int v = 0; v < n; ++v) {
      if (u == v) continue;
      const bool want = brute_diagonal(pts, ccw, u, v);
      diagonals += want;
      ASSERT_EQ(cdt_ccw.is_diagonal(u, v), want) << what << " cdt ccw " << u << " " << v;
      ASSERT_EQ(cdt_cw.is_diagonal(u, v), want) << what << " cdt cw " << u << " " << v;
      ASSERT_EQ(dt_ccw.is_diagonal(u, v), want) << what << " dt ccw " << u << " " << v;
      ASSERT_EQ(dt_cw.is_diagonal(u, v), want) << what << " dt cw " << u << " " << v;
    }
  EXPECT_GE(diagonals, 2 * (n - 3)) << what;  // a triangulation has n - 3 diagonals
  std::set<std::pair<int, int>> edges;
  for (std::size_t a = 0; a < pts.size(); ++a)
    for (int i = dt.adjacency_begin[a]; i < dt.adjacency_begin[a + 1]; ++i)
      edges.insert({static_cast<int>(a), dt.adjacency[static_cast<std::size_t>(i)]});
  for (int i = 0; i < n; ++i)
    if (!edges.count(
            {ccw[static_cast<std::size_t>(i)], ccw[static_cast<std::size_t>((i + 1) % n)]}))
      return;
  if (from_dt) ++*from_dt;
}

/// A simple polygon on grid points made of Delaunay triangles: triangles of the Delaunay
/// triangulation of a random set of grid points, grown from one by adding a neighbour across a
/// boundary edge whose third vertex is new (the region stays a disk with every vertex on its
/// boundary). Returns the polygon (only its vertices).
hodt::Domain grid_delaunay_polygon(int grid, int points, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  std::set<std::pair<int, int>> cells;
  while (static_cast<int>(cells.size()) < points)
    cells.insert({static_cast<int>(g() % static_cast<unsigned>(grid)),
                  static_cast<int>(g() % static_cast<unsigned>(grid))});
  std::vector<Point2> pts;
  for (const auto& [x, y] : cells) pts.push_back({double(x), double(y)});
  const hodt::DelaunayTriangulation dt = hodt::delaunay(pts);
  // Boundary as a counter-clockwise cycle: next[v] for boundary vertices.
  std::vector<int> next(pts.size(), -1);
  const auto& t0 = dt.triangles[g() % dt.triangles.size()];
  for (int i = 0; i < 3; ++i) next[static_cast<std::size_t>(t0[i])] = t0[(i + 1) % 3];
  for (int round = 0; round < 4 * points; ++round) {
    // Triangles (b, a, c) on the right of a boundary edge a -> b, c not on the boundary yet.
    std::vector<std::array<int, 3>> grow;
    for (const auto& t : dt.triangles)
      for (int i = 0; i < 3; ++i) {
        const int b = t[i], a = t[(i + 1) % 3], c = t[(i + 2) % 3];
        if (next[static_cast<std::size_t>(a)] == b && next[static_cast<std::size_t>(c)] < 0)
          grow.push_back({a, c, b});
      }
    if (grow.empty()) break;
    const auto [a, c, b] = grow[g() % grow.size()];
    next[static_cast<std::size_t>(a)] = c;
    next[static_cast<std::size_t>(c)] = b;
  }
  std::vector<Point2> cycle;
  int start = -1;
  for (std::size_t v = 0; v < pts.size(); ++v)
    if (next[v] >= 0) start = static_cast<int>(v);
  int v = start;
  do {
    cycle.push_back(pts[static_cast<std::size_t>(v)]);
    v = next[static_cast<std::size_t>(v)];
  } while (v != start);
  return hodt::Domain::polygon(cycle);
}

TEST(DiagonalOracleTest, RandomSimplePolygons) {
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    const int n = 5 + static_cast<int>(seed % 26);
    check_polygon(
        hodt::Domain::polygon(hodt::random_simple_polygon(static_cast<std::size_t>(n), seed)),
        "random_simple_polygon(" + std::to_string(n) + ", " + std::to_string(seed) + ")");
  }
}

TEST(DiagonalOracleTest, DelaunayPolygonsUseTheDelaunayTriangulation) {
  int from_dt = 0;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const int n = 6 + static_cast<int>(seed % 30);
    check_polygon(
        hodt::Domain::polygon(hodt::random_delaunay_polygon(static_cast<std::size_t>(n), seed)),
        "random_delaunay_polygon(" + std::to_string(n) + ", " + std::to_string(seed) + ")",
        &from_dt);
  }
  EXPECT_EQ(from_dt, 20);
}

TEST(DiagonalOracleTest, GridPolygonsWithCollinearAndCocircularVertices) {
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    const std::size_t grid = 3 + seed % 4;
    const std::size_t n = std::min<std::size_t>(grid * grid, 4 + seed % 20);
    check_polygon(hodt::Domain::polygon(hodt::random_grid_polygon(n, grid, seed)),
                  "random_grid_polygon(" + std::to_string(n) + ", " + std::to_string(grid) + ", " +
                      std::to_string(seed) + ")");
  }
  // Made of Delaunay triangles of grid points: the constructor from the Delaunay
  // triangulation on degenerate input (when the triangulation of the vertices alone has
  // every boundary edge).
  int from_dt = 0;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    const hodt::Domain poly = grid_delaunay_polygon(4 + static_cast<int>(seed % 4),
                                                    8 + static_cast<int>(seed % 12), seed);
    check_polygon(poly, "grid_delaunay_polygon seed " + std::to_string(seed), &from_dt);
  }
  EXPECT_GE(from_dt, 10);
}

TEST(DiagonalOracleTest, HandMadeSegmentsThroughVerticesAndAlongEdges) {
  // A comb on the grid: collinear vertices along the bottom, a reflex notch.
  //  (0,2)           (4,2)
  //    |  (1,1)-(3,1) |
  //    |  |       |   |
  //  (0,0)-(1,0)...(4,0)  -- the bottom runs through (1,0), (2,0), (3,0)
  const std::vector<Point2> p{{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}, {4, 2},
                              {3, 2}, {3, 1}, {1, 1}, {1, 2}, {0, 2}};
  const hodt::Domain poly = hodt::Domain::polygon(p);
  check_polygon(poly, "comb");
  const DiagonalOracle o(poly.points(), poly.boundary());
  EXPECT_FALSE(o.is_diagonal(0, 2));   // along the bottom edges, through vertex 1
  EXPECT_FALSE(o.is_diagonal(0, 4));   // along the bottom, through 1, 2, 3
  EXPECT_FALSE(o.is_diagonal(1, 2));   // a polygon edge
  EXPECT_FALSE(o.is_diagonal(6, 9));   // through the notch, outside
  EXPECT_FALSE(o.is_diagonal(7, 9));   // (3,1)-(1,2): through the notch, outside
  EXPECT_TRUE(o.is_diagonal(2, 8));    // (2,0)-(1,1)
  EXPECT_TRUE(o.is_diagonal(0, 8));    // (0,0)-(1,1)
  EXPECT_FALSE(o.is_diagonal(10, 4));  // (0,2)-(4,0) crosses the notch
}

TEST(DiagonalOracleTest, FreeSegmentsIgnorePointsThatAreNotVertices) {
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    std::mt19937_64 g(seed);
    const bool grid = seed % 2 == 1;
    const int n = 6 + static_cast<int>(seed % 25);
    std::vector<Point2> pts;
    if (grid) {
      std::set<std::pair<int, int>> cells;
      while (static_cast<int>(cells.size()) < n)
        cells.insert({static_cast<int>(g() % 6), static_cast<int>(g() % 6)});
      for (const auto& [x, y] : cells) pts.push_back({double(x), double(y)});
      std::shuffle(pts.begin(), pts.end(), g);
    } else {
      pts = hodt::random_points(static_cast<std::size_t>(n), seed);
    }
    // About two thirds of the points are vertices; constraints: random edges of a Delaunay
    // triangulation of the vertices (pairwise non-crossing, no vertex inside).
    std::vector<int> verts;
    for (int i = 0; i < n; ++i)
      if (g() % 3 != 0) verts.push_back(i);
    if (verts.size() < 3) continue;
    std::vector<Point2> vp;
    for (const int v : verts) vp.push_back(pts[static_cast<std::size_t>(v)]);
    bool collinear = true;
    for (std::size_t i = 2; i < vp.size() && collinear; ++i)
      collinear = hodt::orientation(vp[0], vp[1], vp[i]) == Sign::Zero;
    std::vector<std::array<int, 2>> cons;
    if (!collinear) {
      const hodt::DelaunayTriangulation dt = hodt::delaunay(vp);
      for (std::size_t a = 0; a < vp.size(); ++a)
        for (int i = dt.adjacency_begin[a]; i < dt.adjacency_begin[a + 1]; ++i) {
          const int b = dt.adjacency[static_cast<std::size_t>(i)];
          if (static_cast<int>(a) < b && g() % 3 == 0)
            cons.push_back({verts[a], verts[static_cast<std::size_t>(b)]});
        }
    }
    const DiagonalOracle o(pts, verts, cons);
    for (const int u : verts)
      for (const int v : verts)
        if (u != v)
          ASSERT_EQ(o.is_diagonal(u, v), brute_free(pts, verts, cons, u, v))
              << "seed " << seed << " segment " << u << " " << v;
  }
  // Collinear vertices only (a degenerate region): free iff no vertex between, no constraint.
  const std::vector<Point2> line{{0, 0}, {1, 1}, {2, 2}, {3, 3}, {1, 0}};
  const std::vector<int> verts{0, 1, 2, 3};
  const std::vector<std::array<int, 2>> cons{{1, 2}};
  const DiagonalOracle o(line, verts, cons);
  for (const int u : verts)
    for (const int v : verts)
      if (u != v)
        EXPECT_EQ(o.is_diagonal(u, v), brute_free(line, verts, cons, u, v)) << u << " " << v;
}

TEST(DiagonalOracleTest, ConcurrentQueriesAgree) {
  const hodt::Domain poly = hodt::Domain::polygon(hodt::random_delaunay_polygon(300, 5));
  const DiagonalOracle o(poly.points(), poly.boundary(), hodt::delaunay(poly.points()));
  const int n = static_cast<int>(poly.size());
  std::vector<char> serial(static_cast<std::size_t>(n) * 64);
  const auto query = [&](int u, int j) { return o.is_diagonal(u, (u + 2 + 7 * j) % n); };
  for (int u = 0; u < n; ++u)
    for (int j = 0; j < 64; ++j)
      serial[static_cast<std::size_t>(u) * 64 + static_cast<std::size_t>(j)] = query(u, j);
  std::vector<std::vector<char>> got(4, std::vector<char>(serial.size()));
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (int u = 0; u < n; ++u)
        for (int j = 0; j < 64; ++j)
          got[static_cast<std::size_t>(t)]
             [static_cast<std::size_t>(u) * 64 + static_cast<std::size_t>(j)] =
                 query((u + 37 * t) % n, j);
    });
  for (auto& th : threads) th.join();
  for (int t = 0; t < 4; ++t)
    for (int u = 0; u < n; ++u)
      for (int j = 0; j < 64; ++j)
        ASSERT_EQ(
            got[static_cast<std::size_t>(t)]
               [static_cast<std::size_t>(u) * 64 + static_cast<std::size_t>(j)],
            serial[static_cast<std::size_t>((u + 37 * t) % n) * 64 + static_cast<std::size_t>(j)]);
}

}  // namespace
