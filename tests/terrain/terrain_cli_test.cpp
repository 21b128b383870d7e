// SPDX-License-Identifier: GPL-3.0-or-later
// The terrain command line: a raster through --max-error to every TIN format, each read back
// (GDAL for the vector layers, small readers here for PLY, OBJ, STL, 2DM and LandXML), and the
// bad inputs of the terrain options, each exit 2 with one line and nothing written.
#include <gdal_priv.h>
#include <ogrsf_frmts.h>

#include <cstring>
#include <regex>

#include "cli_fixture.hpp"

using namespace hodt_cli_test;

namespace {

class TerrainCli : public Cli {
 protected:
  /// An AAIGrid (text) raster of w x h cells, z a smooth surface with one nodata cell.
  std::string raster(int w = 9, int h = 7) {
    const std::string p = out_path("dem.asc");
    std::ofstream f(p);
    f << "ncols " << w << "\nnrows " << h << "\nxllcorner 500000\nyllcorner 4100000\n"
      << "cellsize 10\nNODATA_value -9999\n";
    for (int r = 0; r < h; ++r) {
      for (int c = 0; c < w; ++c)
        f << (r == 3 && c == 4 ? -9999.0 : 100 + 5 * std::sin(c * 0.9) * std::cos(r * 0.6) + r)
          << " ";
      f << "\n";
    }
    return p;
  }
  json tin(const std::string& extra = "") {
    return run_json("triangulate " + quote(raster()) +
                    " --k 2 --measure min-weight --a_srs EPSG:32614 --max-error 0.5 " + extra);
  }
};

}  // namespace

TEST_F(TerrainCli, JsonSelectionAndCrs) {
  const json j = tin();
  ASSERT_TRUE(j.contains("selection"));
  const json& s = j["selection"];
  EXPECT_EQ(s["input_points"], 62);
  EXPECT_EQ(s["chosen"], j["vertices"].size());
  EXPECT_LE(s["max_error_delaunay"].get<double>(), 0.5);
  EXPECT_GE(s["max_error"].get<double>(), 0.0);
  EXPECT_NE(j["crs"].get<std::string>().find("UTM zone 14N"), std::string::npos);
  EXPECT_EQ(tin().dump(), j.dump());  // the same on every run
  const json all = run_json("triangulate " + quote(raster()) + " --k 0 --measure min-weight");
  EXPECT_EQ(all["vertices"].size(), 62u);
  EXPECT_FALSE(all.contains("selection"));
}

