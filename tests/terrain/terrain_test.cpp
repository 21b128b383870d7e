// SPDX-License-Identifier: GPL-3.0-or-later
// Terrain inputs and the selection by error, against independent computations: rasters made
// here with GDAL read into exactly the expected points, LAS files written here in every version
// and point format, duplicates merged by each rule, and the greedy selection checked against a
// brute-force Delaunay TIN of the chosen points on many seeded inputs.
#include <gdal_priv.h>
#include <gtest/gtest.h>
#include <ogr_spatialref.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "hodt/error.hpp"
#include "hodt/io.hpp"
#include "hodt/predicates.hpp"
#include "hodt/select.hpp"

namespace fs = std::filesystem;
using namespace hodt;

namespace {

struct Scratch {
  fs::path dir;
  Scratch() {
    std::string t = (fs::temp_directory_path() / "hodt-terrain-XXXXXX").string();
    dir = mkdtemp(t.data());
  }
  ~Scratch() { fs::remove_all(dir); }
  std::string path(const std::string& n) const { return (dir / n).string(); }
};

/// A one-band raster written by GDAL's `driver` with the values `v` (row-major, h rows of w).
void write_raster(const std::string& path, const char* driver, int w, int h,
                  const std::vector<double>& v, const double gt[6], const double* nodata,
                  const char* srs, GDALDataType type = GDT_Float32) {
  GDALAllRegister();
  GDALDriver* mem = GetGDALDriverManager()->GetDriverByName("MEM");
  GDALDatasetUniquePtr ds(mem->Create("", w, h, 1, type, nullptr));
  ds->SetGeoTransform(const_cast<double*>(gt));
  if (srs) {
    OGRSpatialReference s;
    s.SetFromUserInput(srs);
    ds->SetSpatialRef(&s);
  }
  GDALRasterBand* b = ds->GetRasterBand(1);
  if (nodata) b->SetNoDataValue(*nodata);
  ASSERT_EQ(b->RasterIO(GF_Write, 0, 0, w, h, const_cast<double*>(v.data()), w, h, GDT_Float64, 0,
                        0, nullptr),
            CE_None);
  GDALDriver* out = GetGDALDriverManager()->GetDriverByName(driver);
  GDALDatasetUniquePtr copy(
      out->CreateCopy(path.c_str(), ds.get(), FALSE, nullptr, nullptr, nullptr));
  ASSERT_TRUE(copy);
}

Domain read(const std::string& path, const ReadOptions& o, ReadInfo& info) {
  return read_domain(path, "", o, info);
}

}  // namespace

TEST(TerrainRaster, GeoTiffRotatedWithNodataAndNaN) {
  Scratch s;
  const int w = 5, h = 4;
  std::vector<double> v(w * h);
  for (int i = 0; i < w * h; ++i) v[static_cast<std::size_t>(i)] = 0.5 * i - 3;
  const double nd = -9999;
  v[7] = nd;
  v[12] = std::nan("");
  const double gt[6] = {1000.0, 2.0, 0.5, 5000.0, 0.25, -2.0};  // rotated and sheared
  write_raster(s.path("r.tif"), "GTiff", w, h, v, gt, &nd, "EPSG:32633");
  ReadInfo info;
  const Domain d = read(s.path("r.tif"), {}, info);
  std::vector<Point2> want;
  std::vector<double> wz;
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      const double val = v[static_cast<std::size_t>(r * w + c)];
      if (val == nd || std::isnan(val)) continue;
      want.push_back({gt[0] + (c + 0.5) * gt[1] + (r + 0.5) * gt[2],
                      gt[3] + (c + 0.5) * gt[4] + (r + 0.5) * gt[5]});
      wz.push_back(static_cast<float>(val));
    }
  ASSERT_EQ(d.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(d.points()[i], want[i]) << i;
    EXPECT_EQ(d.z()[i], wz[i]) << i;
  }
  EXPECT_NE(info.crs.find("UTM zone 33N"), std::string::npos);
}

