// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of hodt::Domain: validation of point sets, polygons and segment domains, the culprits
// and source lines named by the errors, and the sweep against brute force on degenerate inputs.

#include "hodt/domain.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "hodt/error.hpp"
#include "hodt/predicates.hpp"
#include "test_util.hpp"

namespace {

using hodt::Domain;
using hodt::InputError;
using hodt::Point2;
using hodt::Sign;
using hodt::SourceInfo;
using Segs = std::vector<std::pair<int, int>>;

using hodt::test::input_error;

#define EXPECT_INPUT_ERROR(expr, file_, line_, ...)              \
  do {                                                           \
    const InputError e_ = input_error([&] { (void)(expr); });    \
    EXPECT_EQ(e_.file(), file_) << e_.what();                    \
    EXPECT_EQ(e_.line(), line_) << e_.what();                    \
    for (const char* part_ : {__VA_ARGS__})                      \
      EXPECT_NE(e_.description().find(part_), std::string::npos) \
          << "'" << part_ << "' not in: " << e_.what();          \
  } while (0)

/// SourceInfo with vertex i on line 10 + i, segment s on line 100 + s, hole h on 200 + h.
SourceInfo lines_of(std::size_t n, std::size_t m = 0, std::size_t h = 0) {
  SourceInfo src;
  src.file = "in.poly";
  for (std::size_t i = 0; i < n; ++i) src.vertex_line.push_back(10 + static_cast<long>(i));
  for (std::size_t i = 0; i < m; ++i) src.segment_line.push_back(100 + static_cast<long>(i));
  for (std::size_t i = 0; i < h; ++i) src.hole_line.push_back(200 + static_cast<long>(i));
  src.end_line = 999;
  return src;
}

std::vector<Point2> square4() {
  return {{0, 0}, {4, 0}, {4, 4}, {0, 4}};
}
Segs square_segs() {
  return {{0, 1}, {1, 2}, {2, 3}, {3, 0}};
}

/// Twice the signed area (exact for small integer coordinates).
double area2(const std::vector<Point2>& pts, const std::vector<int>& cycle) {
  double a = 0;
  for (std::size_t i = 0; i < cycle.size(); ++i) {
    const Point2& p = pts[static_cast<std::size_t>(cycle[i])];
    const Point2& q = pts[static_cast<std::size_t>(cycle[(i + 1) % cycle.size()])];
    a += p.x * q.y - p.y * q.x;
  }
  return a;
}

// ---------------------------------------------------------------------------------------------
// Point sets

TEST(DomainPointSet, Valid) {
  const Domain d = Domain::point_set({{0, 0}, {1, 0}, {0, 1}, {1, 1}}, {1, 2, 3, 4});
  EXPECT_EQ(d.size(), 4u);
  EXPECT_TRUE(d.is_point_set());
  EXPECT_TRUE(d.has_z());
  EXPECT_EQ(d.z()[2], 3);
  EXPECT_TRUE(d.boundary().empty());
  EXPECT_TRUE(d.interior_vertices().empty());
  EXPECT_FALSE(d.is_simple_polygon());
  EXPECT_EQ(d.point(3), (Point2{1, 1}));
}

TEST(DomainPointSet, DegenerateButValid) {
  std::vector<Point2> grid;
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 10; ++x) grid.push_back({double(x), double(y)});
  EXPECT_EQ(Domain::point_set(grid).size(), 100u);
  // 999 collinear points and one off the line.
  std::vector<Point2> line;
  for (int i = 0; i < 999; ++i) line.push_back({double(i), 3.0 * i});
  line.push_back({0, 1e-300});
  EXPECT_EQ(Domain::point_set(line).size(), 1000u);
  // Nearly collinear, decided exactly.
  EXPECT_NO_THROW(Domain::point_set({{0, 0}, {1, 1}, {1e16, 1e16 + 2}}));
  EXPECT_NO_THROW(Domain::point_set({{0.1, 0.1}, {0.2, 0.2}, {0.3, 0.30000000000000004}}));
}

TEST(DomainPointSet, TooFew) {
  SourceInfo src = lines_of(2);
  EXPECT_INPUT_ERROR(Domain::point_set({{0, 0}, {1, 0}}, {}, src), "in.poly", 999,
                     "at least 3 points", "found 2");
  EXPECT_INPUT_ERROR(Domain::point_set({}), "", 0, "found 0");
}

TEST(DomainPointSet, NotFinite) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const SourceInfo src = lines_of(4);
  EXPECT_INPUT_ERROR(Domain::point_set({{0, 0}, {1, 0}, {nan, 1}, {0, 1}}, {}, src), "in.poly", 12,
                     "vertex 2", "not finite");
  EXPECT_INPUT_ERROR(Domain::point_set({{0, 0}, {1, -inf}, {1, 1}, {0, 1}}, {}, src), "in.poly", 11,
                     "vertex 1", "not finite");
  EXPECT_INPUT_ERROR(Domain::point_set({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {0, 0, 0, inf}, src),
                     "in.poly", 13, "vertex 3", "elevation", "not finite");
  EXPECT_INPUT_ERROR(Domain::point_set({{0, 0}, {1, 0}, {1, 1}}, {0, 0}), "", 0, "2 values",
                     "3 points");
}

TEST(DomainPointSet, Duplicates) {
  const SourceInfo src = lines_of(6);
  // Vertices 1 and 4 are equal, so are 2 and 5: the first repeat in input order is reported.
  EXPECT_INPUT_ERROR(Domain::point_set({{0, 0}, {1, 0}, {0, 1}, {1, 1}, {1, 0}, {0, 1}}, {}, src),
                     "in.poly", 14, "duplicate", "vertex 4", "vertex 1");
  EXPECT_INPUT_ERROR(Domain::point_set({{0, 0}, {1, 0}, {0, 1}, {0, 1}, {0, 1}}, {}, src),
                     "in.poly", 13, "vertex 3", "vertex 2");
  // -0 and +0 are the same point.
  EXPECT_INPUT_ERROR(Domain::point_set({{0, 0}, {1, 0}, {-0.0, 0}}), "", 0, "vertex 2", "vertex 0");
}