TEST_F(TerrainCli, GeoPackageReadBack) {
  const json j = tin();
  const std::string out = out_path("t.gpkg");
  const CliRun r =
      run("triangulate " + quote(raster()) +
          " --k 2 --measure min-weight --a_srs EPSG:32614 --max-error 0.5 -o " + quote(out));
  ASSERT_EQ(r.status, 0) << r.err;
  GDALAllRegister();
  GDALDatasetUniquePtr ds(GDALDataset::Open(out.c_str(), GDAL_OF_VECTOR));
  ASSERT_TRUE(ds);
  OGRLayer* t = ds->GetLayerByName("triangles");
  OGRLayer* v = ds->GetLayerByName("vertices");
  ASSERT_TRUE(t && v);
  EXPECT_EQ(wkbFlatten(t->GetGeomType()), wkbPolygon);
  EXPECT_TRUE(wkbHasZ(t->GetGeomType()));
  EXPECT_EQ(wkbFlatten(v->GetGeomType()), wkbPoint);
  EXPECT_EQ(t->GetFeatureCount(), static_cast<GIntBig>(j["triangles"].size()));
  EXPECT_EQ(v->GetFeatureCount(), static_cast<GIntBig>(j["vertices"].size()));
  ASSERT_TRUE(t->GetSpatialRef());
  EXPECT_STREQ(t->GetSpatialRef()->GetAuthorityCode(nullptr), "32614");
  // Coordinates and fields round-trip exactly.
  t->ResetReading();
  std::size_t i = 0;
  for (auto& f : *t) {
    const auto& tri = j["triangles"][i];
    for (int c = 0; c < 3; ++c) EXPECT_EQ(f->GetFieldAsInteger(c), tri[c].get<int>());
    EXPECT_EQ(f->GetFieldAsInteger("order"), j["orders"][i].get<int>());
    const OGRPolygon* p = f->GetGeometryRef()->toPolygon();
    const OGRLinearRing* ring = p->getExteriorRing();
    for (int c = 0; c < 3; ++c) {
      const auto& vert = j["vertices"][tri[c].get<int>()];
      EXPECT_EQ(ring->getX(c), vert[0].get<double>());
      EXPECT_EQ(ring->getY(c), vert[1].get<double>());
      EXPECT_EQ(ring->getZ(c), vert[2].get<double>());
    }
    ++i;
  }
  for (const char* f : {"shp", "geojson", "fgb"}) {
    const std::string o = out_path(std::string("t.") + f);
    ASSERT_EQ(run("triangulate " + quote(raster()) +
                  " --k 1 --measure min-weight --a_srs "
                  "EPSG:32614 --max-error 0.5 -o " +
                  quote(o))
                  .status,
              0)
        << f;
    GDALDatasetUniquePtr a(GDALDataset::Open(o.c_str(), GDAL_OF_VECTOR));
    GDALDatasetUniquePtr b(
        GDALDataset::Open(out_path(std::string("t_vertices.") + f).c_str(), GDAL_OF_VECTOR));
    ASSERT_TRUE(a && b) << f;
    EXPECT_EQ(a->GetLayer(0)->GetFeatureCount(), static_cast<GIntBig>(j["triangles"].size())) << f;
    EXPECT_EQ(b->GetLayer(0)->GetFeatureCount(), static_cast<GIntBig>(j["vertices"].size())) << f;
    ASSERT_TRUE(a->GetLayer(0)->GetSpatialRef()) << f;
  }
}

