// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// \file gis.hpp
/// Terrain outputs: a TIN as GIS vector layers (GeoPackage, GeoJSON, Shapefile, FlatGeobuf,
/// through GDAL's OGR) or as a mesh (PLY, OBJ, STL, 2DM, LandXML), and coordinate systems (CRS)
/// as WKT. Everything is built in memory: the caller writes the files whole or not at all.

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "hodt/domain.hpp"
#include "hodt/triangulation.hpp"

namespace hodt {

/// One file of an output: where it goes and its bytes.
struct OutputBytes {
  std::string path;
  std::string bytes;
};

/// The TIN formats: gpkg, geojson, shp, fgb (OGR); ply, obj, stl, 2dm, xml (meshes).
bool is_tin_format(const std::string& format);
/// True for the formats written through GDAL (gpkg, geojson, shp, fgb).
bool is_vector_format(const std::string& format);
/// The TIN format of a path's extension (.gpkg .geojson .shp .fgb .ply .obj .stl .2dm .xml),
/// "" when it names none.
std::string tin_format_of_path(const std::string& path);

/// The files of a TIN in `format` for OUT `path`: OUT itself, and for shp/geojson/fgb (one layer
/// per file) the vertices beside it (OUT's stem + "_vertices"), for shp its .shx .dbf .prj .cpg,
/// for the meshes a .prj when `crs` is known. The same list write_tin returns, without the work.
std::vector<std::string> tin_output_paths(const std::string& format, const std::string& path,
                                          bool has_crs);

/// A TIN in `format`: layers `triangles` (POLYGON Z; a, b, c, order) and `vertices` (POINT Z;
/// index, local_minimum), or the mesh; `local_minimum` flags the vertices (may be empty);
/// `crs` is WKT or "". Vertices without z get z = 0. \throws InputError when GDAL fails or the
/// format is missing from this build.
std::vector<OutputBytes> write_tin(const std::string& format, const std::string& path,
                                   const Domain& d, const Triangulation& t,
                                   const std::vector<int>& local_minima, const std::string& crs);

/// analyze's layers: `fixed_edges` (LINESTRING) and `regions` (POLYGON with size and
/// components), to a GeoPackage (or another OGR format) at `path`.
struct RegionPolygon {
  std::vector<int> boundary;  ///< vertex indices around the region
  long size = 0;
  long components = 0;
};
std::vector<OutputBytes> write_analysis_layers(const std::string& format, const std::string& path,
                                               const Domain& d,
                                               const std::vector<std::array<int, 2>>& fixed,
                                               const std::vector<RegionPolygon>& regions,
                                               const std::string& crs);

/// The WKT of `text` (EPSG:N, or WKT, or anything GDAL's SetFromUserInput takes).
/// \throws InputError naming `option` when it is not a CRS (or the build has no GDAL).
std::string crs_from_user(const std::string& text, const std::string& option);
/// True when `wkt` is a geographic CRS (degrees). False without GDAL.
bool crs_is_geographic(const std::string& wkt);
/// The CRS as a .prj file holds it (ESRI WKT1 when GDAL can write it, else `wkt`).
std::string crs_prj(const std::string& wkt);

}  // namespace hodt
