// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal to the library: the point inputs before validation (rasters, LAS, point lists), the
// merge of duplicate points, and the readers of the terrain formats.

#include <string>
#include <vector>

#include "hodt/domain.hpp"
#include "hodt/io.hpp"

namespace hodt::detail {

/// Points as read, not yet a Domain.
struct RawPoints {
  std::vector<Point2> points;
  std::vector<double> z;  ///< empty, or one per point
  SourceInfo src;
  std::string crs;  ///< WKT, "" when unknown
};

/// Makes points with equal x and y one point (at the place of the earliest, with the z the
/// rule gives; src.vertex_line follows). Duplicates::Error changes nothing (the Domain then
/// reports the first duplicate). \returns the number of points merged away.
std::size_t merge_duplicates(RawPoints& p, Duplicates rule);

/// A GDAL raster: one point per cell centre of `options.band` (nodata and NaN cells skipped),
/// `options.srcwin` and `options.stride` applied. \throws InputError (also when built without
/// GDAL).
RawPoints read_raster(const std::string& path, const ReadOptions& options);

/// A LAS 1.0-1.4 file (point formats 0-10), options.keep_class and options.returns applied.
/// \throws InputError (a truncated file, a wrong signature, .laz).
RawPoints read_las(const std::string& path, const ReadOptions& options);

/// The same from bytes in memory (`name` names them in messages): the fuzzing entry point.
RawPoints read_las_bytes(const unsigned char* data, std::size_t size, const std::string& name,
                         const ReadOptions& options);

}  // namespace hodt::detail