TEST(DomainPointSet, Collinear) {
  SourceInfo src = lines_of(4);
  EXPECT_INPUT_ERROR(Domain::point_set({{0, 0}, {1, 1}, {3, 3}, {-2, -2}}, {}, src), "in.poly", 999,
                     "collinear");
  EXPECT_INPUT_ERROR(Domain::point_set({{0.1, 0.1}, {0.2, 0.2}, {0.3, 0.3}, {1e-17, 1e-17}}), "", 0,
                     "all 4 points are collinear");
  src.end_line = 0;
  EXPECT_INPUT_ERROR(Domain::point_set({{0, 0}, {1, 0}, {2, 0}}, {}, src), "in.poly", 0,
                     "collinear");
}

TEST(DomainPointSet, MessageFormat) {
  SourceInfo src = lines_of(4);
  src.file = "pts.xyz";
  const InputError e = input_error([&] {
    Domain::point_set({{0, 0}, {1, 0}, {0, 1}, {1, 0}}, {}, src);
  });
  EXPECT_EQ(std::string(e.what()),
            "pts.xyz:13: duplicate point: vertex 3 (1, 0) is the same as vertex 1");
  // Without a source, what() is the description alone.
  const InputError f = input_error([] { Domain::point_set({{0, 0}, {1, 0}, {0, 1}, {1, 0}}); });
  EXPECT_EQ(std::string(f.what()), "duplicate point: vertex 3 (1, 0) is the same as vertex 1");
}

// ---------------------------------------------------------------------------------------------
// Polygons

