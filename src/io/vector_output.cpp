// SPDX-License-Identifier: GPL-3.0-or-later
// GIS vector outputs through GDAL's OGR (GeoPackage, GeoJSON, Shapefile, FlatGeobuf), written
// into GDAL's in-memory file system and handed back as bytes (the caller writes the files whole
// or not at all), and the coordinate systems through OSR.
#include <atomic>
#include <filesystem>
#include <string>
#include <vector>

#include "hodt/error.hpp"
#include "hodt/gis.hpp"

#ifdef HODT_WITH_GDAL
#include <cpl_conv.h>
#include <cpl_error.h>
#include <cpl_vsi.h>
#include <gdal_priv.h>
#include <ogr_api.h>
#include <ogr_geometry.h>
#include <ogr_spatialref.h>
#include <ogrsf_frmts.h>

#include "gdal_message.hpp"
#endif

namespace hodt {

#ifndef HODT_WITH_GDAL

namespace {
[[noreturn]] void no_gdal(const std::string& what) {
  throw InputError(what + " needs GDAL, and this hodt was built without GDAL");
}
}  // namespace

std::string crs_from_user(const std::string&, const std::string& option) {
  no_gdal(option);
}
bool crs_is_geographic(const std::string&) {
  return false;
}
std::string crs_prj(const std::string& wkt) {
  return wkt;
}
namespace detail {
std::vector<OutputBytes> write_vector_tin(const std::string& format, const std::string& path,
                                          const Domain&, const Triangulation&,
                                          const std::vector<int>&, const std::string&) {
  no_gdal(path + ": the " + format + " format");
}
}  // namespace detail
std::vector<OutputBytes> write_analysis_layers(const std::string& format, const std::string& path,
                                               const Domain&,
                                               const std::vector<std::array<int, 2>>&,
                                               const std::vector<RegionPolygon>&,
                                               const std::string&) {
  no_gdal(path + ": the " + format + " format");
}

#else

namespace {

using detail::gdal_message;

struct Quiet {
  Quiet() {
    CPLPushErrorHandler(CPLQuietErrorHandler);
    CPLErrorReset();
  }
  ~Quiet() { CPLPopErrorHandler(); }
};

std::unique_ptr<OGRSpatialReference> srs_of(const std::string& wkt) {
  if (wkt.empty()) return nullptr;
  auto srs = std::make_unique<OGRSpatialReference>();
  if (srs->importFromWkt(wkt.c_str()) != OGRERR_NONE) return nullptr;
  // x = easting (longitude), y = northing (latitude), whatever the authority's axis order.
  srs->SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  return srs;
}

const char* driver_name(const std::string& format) {
  if (format == "gpkg") return "GPKG";
  if (format == "geojson") return "GeoJSON";
  if (format == "shp") return "ESRI Shapefile";
  if (format == "fgb") return "FlatGeobuf";
  throw InputError("unknown vector format '" + format + "'");
}

/// An in-memory directory of GDAL's /vsimem/, removed at the end.
class MemDir {
 public:
  MemDir() {
    static std::atomic<long> counter{0};
    dir_ = "/vsimem/hodt_out_" + std::to_string(counter++);
    VSIMkdir(dir_.c_str(), 0755);
  }
  ~MemDir() { VSIRmdirRecursive(dir_.c_str()); }
  const std::string& dir() const { return dir_; }
  /// The bytes of the file `name` in it, moved out. \throws InputError when missing.
  std::string take(const std::string& name) const {
    const std::string p = dir_ + "/" + name;
    vsi_l_offset len = 0;
    GByte* buf = VSIGetMemFileBuffer(p.c_str(), &len, FALSE);
    if (!buf) throw InputError("GDAL did not write " + name);
    return std::string(reinterpret_cast<const char*>(buf), static_cast<std::size_t>(len));
  }

 private:
  std::string dir_;
};

/// One dataset being written into a MemDir.
struct Writer {
  GDALDriver* driver;
  std::string format;
  const std::string& out;  // the user's path, for messages
  const OGRSpatialReference* srs;

