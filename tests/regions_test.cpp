// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of the fixed-edge partition (hodt::FixedEdgePartition; Silveira & van Kreveld,
// Section 6): hand-made cases whose fixed edges are worked out by hand, k = 1 regions are
// triangles and quadrilaterals on random sets (as the paper recalls), invariants on every
// partition (each Delaunay triangle in exactly one region, sizes summing to the triangle
// count, Euler's formula for each region's size, components strictly inside, boundary walks
// along fixed edges), independence of the input order and of the Delaunay triangulation chosen
// for cocircular points, and agreement with the brute-force fixed edges on small sets.
#include "hodt/regions.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "hodt/delaunay.hpp"
#include "hodt/error.hpp"
#include "hodt/generate.hpp"
#include "hodt/order_k.hpp"
#include "reference/brute_force.hpp"

namespace {

using hodt::DelaunayTriangulation;
using hodt::FixedEdgePartition;
using hodt::OrderK;
using hodt::Point2;
using hodt::Region;
using hodt::RegionComponent;
using Edge = std::array<int, 2>;

Edge edge(int a, int b) {
  return {std::min(a, b), std::max(a, b)};
}

bool lowest_leftmost(const Point2& p, const Point2& q) {
  return p.x < q.x || (p.x == q.x && p.y < q.y);
}

double cross(const Point2& o, const Point2& a, const Point2& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

double walk_area(const std::vector<Point2>& p, const std::vector<int>& walk) {
  double a = 0;
  for (std::size_t i = 0; i < walk.size(); ++i) {
    const Point2& u = p[walk[i]];
    const Point2& v = p[walk[(i + 1) % walk.size()]];
    a += u.x * v.y - u.y * v.x;
  }
  return a / 2;
}

bool is_tree(const RegionComponent& c) {
  return c.edges.size() + 1 == c.vertices.size();
}

/// Checks every invariant of regions(k) against the OrderK's fixed edges and the partition's
/// Delaunay triangulation; returns the regions.
std::vector<Region> check_partition(const std::vector<Point2>& p, const OrderK& ok,
                                    const FixedEdgePartition& part, int k,
                                    const std::string& what) {
  SCOPED_TRACE(what + ", k = " + std::to_string(k));
  const int n = static_cast<int>(p.size());
  std::vector<int> tri_region;
  const auto regions = part.regions(k, &tri_region);
  const auto& dt = part.delaunay();
  const auto fixed = ok.fixed_edges(k);
  auto is_fixed = [&](int a, int b) {
    return std::binary_search(fixed.begin(), fixed.end(), edge(a, b));
  };
  // Every fixed edge is a Delaunay edge.
  std::set<Edge> dt_edges;
  for (const auto& t : dt.triangles)
    for (int i = 0; i < 3; ++i) dt_edges.insert(edge(t[i], t[(i + 1) % 3]));
  for (const auto& e : fixed) EXPECT_TRUE(dt_edges.count(e)) << e[0] << "-" << e[1];
  // Hull edges are fixed.
  for (std::size_t i = 0; i < dt.hull.size(); ++i)
    EXPECT_TRUE(is_fixed(dt.hull[i], dt.hull[(i + 1) % dt.hull.size()]));

  // Each Delaunay triangle in exactly one region; sizes count them; they sum to the total.
  EXPECT_EQ(tri_region.size(), dt.triangles.size());
  std::vector<std::size_t> count(regions.size(), 0);
  std::vector<double> area(regions.size(), 0);
  std::vector<std::size_t> half_edges(regions.size(), 0);  // fixed half-edges (walk lengths)
  for (std::size_t t = 0; t < dt.triangles.size(); ++t) {
    const int r = tri_region[t];
    EXPECT_TRUE(r >= 0 && r < static_cast<int>(regions.size()));
    if (r < 0 || r >= static_cast<int>(regions.size())) return regions;
    ++count[r];
    const auto& tr = dt.triangles[t];
    area[r] += cross(p[tr[0]], p[tr[1]], p[tr[2]]) / 2;
    for (int i = 0; i < 3; ++i)
      if (is_fixed(tr[i], tr[(i + 1) % 3])) ++half_edges[r];
  }
  std::size_t total = 0;
  for (std::size_t r = 0; r < regions.size(); ++r) {
    EXPECT_EQ(regions[r].size, count[r]) << "region " << r;
    total += regions[r].size;
  }
  EXPECT_EQ(total, dt.triangles.size());
  EXPECT_EQ(total, static_cast<std::size_t>(2 * n - 2) - dt.hull.size());  // Euler, whole hull

  // Adjacent triangles across a non-fixed edge share a region; across a fixed one they do not
  // (a fixed edge separates two faces, or dangles inside one: then both sides are one region).
  std::vector<int> vertex_seen(static_cast<std::size_t>(n), 0);
  std::set<Edge> walked;  // edges met on boundary walks and in components
  std::size_t all_components = 0;
  for (std::size_t r = 0; r < regions.size(); ++r) {
    const Region& R = regions[r];
    SCOPED_TRACE("region " + std::to_string(r));
    EXPECT_GE(R.boundary.size(), 3u);
    if (R.boundary.size() < 3) continue;
    // The walk: consecutive vertices are joined by fixed edges; counter-clockwise; starts at
    // its lowest-leftmost vertex.
    for (std::size_t i = 0; i < R.boundary.size(); ++i) {
      const int a = R.boundary[i], b = R.boundary[(i + 1) % R.boundary.size()];
      EXPECT_TRUE(is_fixed(a, b)) << a << "-" << b;
      walked.insert(edge(a, b));
      EXPECT_FALSE(lowest_leftmost(p[a], p[R.boundary[0]]));
      vertex_seen[a] = 1;
    }
    EXPECT_GT(walk_area(p, R.boundary), 0);
    // Components strictly inside: not on the walk, disjoint, connected by their own edges,
    // every fixed edge at their vertices listed.
    std::set<int> on_walk(R.boundary.begin(), R.boundary.end());
    std::size_t inner_walks = 0;
    bool trees = true;
    for (const auto& c : R.components) {
      EXPECT_FALSE(c.vertices.empty());
      EXPECT_TRUE(std::is_sorted(c.vertices.begin(), c.vertices.end()));
      EXPECT_TRUE(std::is_sorted(c.edges.begin(), c.edges.end()));
      std::vector<int> parent(c.vertices.size());
      std::iota(parent.begin(), parent.end(), 0);
      auto find = [&](int x) {
        while (parent[x] != x) x = parent[x] = parent[parent[x]];
        return x;
      };
      auto pos = [&](int v) {
        const auto it = std::lower_bound(c.vertices.begin(), c.vertices.end(), v);
        EXPECT_TRUE(it != c.vertices.end() && *it == v) << "edge end " << v << " not listed";
        return static_cast<int>(it - c.vertices.begin());
      };
      for (const auto& e : c.edges) {
        EXPECT_TRUE(is_fixed(e[0], e[1]));
        walked.insert(e);
        parent[find(pos(e[0]))] = find(pos(e[1]));
      }
      for (std::size_t i = 0; i < c.vertices.size(); ++i)
        EXPECT_EQ(find(static_cast<int>(i)), find(0)) << "component not connected";
      for (int v : c.vertices) {
        EXPECT_FALSE(on_walk.count(v)) << "component vertex " << v << " on the outer boundary";
        EXPECT_EQ(vertex_seen[v], 0) << "vertex " << v << " in two components";
        vertex_seen[v] = 2;
      }
      for (const auto& e : fixed)
        if (std::binary_search(c.vertices.begin(), c.vertices.end(), e[0]) ||
            std::binary_search(c.vertices.begin(), c.vertices.end(), e[1]))
          EXPECT_TRUE(std::binary_search(c.edges.begin(), c.edges.end(), e))
              << "fixed edge " << e[0] << "-" << e[1] << " missing from its component";
      if (is_tree(c))
        inner_walks += 2 * c.edges.size();
      else
        trees = false;
    }
    all_components += R.components.size();
    // Euler (angle sum): size = B + 2h - 2, B the walk lengths, h the components inside.
    EXPECT_EQ(R.size + 2, half_edges[r] + 2 * R.components.size());
    if (trees) {
      EXPECT_EQ(half_edges[r], R.boundary.size() + inner_walks);
      EXPECT_NEAR(walk_area(p, R.boundary), area[r], 1e-9 * std::fabs(area[r]));
    } else {
      EXPECT_GT(walk_area(p, R.boundary), area[r]);  // the rings enclose other regions
    }
    if (r > 0) {
      const auto& prev = regions[r - 1].boundary;
      EXPECT_TRUE(std::lexicographical_compare(
          prev.begin(), prev.end(), R.boundary.begin(), R.boundary.end(),
          [&](int u, int v) { return lowest_leftmost(p[u], p[v]); }))
          << "regions not sorted by their walks";
    }
  }
  // Every vertex is on some region's walk or in some component; every fixed edge is walked
  // or in a component.
  for (int v = 0; v < n; ++v) EXPECT_NE(vertex_seen[v], 0) << "vertex " << v;
  EXPECT_EQ(std::vector<Edge>(walked.begin(), walked.end()), fixed);

  // Planar graph counts (independent of the triangles): with C the connected components of
  // the fixed graph (isolated points included), the bounded faces number F - n + C, and every
  // component but the hull's lies strictly inside exactly one region.
  std::vector<int> parent(static_cast<std::size_t>(n));
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const auto& e : fixed) parent[find(e[0])] = find(e[1]);
  int C = 0;
  for (int v = 0; v < n; ++v) C += find(v) == v;
  EXPECT_EQ(static_cast<long>(regions.size()),
            static_cast<long>(fixed.size()) - static_cast<long>(n) + C);
  EXPECT_EQ(all_components, static_cast<std::size_t>(C - 1));

  // The figures agree with the list.
  const auto f = part.figures(k), g = hodt::figures_of(regions);
  EXPECT_EQ(f.count, g.count);
  EXPECT_EQ(f.max_size, g.max_size);
  EXPECT_EQ(f.max_components, g.max_components);
  EXPECT_DOUBLE_EQ(f.avg_size, g.avg_size);
  EXPECT_DOUBLE_EQ(f.avg_components, g.avg_components);
  EXPECT_EQ(f.count, regions.size());
  return regions;
}

std::vector<Point2> grid(int w, int h) {
  std::vector<Point2> p;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) p.push_back({double(x), double(y)});
  return p;
}

