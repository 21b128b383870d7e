// SPDX-License-Identifier: GPL-3.0-or-later
// Rasters through GDAL: one point per cell centre (the full geotransform), z the cell value of
// one band, nodata and NaN cells skipped; a window (--srcwin) and a stride. The only file that
// reads rasters; GDAL stays here and in the other GIS files of src/io.
#include <cmath>
#include <string>
#include <vector>

#include "hodt/error.hpp"
#include "terrain_internal.hpp"

#ifdef HODT_WITH_GDAL
#include <cpl_error.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include "gdal_message.hpp"
#endif

namespace hodt {

#ifdef HODT_WITH_GDAL
bool have_gdal() noexcept {
  return true;
}
#else
bool have_gdal() noexcept {
  return false;
}
#endif

namespace detail {

#ifndef HODT_WITH_GDAL
RawPoints read_raster(const std::string& path, const ReadOptions&) {
  throw InputError("rasters are read through GDAL, and this hodt was built without GDAL", path);
}
#else

namespace {}  // namespace

RawPoints read_raster(const std::string& path, const ReadOptions& o) {
  GDALAllRegister();
  CPLPushErrorHandler(CPLQuietErrorHandler);
  CPLErrorReset();
  struct Pop {
    ~Pop() { CPLPopErrorHandler(); }
  } pop;
  GDALDatasetUniquePtr ds(GDALDataset::Open(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY,
                                            nullptr, nullptr, nullptr));
  if (!ds)
    throw InputError("cannot read as a raster: " + gdal_message("not a raster GDAL reads"), path);
  const long w = ds->GetRasterXSize(), h = ds->GetRasterYSize();
  const int bands = ds->GetRasterCount();
  if (o.band < 1 || o.band > bands)
    throw InputError("--band " + std::to_string(o.band) + ": the raster has " +
                         std::to_string(bands) + (bands == 1 ? " band" : " bands"),
                     path);
  long x0 = 0, y0 = 0, xs = w, ys = h;
  if (!o.srcwin.empty()) {
    if (o.srcwin.size() != 4) throw InputError("--srcwin: expected XOFF YOFF XSIZE YSIZE", path);
    x0 = o.srcwin[0], y0 = o.srcwin[1], xs = o.srcwin[2], ys = o.srcwin[3];
    if (x0 < 0 || y0 < 0 || xs < 1 || ys < 1 || x0 + xs > w || y0 + ys > h)
      throw InputError("--srcwin " + std::to_string(x0) + " " + std::to_string(y0) + " " +
                           std::to_string(xs) + " " + std::to_string(ys) +
                           ": outside the raster of " + std::to_string(w) + " x " +
                           std::to_string(h) + " cells",
                       path);
  }
  const long s = o.stride;
  if (s < 1) throw InputError("--stride: expected a positive integer", path);
  double gt[6] = {0, 1, 0, 0, 0, 1};
  if (ds->GetGeoTransform(gt) != CE_None) {
    // No georeferencing: cell (col, row) at (col + 0.5, row + 0.5), as GDAL's default.
    gt[0] = 0, gt[1] = 1, gt[2] = 0, gt[3] = 0, gt[4] = 0, gt[5] = 1;
  }
  GDALRasterBand* band = ds->GetRasterBand(o.band);
  int has_nodata = 0;
  const double nodata = band->GetNoDataValue(&has_nodata);
  RawPoints out;
  out.src.file = path;
  if (const OGRSpatialReference* srs = ds->GetSpatialRef()) {
    char* wkt = nullptr;
    const char* opts[] = {"FORMAT=WKT2_2019", nullptr};
    if (srs->exportToWkt(&wkt, opts) == OGRERR_NONE && wkt) out.crs = wkt;
    CPLFree(wkt);
  }
  std::vector<double> row(static_cast<std::size_t>(xs));
  for (long r = y0; r < y0 + ys; r += s) {
    if (band->RasterIO(GF_Read, static_cast<int>(x0), static_cast<int>(r), static_cast<int>(xs), 1,
                       row.data(), static_cast<int>(xs), 1, GDT_Float64, 0, 0, nullptr) != CE_None)
      throw InputError("cannot read row " + std::to_string(r) + ": " + gdal_message("read error"),
                       path);
    const double yc = static_cast<double>(r) + 0.5;
    for (long c = x0; c < x0 + xs; c += s) {
      const double v = row[static_cast<std::size_t>(c - x0)];
      if (std::isnan(v) || (has_nodata && v == nodata)) continue;
      if (!std::isfinite(v))
        throw InputError("cell (column " + std::to_string(c) + ", row " + std::to_string(r) +
                             ") of band " + std::to_string(o.band) + " is infinite",
                         path);
      const double xc = static_cast<double>(c) + 0.5;
      out.points.push_back({gt[0] + xc * gt[1] + yc * gt[2], gt[3] + xc * gt[4] + yc * gt[5]});
      out.z.push_back(v);
    }
  }
  if (out.points.empty()) throw InputError("no points: every cell read is nodata or NaN", path);
  return out;
}
#endif

}  // namespace detail
}  // namespace hodt
