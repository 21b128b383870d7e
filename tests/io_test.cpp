// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of the input readers: every format variant of the contract, and every bad input with
// the exact file and line of its error (the files of tests/data, listed in its README.md).

#include "hodt/io.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "hodt/error.hpp"
#include "test_util.hpp"

namespace {

using hodt::Domain;
using hodt::InputError;
using hodt::InputFormat;
using hodt::Point2;
using Segs = std::vector<std::pair<int, int>>;

const std::string kData = HODT_TEST_DATA_DIR;
std::string data(const std::string& name) {
  return kData + "/" + name;
}

using hodt::test::input_error;

/// Parses `text` as `format` (named "mem.<ext>" in messages).
Domain parse(const std::string& text, InputFormat format, const std::string& name = "mem") {
  std::istringstream in(text);
  return hodt::read_domain(in, format, name);
}

InputError parse_error(const std::string& text, InputFormat format) {
  return input_error([&] { parse(text, format); });
}

// ---------------------------------------------------------------------------------------------
// Formats

TEST(IoFormat, Names) {
  EXPECT_EQ(hodt::input_format_from_name("poly"), InputFormat::Poly);
  EXPECT_EQ(hodt::input_format_from_name(".node"), InputFormat::Node);
  EXPECT_EQ(hodt::input_format_from_name("XYZ"), InputFormat::Xyz);
  EXPECT_EQ(hodt::input_format_from_name("txt"), InputFormat::Xyz);
  EXPECT_EQ(hodt::input_format_from_name("csv"), InputFormat::Xyz);
  const InputError e = input_error([] { hodt::input_format_from_name("off"); });
  EXPECT_EQ(std::string(e.what()),
            "unknown input format 'off' (valid: poly, node, xyz, txt, csv, raster, las)");
}

TEST(IoFormat, Paths) {
  EXPECT_EQ(hodt::input_format_of_path("a/b.c/square.poly"), InputFormat::Poly);
  EXPECT_EQ(hodt::input_format_of_path("terrain.NODE"), InputFormat::Node);
  EXPECT_EQ(hodt::input_format_of_path("p.csv"), InputFormat::Xyz);
  const InputError e = input_error([] { hodt::input_format_of_path("unknown.ext"); });
  EXPECT_EQ(std::string(e.what()),
            "unknown.ext: unknown input extension '.ext' (valid: .poly, .node, .xyz, .txt, .csv, "
            ".tif, .tiff, .asc, .img, .vrt, .dem, .las)");
  const InputError f = input_error([] { hodt::input_format_of_path("dir.d/points"); });
  EXPECT_EQ(f.file(), "dir.d/points");
  EXPECT_NE(f.description().find("no file extension"), std::string::npos);
  const InputError g = input_error([] { hodt::input_format_of_path("-"); });
  EXPECT_NE(g.description().find("standard input needs an input format"), std::string::npos);
}

TEST(IoFormat, UnknownExtensionFile) {
  const std::string path = data("unknown.ext");
  const InputError e = input_error([&] { hodt::read_domain(path); });
  EXPECT_EQ(e.file(), path);
  EXPECT_EQ(e.line(), 0);
  EXPECT_NE(e.description().find(".poly, .node, .xyz, .txt, .csv"), std::string::npos);
  // An explicit format overrides the extension.
  EXPECT_EQ(hodt::read_domain(path, "xyz").size(), 3u);
}

TEST(IoFormat, Unreadable) {
  const std::string path = data("does-not-exist.xyz");
  const InputError e = input_error([&] { hodt::read_domain(path); });
  EXPECT_EQ(e.file(), path);
  EXPECT_EQ(e.line(), 0);
  EXPECT_NE(e.description().find("cannot open"), std::string::npos);
  const std::string dir = testing::TempDir() + "/hodt-io-dir.xyz";
  std::filesystem::create_directories(dir);
  const InputError d = input_error([&] { hodt::read_domain(dir); });
  EXPECT_EQ(d.file(), dir);
  EXPECT_NE(d.description().find("cannot read"), std::string::npos);
}

TEST(IoFormat, StdinNeedsFormat) {
  const InputError e = input_error([] { hodt::read_domain("-"); });
  EXPECT_EQ(e.file(), "-");
  EXPECT_NE(e.description().find("poly, node, xyz, txt, csv"), std::string::npos);
  EXPECT_THROW(hodt::read_domain("-", "obj"), InputError);
}

TEST(IoFormat, Stdin) {
  ASSERT_NE(std::freopen(data("grid5.xyz").c_str(), "r", stdin), nullptr);
  const Domain d = hodt::read_domain("-", "xyz");
  EXPECT_EQ(d.size(), 25u);
}

TEST(IoFormat, StdinPolyWithoutVertices) {
  const InputError e =
      input_error([] { parse("0 2 0 0\n3 0\n0 0 1\n1 1 2\n2 2 0\n", InputFormat::Poly, "-"); });
  EXPECT_EQ(e.file(), "-");
  EXPECT_EQ(e.line(), 1);
  EXPECT_NE(e.description().find("standard input"), std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// Good files

TEST(IoGood, SquarePoly) {
  const Domain d = hodt::read_domain(data("square.poly"));
  EXPECT_EQ(d.points(), (std::vector<Point2>{{0, 0}, {1, 0}, {1, 1}, {0, 1}}));
  EXPECT_FALSE(d.has_z());
  EXPECT_EQ(d.boundary(), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_TRUE(d.is_simple_polygon());
}

TEST(IoGood, SquareFrom1Clockwise) {
  const Domain d = hodt::read_domain(data("square-from1.poly"));
  EXPECT_EQ(d.points(), (std::vector<Point2>{{0, 0}, {0, 1}, {1, 1}, {1, 0}}));
  EXPECT_EQ(d.boundary(), (std::vector<int>{0, 3, 2, 1}));  // stored counter-clockwise
}

TEST(IoGood, PolygonWithHole) {
  const Domain d = hodt::read_domain(data("polygon-with-hole.poly"));
  EXPECT_EQ(d.size(), 9u);
  EXPECT_EQ(d.boundary(), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(d.segments(), (Segs{{4, 5}, {5, 6}, {6, 7}, {7, 4}}));
  EXPECT_EQ(d.holes(), (std::vector<Point2>{{2, 2}}));
  EXPECT_EQ(d.interior_vertices(), (std::vector<int>{4, 5, 6, 7, 8}));
  EXPECT_EQ(d.point(8), (Point2{0.5, 3.5}));
}

TEST(IoGood, InteriorSegmentsWithZ) {
  const Domain d = hodt::read_domain(data("interior-segments.poly"));
  EXPECT_EQ(d.size(), 9u);
  EXPECT_TRUE(d.has_z());
  EXPECT_EQ(d.z()[0], 10);
  EXPECT_EQ(d.z()[8], 18);
  EXPECT_EQ(d.point(8), (Point2{4, 2.5}));
  EXPECT_EQ(d.boundary(), (std::vector<int>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(d.segments(), (Segs{{6, 7}, {7, 8}}));
  EXPECT_TRUE(d.holes().empty());
}

TEST(IoGood, PolyWithoutSegmentsIsPointSet) {
  const Domain d = hodt::read_domain(data("points.poly"));
  EXPECT_TRUE(d.is_point_set());
  EXPECT_EQ(d.size(), 5u);
  EXPECT_EQ(d.z(), (std::vector<double>{1.5, 2.5, 3.5, 4.5, 5.5}));
}

TEST(IoGood, PolyWithNodeFile) {
  const Domain d = hodt::read_domain(data("from-node.poly"));
  EXPECT_EQ(d.points(), (std::vector<Point2>{{0, 0}, {2, 0}, {2, 2}, {0, 2}}));
  EXPECT_EQ(d.boundary(), (std::vector<int>{0, 1, 2, 3}));
  // The same through a stream named after the file.
  std::ifstream in(data("from-node.poly"));
  EXPECT_EQ(hodt::read_domain(in, InputFormat::Poly, data("from-node.poly")).size(), 4u);
}

TEST(IoGood, PolyWithRegions) {
  const Domain d = hodt::read_domain(data("regions.poly"));
  EXPECT_EQ(d.boundary(), (std::vector<int>{0, 1, 2}));
}

TEST(IoGood, TerrainNode) {
  const Domain d = hodt::read_domain(data("terrain.node"));
  EXPECT_TRUE(d.is_point_set());
  EXPECT_EQ(d.size(), 6u);
  EXPECT_EQ(d.z(), (std::vector<double>{10, 12.5, 11, 15, 9, 13.25}));
  EXPECT_EQ(d.point(2), (Point2{2, 0.5}));
}

TEST(IoGood, Grid5Xyz) {
  const Domain d = hodt::read_domain(data("grid5.xyz"));
  EXPECT_EQ(d.size(), 25u);
  EXPECT_FALSE(d.has_z());
  EXPECT_EQ(d.point(7), (Point2{2, 1}));
}

TEST(IoGood, CsvWithHeader) {
  const Domain d = hodt::read_domain(data("points.csv"));
  EXPECT_EQ(d.points(), (std::vector<Point2>{{0, 0}, {1.5, 0}, {1, 1}, {0, 1}, {0.25, 0.5}}));
  EXPECT_EQ(d.z(), (std::vector<double>{1, 2, 3, 4, -1e-3}));
}

TEST(IoGood, TxtCrlfTabsScientific) {
  const Domain d = hodt::read_domain(data("points.txt"));
  EXPECT_EQ(d.points(), (std::vector<Point2>{{0, 0}, {10, 0}, {10, 10}, {0, 10}, {5, 5}}));
}

// ---------------------------------------------------------------------------------------------
// Bad files: each gives its error on the line listed in tests/data/README.md.

struct BadFile {
  const char* name;
  long line;
  const char* message;  // the whole description
};

const BadFile kBadFiles[] = {
    {"bad-duplicate.xyz", 5, "duplicate point: vertex 3 (1, 0) is the same as vertex 1"},
    {"bad-collinear.xyz", 5, "all 4 points are collinear"},
    {"bad-nan.xyz", 3, "the x coordinate 'nan' is not finite"},
    {"bad-inf.xyz", 3, "the elevation z 'inf' is not finite"},
    {"bad-overflow.xyz", 2, "the x coordinate '1e999' is not finite (too large for a double)"},
    {"bad-malformed.xyz", 3, "expected a number for the x coordinate, found '1.5abc'"},
    {"bad-width.xyz", 3, "expected 3 values 'x y z' like the first point (line 1), found 2"},
    {"bad-values.xyz", 2, "expected 2 values 'x y' like the first point (line 1), found 4"},
    {"bad-empty.xyz", 1, "no points: the file is empty"},
    {"bad-comments-only.xyz", 3, "no points: the file has only comments"},
    {"bad-too-few.xyz", 2, "need at least 3 points, found 2"},
    {"bad-empty-field.csv", 3, "a value is missing between two commas"},
    {"bad-late-header.csv", 2, "expected a number for the x coordinate, found 'x'"},
    {"bad-selfintersect.poly", 10,
     "the boundary intersects itself: segment 0 (vertices 0-1) crosses segment 2 (vertices 2-3)"},
    {"bad-touching.poly", 7,
     "the boundary touches itself: vertex 4 (2, 0) lies on segment 0 (vertices 0-1) but is not "
     "one of its endpoints"},
    {"bad-two-cycles.poly", 16,
     "more than one boundary cycle: the cycle of segment 4 (vertices 4-5) lies outside the outer "
     "boundary (through vertex 0)"},
    {"bad-point-outside.poly", 7, "vertex 4 (3, 1) lies outside the boundary"},
    {"bad-open-chain.poly", 3,
     "the boundary is not closed: the segments from vertex 0 to vertex 3 form an open chain (the "
     "segments must form one closed outer cycle plus pieces strictly inside it)"},
    {"bad-chain-outside.poly", 15,
     "segment 4 (vertices 4-5) lies outside the boundary (vertex 4 (2, 0) is outside it)"},
    {"bad-degree3.poly", 4,
     "vertex 1 is on 3 segments: the outer boundary must be a simple cycle (2 segments at each "
     "vertex) and interior segments must not touch it"},
    {"bad-segment-index.poly", 11,
     "segment endpoint 4 is not a vertex (the vertices are numbered 0 to 3)"},
    {"bad-hole-outside.poly", 21, "hole 0 (5, 5) lies outside the boundary"},
    {"bad-hole-on-segment.poly", 21, "hole 0 (2, 1) lies on segment 4 (vertices 4-5)"},
    {"bad-point-in-hole.poly", 11,
     "vertex 8 (2, 1.8) lies inside hole 0 (2, 2): the hole removes the region around it, but "
     "every input point must be a vertex of the triangulation"},
    {"bad-hole-ring.poly", 5,
     "vertex 0 (0, 0) is on the boundary and hole 0 (1, 1) removes every region next to it "
     "inside, but every input point must be a vertex of the triangulation"},
    {"bad-hole-removes-all.poly", 13,
     "hole 0 (1, 1) removes the whole domain: the region around it, bounded by segments, is "
     "everything inside the boundary, so nothing is left to triangulate"},
    {"bad-segments-cross.poly", 17, "segment 4 (vertices 4-5) crosses segment 5 (vertices 6-7)"},
    {"bad-segment-crosses-boundary.poly", 14,
     "a segment crosses the boundary: segment 1 (vertices 1-2) crosses segment 4 (vertices 4-5)"},
    {"bad-vertex-on-segment.poly", 9,
     "vertex 6 (2, 2) lies on segment 4 (vertices 4-5) but is not one of its endpoints"},
    {"bad-count.poly", 7,
     "expected 3 values '<vertex #> <x> <y>' (line 2 announces 0 attributes and 0 boundary "
     "markers), found 2 (fewer vertices than the 5 announced on line 2?)"},
    {"bad-truncated.poly", 10, "the file ends after 3 of the 4 segments announced on line 7"},
    {"bad-numbering.poly", 5, "expected vertex number 2 (numbers are consecutive), found 3"},
    {"bad-duplicate-segment.poly", 12, "segment 4 repeats segment 1 (vertices 1-2)"},
    {"bad-dimension.node", 2, "the dimension must be 2, found 3"},
    {"bad-nan.node", 3, "the elevation z 'nan' is not finite"},
    {"bad-vertex-line.node", 4,
     "expected 5 values '<vertex #> <x> <y> <z> <boundary marker>' (line 2 announces 1 attribute "
     "and 1 boundary marker), found 4"},
};

TEST(IoBad, EveryFileItsLine) {
  for (const BadFile& b : kBadFiles) {
    SCOPED_TRACE(b.name);
    const std::string path = data(b.name);
    ASSERT_TRUE(std::filesystem::exists(path));
    const InputError e = input_error([&] { hodt::read_domain(path); });
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), b.line);
    EXPECT_EQ(e.description(), b.message);
    EXPECT_EQ(std::string(e.what()), path + ":" + std::to_string(b.line) + ": " + b.message);
  }
}

TEST(IoBad, MissingNodeFile) {
  const std::string path = data("bad-no-node.poly");
  const InputError e = input_error([&] { hodt::read_domain(path); });
  EXPECT_EQ(e.file(), path);
  EXPECT_EQ(e.line(), 2);
  EXPECT_NE(e.description().find(data("bad-no-node.node") + ", which cannot be read"),
            std::string::npos)
      << e.what();
}

TEST(IoBad, ErrorInNodeFileOfPoly) {
  // Vertex errors of a .poly without vertices point into its .node file.
  const std::string dir = testing::TempDir() + "/hodt-io-node";
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/a.node") << "# vertices\n4 2 0 0\n0 0 0\n1 2 0\n2 2 2\n3 9 9\n";
  std::ofstream(dir + "/a.poly") << "0 2 0 0\n3 0\n0 0 1\n1 1 2\n2 2 0\n0\n";
  const InputError e = input_error([&] { hodt::read_domain(dir + "/a.poly"); });
  EXPECT_EQ(e.file(), dir + "/a.node");
  EXPECT_EQ(e.line(), 6);
  EXPECT_EQ(e.description(), "vertex 3 (9, 9) lies outside the boundary");
  std::ofstream(dir + "/a.node") << "4 2 0 0\n0 0 0\n1 2 0\n2 2 2\n3 1 1\n4 5 5\n";
  const InputError f = input_error([&] { hodt::read_domain(dir + "/a.poly"); });
  EXPECT_EQ(f.file(), dir + "/a.node");
  EXPECT_EQ(f.line(), 6);
  EXPECT_NE(f.description().find("unexpected line after the last vertex"), std::string::npos);
  // Segment errors stay in the .poly.
  std::ofstream(dir + "/a.node") << "4 2 0 0\n0 0 0\n1 2 0\n2 2 2\n3 1 1\n";
  std::ofstream(dir + "/a.poly") << "0 2 0 0\n3 0\n0 0 1\n1 1 2\n2 2 5\n0\n";
  const InputError g = input_error([&] { hodt::read_domain(dir + "/a.poly"); });
  EXPECT_EQ(g.file(), dir + "/a.poly");
  EXPECT_EQ(g.line(), 5);
}

// ---------------------------------------------------------------------------------------------
// Point lists in detail

TEST(IoXyz, Numbers) {
  const Domain d = parse("+1 -2\n1e-3 2.5E+2\n.5 5.\n-0 1e-400\n", InputFormat::Xyz);
  EXPECT_EQ(d.points(), (std::vector<Point2>{{1, -2}, {1e-3, 250}, {0.5, 5}, {0, 0}}));
  for (const char* bad : {"0x10 1", "1,5 2 3 4", "1. 2.x", "- 1", "+-1 2", "1e 2", "inf 0",
                          "0 -inf", "0 nan(1)", "0 1e400", "1 2 three"}) {
    SCOPED_TRACE(bad);
    const InputError e = parse_error(std::string("5 5\n") + bad + "\n6 6\n", InputFormat::Xyz);
    EXPECT_EQ(e.file(), "mem");
    EXPECT_EQ(e.line(), 2);
  }
  EXPECT_EQ(parse_error("0 0\n1 1\n0 -inf\n", InputFormat::Xyz).description(),
            "the y coordinate '-inf' is not finite");
  EXPECT_EQ(parse_error("0 0\n1 1\n2 2e\n", InputFormat::Xyz).description(),
            "expected a number for the y coordinate, found '2e'");
}

TEST(IoXyz, Separators) {
  const std::vector<Point2> want = {{0, 0}, {1, 0}, {0, 1}};
  EXPECT_EQ(parse("0,0\n1,0\n0,1\n", InputFormat::Xyz).points(), want);
  EXPECT_EQ(parse("0, 0\n1 ,0\n 0 , 1 \n", InputFormat::Xyz).points(), want);
  EXPECT_EQ(parse("0\t0\n1 \t 0\r\n0 1", InputFormat::Xyz).points(), want);  // no final newline
  EXPECT_EQ(parse("\xEF\xBB\xBF"
                  "0 0\n1 0\n0 1\n",
                  InputFormat::Xyz)
                .points(),
            want);  // BOM
  EXPECT_EQ(parse("0 0 # a\n# b\n\n   \n1 0#c\n0 1\n#", InputFormat::Xyz).points(), want);
  EXPECT_EQ(parse_error("0 0\n1 0,\n0 1\n", InputFormat::Xyz).description(),
            "a value is missing after the last ','");
  EXPECT_EQ(parse_error("0 0\n,1 0\n0 1\n", InputFormat::Xyz).description(),
            "a value is missing before the first ','");
  EXPECT_EQ(parse_error("0 0\n1 0\n0,,1\n", InputFormat::Xyz).line(), 3);
}

TEST(IoXyz, Header) {
  const Domain d = parse("# survey\nx y z\n0 0 1\n1 0 2\n0 1 3\n", InputFormat::Xyz);
  EXPECT_EQ(d.size(), 3u);
  EXPECT_EQ(parse("\"lon\",\"lat\"\n0,0\n1,0\n0,1\n", InputFormat::Xyz).size(), 3u);
  const InputError e = parse_error("x,y,z\n", InputFormat::Xyz);
  EXPECT_EQ(e.line(), 1);
  EXPECT_EQ(e.description(), "no points: the file has only a header line");
  // Only the first line may be a header; a number-like word is no header.
  EXPECT_EQ(parse_error("x y\n0 0\ny x\n", InputFormat::Xyz).line(), 3);
  EXPECT_EQ(parse_error("nan nan\n0 0\n1 0\n0 1\n", InputFormat::Xyz).description(),
            "the x coordinate 'nan' is not finite");
  EXPECT_EQ(parse_error("x 1\n0 0\n1 0\n0 1\n", InputFormat::Xyz).line(), 1);
}

TEST(IoXyz, Counts) {
  EXPECT_EQ(parse_error("0\n", InputFormat::Xyz).description(),
            "expected 2 or 3 values 'x y [z]', found 1");
  EXPECT_EQ(parse_error("# c\n0 0 0 0\n", InputFormat::Xyz).line(), 2);
  EXPECT_EQ(parse_error("", InputFormat::Xyz).line(), 1);
  EXPECT_EQ(parse_error("\n\n\n", InputFormat::Xyz).line(), 3);
  const InputError e = parse_error("0 0\n1 1\n\n", InputFormat::Xyz);
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.description(), "need at least 3 points, found 2");
}

// ---------------------------------------------------------------------------------------------
// Triangle's formats in detail

TEST(IoNode, HeaderDefaults) {
  // Triangle's defaults for a short header: dimension 2, no attributes, no markers.
  EXPECT_EQ(parse("3\n0 0 0\n1 1 0\n2 0 1\n", InputFormat::Node).size(), 3u);
  EXPECT_EQ(parse("3 2\n1 0 0\n2 1 0\n3 0 1\n", InputFormat::Node).size(), 3u);
  // Two attributes: the first is z, the second is ignored (and may even be nan).
  const Domain d = parse("3 2 2 1\n0 0 0 7 nan 1\n1 1 0 8 2 0\n2 0 1 9 3 1\n", InputFormat::Node);
  EXPECT_EQ(d.z(), (std::vector<double>{7, 8, 9}));
}

TEST(IoNode, Errors) {
  auto err = [](const std::string& text) { return parse_error(text, InputFormat::Node); };
  EXPECT_EQ(err("3 2 0 0 0\n").line(), 1);
  EXPECT_EQ(err("3 2 0 2\n").description(),
            "the number of boundary markers must be 0 or 1, found 2");
  EXPECT_EQ(err("-3 2 0 0\n").description(), "the number of vertices is negative");
  EXPECT_EQ(err("3.5 2 0 0\n").description(),
            "expected an integer for the number of vertices, found '3.5'");
  EXPECT_EQ(err("0 2 0 0\n").description(), "no points: the header announces 0 vertices");
  EXPECT_EQ(err("3 2 0 0\n2 0 0\n3 1 0\n4 0 1\n").description(),
            "the first vertex is numbered 2; numbering must start at 0 or 1");
  EXPECT_EQ(err("3 2 0 0\n1 0 0\n2 1 0\n").line(), 3);
  EXPECT_EQ(err("3 2 0 0\n1 0 0\n2 1 0\n").description(),
            "the file ends after 2 of the 3 vertices announced on line 1");
  EXPECT_EQ(err("3 2 0 1\n1 0 0 1\n2 1 0 x\n3 0 1 1\n").description(),
            "expected an integer for the boundary marker, found 'x'");
  EXPECT_EQ(err("3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n4 1 1\n").line(), 5);
  EXPECT_EQ(err("# only a comment\n").description(),
            "no points: the file has only comments (expected the header '<#vertices> "
            "<dimension> <#attributes> <#boundary markers>')");
  EXPECT_EQ(err("3 2 0 0\n0 0 0\n1 1 0\n2 0 1e999\n").description(),
            "the y coordinate '1e999' is not finite (too large for a double)");
}

TEST(IoPoly, OptionalSections) {
  const std::string vertices = "4 2 0 0\n0 0 0\n1 1 0\n2 1 1\n3 0 1\n";
  const std::string segments = "4 0\n0 0 1\n1 1 2\n2 2 3\n3 3 0\n";
  // No holes section, no segment section.
  EXPECT_TRUE(parse(vertices + segments, InputFormat::Poly).is_simple_polygon());
  EXPECT_TRUE(parse(vertices, InputFormat::Poly).is_point_set());
  // A segment header without the marker count; vertices from 1 and segments from 0.
  const Domain d = parse("4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n4\n0 1 2\n1 2 3\n2 3 4\n3 4 1\n0\n",
                         InputFormat::Poly);
  EXPECT_EQ(d.boundary(), (std::vector<int>{0, 1, 2, 3}));
  // Regions: 4 or 5 values per line, ignored.
  EXPECT_TRUE(parse(vertices + segments + "0\n2\n0 0.5 0.5 1\n1 0.5 0.5 2 0.1\n", InputFormat::Poly)
                  .is_simple_polygon());
}

TEST(IoPoly, Errors) {
  const std::string vertices = "4 2 0 0\n0 0 0\n1 1 0\n2 1 1\n3 0 1\n";      // lines 1-5
  const std::string segments = "4 1\n0 0 1 1\n1 1 2 1\n2 2 3 1\n3 3 0 1\n";  // lines 6-10
  auto err = [](const std::string& text) { return parse_error(text, InputFormat::Poly); };
  EXPECT_EQ(err(vertices + "4 1 2\n").description(),
            "expected the segment header '<#segments> <#boundary markers>', found 3 values (more "
            "vertices than the 4 announced on line 1?)");
  EXPECT_EQ(err(vertices + "4 2\n").description(),
            "the number of boundary markers must be 0 or 1, found 2");
  EXPECT_EQ(err(vertices + "4 1\n0 0 1\n").description(),
            "expected 4 values '<segment #> <vertex> <vertex> <boundary marker>' (line 6 "
            "announces 1 boundary marker), found 3");
  EXPECT_EQ(err(vertices + "4 1\n1 0 1 1\n3 1 2 1\n").description(),
            "expected segment number 2 (numbers are consecutive), found 3");
  EXPECT_EQ(err(vertices + "1 0\n0 0 1.5\n").description(),
            "expected an integer for the segment endpoint (a vertex number), found '1.5'");
  EXPECT_EQ(err(vertices + "1 0\n0 0 -1\n").line(), 7);
  EXPECT_EQ(err(vertices + segments + "1\n").description(),
            "the file ends after 0 of the 1 holes announced on line 11");
  EXPECT_EQ(err(vertices + segments + "1\n0 0.5\n").description(),
            "expected 3 values '<hole #> <x> <y>', found 2");
  EXPECT_EQ(err(vertices + segments + "1\n0 0.5 inf\n").description(),
            "the y coordinate of the hole 'inf' is not finite");
  EXPECT_EQ(err(vertices + segments + "1\n5 0.5 0.5\n").description(),
            "the first hole is numbered 5; numbering must start at 0 or 1");
  EXPECT_EQ(err(vertices + segments + "0 1\n").line(), 11);
  EXPECT_EQ(err(vertices + segments + "0\n1\n0 0.5 0.5\n").description(),
            "expected 4 or 5 values '<region #> <x> <y> <attribute> [<maximum area>]', found 3");
  EXPECT_EQ(err(vertices + segments + "0\n0\n7\n").description(),
            "unexpected line after the regional attributes (the last section of a .poly file)");
  EXPECT_EQ(err(vertices + segments + "0\n0\n7\n").line(), 13);
  // Errors found by the domain carry the .poly lines.
  const InputError e = err(vertices + "4 0\n0 0 1\n1 1 2\n2 2 3\n3 2 1\n0\n");
  EXPECT_EQ(e.line(), 10);
  EXPECT_EQ(e.description(), "segment 3 repeats segment 1 (vertices 1-2)");
  const InputError f = err(vertices + "4 0\n0 0 1\n1 1 2\n2 2 3\n3 3 0\n1\n0 2 2\n");
  EXPECT_EQ(f.line(), 12);
  EXPECT_EQ(f.description(), "hole 0 (2, 2) lies outside the boundary");
}

// ---------------------------------------------------------------------------------------------
// Scale

TEST(IoLarge, MillionPointXyz) {
  const std::string path = testing::TempDir() + "/hodt-io-million.xyz";
  {
    std::FILE* f = std::fopen(path.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(0, 1000);
    for (int i = 0; i < 1000000; ++i) std::fprintf(f, "%.17g %.17g %.3f\n", u(rng), u(rng), u(rng));
    std::fclose(f);
  }
  const auto t0 = std::chrono::steady_clock::now();
  const Domain d = hodt::read_domain(path);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(d.size(), 1000000u);
  EXPECT_TRUE(d.has_z());
  std::printf("read and validated 10^6 points in %.3f s\n", s);
  std::remove(path.c_str());
}

// A large text is parsed in pieces in parallel: the same points, lines and first errors as
// one sequential pass (pieces of 4 MB: these texts have several).
TEST(IoLarge, PiecesParseLikeOneText) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<std::string> lines;
  for (int i = 0; i < 400000; ++i) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%.17g,%.17g,%.3f\r\n", u(rng), u(rng), u(rng));
    lines.push_back(i % 5000 == 0 ? std::string("# note\n\n") + buf : buf);
  }
  const auto text = [&](const std::string& head, std::size_t at = 0, const std::string& line = "") {
    std::string t = head;
    for (std::size_t i = 0; i < lines.size(); ++i) t += i == at && !line.empty() ? line : lines[i];
    return t;
  };
  // Line of lines[i] (i not a multiple of 5000) after the head "x,y,z\n": each note adds two
  // lines before its point.
  const auto line_of = [](std::size_t i) { return static_cast<long>(2 + i + 2 * (i / 5000 + 1)); };
  const Domain d = parse(text("x,y,z\n"), InputFormat::Xyz);
  ASSERT_EQ(d.size(), lines.size());
  ASSERT_TRUE(d.has_z());
  // Every point and elevation as written (%.17g round-trips; z as strtod reads "%.3f").
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    const std::size_t at = l.find_last_of('\n', l.size() - 3);  // after a note's two lines
    const char* c = l.c_str() + (at == std::string::npos ? 0 : at + 1);
    char* end = nullptr;
    const double x = std::strtod(c, &end);
    const double y = std::strtod(end + 1, &end);
    const double z = std::strtod(end + 1, &end);
    ASSERT_EQ(d.points()[i].x, x) << "point " << i;
    ASSERT_EQ(d.points()[i].y, y) << "point " << i;
    ASSERT_EQ(d.z()[i], z) << "point " << i;
  }
  const InputError bad = parse_error(text("x,y,z\n", 300001, "1,oops,2\n"), InputFormat::Xyz);
  EXPECT_EQ(bad.line(), line_of(300001));
  EXPECT_EQ(bad.description(), "expected a number for the y coordinate, found 'oops'");
  const InputError wide = parse_error(text("x,y,z\n", 250001, "1,2\n"), InputFormat::Xyz);
  EXPECT_EQ(wide.line(), line_of(250001));
  const InputError header = parse_error(text("", 390001, "x,y,z\n"), InputFormat::Xyz);
  EXPECT_EQ(header.line(), line_of(390001) - 1);
  const InputError dup = parse_error(text("x,y,z\n", 333333, lines[7]), InputFormat::Xyz);
  EXPECT_EQ(dup.line(), line_of(333333));
  // A header after more than a piece of comments is still the first content line.
  const Domain late = parse(std::string(5'000'000, '#') + "\nx y z\n" + text(""), InputFormat::Xyz);
  EXPECT_EQ(late.size(), lines.size());
  // A whole-file error names the last line, in pieces as in one pass (a first piece with no
  // content leaves the text to the sequential pass: one line more).
  std::string col = "x,y,z\n";
  for (int i = 0; i < 700000; ++i) col += std::to_string(i) + "," + std::to_string(2 * i) + ",1\n";
  ASSERT_GT(col.size(), std::size_t{9} << 20);  // more than two pieces
  const InputError ce = parse_error(col, InputFormat::Xyz);
  EXPECT_EQ(ce.line(), 700001);
  EXPECT_EQ(ce.description(), "all 700000 points are collinear");
  const InputError cs = parse_error(std::string(5'000'000, '#') + "\n" + col, InputFormat::Xyz);
  EXPECT_EQ(cs.line(), 700002);
  EXPECT_EQ(cs.description(), ce.description());
}

}  // namespace
