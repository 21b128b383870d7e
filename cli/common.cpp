// SPDX-License-Identifier: GPL-3.0-or-later
#include "common.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <iterator>

#include "hodt/error.hpp"
#include "hodt/gis.hpp"
#include "hodt/io.hpp"

namespace hodt::cli {

int KArg::build_k(std::size_t n) const {
  return inf ? static_cast<int>(std::min<std::size_t>(n, INT_MAX)) : value;
}

KArg parse_k(const std::string& s) {
  KArg k;
  if (s == "inf") {
    k.inf = true;
    return k;
  }
  const bool digits =
      !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
  if (!digits) throw UsageError("--k: expected a non-negative integer or 'inf', got '" + s + "'");
  if (s.size() > 9) throw UsageError("--k: " + s + " is too large (use 'inf' for no limit)");
  k.value = std::stoi(s);
  return k;
}

const MeasureInfo& parse_measure(const std::string& name) {
  if (const MeasureInfo* m = find_measure(name)) return *m;
  throw UsageError("--measure: unknown measure '" + name +
                   "' (expected one of: " + measure_names_joined() + ")");
}

RegionSolver parse_region_solver(const std::string& s) {
  if (s == "auto") return RegionSolver::Auto;
  if (s == "enumerate") return RegionSolver::Enumerate;
  if (s == "milp") return RegionSolver::Milp;
  throw UsageError("--region-solver: unknown value '" + s + "' (expected auto, enumerate or milp)");
}

/// --time-limit: a finite non-negative number of seconds (0: none).
double parse_time_limit(const std::string& s) {
  const std::string msg =
      "--time-limit: expected a non-negative number of seconds, got '" + s + "'";
  if (s.empty() || std::isspace(static_cast<unsigned char>(s.front()))) throw UsageError(msg);
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || errno != 0 || !std::isfinite(v) || v < 0 || std::signbit(v))
    throw UsageError(msg);
  return v;
}

const char* const kFormatsHelp =
    "Input (by extension; '-' reads stdin, then --input-format names the format):\n"
    "  .poly .node   Triangle's formats (.poly: vertices, segments, holes; the first vertex\n"
    "                attribute is the elevation z; a .poly without segments is a point set)\n"
    "  .xyz .txt .csv  one point 'x y [z]' a line, white space or commas, '#' comments\n"
    "  .tif .tiff .asc .img .vrt .dem  a GDAL raster (--input-format raster for others): a\n"
    "                point per cell centre, z = the band's value, nodata and NaN skipped\n"
    "  .las          LAS 1.0-1.4 (point formats 0-10); .laz is not read (decompress it)\n"
    "Vertex indices in the output are 0-based, in input order.\n";

CLI::Validator non_negative_integer() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        const bool digits = !s.empty() && std::all_of(s.begin(), s.end(),
                                                      [](char c) { return c >= '0' && c <= '9'; });
        if (!digits) return "expected a non-negative integer, got '" + s + "'";
        s.erase(0, std::min(s.find_first_not_of('0'), s.size() - 1));
        // (Beyond 9 digits a count would saturate or wrap on conversion: no limit at all.)
        if (s.size() > 9) return "expected a non-negative integer below 10^9, got '" + s + "'";
        return std::string();
      },
      "", "non-negative integer");
}

void add_threads(CLI::App* sub, unsigned& threads) {
  sub->add_option("--threads", threads,
                  "Threads for the parallel steps: reading, the order-k structure (default 0: "
                  "all cores; the result does not depend on it)")
      ->type_name("T")
      ->check(non_negative_integer());
}

void add_input(CLI::App* sub, Common& c) {
  sub->add_option("INPUT", c.input, "Input file (.poly .node .xyz .txt .csv), '-' = stdin")
      ->required()
      ->type_name("");
}

void add_io_options(CLI::App* sub, Common& c, bool pretty) {
  sub->add_option("--input-format", c.input_format,
                  "poly|node|xyz|txt|csv: format of INPUT (for '-')")
      ->type_name("NAME");
  sub->add_option("-o,--output", c.output, "Write to OUT (whole or not at all), not stdout")
      ->type_name("OUT");
  if (pretty) sub->add_flag("--pretty", c.pretty, "Indent the JSON (default: compact, one line)");
  // Terrain inputs.
  sub->add_option("--band", c.band, "Raster input: the band read (default 1)")
      ->type_name("B")
      ->check(non_negative_integer());
  sub->add_option("--srcwin", c.srcwin, "Raster input: the window read, in cells")
      ->type_name("XOFF YOFF XSIZE YSIZE")
      ->expected(4);
  sub->add_option("--stride", c.stride, "Raster input: every S-th row and column (default 1)")
      ->type_name("S")
      ->check(non_negative_integer());
  sub->add_option("--keep-class", c.keep_class, "LAS input: the ASPRS classes kept (2 = ground)")
      ->type_name("C[,C...]");
  sub->add_option("--returns", c.returns, "LAS input: all (default), first or last returns")
      ->type_name("all|first|last");
  sub->add_option("--duplicates", c.duplicates,
                  "Points with equal x and y: error (default), or one point with the z of the "
                  "first, lowest, highest or mean")
      ->type_name("RULE");
  sub->add_option("--a_srs", c.a_srs, "The coordinate system of the input (sets or overrides it)")
      ->type_name("EPSG:N|WKT");
  sub->add_flag("--allow-geographic", c.allow_geographic,
                "Accept a geographic CRS (degrees; circles are then not circles on the ground)");
}