/// A Delaunay triangulation of the w x h grid (points as grid()), each cell split by its
/// diagonal '/' (pattern 0), '\' (pattern 1) or alternately (pattern 2). Only the triangles
/// and the hull are filled in (all FixedEdgePartition reads).
DelaunayTriangulation grid_triangulation(int w, int h, int pattern) {
  DelaunayTriangulation dt;
  auto id = [&](int x, int y) { return y * w + x; };
  for (int y = 0; y + 1 < h; ++y)
    for (int x = 0; x + 1 < w; ++x) {
      const int a = id(x, y), b = id(x + 1, y), c = id(x + 1, y + 1), d = id(x, y + 1);
      const bool slash = pattern == 0 || (pattern == 2 && (x + y) % 2 == 0);
      if (slash) {
        dt.triangles.push_back({a, b, c});
        dt.triangles.push_back({a, c, d});
      } else {
        dt.triangles.push_back({a, b, d});
        dt.triangles.push_back({b, c, d});
      }
    }
  for (int x = 0; x + 1 < w; ++x) dt.hull.push_back(id(x, 0));
  for (int y = 0; y + 1 < h; ++y) dt.hull.push_back(id(w - 1, y));
  for (int x = w - 1; x > 0; --x) dt.hull.push_back(id(x, h - 1));
  for (int y = h - 1; y > 0; --y) dt.hull.push_back(id(0, y));
  return dt;
}