  GDALDatasetUniquePtr create(const std::string& mem_path) const {
    GDALDatasetUniquePtr ds(driver->Create(mem_path.c_str(), 0, 0, 0, GDT_Unknown, nullptr));
    if (!ds) throw InputError("cannot write " + format + ": " + gdal_message("GDAL failed"), out);
    return ds;
  }
  OGRLayer* layer(GDALDataset& ds, const std::string& name, OGRwkbGeometryType type) const {
    char** opts = nullptr;
    if (format == "geojson") opts = CSLSetNameValue(opts, "WRITE_NAME", "YES");
    if (format == "geojson") opts = CSLSetNameValue(opts, "COORDINATE_PRECISION", "17");
    if (format == "fgb") opts = CSLSetNameValue(opts, "SPATIAL_INDEX", "NO");
    OGRLayer* l = ds.CreateLayer(name.c_str(), const_cast<OGRSpatialReference*>(srs), type, opts);
    CSLDestroy(opts);
    if (!l)
      throw InputError("cannot write layer " + name + ": " + gdal_message("GDAL failed"), out);
    return l;
  }
  void field(OGRLayer* l, const char* name, bool boolean = false) const {
    OGRFieldDefn f(name, OFTInteger);
    if (boolean) f.SetSubType(OFSTBoolean);
    if (l->CreateField(&f) != OGRERR_NONE)
      throw InputError(
          std::string("cannot write field ") + name + ": " + gdal_message("GDAL failed"), out);
  }
  void add(OGRLayer* l, OGRFeature& f) const {
    if (l->CreateFeature(&f) != OGRERR_NONE)
      throw InputError("cannot write a feature: " + gdal_message("GDAL failed"), out);
  }
};

std::string stem_of(const std::string& path) {
  return std::filesystem::path(path).stem().string();
}
std::string beside(const std::string& path, const std::string& name) {
  return (std::filesystem::path(path).parent_path() / name).string();
}

double zof(const Domain& d, std::size_t i) {
  return d.has_z() ? d.z()[i] : 0.0;
}

/// Collects every file of the MemDir as outputs beside `path` (same names).
std::vector<OutputBytes> collect(const MemDir& mem, const std::string& path) {
  std::vector<OutputBytes> out;
  char** names = VSIReadDir(mem.dir().c_str());
  for (int i = 0; names && names[i]; ++i) {
    const std::string n = names[i];
    if (n == "." || n == "..") continue;
    out.push_back({beside(path, n), mem.take(n)});
  }
  CSLDestroy(names);
  return out;
}

}  // namespace

std::string crs_from_user(const std::string& text, const std::string& option) {
  Quiet quiet;
  OGRSpatialReference srs;
  if (srs.SetFromUserInput(text.c_str()) != OGRERR_NONE)
    throw InputError(option + ": '" + text.substr(0, 80) +
                     "' is not a coordinate system (expected EPSG:N or WKT)");
  char* wkt = nullptr;
  const char* opts[] = {"FORMAT=WKT2_2019", nullptr};
  srs.exportToWkt(&wkt, opts);
  std::string s = wkt ? wkt : "";
  CPLFree(wkt);
  return s;
}

bool crs_is_geographic(const std::string& wkt) {
  Quiet quiet;
  auto srs = srs_of(wkt);
  return srs && srs->IsGeographic();
}

std::string crs_prj(const std::string& wkt) {
  Quiet quiet;
  auto srs = srs_of(wkt);
  if (!srs) return wkt;
  char* out = nullptr;
  const char* opts[] = {"FORMAT=WKT1_ESRI", nullptr};
  std::string s = wkt;
  if (srs->exportToWkt(&out, opts) == OGRERR_NONE && out && *out) s = out;
  CPLFree(out);
  return s;
}

namespace detail {

std::vector<OutputBytes> write_vector_tin(const std::string& format, const std::string& path,
                                          const Domain& d, const Triangulation& t,
                                          const std::vector<int>& local_minima,
                                          const std::string& crs) {
  GDALAllRegister();
  Quiet quiet;
  GDALDriver* drv = GetGDALDriverManager()->GetDriverByName(driver_name(format));
  if (!drv) throw InputError("this GDAL has no " + format + " driver", path);
  const auto srs = srs_of(crs);
  const Writer w{drv, format, path, srs.get()};
  MemDir mem;
  const std::string ext = std::filesystem::path(path).extension().string();
  const bool one_file = format == "gpkg";
  // Shapefile, GeoJSON, FlatGeobuf: one layer per file, the vertices beside OUT.
  const std::string tri_name = stem_of(path) + ext;
  const std::string vert_name = stem_of(path) + "_vertices" + ext;
  std::vector<char> minimum(d.size(), 0);
  for (int v : local_minima) minimum[static_cast<std::size_t>(v)] = 1;
  {
    GDALDatasetUniquePtr ds = w.create(mem.dir() + "/" + tri_name);
    // A Shapefile's layer is named after its file.
    OGRLayer* tl = w.layer(*ds, format == "shp" ? stem_of(path) : "triangles", wkbPolygon25D);
    for (const char* f : {"a", "b", "c", "order"}) w.field(tl, f);
    const bool tx = ds->TestCapability(ODsCTransactions) && ds->StartTransaction() == OGRERR_NONE;
    for (std::size_t i = 0; i < t.triangles.size(); ++i) {
      OGRFeature f(tl->GetLayerDefn());
      const auto& tri = t.triangles[i];
      for (int c = 0; c < 3; ++c) f.SetField(c, tri[static_cast<std::size_t>(c)]);
      f.SetField(3, t.orders[i]);
      auto* ring = new OGRLinearRing;
      for (int c = 0; c <= 3; ++c) {
        const auto v = static_cast<std::size_t>(tri[static_cast<std::size_t>(c % 3)]);
        ring->addPoint(d.points()[v].x, d.points()[v].y, zof(d, v));
      }
      auto* poly = new OGRPolygon;
      poly->addRingDirectly(ring);
      f.SetGeometryDirectly(poly);
      w.add(tl, f);
    }
    if (tx && ds->CommitTransaction() != OGRERR_NONE)
      throw InputError("cannot write: " + gdal_message("GDAL failed"), path);
    GDALDatasetUniquePtr vds;
    GDALDataset* vd = ds.get();
    if (!one_file) {
      vds = w.create(mem.dir() + "/" + vert_name);
      vd = vds.get();
    }
    OGRLayer* vl =
        w.layer(*vd, format == "shp" ? stem_of(path) + "_vertices" : "vertices", wkbPoint25D);
    w.field(vl, "index");
    w.field(vl, "local_minimum", true);
    const bool vtx = vd->TestCapability(ODsCTransactions) && vd->StartTransaction() == OGRERR_NONE;
    for (std::size_t i = 0; i < d.size(); ++i) {
      OGRFeature f(vl->GetLayerDefn());
      f.SetField(0, static_cast<int>(i));
      f.SetField(1, minimum[i] ? 1 : 0);
      f.SetGeometryDirectly(new OGRPoint(d.points()[i].x, d.points()[i].y, zof(d, i)));
      w.add(vl, f);
    }
    if (vtx && vd->CommitTransaction() != OGRERR_NONE)
      throw InputError("cannot write: " + gdal_message("GDAL failed"), path);
    CPLErrorReset();
    vds.reset();
    ds.reset();  // closed: the files are complete
    if (CPLGetLastErrorType() == CE_Failure)
      throw InputError("cannot write: " + gdal_message("GDAL failed"), path);
  }
  return collect(mem, path);
}

}  // namespace detail

std::vector<OutputBytes> write_analysis_layers(const std::string& format, const std::string& path,
                                               const Domain& d,
                                               const std::vector<std::array<int, 2>>& fixed,
                                               const std::vector<RegionPolygon>& regions,
                                               const std::string& crs) {
  GDALAllRegister();
  Quiet quiet;
  if (format != "gpkg")
    throw InputError("analyze writes its layers to a GeoPackage only (--format gpkg)", path);
  GDALDriver* drv = GetGDALDriverManager()->GetDriverByName(driver_name(format));
  if (!drv) throw InputError("this GDAL has no " + format + " driver", path);
  const auto srs = srs_of(crs);
  const Writer w{drv, format, path, srs.get()};
  MemDir mem;
  const std::string name = std::filesystem::path(path).filename().string();
  {
    GDALDatasetUniquePtr ds = w.create(mem.dir() + "/" + name);
    OGRLayer* el = w.layer(*ds, "fixed_edges", wkbLineString);
    w.field(el, "a");
    w.field(el, "b");
    ds->StartTransaction();
    for (const auto& e : fixed) {
      OGRFeature f(el->GetLayerDefn());
      f.SetField(0, e[0]);
      f.SetField(1, e[1]);
      auto* ls = new OGRLineString;
      for (int v : e) ls->addPoint(d.point(v).x, d.point(v).y);
      f.SetGeometryDirectly(ls);
      w.add(el, f);
    }
    OGRLayer* rl = w.layer(*ds, "regions", wkbPolygon);
    w.field(rl, "size");
    w.field(rl, "components");
    for (const auto& r : regions) {
      OGRFeature f(rl->GetLayerDefn());
      f.SetField(0, static_cast<GIntBig>(r.size));
      f.SetField(1, static_cast<GIntBig>(r.components));
      auto* ring = new OGRLinearRing;
      for (int v : r.boundary) ring->addPoint(d.point(v).x, d.point(v).y);
      if (!r.boundary.empty()) ring->addPoint(d.point(r.boundary[0]).x, d.point(r.boundary[0]).y);
      auto* poly = new OGRPolygon;
      poly->addRingDirectly(ring);
      f.SetGeometryDirectly(poly);
      w.add(rl, f);
    }
    if (ds->CommitTransaction() != OGRERR_NONE)
      throw InputError("cannot write: " + gdal_message("GDAL failed"), path);
    CPLErrorReset();
    ds.reset();
    if (CPLGetLastErrorType() == CE_Failure)
      throw InputError("cannot write: " + gdal_message("GDAL failed"), path);
  }
  return collect(mem, path);
}

#endif

}  // namespace hodt
