// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// \file io.hpp
/// Readers for the input formats of the command-line contract, chosen by extension:
/// `.poly` and `.node` (Triangle's formats), `.xyz`, `.txt`, `.csv` (one point `x y [z]` a
/// line, white space or commas, `#` comments). `-` reads standard input (then the format must
/// be named).

#include <array>
#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

#include "hodt/domain.hpp"

namespace hodt {

/// Input formats.
enum class InputFormat { Poly, Node, Xyz, Raster, Las };

/// What becomes of points with equal x and y (`--duplicates`): an error (the default), or one
/// point with the z of the earliest, the lowest, the highest or the mean of them.
enum class Duplicates { Error, First, Lowest, Highest, Mean };

/// Which LAS returns are kept (`--returns`).
enum class Returns { All, First, Last };

/// Options of the terrain inputs (rasters, LAS) and of every point input (duplicates).
struct ReadOptions {
  Duplicates duplicates = Duplicates::Error;
  int band = 1;                    ///< raster band, 1-based
  std::vector<long> srcwin;        ///< empty, or XOFF YOFF XSIZE YSIZE in cells
  long stride = 1;                 ///< every stride-th row and column of a raster
  std::vector<int> keep_class;     ///< LAS classes kept (empty: all)
  Returns returns = Returns::All;  ///< LAS returns kept
};

/// What a reader learnt besides the domain.
struct ReadInfo {
  std::vector<std::string> files;     ///< the files read (see read_domain)
  std::string crs;                    ///< the coordinate system's WKT, "" when unknown
  std::size_t merged_duplicates = 0;  ///< points merged into others by ReadOptions::duplicates
};

/// The duplicates rule named `name` (error, first, lowest, highest, mean). \throws InputError
Duplicates duplicates_from_name(const std::string& name);

/// True when this hodt reads rasters and writes GIS formats (built with GDAL).
bool have_gdal() noexcept;

/// The format named by a file extension or a `--input-format` value ("poly", "node", "xyz",
/// "txt", "csv"). \throws InputError for an unknown one (naming the valid ones).
InputFormat input_format_from_name(const std::string& name_or_extension);

/// The format of a path, by its extension. \throws InputError on an unknown extension.
InputFormat input_format_of_path(const std::string& path);

/// Reads and validates a domain. \param path a file, or "-" for stdin
/// \param format_name "" to choose by extension. \throws InputError naming file and line.
Domain read_domain(const std::string& path, const std::string& format_name = "");

/// Same, and sets `files` to the files it read: `path` ("-" for stdin), then, for a .poly
/// announcing 0 vertices, the .node file beside it that holds them. The command line uses it
/// to refuse to write over an input.
Domain read_domain(const std::string& path, const std::string& format_name,
                   std::vector<std::string>& files);

/// Same, with the terrain options; `info` gets the files read, the CRS and the merged count.
Domain read_domain(const std::string& path, const std::string& format_name,
                   const ReadOptions& options, ReadInfo& info);

/// Reads and validates a domain from a stream; `name` is used in messages (and, for a .poly
/// announcing 0 vertices, names the file beside which the .node file is looked for).
Domain read_domain(std::istream& in, InputFormat format, const std::string& name);

}  // namespace hodt