TEST(DomainPolygon, CounterClockwiseKept) {
  const Domain d = Domain::polygon(square4());
  EXPECT_EQ(d.boundary(), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_TRUE(d.is_simple_polygon());
  EXPECT_FALSE(d.is_point_set());
  EXPECT_TRUE(d.segments().empty());
  EXPECT_TRUE(d.interior_vertices().empty());
}

TEST(DomainPolygon, ClockwiseReversed) {
  const Domain d = Domain::polygon({{0, 0}, {0, 4}, {4, 4}, {4, 0}});
  EXPECT_EQ(d.boundary(), (std::vector<int>{0, 3, 2, 1}));
  EXPECT_GT(area2(d.points(), d.boundary()), 0);
}

TEST(DomainPolygon, DegenerateButValid) {
  // Collinear consecutive vertices along every side.
  const Domain a = Domain::polygon(
      {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {3, 1}, {3, 2}, {2, 2}, {1, 2}, {0, 2}, {0, 1}});
  EXPECT_EQ(a.boundary().size(), 10u);
  // A comb whose teeth come close to each other on integer coordinates; starts at a reflex
  // vertex.
  const Domain b = Domain::polygon({{2, 1},
                                    {3, 3},
                                    {3, 0},
                                    {4, 0},
                                    {4, 3},
                                    {5, 3},
                                    {5, 0},
                                    {6, 0},
                                    {6, 4},
                                    {0, 4},
                                    {0, 0},
                                    {1, 0},
                                    {1, 3}});
  EXPECT_GT(area2(b.points(), b.boundary()), 0);
  EXPECT_EQ(b.boundary()[0], 0);
  // Vertical and horizontal edges only, clockwise.
  const Domain c =
      Domain::polygon({{0, 0}, {0, 3}, {1, 3}, {1, 1}, {2, 1}, {2, 3}, {3, 3}, {3, 0}});
  EXPECT_EQ(c.boundary(), (std::vector<int>{0, 7, 6, 5, 4, 3, 2, 1}));
  // A triangle.
  EXPECT_NO_THROW(Domain::polygon({{0, 0}, {1, 0}, {0, 1}}));
}

TEST(DomainPolygon, SelfIntersecting) {
  const SourceInfo src = lines_of(4);
  // Bow tie: edges 0 (0-1) and 2 (2-3) cross; reported on the line of the later edge's first
  // vertex (a polygon has no segment lines).
  EXPECT_INPUT_ERROR(Domain::polygon({{0, 0}, {1, 1}, {1, 0}, {0, 1}}, {}, src), "in.poly", 12,
                     "intersects itself", "edge 0 (vertices 0-1)", "edge 2 (vertices 2-3)");
}

TEST(DomainPolygon, TouchingItself) {
  const SourceInfo src = lines_of(5);
  // Vertex 4 lies on edge 0.
  EXPECT_INPUT_ERROR(Domain::polygon({{0, 0}, {4, 0}, {4, 4}, {2, 0}, {0, 4}}, {}, src), "in.poly",
                     13, "vertex 3", "edge 0 (vertices 0-1)");
  // A spike folding back on itself: 1 -> 2 -> 3 with 3 between 1 and 2.
  EXPECT_INPUT_ERROR(Domain::polygon({{0, 0}, {2, 0}, {4, 0}, {3, 0}, {2, 3}}), "", 0, "vertex 3",
                     "edge 1 (vertices 1-2)");
  // Two vertices touching (a figure eight through one point is a duplicate point).
  EXPECT_INPUT_ERROR(Domain::polygon({{0, 0}, {2, 2}, {4, 0}, {4, 4}, {2, 2}, {0, 4}}), "", 0,
                     "duplicate", "vertex 4", "vertex 1");
}

TEST(DomainPolygon, CollinearOverlap) {
  // Edges 0 (0-1) and 3 (3-4) are collinear and overlap: vertex 3 is inside edge 0.
  EXPECT_INPUT_ERROR(Domain::polygon({{0, 0}, {3, 0}, {3, 1}, {1, 0}, {0, 2}}), "", 0, "vertex 3",
                     "edge 0");
}

// ---------------------------------------------------------------------------------------------
// Segment domains (Triangle's .poly)

TEST(DomainSegments, SquareWithInteriorPieces) {
  std::vector<Point2> pts = square4();
  pts.insert(pts.end(), {{1, 1}, {2, 1}, {3, 3}, {1, 3}});  // 4..7
  Segs segs = square_segs();
  segs.insert(segs.end(), {{4, 5}, {5, 6}});  // an interior chain; 7 is an isolated point
  const Domain d = Domain::from_segments(pts, {}, segs, {});
  EXPECT_EQ(d.boundary(), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(d.segments(), (Segs{{4, 5}, {5, 6}}));
  EXPECT_EQ(d.interior_vertices(), (std::vector<int>{4, 5, 6, 7}));
  EXPECT_FALSE(d.is_simple_polygon());
  EXPECT_FALSE(d.is_point_set());
}

TEST(DomainSegments, ClockwiseAndShuffled) {
  // The boundary segments in arbitrary order and directions, the cycle clockwise by index.
  const std::vector<Point2> pts = {{0, 4}, {4, 4}, {4, 0}, {0, 0}, {2, 2}};
  const Domain d = Domain::from_segments(pts, {}, {{2, 1}, {3, 0}, {3, 2}, {0, 1}}, {});
  EXPECT_EQ(d.boundary(), (std::vector<int>{0, 3, 2, 1}));
  EXPECT_GT(area2(pts, d.boundary()), 0);
  EXPECT_EQ(d.interior_vertices(), (std::vector<int>{4}));
}

TEST(DomainSegments, HoleInsideInnerCycle) {
  std::vector<Point2> pts = square4();
  pts.insert(pts.end(), {{1, 1}, {3, 1}, {3, 3}, {1, 3}});
  Segs segs = square_segs();
  segs.insert(segs.end(), {{4, 5}, {5, 6}, {6, 7}, {7, 4}});
  const Domain d = Domain::from_segments(pts, {1, 2, 3, 4, 5, 6, 7, 8}, segs, {{2, 2}});
  EXPECT_EQ(d.holes().size(), 1u);
  EXPECT_EQ(d.segments().size(), 4u);
  EXPECT_TRUE(d.has_z());
  // A cycle nested in a cycle nested in the boundary is fine too.
  pts.insert(pts.end(), {{1.5, 1.5}, {2.5, 1.5}, {2.5, 2.5}});
  segs.insert(segs.end(), {{8, 9}, {9, 10}, {10, 8}});
  EXPECT_NO_THROW(Domain::from_segments(pts, {}, segs, {{1.2, 2}}));
}

/// tests/data/hole-island.poly: the square 0..10, the segment squares [2,8]^2 (vertices 4-7)
/// and [4,6]^2 (vertices 8-11), counter-clockwise.
std::vector<Point2> nested_squares() {
  return {{0, 0}, {10, 0}, {10, 10}, {0, 10}, {2, 2}, {8, 2},
          {8, 8}, {2, 8},  {4, 4},   {6, 4},  {6, 6}, {4, 6}};
}
Segs nested_square_segs() {
  return {{0, 1}, {1, 2}, {2, 3}, {3, 0},  {4, 5},   {5, 6},
          {6, 7}, {7, 4}, {8, 9}, {9, 10}, {10, 11}, {11, 8}};
}

TEST(DomainHoles, AHoleRemovesItsFaceOnlyAsInTriangle) {
  // An island in a lake: the hole between the inner squares removes the annulus; the outer ring
  // (outside [2,8]^2) and the island (inside [4,6]^2) stay.
  const Domain lake = Domain::from_segments(nested_squares(), {}, nested_square_segs(), {{3, 3}});
  ASSERT_EQ(lake.boundary(), (std::vector<int>{0, 1, 2, 3}));
  ASSERT_EQ(lake.segments().size(), 8u);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(lake.boundary_edge_hole(i), -1) << i;
  for (std::size_t s = 0; s < 4; ++s) {  // [2,8]^2, counter-clockwise: the annulus on its left
    EXPECT_EQ(lake.segment_side_hole(s, true), 0) << s;
    EXPECT_EQ(lake.segment_side_hole(s, false), -1) << s;
  }
  for (std::size_t s = 4; s < 8; ++s) {  // [4,6]^2: the island on its left, the annulus right
    EXPECT_EQ(lake.segment_side_hole(s, true), -1) << s;
    EXPECT_EQ(lake.segment_side_hole(s, false), 0) << s;
  }
  // A hole in the outer ring would remove the ring, leaving the boundary's corners in no
  // triangle: bad input naming vertex 0.
  const hodt::InputError e = hodt::test::input_error([] {
    (void)Domain::from_segments(nested_squares(), {}, nested_square_segs(), {{1, 1}});
  });
  EXPECT_NE(std::string(e.what()).find("vertex 0 (0, 0) is on the boundary and hole 0 (1, 1)"),
            std::string::npos)
      << e.what();
  // A hole on the island removes the island only; two holes in one face are reported by the
  // first in input order. Segments given clockwise: left and right swap.
  Segs cw = nested_square_segs();
  for (auto& [a, b] : cw) std::swap(a, b);
  const Domain island = Domain::from_segments(nested_squares(), {}, cw, {{5.5, 5.5}, {5, 5}});
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(island.boundary_edge_hole(i), -1) << i;
  for (std::size_t s = 0; s < 4; ++s) {
    EXPECT_EQ(island.segment_side_hole(s, true), -1) << s;
    EXPECT_EQ(island.segment_side_hole(s, false), -1) << s;
  }
  for (std::size_t s = 4; s < 8; ++s) {
    EXPECT_EQ(island.segment_side_hole(s, true), -1) << s;
    EXPECT_EQ(island.segment_side_hole(s, false), 0) << s;
  }
  // Without holes every side is kept.
  const Domain none = Domain::from_segments(nested_squares(), {}, nested_square_segs(), {});
  EXPECT_EQ(none.boundary_edge_hole(0), -1);
  EXPECT_EQ(none.segment_side_hole(0, true), -1);
  EXPECT_EQ(none.segment_side_hole(0, false), -1);
}

TEST(DomainHoles, APointInsideAHoleIsAnError) {
  // The interior point (5, 5) on the island is kept; at (3, 3) it is in the annulus.
  std::vector<Point2> pts = nested_squares();
  pts.push_back({5, 5});
  EXPECT_NO_THROW(Domain::from_segments(pts, {}, nested_square_segs(), {{3, 3}}));
  pts.back() = {3, 7};
  EXPECT_INPUT_ERROR(
      Domain::from_segments(pts, {}, nested_square_segs(), {{3, 3}}, lines_of(13, 12, 1)),
      "in.poly", 22, "vertex 12 (3, 7) lies inside hole 0 (3, 3)",
      "every input point must be a vertex");
  // A chain of segments inside the hole: its vertices are lost too.
  pts.push_back({3, 5});
  Segs segs = nested_square_segs();
  segs.push_back({12, 13});
  EXPECT_INPUT_ERROR(Domain::from_segments(pts, {}, segs, {{3, 3}}, lines_of(14, 13, 1)), "in.poly",
                     22, "vertex 12 (3, 7) lies inside hole 0 (3, 3)");
  // The island's corners between two removed faces (the annulus and the island itself).
  EXPECT_INPUT_ERROR(Domain::from_segments(nested_squares(), {}, nested_square_segs(),
                                           {{3, 3}, {5, 5}}, lines_of(12, 12, 2)),
                     "in.poly", 18, "vertex 8 (4, 4) lies inside hole");
  // A hole in the ring removes the ring (as in Triangle) and would leave the outer boundary's
  // corners in no triangle: an error too.
  EXPECT_INPUT_ERROR(Domain::from_segments(nested_squares(), {}, nested_square_segs(), {{1, 1}},
                                           lines_of(12, 12, 1)),
                     "in.poly", 10, "vertex 0 (0, 0) is on the boundary and hole 0 (1, 1)",
                     "every input point must be a vertex");
}

TEST(DomainHoles, HolesThatRemoveEverythingAreAnError) {
  EXPECT_INPUT_ERROR(
      Domain::from_segments(square4(), {}, square_segs(), {{1, 1}}, lines_of(4, 4, 1)), "in.poly",
      200, "hole 0 (1, 1) removes the whole domain");
  // Every face of the nested squares removed, by three hole points (one of them twice).
  EXPECT_INPUT_ERROR(Domain::from_segments(nested_squares(), {}, nested_square_segs(),
                                           {{1, 1}, {3, 3}, {5, 5}, {1, 2}}, lines_of(12, 12, 4)),
                     "in.poly", 200,
                     "the 4 holes (hole 0 (1, 1) and the others) remove the whole domain");
  // One face removed by two hole points: fine (two faces removed would leave the corners
  // between them in no triangle, an error of its own, see APointInsideAHoleIsAnError).
  EXPECT_NO_THROW(
      Domain::from_segments(nested_squares(), {}, nested_square_segs(), {{3, 3}, {7, 7}}));
}

TEST(DomainSegments, NoSegmentsIsPointSet) {
  const Domain d = Domain::from_segments(square4(), {}, {}, {});
  EXPECT_TRUE(d.is_point_set());
  EXPECT_INPUT_ERROR(Domain::from_segments(square4(), {}, {}, {{1, 1}}, lines_of(4, 0, 1)),
                     "in.poly", 200, "hole 0", "segments");
}

TEST(DomainSegments, BadIndices) {
  const SourceInfo src = lines_of(4, 5);
  Segs segs = square_segs();
  segs.push_back({1, 4});
  EXPECT_INPUT_ERROR(Domain::from_segments(square4(), {}, segs, {}, src), "in.poly", 104,
                     "segment 4", "index 4 out of range");
  segs.back() = {-1, 2};
  EXPECT_INPUT_ERROR(Domain::from_segments(square4(), {}, segs, {}, src), "in.poly", 104,
                     "index -1");
  segs.back() = {2, 2};
  EXPECT_INPUT_ERROR(Domain::from_segments(square4(), {}, segs, {}, src), "in.poly", 104,
                     "segment 4 joins vertex 2 to itself");
  segs.back() = {2, 1};
  EXPECT_INPUT_ERROR(Domain::from_segments(square4(), {}, segs, {}, src), "in.poly", 104,
                     "segment 4 repeats segment 1 (vertices 1-2)");
}

TEST(DomainSegments, SelfIntersectingBoundary) {
  const SourceInfo src = lines_of(4, 4);
  EXPECT_INPUT_ERROR(
      Domain::from_segments({{0, 0}, {1, 1}, {1, 0}, {0, 1}}, {}, square_segs(), {}, src),
      "in.poly", 102, "boundary intersects itself", "segment 0 (vertices 0-1)",
      "segment 2 (vertices 2-3)");
}

TEST(DomainSegments, BoundaryTouchesItself) {
  const SourceInfo src = lines_of(5, 5);
  EXPECT_INPUT_ERROR(Domain::from_segments({{0, 0}, {4, 0}, {4, 4}, {0, 4}, {2, 0}}, {},
                                           {{0, 1}, {1, 2}, {2, 4}, {4, 3}, {3, 0}}, {}, src),
                     "in.poly", 14, "boundary touches itself", "vertex 4",
                     "segment 0 (vertices 0-1)");
}

TEST(DomainSegments, OpenChain) {
  const SourceInfo src = lines_of(4, 3);
  EXPECT_INPUT_ERROR(Domain::from_segments(square4(), {}, {{0, 1}, {1, 2}, {2, 3}}, {}, src),
                     "in.poly", 10, "not closed", "from vertex 0 to vertex 3");
  // The lowest point on no segment, only an open chain elsewhere.
  EXPECT_INPUT_ERROR(Domain::from_segments(square4(), {}, {{1, 2}, {2, 3}}, {}, src), "in.poly", 11,
                     "not closed", "from vertex 1 to vertex 3");
}

TEST(DomainSegments, OpenChainOutside) {
  std::vector<Point2> pts = square4();
  pts.insert(pts.end(), {{5, 0}, {6, 1}, {5, 3}});
  Segs segs = square_segs();
  segs.insert(segs.end(), {{4, 5}, {5, 6}});
  EXPECT_INPUT_ERROR(Domain::from_segments(pts, {}, segs, {}, lines_of(7, 6)), "in.poly", 104,
                     "segment 4 (vertices 4-5) lies outside the boundary");
}

TEST(DomainSegments, TwoCycles) {
  std::vector<Point2> pts = square4();
  pts.insert(pts.end(), {{5, 0}, {6, 0}, {6, 1}});
  Segs segs = square_segs();
  segs.insert(segs.end(), {{4, 5}, {5, 6}, {6, 4}});
  EXPECT_INPUT_ERROR(Domain::from_segments(pts, {}, segs, {}, lines_of(7, 7)), "in.poly", 104,
                     "more than one boundary cycle", "segment 4");
  // The same, with the second cycle given first.
  Segs rev(segs.rbegin(), segs.rend());
  EXPECT_INPUT_ERROR(Domain::from_segments(pts, {}, rev, {}, lines_of(7, 7)), "in.poly", 100,
                     "more than one boundary cycle", "segment 0 (vertices 6-4)");
  // Lowest point outside every cycle.
  pts.push_back({-1, 2});
  EXPECT_INPUT_ERROR(Domain::from_segments(pts, {}, square_segs(), {}, lines_of(8, 4)), "in.poly",
                     17, "vertex 7", "outside the boundary");
}

TEST(DomainSegments, DegreeNotTwo) {
  std::vector<Point2> pts = square4();
  pts.push_back({2, 2});
  Segs segs = square_segs();
  segs.push_back({4, 1});  // a segment from inside touching the boundary at vertex 1
  EXPECT_INPUT_ERROR(Domain::from_segments(pts, {}, segs, {}, lines_of(5, 5)), "in.poly", 11,
                     "vertex 1 is on 3 segments");
  // A chord between two boundary vertices.
  pts.back() = {1, 2};
  segs.back() = {0, 2};
  EXPECT_INPUT_ERROR(Domain::from_segments(pts, {}, segs, {}, lines_of(5, 5)), "in.poly", 10,
                     "vertex 0 is on 3 segments");
}

TEST(DomainSegments, InteriorSegmentsCross) {
  std::vector<Point2> pts = square4();
  pts.insert(pts.end(), {{1, 1}, {3, 3}, {1, 3}, {3, 1}});
  Segs segs = square_segs();
  segs.insert(segs.end(), {{4, 5}, {6, 7}});
  EXPECT_INPUT_ERROR(Domain::from_segments(pts, {}, segs, {}, lines_of(8, 6)), "in.poly", 105,
                     "segment 4 (vertices 4-5) crosses segment 5 (vertices 6-7)");
  // Sharing an endpoint is fine, overlapping is not.
  segs.back() = {5, 6};
  EXPECT_NO_THROW(Domain::from_segments(pts, {}, segs, {}));
  pts.push_back({2, 2});
  segs.back() = {8, 5};
  EXPECT_INPUT_ERROR(Domain::from_segments(pts, {}, segs, {}, lines_of(9, 6)), "in.poly", 18,
                     "vertex 8", "lies on segment 4 (vertices 4-5)");
}

TEST(DomainSegments, SegmentCrossesBoundary) {
  std::vector<Point2> pts = square4();
  pts.insert(pts.end(), {{2, 2}, {6, 2}});
  Segs segs = square_segs();
  segs.push_back({4, 5});
  EXPECT_INPUT_ERROR(Domain::from_segments(pts, {}, segs, {}, lines_of(6, 5)), "in.poly", 104,
                     "crosses the boundary", "segment 1 (vertices 1-2)",
                     "segment 4 (vertices 4-5)");
  // Passing through a boundary vertex.
  pts.back() = {6, 6};
  EXPECT_INPUT_ERROR(Domain::from_segments(pts, {}, segs, {}, lines_of(6, 5)), "in.poly", 12,
                     "vertex 2", "segment 4 (vertices 4-5)");
}

TEST(DomainSegments, VertexOnSegment) {
  std::vector<Point2> pts = square4();
  pts.insert(pts.end(), {{1, 1}, {3, 3}, {2, 2}});
  Segs segs = square_segs();
  segs.push_back({4, 5});
  EXPECT_INPUT_ERROR(Domain::from_segments(pts, {}, segs, {}, lines_of(7, 5)), "in.poly", 16,
                     "vertex 6 (2, 2) lies on segment 4 (vertices 4-5)");
  // An isolated vertex on the boundary.
  pts.back() = {4, 1};
  EXPECT_INPUT_ERROR(Domain::from_segments(pts, {}, segs, {}, lines_of(7, 5)), "in.poly", 16,
                     "vertex 6 (4, 1) lies on segment 1 (vertices 1-2)");
}

TEST(DomainSegments, VertexOutside) {
  std::vector<Point2> pts = square4();
  pts.insert(pts.end(), {{2, 2}, {5, 2}});
  EXPECT_INPUT_ERROR(Domain::from_segments(pts, {}, square_segs(), {}, lines_of(6, 4)), "in.poly",
                     15, "vertex 5 (5, 2) lies outside the boundary");
  // Outside a non-convex boundary, in the notch, level with a vertex.
  const std::vector<Point2> u = {{0, 0}, {3, 0}, {3, 3}, {2, 3},  {2, 1},
                                 {1, 1}, {1, 3}, {0, 3}, {1.5, 2}};
  const Segs us = {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 5}, {5, 6}, {6, 7}, {7, 0}};
  EXPECT_INPUT_ERROR(Domain::from_segments(u, {}, us, {}, lines_of(9, 8)), "in.poly", 18,
                     "vertex 8", "outside");
  // (1.5, 1) is on the boundary segment 4-5.
  std::vector<Point2> u2(u.begin(), u.end() - 1);
  u2.push_back({1.5, 1});
  EXPECT_INPUT_ERROR(Domain::from_segments(u2, {}, us, {}), "", 0, "vertex 8",
                     "segment 4 (vertices 4-5)");
  // (1.5, 0.5) and (2.5, 2) are inside.
  u2.back() = {1.5, 0.5};
  u2.push_back({2.5, 2});
  EXPECT_EQ(Domain::from_segments(u2, {}, us, {}).interior_vertices(), (std::vector<int>{8, 9}));
}

TEST(DomainSegments, Holes) {
  std::vector<Point2> pts = square4();
  pts.insert(pts.end(), {{1, 1}, {3, 1}, {3, 3}, {1, 3}});
  Segs segs = square_segs();
  segs.insert(segs.end(), {{4, 5}, {5, 6}, {6, 7}, {7, 4}});
  const SourceInfo src = lines_of(8, 8, 2);
  EXPECT_INPUT_ERROR(Domain::from_segments(pts, {}, segs, {{2, 2}, {5, 5}}, src), "in.poly", 201,
                     "hole 1 (5, 5) lies outside the boundary");
  EXPECT_INPUT_ERROR(Domain::from_segments(pts, {}, segs, {{2, 1}}, src), "in.poly", 200,
                     "hole 0 (2, 1) lies on segment 4 (vertices 4-5)");
  EXPECT_INPUT_ERROR(Domain::from_segments(pts, {}, segs, {{3, 3}}, src), "in.poly", 200,
                     "hole 0 (3, 3) lies on vertex 6");
  EXPECT_INPUT_ERROR(Domain::from_segments(pts, {}, segs, {{0, 2}}, src), "in.poly", 200,
                     "hole 0 (0, 2) lies on segment 3 (vertices 3-0)");
  EXPECT_INPUT_ERROR(
      Domain::from_segments(pts, {}, segs, {{std::numeric_limits<double>::quiet_NaN(), 0}}, src),
      "in.poly", 200, "hole 0", "not finite");
  // Two equal hole points are harmless.
  EXPECT_NO_THROW(Domain::from_segments(pts, {}, segs, {{2, 2}, {2, 2}}, src));
}

TEST(DomainSegments, VertexFile) {
  // Vertex errors point into the .node file, segment errors into the .poly.
  SourceInfo src = lines_of(5, 5);
  src.vertex_file = "in.node";
  std::vector<Point2> pts = square4();
  pts.push_back({9, 9});
  EXPECT_INPUT_ERROR(Domain::from_segments(pts, {}, square_segs(), {}, src), "in.node", 14,
                     "vertex 4");
  pts.back() = {2, 2};
  Segs segs = square_segs();
  segs.push_back({0, 0});
  EXPECT_INPUT_ERROR(Domain::from_segments(pts, {}, segs, {}, src), "in.poly", 104, "segment 4");
}

// ---------------------------------------------------------------------------------------------
// Against brute force, on small integer grids (many collinear and touching configurations).

int sgn(Sign s) {
  return static_cast<int>(s);
}

/// Closed segments [a,b] and [c,d] share a point other than a common endpoint (brute force).
bool brute_conflict(const std::vector<Point2>& p, std::pair<int, int> s, std::pair<int, int> t) {
  const auto [a, b] = s;
  const auto [c, d] = t;
  auto on = [&](int x, int y, int z) { return hodt::on_segment(p[x], p[y], p[z]); };
  for (int u : {c, d})
    if (u != a && u != b && on(a, b, u)) return true;
  for (int u : {a, b})
    if (u != c && u != d && on(c, d, u)) return true;
  const bool shared = a == c || a == d || b == c || b == d;
  if (shared) return false;  // no other endpoint on the other segment: they meet only there
  const int o1 = sgn(hodt::orientation(p[a], p[b], p[c]));
  const int o2 = sgn(hodt::orientation(p[a], p[b], p[d]));
  const int o3 = sgn(hodt::orientation(p[c], p[d], p[a]));
  const int o4 = sgn(hodt::orientation(p[c], p[d], p[b]));
  return o1 * o2 < 0 && o3 * o4 < 0;
}

bool brute_collinear(const std::vector<Point2>& p) {
  for (std::size_t i = 2; i < p.size(); ++i)
    if (hodt::orientation(p[0], p[1], p[i]) != Sign::Zero) return false;
  return true;
}

bool brute_polygon_ok(const std::vector<Point2>& p) {
  const int n = static_cast<int>(p.size());
  if (brute_collinear(p)) return false;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (brute_conflict(p, {i, (i + 1) % n}, {j, (j + 1) % n})) return false;
  return true;
}

/// q strictly inside the polygon `cycle` (q on no edge): crossing number, exact.
bool brute_inside(const std::vector<Point2>& p, const std::vector<int>& cycle, Point2 q) {
  bool in = false;
  for (std::size_t i = 0; i < cycle.size(); ++i) {
    const Point2& a = p[static_cast<std::size_t>(cycle[i])];
    const Point2& b = p[static_cast<std::size_t>(cycle[(i + 1) % cycle.size()])];
    if ((a.y > q.y) != (b.y > q.y)) {
      const Sign o = hodt::orientation(a, b, q);
      if (b.y > a.y ? o == Sign::Positive : o == Sign::Negative) in = !in;
    }
  }
  return in;
}

/// The contract, by brute force: one component of the segments is a simple cycle and every
/// other vertex and every hole lies strictly inside it; no two segments meet except at a
/// shared endpoint, no vertex or hole lies on a segment it is not an endpoint of.
bool brute_pslg_ok(const std::vector<Point2>& p, const Segs& segs, const std::vector<Point2>& holes,
                   std::vector<int>* boundary_set) {
  const int n = static_cast<int>(p.size());
  if (brute_collinear(p)) return false;
  for (std::size_t i = 0; i < segs.size(); ++i) {
    auto [a, b] = segs[i];
    if (a == b) return false;
    for (std::size_t j = 0; j < i; ++j) {
      auto [c, d] = segs[j];
      if (std::minmax(a, b) == std::minmax(c, d)) return false;
      if (brute_conflict(p, segs[i], segs[j])) return false;
    }
    for (int v = 0; v < n; ++v)
      if (v != a && v != b && hodt::on_segment(p[a], p[b], p[v])) return false;
    for (const Point2& h : holes)
      if (hodt::on_segment(p[a], p[b], h)) return false;
  }
  for (const Point2& h : holes)
    if (std::find(p.begin(), p.end(), h) != p.end()) return false;
  if (segs.empty()) return holes.empty();
  std::vector<int> comp(n);
  std::iota(comp.begin(), comp.end(), 0);
  for (bool changed = true; changed;) {
    changed = false;
    for (auto [a, b] : segs) {
      const int c = std::min(comp[a], comp[b]);
      if (comp[a] != c || comp[b] != c) comp[a] = comp[b] = c, changed = true;
    }
  }
  std::vector<int> deg(n, 0);
  for (auto [a, b] : segs) ++deg[a], ++deg[b];
  for (int c = 0; c < n; ++c) {
    bool has = false, cyc = true;
    for (int v = 0; v < n; ++v)
      if (comp[v] == c) has = has || deg[v] > 0, cyc = cyc && deg[v] == 2;
    if (!has || !cyc) continue;
    // Walk the cycle.
    std::vector<int> cycle;
    int start = -1;
    for (int v = 0; v < n && start < 0; ++v)
      if (comp[v] == c) start = v;
    int prev = -1, cur = start;
    do {
      cycle.push_back(cur);
      int next = -1;
      for (auto [a, b] : segs) {
        if (a == cur && b != prev && next < 0)
          next = b;
        else if (b == cur && a != prev && next < 0)
          next = a;
      }
      prev = cur;
      cur = next;
    } while (cur != start);
    bool all_inside = true;
    for (int v = 0; v < n && all_inside; ++v)
      if (comp[v] != c && !brute_inside(p, cycle, p[v])) all_inside = false;
    for (const Point2& h : holes)
      if (!brute_inside(p, cycle, h)) all_inside = false;
    if (all_inside) {
      if (boundary_set)
        *boundary_set = cycle, std::sort(boundary_set->begin(), boundary_set->end());
      return true;
    }
  }
  return false;
}

TEST(DomainBruteForce, RandomGridPolygons) {
  std::mt19937 rng(12345);
  int valid = 0, invalid = 0;
  for (int run = 0; run < 20000; ++run) {
    const int g = 3 + run % 4;
    const int n = 3 + static_cast<int>(rng() % 6);
    std::vector<Point2> cells;
    for (int x = 0; x < g; ++x)
      for (int y = 0; y < g; ++y) cells.push_back({double(x), double(y)});
    std::shuffle(cells.begin(), cells.end(), rng);
    if (n > static_cast<int>(cells.size())) continue;
    std::vector<Point2> p(cells.begin(), cells.begin() + n);
    const bool expect = brute_polygon_ok(p);
    bool got = true;
    try {
      const Domain d = Domain::polygon(p);
      ASSERT_GT(area2(p, d.boundary()), 0);
      std::vector<int> b = d.boundary();
      ASSERT_EQ(b[0], 0);
      const bool fwd = b[1] == 1 % n;
      for (int i = 0; i < n; ++i) ASSERT_EQ(b[i], fwd ? i : (n - i) % n);
    } catch (const InputError& e) {
      got = false;
      if (expect) ADD_FAILURE() << e.what();
    }
    ASSERT_EQ(got, expect) << "run " << run;
    (expect ? valid : invalid)++;
  }
  EXPECT_GT(valid, 2000);
  EXPECT_GT(invalid, 2000);
}

TEST(DomainBruteForce, RandomGridSegmentDomains) {
  std::mt19937 rng(777);
  int valid = 0, invalid = 0, removed = 0;
  for (int run = 0; run < 20000; ++run) {
    const int g = 5;
    std::vector<Point2> cells;
    for (int x = 0; x < g; ++x)
      for (int y = 0; y < g; ++y) cells.push_back({double(x), double(y)});
    std::shuffle(cells.begin(), cells.end(), rng);
    const int n = 4 + static_cast<int>(rng() % 7);
    std::vector<Point2> p(cells.begin(), cells.begin() + n);
    // A cycle through the first k points in angular order around their mean (often simple).
    const int k = 3 + static_cast<int>(rng() % (n - 2));
    Point2 c{0, 0};
    for (int i = 0; i < k; ++i) c.x += p[i].x / k, c.y += p[i].y / k;
    std::vector<int> cyc(k);
    std::iota(cyc.begin(), cyc.end(), 0);
    std::sort(cyc.begin(), cyc.end(), [&](int a, int b) {
      return std::atan2(p[a].y - c.y, p[a].x - c.x) < std::atan2(p[b].y - c.y, p[b].x - c.x);
    });
    Segs segs;
    for (int i = 0; i < k; ++i) segs.push_back({cyc[i], cyc[(i + 1) % k]});
    if (rng() % 2) std::reverse(segs.begin(), segs.end());
    const int extra = static_cast<int>(rng() % 4);
    for (int e = 0; e < extra; ++e) {
      // mostly among the non-cycle points, sometimes touching the cycle
      const int lo = rng() % 5 == 0 ? 0 : k;
      if (n - lo < 2) break;
      const int a = lo + static_cast<int>(rng() % (n - lo));
      const int b = lo + static_cast<int>(rng() % (n - lo));
      segs.push_back({a, b});
    }
    if (rng() % 8 == 0 && !segs.empty()) segs.pop_back();  // sometimes open
    std::shuffle(segs.begin(), segs.end(), rng);
    std::vector<Point2> holes;
    const int nh = static_cast<int>(rng() % 3);
    for (int h = 0; h < nh; ++h)
      holes.push_back({0.5 * static_cast<double>(rng() % (2 * g - 1)),
                       0.5 * static_cast<double>(rng() % (2 * g - 1))});
    std::vector<int> bset;
    const bool expect = brute_pslg_ok(p, segs, holes, &bset);
    bool got = true;
    try {
      const Domain d = Domain::from_segments(p, {}, segs, holes);
      if (!segs.empty()) {
        ASSERT_GT(area2(p, d.boundary()), 0);
        std::vector<int> b = d.boundary();
        std::sort(b.begin(), b.end());
        ASSERT_EQ(b, bset);
        ASSERT_EQ(d.segments().size() + d.boundary().size(), segs.size());
        ASSERT_EQ(d.interior_vertices().size() + d.boundary().size(), p.size());
      }
    } catch (const InputError& e) {
      got = false;
      // Holes that remove every face, or the faces around a vertex, are beyond the brute
      // force's contract (DomainHoles checks them): the same input without holes is valid.
      const std::string what = e.description();
      if (expect && (what.find("removes the whole domain") != std::string::npos ||
                     what.find("remove the whole domain") != std::string::npos ||
                     what.find(" lies inside hole ") != std::string::npos)) {
        EXPECT_NO_THROW(Domain::from_segments(p, {}, segs, {})) << "run " << run;
        ++removed;
        continue;
      }
      if (expect) ADD_FAILURE() << "run " << run << ": " << e.what();
    }
    ASSERT_EQ(got, expect) << "run " << run;
    (expect ? valid : invalid)++;
  }
  EXPECT_GT(valid, 1000);
  EXPECT_GT(invalid, 1000);
  EXPECT_LT(removed, valid);
}

TEST(DomainBruteForce, AngularGridPolygons) {
  // Grid points sorted by angle around a grid point or a cell centre: larger polygons full of
  // collinear edges, spikes and touching vertices (points in line with the centre).
  std::mt19937 rng(4242);
  int valid = 0, invalid = 0;
  for (int run = 0; run < 3000; ++run) {
    const int g = 8;
    std::vector<Point2> cells;
    for (int x = 0; x < g; ++x)
      for (int y = 0; y < g; ++y) cells.push_back({double(x), double(y)});
    std::shuffle(cells.begin(), cells.end(), rng);
    const int n = 10 + static_cast<int>(rng() % 30);
    std::vector<Point2> p(cells.begin(), cells.begin() + n);
    const double off = run % 2 ? 0.5 : 0.0;
    const Point2 c{3 + off, 4 + off};
    auto key = [&](const Point2& q) {
      return std::pair(std::atan2(q.y - c.y, q.x - c.x), std::hypot(q.x - c.x, q.y - c.y));
    };
    std::sort(p.begin(), p.end(),
              [&](const Point2& a, const Point2& b) { return key(a) < key(b); });
    if (run % 3 == 0) {  // a local defect: swap two consecutive vertices
      const std::size_t i = rng() % (p.size() - 1);
      std::swap(p[i], p[i + 1]);
    }
    const bool expect = brute_polygon_ok(p);
    bool got = true;
    try {
      const Domain d = Domain::polygon(p);
      ASSERT_GT(area2(p, d.boundary()), 0);
    } catch (const InputError&) {
      got = false;
    }
    ASSERT_EQ(got, expect) << "run " << run;
    (expect ? valid : invalid)++;
  }
  EXPECT_GT(valid, 300);
  EXPECT_GT(invalid, 300);
}

/// A random star-shaped polygon around the origin (angles sorted, radii random).
std::vector<Point2> star_polygon(int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<double> ang(static_cast<std::size_t>(n));
  for (double& a : ang) a = u(rng) * 2 * M_PI;
  std::sort(ang.begin(), ang.end());
  std::vector<Point2> p;
  for (double a : ang) {
    const double r = 0.1 + 0.9 * u(rng);
    p.push_back({r * std::cos(a), r * std::sin(a)});
  }
  return p;
}

TEST(DomainBruteForce, PerturbedStarPolygons) {
  // Larger, non-degenerate inputs: a star polygon with one vertex moved anywhere.
  std::mt19937 rng(99);
  int valid = 0, invalid = 0;
  for (int run = 0; run < 60; ++run) {
    std::vector<Point2> p = star_polygon(200, 1000 + run);
    const int k = static_cast<int>(rng() % 200);
    std::uniform_real_distribution<double> u(-1, 1);
    p[k] = {u(rng), u(rng)};
    const bool expect = brute_polygon_ok(p);
    bool got = true;
    try {
      Domain::polygon(p);
    } catch (const InputError&) {
      got = false;
    }
    ASSERT_EQ(got, expect) << "run " << run;
    (expect ? valid : invalid)++;
  }
  EXPECT_GT(valid, 3);
  EXPECT_GT(invalid, 3);
}

// ---------------------------------------------------------------------------------------------
// Scale

TEST(DomainLarge, StarPolygon100k) {
  const std::vector<Point2> p = star_polygon(100000, 7);
  const Domain d = Domain::polygon(p);
  EXPECT_EQ(d.boundary().size(), 100000u);
  EXPECT_EQ(d.boundary()[1], 1);  // angles increase: counter-clockwise as given
  // Clockwise, and as a segment list with 10^5 interior points.
  std::vector<Point2> cw(p.rbegin(), p.rend());
  EXPECT_EQ(Domain::polygon(cw).boundary()[1], 99999);
  std::vector<Point2> q = p;
  Segs segs;
  for (int i = 0; i < 100000; ++i) segs.push_back({i, (i + 1) % 100000});
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-0.07, 0.07);
  for (int i = 0; i < 100000; ++i) q.push_back({u(rng), u(rng)});
  // A hole point in a small square of segments (a hole with no segments around it would
  // remove the whole polygon).
  q.insert(q.end(), {{0.075, -0.005}, {0.085, -0.005}, {0.085, 0.005}, {0.075, 0.005}});
  for (int i = 0; i < 4; ++i) segs.push_back({200000 + i, 200000 + (i + 1) % 4});
  const Domain e = Domain::from_segments(q, {}, segs, {{0.08, 0.0}});
  EXPECT_EQ(e.interior_vertices().size(), 100004u);
  EXPECT_EQ(e.segment_side_hole(0, true), 0);
  EXPECT_EQ(e.segment_side_hole(0, false), -1);
}

TEST(DomainLarge, StarPolygonWithOneCrossing) {
  std::vector<Point2> p = star_polygon(100000, 8);
  std::swap(p[500], p[60000]);
  EXPECT_INPUT_ERROR(Domain::polygon(p), "", 0, "intersects itself");
}

}  // namespace