TEST(TerrainRaster, WindowStrideAndAAIGrid) {
  Scratch s;
  const int w = 7, h = 6;
  std::vector<double> v(w * h);
  for (int i = 0; i < w * h; ++i) v[static_cast<std::size_t>(i)] = i * 1.25;
  const double gt[6] = {10.0, 1.0, 0.0, 20.0, 0.0, -1.0};
  write_raster(s.path("r.asc"), "AAIGrid", w, h, v, gt, nullptr, nullptr, GDT_Float64);
  ReadOptions o;
  o.srcwin = {1, 2, 5, 3};
  o.stride = 2;
  ReadInfo info;
  const Domain d = read(s.path("r.asc"), o, info);
  std::vector<double> wz;
  std::vector<Point2> want;
  for (int r = 2; r < 5; r += 2)
    for (int c = 1; c < 6; c += 2) {
      want.push_back({10 + c + 0.5, 20 - (r + 0.5)});
      wz.push_back(v[static_cast<std::size_t>(r * w + c)]);
    }
  ASSERT_EQ(d.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(d.points()[i], want[i]);
    EXPECT_EQ(d.z()[i], wz[i]);
  }
  EXPECT_EQ(info.crs, "");
  o.srcwin = {3, 3, 5, 3};  // beyond the right edge
  EXPECT_THROW(read(s.path("r.asc"), o, info), InputError);
  o.srcwin.clear();
  o.band = 2;
  EXPECT_THROW(read(s.path("r.asc"), o, info), InputError);
}

TEST(TerrainDuplicates, EveryRule) {
  Scratch s;
  {
    std::ofstream f(s.path("p.xyz"));
    f << "0 0 5\n1 0 1\n0 0 2\n0 1 3\n1 0 7\n0 0 8\n1 1 0\n";
  }
  ReadInfo info;
  EXPECT_THROW(read(s.path("p.xyz"), {}, info), InputError);
  const std::vector<std::pair<Duplicates, std::array<double, 2>>> cases = {
      {Duplicates::First, {5, 1}},
      {Duplicates::Lowest, {2, 1}},
      {Duplicates::Highest, {8, 7}},
      {Duplicates::Mean, {5, 4}}};
  for (const auto& [rule, z] : cases) {
    ReadOptions o;
    o.duplicates = rule;
    const Domain d = read(s.path("p.xyz"), o, info);
    EXPECT_EQ(info.merged_duplicates, 3u);
    ASSERT_EQ(d.size(), 4u);
    EXPECT_EQ(d.points()[0], (Point2{0, 0}));
    EXPECT_EQ(d.points()[1], (Point2{1, 0}));
    EXPECT_EQ(d.points()[2], (Point2{0, 1}));
    EXPECT_EQ(d.z()[0], z[0]);
    EXPECT_EQ(d.z()[1], z[1]);
    EXPECT_EQ(d.z()[3], 0);
  }
}

// ---- selection against brute force ------------------------------------------------------