/// The regions of `shuffled` (shuffled[i] = p[perm[i]]) in the indices of p.
std::vector<Region> unshuffle(std::vector<Region> regions, const std::vector<int>& perm) {
  for (auto& r : regions) {
    for (int& v : r.boundary) v = perm[v];
    for (auto& c : r.components) {
      for (int& v : c.vertices) v = perm[v];
      std::sort(c.vertices.begin(), c.vertices.end());
      for (auto& e : c.edges) e = edge(perm[e[0]], perm[e[1]]);
      std::sort(c.edges.begin(), c.edges.end());
    }
  }
  return regions;
}

bool collinear(const std::vector<Point2>& p) {
  for (std::size_t i = 2; i < p.size(); ++i)
    if (hodt::orientation(p[0], p[1], p[i]) != hodt::Sign::Zero) return false;
  return true;
}

// ---- hand-made cases ----------------------------------------------------------------------

TEST(RegionsTest, ConvexPosition) {
  // Points on the parabola y = x^2, x = 1..8: convex position, and no four cocircular (four
  // points of a parabola are cocircular only when their x sum to 0). Order 0: the fixed edges
  // are the Delaunay edges, every region a triangle. Order n - 3 = 5: every triangulation is
  // allowed, every diagonal is crossed by another, only the hull is fixed: one region, the
  // whole convex polygon, counter-clockwise from (1, 1) along the lower chain.
  std::vector<Point2> p;
  for (int x = 1; x <= 8; ++x) p.push_back({double(x), double(x * x)});
  const OrderK ok(p, 5);
  const FixedEdgePartition part(ok);
  const auto r0 = check_partition(p, ok, part, 0, "parabola");
  ASSERT_EQ(r0.size(), 6u);
  for (const auto& r : r0) {
    EXPECT_EQ(r.size, 1u);
    EXPECT_EQ(r.boundary.size(), 3u);
    EXPECT_TRUE(r.components.empty());
  }
  const auto r5 = check_partition(p, ok, part, 5, "parabola");
  ASSERT_EQ(r5.size(), 1u);
  EXPECT_EQ(r5[0].boundary, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7}));
  EXPECT_EQ(r5[0].size, 6u);
  EXPECT_TRUE(r5[0].components.empty());
  const auto f = part.figures(5);
  EXPECT_EQ(f.count, 1u);
  EXPECT_EQ(f.max_size, 6u);
  EXPECT_DOUBLE_EQ(f.avg_size, 6.0);
  EXPECT_EQ(f.max_components, 0u);
  for (int k = 1; k <= 4; ++k) check_partition(p, ok, part, k, "parabola");
}