TEST_F(TerrainCli, MeshesReadBack) {
  const json j = tin();
  const auto& V = j["vertices"];
  const auto& T = j["triangles"];
  const auto run_to = [&](const std::string& name) {
    const std::string o = out_path(name);
    const CliRun r =
        run("triangulate " + quote(raster()) +
            " --k 2 --measure min-weight --a_srs EPSG:32614 --max-error 0.5 -o " + quote(o));
    EXPECT_EQ(r.status, 0) << r.err;
    return slurp(o);
  };
  {  // PLY: binary doubles, a face property order
    const std::string s = run_to("t.ply");
    const std::size_t end = s.find("end_header\n");
    ASSERT_NE(end, std::string::npos);
    EXPECT_NE(s.find("element vertex " + std::to_string(V.size())), std::string::npos);
    EXPECT_NE(s.find("property int order"), std::string::npos);
    const char* p = s.data() + end + 11;
    for (std::size_t i = 0; i < V.size(); ++i)
      for (int c = 0; c < 3; ++c) {
        double x;
        std::memcpy(&x, p, 8);
        p += 8;
        EXPECT_EQ(x, V[i][c].get<double>());
      }
    for (std::size_t f = 0; f < T.size(); ++f) {
      EXPECT_EQ(*p, 3);
      ++p;
      for (int c = 0; c < 4; ++c) {
        int32_t k;
        std::memcpy(&k, p, 4);
        p += 4;
        EXPECT_EQ(k, c < 3 ? T[f][c].get<int>() : j["orders"][f].get<int>());
      }
    }
    EXPECT_EQ(p, s.data() + s.size());
    EXPECT_TRUE(fs::exists(out_path("t.prj")));
  }
  {  // OBJ
    std::istringstream in(run_to("t.obj"));
    std::size_t nv = 0, nf = 0;
    for (std::string tag; in >> tag;) {
      if (tag == "v") {
        double x, y, z;
        in >> x >> y >> z;
        EXPECT_EQ(x, V[nv][0].get<double>());
        EXPECT_EQ(z, V[nv][2].get<double>());
        ++nv;
      } else if (tag == "f") {
        int a, b, c;
        in >> a >> b >> c;
        EXPECT_EQ(a - 1, T[nf][0].get<int>());
        ++nf;
      } else {
        std::string rest;
        std::getline(in, rest);
      }
    }
    EXPECT_EQ(nv, V.size());
    EXPECT_EQ(nf, T.size());
  }
  {  // STL: origin in the header, float coordinates relative to it
    const std::string s = run_to("t.stl");
    ASSERT_EQ(s.size(), 84 + 50 * T.size());
    std::smatch m;
    const std::string head = s.substr(0, 80);
    ASSERT_TRUE(std::regex_search(head, m, std::regex("origin (\\S+) (\\S+) (\\S+)")));
    const double ox = std::stod(m[1]), oy = std::stod(m[2]);
    uint32_t n;
    std::memcpy(&n, s.data() + 80, 4);
    EXPECT_EQ(n, T.size());
    float x;
    std::memcpy(&x, s.data() + 84 + 12, 4);
    EXPECT_NEAR(x + ox, V[T[0][0].get<int>()][0].get<double>(), 1e-3);
    std::memcpy(&x, s.data() + 84 + 16, 4);
    EXPECT_NEAR(x + oy, V[T[0][0].get<int>()][1].get<double>(), 1e-3);
  }
  {  // 2DM
    std::istringstream in(run_to("t.2dm"));
    std::string first;
    std::getline(in, first);
    EXPECT_EQ(first, "MESH2D");
    std::size_t nd = 0, e3t = 0;
    for (std::string tag; in >> tag;) {
      std::string rest;
      if (tag == "ND") {
        long id;
        double x, y, z;
        in >> id >> x >> y >> z;
        EXPECT_EQ(static_cast<std::size_t>(id), nd + 1);
        EXPECT_EQ(y, V[nd][1].get<double>());
        ++nd;
      } else if (tag == "E3T") {
        long id, a, b, c, mat;
        in >> id >> a >> b >> c >> mat;
        EXPECT_EQ(b - 1, T[e3t][1].get<int>());
        ++e3t;
      }
      std::getline(in, rest);
    }
    EXPECT_EQ(nd, V.size());
    EXPECT_EQ(e3t, T.size());
  }
  {  // LandXML: northing before easting, 1-based faces
    const std::string s = run_to("t.xml");
    EXPECT_NE(s.find("<Units>"), std::string::npos);
    std::smatch m;
    ASSERT_TRUE(std::regex_search(s, m, std::regex("<P id=\"1\">(\\S+) (\\S+) (\\S+)</P>")));
    EXPECT_EQ(std::stod(m[1]), V[0][1].get<double>());
    EXPECT_EQ(std::stod(m[2]), V[0][0].get<double>());
    const std::regex f("<F>(\\d+) (\\d+) (\\d+)</F>");
    EXPECT_EQ(static_cast<std::size_t>(std::distance(std::sregex_iterator(s.begin(), s.end(), f),
                                                     std::sregex_iterator())),
              T.size());
  }
}