namespace {

/// Every triangle of the points `idx` of d with no point of them strictly inside its
/// circumcircle (the Delaunay triangles, unique in general position), counter-clockwise.
std::vector<std::array<int, 3>> brute_delaunay(const Domain& d, const std::vector<int>& idx) {
  std::vector<std::array<int, 3>> out;
  const std::size_t m = idx.size();
  for (std::size_t a = 0; a < m; ++a)
    for (std::size_t b = a + 1; b < m; ++b)
      for (std::size_t c = b + 1; c < m; ++c) {
        int A = idx[a], B = idx[b], C = idx[c];
        const Sign o = orientation(d.point(A), d.point(B), d.point(C));
        if (o == Sign::Zero) continue;
        if (o == Sign::Negative) std::swap(B, C);
        bool empty = true;
        for (std::size_t e = 0; e < m && empty; ++e) {
          const int E = idx[e];
          if (E == A || E == B || E == C) continue;
          if (in_circle(d.point(A), d.point(B), d.point(C), d.point(E)) == Sign::Positive)
            empty = false;
        }
        if (empty) out.push_back({A, B, C});
      }
  return out;
}

double plane_error(const Domain& d, const std::array<int, 3>& t, int r) {
  const Point2 &a = d.point(t[0]), &b = d.point(t[1]), &c = d.point(t[2]), &p = d.point(r);
  const double det = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  const double lb = ((p.x - a.x) * (c.y - a.y) - (p.y - a.y) * (c.x - a.x)) / det;
  const double lc = ((b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x)) / det;
  const double za = d.z()[static_cast<std::size_t>(t[0])];
  return std::fabs(d.z()[static_cast<std::size_t>(r)] -
                   (za + lb * (d.z()[static_cast<std::size_t>(t[1])] - za) +
                    lc * (d.z()[static_cast<std::size_t>(t[2])] - za)));
}

/// Error of each input point against the TIN `tris` (closed triangles; the first found).
std::vector<double> errors(const Domain& d, const std::vector<std::array<int, 3>>& tris) {
  std::vector<double> e(d.size(), -1);
  for (std::size_t r = 0; r < d.size(); ++r)
    for (const auto& t : tris) {
      const Point2& p = d.point(static_cast<int>(r));
      if (orientation(d.point(t[0]), d.point(t[1]), p) != Sign::Negative &&
          orientation(d.point(t[1]), d.point(t[2]), p) != Sign::Negative &&
          orientation(d.point(t[2]), d.point(t[0]), p) != Sign::Negative) {
        e[r] = plane_error(d, t, static_cast<int>(r));
        break;
      }
    }
  return e;
}

bool is_hull_corner(const Domain& d, int p) {
  // p is a corner unless it lies in a closed triangle of three other points.
  const int n = static_cast<int>(d.size());
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b)
      for (int c = b + 1; c < n; ++c) {
        if (a == p || b == p || c == p) continue;
        Sign o = orientation(d.point(a), d.point(b), d.point(c));
        if (o == Sign::Zero) continue;
        const Point2 &A = d.point(a), &B = o == Sign::Positive ? d.point(b) : d.point(c),
                     &C = o == Sign::Positive ? d.point(c) : d.point(b), &P = d.point(p);
        if (orientation(A, B, P) != Sign::Negative && orientation(B, C, P) != Sign::Negative &&
            orientation(C, A, P) != Sign::Negative)
          return false;
      }
  return true;
}

Domain random_terrain(unsigned seed, int n) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 100), zz(0, 10);
  std::vector<Point2> pts;
  std::vector<double> z;
  for (int i = 0; i < n; ++i) {
    pts.push_back({u(rng), u(rng)});
    z.push_back(zz(rng));
  }
  return Domain::point_set(pts, z);
}

}  // namespace