TEST(RegionsTest, HexagonWithCentre) {
  // 0 (2, 0), 1 (1, 2), 2 (-1, 2), 3 (-2, 0), 4 (-1, -2), 5 (1, -2) and the centre 6 (0, 0).
  // The circle through 1, 2, 4, 5 holds 6, so the Delaunay triangulation is the unique fan
  // around 6 (k = 0: six triangles). The spoke 6-0 can only be crossed by 1-5 (2-4 misses it,
  // 1-4 and 2-5 pass through 6), whose triangle on the right must be (5, 1, 0): its circle,
  // centre (-0.5, 0) and radius 2.5, holds 2, 3, 4 and 6, order 4; the same for 6-3 by
  // symmetry. The spokes to 1, 2, 4, 5 are crossed at order 1 (e.g. 0-2 with triangle (0, 1,
  // 2): centre (0, 0.25), holding 6 only, 3 on the circle). So for k = 1..3 the fixed edges
  // are the hull and 3-6-0: two pentagons of 3 triangles; at k = 4 only the hull: one region,
  // the hexagon, with the centre an isolated point inside (6 triangles = 6 + 2 - 2).
  const std::vector<Point2> p = {{2, 0}, {1, 2}, {-1, 2}, {-2, 0}, {-1, -2}, {1, -2}, {0, 0}};
  const OrderK ok(p, 4);
  const FixedEdgePartition part(ok);
  const auto r0 = check_partition(p, ok, part, 0, "hexagon");
  ASSERT_EQ(r0.size(), 6u);
  for (const auto& r : r0) EXPECT_EQ(r.size, 1u);
  for (int k = 1; k <= 3; ++k) {
    const auto r = check_partition(p, ok, part, k, "hexagon");
    ASSERT_EQ(r.size(), 2u);
    EXPECT_EQ(r[0].boundary, (std::vector<int>{3, 4, 5, 0, 6}));
    EXPECT_EQ(r[1].boundary, (std::vector<int>{3, 6, 0, 1, 2}));
    EXPECT_EQ(r[0].size, 3u);
    EXPECT_EQ(r[1].size, 3u);
    EXPECT_TRUE(r[0].components.empty() && r[1].components.empty());
  }
  const auto r4 = check_partition(p, ok, part, 4, "hexagon");
  ASSERT_EQ(r4.size(), 1u);
  EXPECT_EQ(r4[0].boundary, (std::vector<int>{3, 4, 5, 0, 1, 2}));
  EXPECT_EQ(r4[0].size, 6u);
  ASSERT_EQ(r4[0].components.size(), 1u);
  EXPECT_EQ(r4[0].components[0], (RegionComponent{{6}, {}}));
  const auto f = part.figures(4);
  EXPECT_EQ(f.count, 1u);
  EXPECT_EQ(f.max_components, 1u);
  EXPECT_DOUBLE_EQ(f.avg_components, 1.0);
}