TEST_F(TerrainCli, BadInputs) {
  const std::string dem = raster();
  const std::string o = out_path("x.gpkg");
  const auto bad = [&](const std::string& args, const std::string& part) {
    const CliRun r = run(args);
    const std::string line = expect_error(r, "hodt: error: ", args);
    EXPECT_TRUE(Contains(line, part)) << args;
    EXPECT_FALSE(fs::exists(o)) << args;
  };
  const std::string t = "triangulate " + quote(dem) + " --k 1 --measure min-weight -o " + quote(o);
  bad(t + " --band 2", "the raster has 1 band");
  bad(t + " --srcwin 5 5 10 10", "outside the raster");
  bad(t + " --a_srs EPSG:4326", "gdalwarp -t_srs");
  bad(t + " --a_srs EPSG:nonsense", "--a_srs");
  bad(t + " --duplicates some", "--duplicates");
  bad(t + " --max-points 2", "corners of the convex hull");
  bad(t + " --keep-class 300", "--keep-class");
  bad(t + " --returns second", "--returns");
  {
    std::ofstream(out_path("a.laz")) << "LASF";
    bad("triangulate " + quote(out_path("a.laz")) + " --k 1 --measure min-weight -o " + quote(o),
        "decompress");
    std::ofstream(out_path("a.las")) << "not a las file at all";
    bad("triangulate " + quote(out_path("a.las")) + " --k 1 --measure min-weight -o " + quote(o),
        "signature");
  }
  bad(t + " --stride 0", "--stride");
  {  // --duplicates is for point inputs: a .poly with it is refused, duplicate or not.
    std::ofstream(out_path("sq.poly")) << "4 2 0 0\n0 0 0\n1 1 0\n2 1 1\n3 0 1\n4 0\n0 0 1\n"
                                          "1 1 2\n2 2 3\n3 3 0\n0\n";
    const std::string p =
        "triangulate " + quote(out_path("sq.poly")) + " --k 0 --measure min-weight";
    bad(p + " --duplicates first -o " + quote(o), "not the vertices of a polygon (.poly)");
    EXPECT_EQ(run(p + " --duplicates error").status, 0);  // the default rule: allowed
  }
  {  // Every cell nodata: no points.
    std::ofstream f(out_path("empty.asc"));
    f << "ncols 2\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1\nNODATA_value -1\n-1 -1\n-1 -1\n";
    f.close();
    bad("triangulate " + quote(out_path("empty.asc")) + " --k 1 --measure min-weight -o " +
            quote(o),
        "no points");
  }
  {  // The window and the stride through the command line: 3 x 2 cells of the 9 x 7.
    const json w = run_json("triangulate " + quote(dem) +
                            " --k 0 --measure min-weight --srcwin 0 0 5 3 --stride 2");
    EXPECT_EQ(w["vertices"].size(), 6u);
    EXPECT_EQ(w["vertices"][1][0].get<double>(), 500025.0);
  }
  {  // An STL header cannot hold an origin of 17-digit coordinates.
    std::ofstream f(out_path("far.xyz"));
    f << "1.2345678901234567e300 0 0\n-1.2345678901234567e300 1 1\n0 1.2345678901234567e300 2\n";
    const std::string stl = out_path("far.stl");
    const CliRun r = run("triangulate " + quote(out_path("far.xyz")) +
                         " --k 0 --measure min-max-edge -o " + quote(stl));
    expect_error(r, "hodt: error: ", "stl");
    EXPECT_FALSE(fs::exists(stl));
  }
  EXPECT_EQ(run("triangulate " + quote(dem) +
                " --k 1 --measure min-weight --a_srs EPSG:4326 "
                "--allow-geographic")
                .status,
            0);
}

TEST_F(TerrainCli, AnalyzeGeoPackage) {
  const std::string dem = raster();
  const json j = run_json("analyze " + quote(dem) + " --k 2 --a_srs EPSG:32614 --regions");
  const std::string o = out_path("a.gpkg");
  const CliRun r =
      run("analyze " + quote(dem) + " --k 2 --a_srs EPSG:32614 --format gpkg -o " + quote(o));
  ASSERT_EQ(r.status, 0) << r.err;
  GDALAllRegister();
  GDALDatasetUniquePtr ds(GDALDataset::Open(o.c_str(), GDAL_OF_VECTOR));
  ASSERT_TRUE(ds);
  OGRLayer* e = ds->GetLayerByName("fixed_edges");
  OGRLayer* g = ds->GetLayerByName("regions");
  ASSERT_TRUE(e && g);
  EXPECT_EQ(wkbFlatten(e->GetGeomType()), wkbLineString);
  EXPECT_EQ(wkbFlatten(g->GetGeomType()), wkbPolygon);
  EXPECT_EQ(e->GetFeatureCount(), j["fixed_edges"].get<GIntBig>());
  EXPECT_EQ(g->GetFeatureCount(), j["regions"]["count"].get<GIntBig>());
  GIntBig total = 0;
  for (auto& f : *g) total += f->GetFieldAsInteger64("size");
  GIntBig want = 0;
  for (const auto& reg : j["regions"]["list"]) want += reg["size"].get<GIntBig>();
  EXPECT_EQ(total, want);
  ASSERT_TRUE(e->GetSpatialRef());
  expect_error(run("analyze " + quote(dem) + " --k 2 --format gpkg"), "hodt: error: ", "no -o");
}