TEST(TerrainSelection, GreedyAgainstBruteForce) {
  for (unsigned seed = 1; seed <= 25; ++seed) {
    const Domain d = random_terrain(seed, 18 + static_cast<int>(seed % 7));
    const int n = static_cast<int>(d.size());
    // The corners, always chosen.
    SelectionOptions none;
    none.max_error = 1e300;
    const Selection start = select_points(d, none);
    for (int p = 0; p < n; ++p)
      EXPECT_EQ(std::count(start.chosen.begin(), start.chosen.end(), p) == 1, is_hull_corner(d, p))
          << "seed " << seed << " point " << p;
    // Each step inserts the point farthest from the brute-force Delaunay TIN of the chosen.
    std::vector<int> prev = start.chosen;
    for (std::size_t m = prev.size() + 1; m <= static_cast<std::size_t>(n); ++m) {
      SelectionOptions o;
      o.max_points = m;
      const Selection s = select_points(d, o);
      ASSERT_EQ(s.chosen.size(), m) << "seed " << seed;
      const std::vector<double> e = errors(d, brute_delaunay(d, prev));
      int best = -1;
      for (int r = 0; r < n; ++r) {
        if (std::count(prev.begin(), prev.end(), r)) continue;
        ASSERT_GE(e[static_cast<std::size_t>(r)], 0) << "point outside the TIN";
        if (best < 0 || e[static_cast<std::size_t>(r)] > e[static_cast<std::size_t>(best)] + 1e-9)
          best = r;
      }
      std::vector<int> want = prev;
      want.push_back(best);
      std::sort(want.begin(), want.end());
      // (An exact tie in the doubles could pick another; random z makes that unlikely.)
      EXPECT_EQ(s.chosen, want) << "seed " << seed << " m " << m;
      const std::vector<double> e2 = errors(d, brute_delaunay(d, s.chosen));
      EXPECT_NEAR(*std::max_element(e2.begin(), e2.end()), s.max_error_delaunay, 1e-9);
      prev = s.chosen;
    }
    // --max-error: every point within E of the chosen points' Delaunay TIN.
    for (double E : {0.5, 2.0, 5.0}) {
      SelectionOptions o;
      o.max_error = E;
      const Selection s = select_points(d, o);
      const std::vector<double> e = errors(d, brute_delaunay(d, s.chosen));
      for (int r = 0; r < n; ++r) EXPECT_LE(e[static_cast<std::size_t>(r)], E + 1e-9);
      EXPECT_LE(s.max_error_delaunay, E);
      EXPECT_EQ(select_points(d, o).chosen, s.chosen);  // the same on every run
    }
  }
}

TEST(TerrainSelection, GridAndTooFewPoints) {
  // A grid (every cell cocircular): the result stays within E and the corners are chosen.
  std::vector<Point2> pts;
  std::vector<double> z;
  for (int r = 0; r < 9; ++r)
    for (int c = 0; c < 11; ++c) {
      pts.push_back({double(c), double(r)});
      z.push_back(std::sin(c * 0.7) * std::cos(r * 0.5) * 10);
    }
  const Domain d = Domain::point_set(pts, z);
  SelectionOptions o;
  o.max_error = 0.3;
  const Selection s = select_points(d, o);
  EXPECT_LE(s.max_error_delaunay, 0.3);
  for (int corner : {0, 10, 88, 98})
    EXPECT_TRUE(std::count(s.chosen.begin(), s.chosen.end(), corner));
  o.max_points = 3;
  EXPECT_THROW(select_points(d, o), InputError);
}

// ---- LAS ----------------------------------------------------------------------------------

namespace {

constexpr unsigned kRecord[11] = {20, 28, 26, 34, 57, 63, 30, 36, 38, 59, 67};

struct LasPoint {
  std::int32_t X, Y, Z;
  unsigned cls, ret, of;
};

template <class T>
void put(std::string& s, std::size_t at, T v) {
  if (s.size() < at + sizeof v) s.resize(at + sizeof v, '\0');
  std::memcpy(&s[at], &v, sizeof v);
}

/// A LAS file of version 1.minor, point format `fmt`, with `extra` bytes per record and a WKT VLR.
std::string las_bytes(unsigned minor, unsigned fmt, const std::vector<LasPoint>& pts,
                      const std::string& wkt, unsigned extra = 0) {
  const unsigned header = minor >= 4 ? 375 : minor == 3 ? 235 : 227;
  std::string s(header, '\0');
  std::memcpy(&s[0], "LASF", 4);
  s[24] = 1;
  s[25] = static_cast<char>(minor);
  put<std::uint16_t>(s, 94, static_cast<std::uint16_t>(header));
  const unsigned vlr = wkt.empty() ? 0 : 54 + static_cast<unsigned>(wkt.size()) + 1;
  put<std::uint32_t>(s, 96, header + vlr);
  put<std::uint32_t>(s, 100, wkt.empty() ? 0 : 1);
  s[104] = static_cast<char>(fmt);
  const unsigned rec = kRecord[fmt] + extra;
  put<std::uint16_t>(s, 105, static_cast<std::uint16_t>(rec));
  put<std::uint32_t>(s, 107, minor >= 4 ? 0 : static_cast<std::uint32_t>(pts.size()));
  put<double>(s, 131, 0.01);
  put<double>(s, 139, 0.01);
  put<double>(s, 147, 0.001);
  put<double>(s, 155, 500000.0);
  put<double>(s, 163, 4000000.0);
  put<double>(s, 171, -10.0);
  if (minor >= 4) put<std::uint64_t>(s, 247, pts.size());
  if (!wkt.empty()) {
    std::string v(54, '\0');
    std::memcpy(&v[2], "LASF_Projection", 15);
    put<std::uint16_t>(v, 18, 2112);
    put<std::uint16_t>(v, 20, static_cast<std::uint16_t>(wkt.size() + 1));
    s += v + wkt + std::string(1, '\0');
  }
  for (const LasPoint& p : pts) {
    std::string r(rec, '\0');
    put(r, 0, p.X);
    put(r, 4, p.Y);
    put(r, 8, p.Z);
    if (fmt >= 6) {
      r[14] = static_cast<char>(p.ret | (p.of << 4));
      r[16] = static_cast<char>(p.cls);
    } else {
      r[14] = static_cast<char>(p.ret | (p.of << 3));
      r[15] = static_cast<char>(p.cls);
    }
    s += r;
  }
  return s;
}

std::string write_file(const Scratch& s, const std::string& name, const std::string& bytes) {
  std::ofstream(s.path(name), std::ios::binary) << bytes;
  return s.path(name);
}

}  // namespace