TEST(RegionsTest, TinyTriangleInsideAHexagon) {
  // A hexagon of radius 100 around a tiny triangle 6 (0, 1), 7 (-1, -1), 8 (1, -1). At k = 6
  // = n - 3 every triangulation is allowed and only the hull is fixed: one region of
  // 2n - 2 - 6 = 10 triangles with the three tiny points isolated inside (10 = 6 + 3 * 2 - 2).
  // At k = 3 the short edge 7-8 is still fixed (crossing it takes a long edge through the tiny
  // triangle, of order >= 4), alone inside: a component with an edge (walk of length 2) and
  // the point 6 (10 = 6 + 2 + 2 * 2 - 2); the brute force below confirms these fixed edges.
  const std::vector<Point2> p = {{100, 0},  {50, 87}, {-50, 87}, {-100, 0}, {-50, -87},
                                 {50, -87}, {0, 1},   {-1, -1},  {1, -1}};
  const OrderK ok(p, 6);
  const FixedEdgePartition part(ok);
  const auto brute = hodt::reference::brute_order_k_all(p, 6);
  for (int k = 0; k <= 6; ++k) {
    EXPECT_EQ(ok.fixed_edges(k), brute[k].fixed_edges) << k;
    check_partition(p, ok, part, k, "tiny triangle");
  }
  const auto r6 = part.regions(6);
  ASSERT_EQ(r6.size(), 1u);
  EXPECT_EQ(r6[0].boundary, (std::vector<int>{3, 4, 5, 0, 1, 2}));
  EXPECT_EQ(r6[0].size, 10u);
  // Sorted by lowest-leftmost vertex: 7 (-1, -1), 6 (0, 1), 8 (1, -1).
  EXPECT_EQ(r6[0].components, (std::vector<RegionComponent>{{{7}, {}}, {{6}, {}}, {{8}, {}}}));
  const auto r3 = part.regions(3);
  ASSERT_EQ(r3.size(), 1u);
  EXPECT_EQ(r3[0].size, 10u);
  EXPECT_EQ(r3[0].components, (std::vector<RegionComponent>{{{7, 8}, {{7, 8}}}, {{6}, {}}}));
}