Json input_json(const Common& c) {
  Json j = Json::object();
  if (!c.read_info.crs.empty()) j["crs"] = c.read_info.crs;
  if (!c.duplicates.empty()) j["merged_duplicates"] = c.read_info.merged_duplicates;
  return j;
}

namespace {

ReadOptions read_options(const Common& c) {
  ReadOptions o;
  if (!c.duplicates.empty()) {
    try {
      o.duplicates = duplicates_from_name(c.duplicates);
    } catch (const InputError& e) {
      throw UsageError(e.description());
    }
  }
  if (c.band < 1) throw UsageError("--band: bands are numbered from 1");
  o.band = c.band;
  o.srcwin = c.srcwin;
  if (c.stride < 1) throw UsageError("--stride: expected a positive integer");
  o.stride = c.stride;
  if (c.returns == "all")
    o.returns = Returns::All;
  else if (c.returns == "first")
    o.returns = Returns::First;
  else if (c.returns == "last")
    o.returns = Returns::Last;
  else
    throw UsageError("--returns: expected all, first or last, got '" + c.returns + "'");
  if (!c.keep_class.empty()) {
    std::string s = c.keep_class + ",";
    for (std::size_t at = 0, comma; (comma = s.find(',', at)) != std::string::npos;
         at = comma + 1) {
      const std::string f = s.substr(at, comma - at);
      const bool digits =
          !f.empty() && f.size() <= 3 &&
          std::all_of(f.begin(), f.end(), [](char ch) { return ch >= '0' && ch <= '9'; });
      if (!digits || std::stoi(f) > 255)
        throw UsageError("--keep-class: '" + f + "' is not an ASPRS class (0 to 255)");
      o.keep_class.push_back(std::stoi(f));
    }
  }
  return o;
}

}  // namespace

void add_k(CLI::App* sub, std::string& k) {
  sub->add_option("--k", k, "Order: a non-negative integer, or 'inf'")->required()->type_name("K");
}

Domain load(const Common& c) {
  return load(c, {c.output}, {});
}

Domain load(const Common& c, const std::vector<std::string>& outputs,
            const std::vector<std::string>& other_inputs) {
  if (!c.input_format.empty()) {
    static const char* kNames[] = {"poly", "node", "xyz", "txt", "csv", "raster", "las"};
    if (std::find(std::begin(kNames), std::end(kNames), c.input_format) == std::end(kNames))
      throw UsageError("--input-format: unknown format '" + c.input_format +
                       "' (expected poly, node, xyz, txt, csv, raster or las)");
  }
  if (c.input == "-" && c.input_format.empty())
    throw UsageError(
        "INPUT: reading stdin ('-') needs --input-format NAME (poly, node, xyz, "
        "txt or csv)");
  const ReadOptions options = read_options(c);
  Domain d = read_domain(c.input, c.input_format, options, c.read_info);
  std::vector<std::string> inputs = c.read_info.files;
  if (!c.a_srs.empty()) c.read_info.crs = crs_from_user(c.a_srs, "--a_srs");
  if (!c.read_info.crs.empty() && !c.allow_geographic && crs_is_geographic(c.read_info.crs))
    throw UsageError(c.input +
                     ": the coordinate system is geographic (degrees: circles are not circles "
                     "on the ground); reproject first (gdalwarp -t_srs EPSG:N IN OUT for a "
                     "raster, N a projected CRS such as UTM), or pass --allow-geographic");
  // Checked after reading, since only then is it known whether a .poly took its vertices
  // from the .node beside it (which --format ele may be about to write).
  inputs.insert(inputs.end(), other_inputs.begin(), other_inputs.end());
  check_outputs(outputs, inputs);
  return d;
}

std::string one_line(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
  std::replace(s.begin(), s.end(), '\n', ' ');
  std::replace(s.begin(), s.end(), '\r', ' ');
  return s;
}

}  // namespace hodt::cli