TEST(TerrainLas, EveryVersionAndFormat) {
  Scratch s;
  std::vector<LasPoint> pts;
  std::mt19937 rng(7);
  for (int i = 0; i < 40; ++i) {
    const unsigned of = 1 + rng() % 3;
    pts.push_back({static_cast<std::int32_t>(rng() % 100000) - 50000,
                   static_cast<std::int32_t>(rng() % 100000),
                   static_cast<std::int32_t>(rng() % 9000),
                   static_cast<unsigned>(i % 3 == 0 ? 2 : 1 + rng() % 6),
                   1 + static_cast<unsigned>(rng() % of), of});
  }
  const std::string wkt = "PROJCS[\"test\"]";
  for (unsigned minor = 0; minor <= 4; ++minor)
    for (unsigned fmt = 0; fmt <= 10; ++fmt) {
      if (minor < 4 && fmt > 5) continue;
      const std::string f =
          write_file(s, "p.las", las_bytes(minor, fmt, pts, wkt, fmt % 2 ? 3 : 0));
      for (int mode = 0; mode < 4; ++mode) {
        ReadOptions o;
        o.duplicates = Duplicates::First;
        if (mode == 1) o.keep_class = {2};
        if (mode == 2) o.returns = Returns::First;
        if (mode == 3) o.returns = Returns::Last;
        ReadInfo info;
        const Domain d = read(f, o, info);
        std::vector<std::array<double, 3>> want;
        std::set<std::pair<double, double>> seen;
        for (const LasPoint& p : pts) {
          if (mode == 1 && p.cls != 2) continue;
          if (mode == 2 && p.ret != 1) continue;
          if (mode == 3 && p.ret != p.of) continue;
          const double x = p.X * 0.01 + 500000.0, y = p.Y * 0.01 + 4000000.0, z = p.Z * 0.001 - 10;
          if (!seen.insert({x, y}).second) continue;
          want.push_back({x, y, z});
        }
        ASSERT_EQ(d.size(), want.size()) << "1." << minor << " format " << fmt << " mode " << mode;
        for (std::size_t i = 0; i < want.size(); ++i) {
          EXPECT_EQ(d.points()[i].x, want[i][0]);
          EXPECT_EQ(d.points()[i].y, want[i][1]);
          EXPECT_EQ(d.z()[i], want[i][2]);
        }
        EXPECT_EQ(info.crs, wkt);
      }
    }
}