TEST(RegionsTest, GridCellsAtOrderZero) {
  // A w x h integer grid: each unit cell's four corners are cocircular with nothing inside, so
  // both diagonals are Delaunay and cross: neither is fixed, the cell sides are. Regions: the
  // (w - 1)(h - 1) cells, 2 triangles each, from their lower-left corner.
  const int w = 5, h = 4;
  const auto p = grid(w, h);
  const OrderK ok(p, 4);
  const FixedEdgePartition part(ok);
  const auto r = check_partition(p, ok, part, 0, "grid");
  ASSERT_EQ(r.size(), static_cast<std::size_t>((w - 1) * (h - 1)));
  std::size_t i = 0;
  for (int x = 0; x + 1 < w; ++x)  // sorted by the lower-left corner, x first
    for (int y = 0; y + 1 < h; ++y, ++i) {
      const int a = y * w + x;
      EXPECT_EQ(r[i].boundary, (std::vector<int>{a, a + 1, a + w + 1, a + w}));
      EXPECT_EQ(r[i].size, 2u);
      EXPECT_TRUE(r[i].components.empty());
    }
  for (int k = 1; k <= 4; ++k) check_partition(p, ok, part, k, "grid");
}

TEST(RegionsTest, SizesDoNotDependOnTheDelaunayTriangulation) {
  // On grids every Delaunay triangulation splits each cell by one of its diagonals: the
  // regions (walks, sizes, components) must be the same for all of them.
  for (const auto [w, h] : {std::array<int, 2>{3, 3}, {4, 4}, {6, 5}}) {
    const auto p = grid(w, h);
    const OrderK ok(p, 6);
    const FixedEdgePartition lib(ok);
    for (int pattern = 0; pattern < 3; ++pattern) {
      const FixedEdgePartition other(ok, grid_triangulation(w, h, pattern));
      for (int k = 0; k <= ok.max_k(); ++k) {
        const std::string what = "grid " + std::to_string(w) + "x" + std::to_string(h) +
                                 " pattern " + std::to_string(pattern);
        const auto a = check_partition(p, ok, other, k, what);
        EXPECT_EQ(a, lib.regions(k)) << what << " k = " << k;
      }
    }
  }
}

TEST(RegionsTest, RejectsATriangulationThatIsNotDelaunay) {
  // A convex quadrilateral in general position: its Delaunay diagonal 0-2 is fixed at order 0;
  // the triangulation by the other diagonal misses it.
  const std::vector<Point2> p = {{0, 0}, {4, -1}, {5, 3}, {-1, 4}};
  const OrderK ok(p, 1);
  const FixedEdgePartition lib(ok);
  ASSERT_EQ(lib.regions(0).size(), 2u);
  DelaunayTriangulation bad;
  bad.triangles = {{0, 1, 3}, {1, 2, 3}};
  bad.hull = {0, 1, 2, 3};
  const auto fixed0 = ok.fixed_edges(0);
  const bool diagonal_02 = std::binary_search(fixed0.begin(), fixed0.end(), Edge{0, 2});
  if (diagonal_02) {
    EXPECT_THROW(FixedEdgePartition(ok, bad), hodt::InputError);
  } else {
    bad.triangles = {{0, 1, 2}, {0, 2, 3}};
    EXPECT_THROW(FixedEdgePartition(ok, bad), hodt::InputError);
  }
  DelaunayTriangulation clockwise = lib.delaunay();
  std::swap(clockwise.triangles[0][0], clockwise.triangles[0][1]);
  EXPECT_THROW(FixedEdgePartition(ok, clockwise), hodt::InputError);
  DelaunayTriangulation overlapping;
  overlapping.triangles = {{0, 1, 2}, {0, 1, 2}};
  overlapping.hull = {0, 1, 2, 3};
  EXPECT_THROW(FixedEdgePartition(ok, overlapping), hodt::InputError);
}

// ---- random sets --------------------------------------------------------------------------

TEST(RegionsTest, OrderOneRegionsAreTrianglesOrQuadrilaterals) {
  // Section 6: "For k = 1 ... these polygons are always empty triangles or quadrilaterals".
  for (const std::size_t n : {10u, 100u, 1000u, 4000u})
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      const auto p = hodt::random_points(n, seed);
      const OrderK ok(p, 1);
      const FixedEdgePartition part(ok);
      const auto regions = check_partition(
          p, ok, part, 1, "n = " + std::to_string(n) + ", seed " + std::to_string(seed));
      for (const auto& r : regions) {
        EXPECT_TRUE((r.boundary.size() == 3 && r.size == 1) ||
                    (r.boundary.size() == 4 && r.size == 2))
            << "a region with " << r.boundary.size() << " corners, size " << r.size;
        EXPECT_TRUE(r.components.empty());
      }
      EXPECT_EQ(part.figures(1).max_components, 0u);
      EXPECT_LE(part.figures(1).max_size, 2u);
    }
}

TEST(RegionsTest, RandomSetsUpToOrderTen) {
  for (const std::size_t n : {30u, 300u, 2000u}) {
    const auto p = hodt::random_points(n, 7);
    const OrderK ok(p, 10);
    const FixedEdgePartition part(ok);
    std::size_t previous = 0;
    for (int k = 0; k <= 10; ++k) {
      const auto r = check_partition(p, ok, part, k, "n = " + std::to_string(n));
      if (k > 0) EXPECT_LE(r.size(), previous) << "fewer fixed edges, fewer regions";
      previous = r.size();
    }
  }
}

TEST(RegionsTest, IndependentOfThePointOrder) {
  std::mt19937 rng(11);
  std::vector<std::vector<Point2>> sets = {hodt::random_points(400, 3), grid(5, 5), grid(7, 4)};
  for (const auto& p : sets) {
    const int K = 6;
    const OrderK ok(p, K);
    const FixedEdgePartition part(ok);
    for (int round = 0; round < 3; ++round) {
      std::vector<int> perm(p.size());
      std::iota(perm.begin(), perm.end(), 0);
      std::shuffle(perm.begin(), perm.end(), rng);
      std::vector<Point2> q(p.size());
      for (std::size_t i = 0; i < p.size(); ++i) q[i] = p[perm[i]];
      const OrderK okq(q, K);
      const FixedEdgePartition partq(okq);
      for (int k = 0; k <= ok.max_k(); ++k) {
        const auto a = part.regions(k);
        const auto b = unshuffle(check_partition(q, okq, partq, k, "shuffled"), perm);
        EXPECT_EQ(a, b) << "n = " << p.size() << ", k = " << k;
      }
    }
  }
}

TEST(RegionsTest, AgreesWithTheBruteForceFixedEdges) {
  // Small random and degenerate (grid) sets: the partition of the brute force's fixed edges.
  std::mt19937 rng(5);
  int checked = 0;
  for (int round = 0; round < 60; ++round) {
    const int n = 4 + round % 6;  // 4..9
    std::vector<Point2> p;
    if (round % 2 == 0) {
      std::uniform_real_distribution<double> d(-1, 1);
      for (int i = 0; i < n; ++i) p.push_back({d(rng), d(rng)});
    } else {
      auto all = grid(4, 4);
      std::shuffle(all.begin(), all.end(), rng);
      p.assign(all.begin(), all.begin() + n);
    }
    if (collinear(p)) continue;
    const auto brute = hodt::reference::brute_order_k_all(p, 6);
    const OrderK ok(p, 6);
    const FixedEdgePartition part(ok);
    for (int k = 0; k <= ok.max_k(); ++k) {
      ASSERT_EQ(ok.fixed_edges(k), brute[k].fixed_edges);
      check_partition(p, ok, part, k, "brute force round " + std::to_string(round));
    }
    ++checked;
  }
  EXPECT_GE(checked, 50);
  // The 3 x 3 grid in full.
  const auto p = grid(3, 3);
  const auto brute = hodt::reference::brute_order_k_all(p, 6);
  const OrderK ok(p, 6);
  const FixedEdgePartition part(ok);
  for (int k = 0; k <= 6; ++k) {
    EXPECT_EQ(ok.fixed_edges(k), brute[k].fixed_edges);
    check_partition(p, ok, part, k, "3x3 grid");
  }
}

}  // namespace