TEST(TerrainLas, BadFiles) {
  Scratch s;
  std::vector<LasPoint> pts;
  for (int i = 0; i < 5; ++i) pts.push_back({i * 100, (i * i) * 37 % 101, i, 2, 1, 1});
  const std::string good = las_bytes(2, 1, pts, "");
  ReadInfo info;
  EXPECT_NO_THROW(read(write_file(s, "g.las", good), {}, info));
  const auto message = [&](const std::string& bytes, const std::string& name = "b.las") {
    try {
      read(write_file(s, name, bytes), {}, info);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(good.substr(0, good.size() - 5)).find("truncated"), std::string::npos);
  EXPECT_NE(message(good.substr(0, 100)).find("truncated"), std::string::npos);
  std::string bad = good;
  bad[0] = 'X';
  EXPECT_NE(message(bad).find("signature"), std::string::npos);
  bad = good;
  bad[104] = static_cast<char>(0x81);  // LASzip's compression bit
  EXPECT_NE(message(bad).find("compressed"), std::string::npos);
  EXPECT_NE(message(good, "c.laz").find("compressed"), std::string::npos);
  EXPECT_NE(message("").find("signature"), std::string::npos);
  ReadOptions o;
  o.keep_class = {9};
  EXPECT_THROW(read(write_file(s, "g.las", good), o, info), InputError);
}

TEST(TerrainSelection, ErrorOfAnyTinAgainstBruteForce) {
  for (unsigned seed = 30; seed < 45; ++seed) {
    const Domain d = random_terrain(seed, 25);
    SelectionOptions o;
    SelectionOptions corners;
    corners.max_error = 1e300;
    o.max_points = select_points(d, corners).chosen.size() + 2 + seed % 4;
    const Selection s = select_points(d, o);
    // The brute-force Delaunay TIN of the chosen points, in positions of `chosen`.
    const auto tris = brute_delaunay(d, s.chosen);
    Triangulation t;
    for (const auto& tri : tris) {
      std::array<int, 3> local{};
      for (int c = 0; c < 3; ++c)
        local[static_cast<std::size_t>(c)] = static_cast<int>(
            std::find(s.chosen.begin(), s.chosen.end(), tri[static_cast<std::size_t>(c)]) -
            s.chosen.begin());
      t.triangles.push_back(local);
    }
    const std::vector<double> e = errors(d, tris);
    EXPECT_NEAR(max_vertical_error(d, s.chosen, t), *std::max_element(e.begin(), e.end()), 1e-9);
  }
}

TEST(TerrainRaster, JacksboroDem) {
  const std::string npz = "/usr/share/matplotlib/mpl-data/sample_data/jacksboro_fault_dem.npz";
  if (!fs::exists(npz) || !fs::exists("/usr/bin/python3")) GTEST_SKIP() << "no " << npz;
  Scratch s;
  const std::string tif = s.path("j.tif");
  const std::string cmd = "/usr/bin/python3 " HODT_SOURCE_DIR "/examples/jacksboro_to_geotiff.py " +
                          npz + " " + tif +
                          " && /usr/bin/python3 -c \"import numpy as np; "
                          "e=np.load('" +
                          npz +
                          "')['elevation']; print(float(e.min()), "
                          "float(e.max()), float(e[0,0]), float(e[343,402]))\" > " +
                          s.path("v.txt");
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  double lo, hi, first, last;
  std::ifstream(s.path("v.txt")) >> lo >> hi >> first >> last;
  ReadOptions o;
  ReadInfo info;
  const Domain d = read(tif, o, info);
  ASSERT_EQ(d.size(), 344u * 403u);
  EXPECT_EQ(d.z().front(), static_cast<float>(first));
  EXPECT_EQ(d.z().back(), static_cast<float>(last));
  EXPECT_EQ(*std::min_element(d.z().begin(), d.z().end()), static_cast<float>(lo));
  EXPECT_EQ(*std::max_element(d.z().begin(), d.z().end()), static_cast<float>(hi));
  EXPECT_NE(info.crs.find("WGS 84"), std::string::npos);
}
