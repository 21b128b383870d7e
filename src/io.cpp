// SPDX-License-Identifier: GPL-3.0-or-later
/// \file io.cpp
/// Readers for the input formats of the command-line contract: Triangle's .poly and .node,
/// and point lists (.xyz, .txt, .csv).
///
/// The whole input is read into memory and parsed in place (string_view fields, strict
/// std::from_chars numbers; a large point list in pieces of whole lines, in parallel): a
/// million-point file parses in a fraction of a second. Every error is an InputError naming the
/// file and the 1-based line, and what was expected there.

#include "hodt/io.hpp"

#include <sys/stat.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <istream>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "hodt/error.hpp"
#include "io/terrain_internal.hpp"

namespace hodt {

namespace {

constexpr const char* kValidNames = "poly, node, xyz, txt, csv, raster, las";
constexpr const char* kValidExtensions =
    ".poly, .node, .xyz, .txt, .csv, .tif, .tiff, .asc, .img, .vrt, .dem, .las";

/// The options of the read under way (read_domain with ReadOptions) and what it learns: the
/// point-set readers end in make_point_set, which merges duplicates by them.
thread_local const ReadOptions* t_options = nullptr;
thread_local ReadInfo* t_info = nullptr;

Domain make_point_set(std::vector<Point2> pts, std::vector<double> z, SourceInfo src,
                      std::string crs = {}) {
  if (!t_options || t_options->duplicates == Duplicates::Error) {
    if (t_info) t_info->crs = std::move(crs);
    return Domain::point_set(std::move(pts), std::move(z), src);
  }
  detail::RawPoints raw{std::move(pts), std::move(z), std::move(src), std::move(crs)};
  const std::size_t merged = detail::merge_duplicates(raw, t_options->duplicates);
  if (t_info) {
    t_info->merged_duplicates = merged;
    t_info->crs = std::move(raw.crs);
  }
  return Domain::point_set(std::move(raw.points), std::move(raw.z), raw.src);
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// ---------------------------------------------------------------------------------------------
// Lines and fields

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

/// One line with content: its 1-based number and its fields (comments stripped).
struct Line {
  long number = 0;
  std::vector<std::string_view> fields;
};

/// Iterates over the lines of a text that have content: '#' starts a comment anywhere, blank
/// lines are skipped, fields are separated by white space and/or one comma.
class Lines {
 public:
  Lines(std::string_view text, std::string file) : text_(text), file_(std::move(file)) {
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") text_.remove_prefix(3);  // UTF-8 byte order mark
  }

  /// The next line with content; false at the end of the text.
  bool next(Line& line) {
    while (pos_ < text_.size()) {
      const char* begin = text_.data() + pos_;
      const char* stop = text_.data() + text_.size();
      const char* nl = static_cast<const char*>(
          std::memchr(begin, '\n', static_cast<std::size_t>(stop - begin)));
      const char* end = nl ? nl : stop;
      pos_ = static_cast<std::size_t>((nl ? nl + 1 : stop) - text_.data());
      ++number_;
      if (const void* hash = std::memchr(begin, '#', static_cast<std::size_t>(end - begin)))
        end = static_cast<const char*>(hash);
      line.number = number_;
      line.fields.clear();
      split(begin, end, line);
      if (!line.fields.empty()) return true;
    }
    return false;
  }

  const std::string& file() const { return file_; }
  /// "is empty" or "has only comments" (for a text without any line with content).
  std::string emptiness() const {
    for (char c : text_)
      if (!is_space(c) && c != '\n') return "has only comments";
    return "is empty";
  }
  /// Number of lines of the text, once next() has returned false (at least 1, so that an
  /// empty file has a line to point at).
  long last_line() const { return number_ > 0 ? number_ : 1; }

  [[noreturn]] void fail(long line, const std::string& msg) const {
    throw InputError(msg, file_, line);
  }

 private:
  void split(const char* p, const char* end, Line& line) const {
    bool need_field = false;  // after a comma
    while (true) {
      while (p < end && is_space(*p)) ++p;
      if (p == end) {
        if (need_field) fail(number_, "a value is missing after the last ','");
        return;
      }
      if (*p == ',') {
        if (need_field) fail(number_, "a value is missing between two commas");
        if (line.fields.empty()) fail(number_, "a value is missing before the first ','");
        need_field = true;
        ++p;
        continue;
      }
      const char* q = p;
      while (q < end && !is_space(*q) && *q != ',') ++q;
      line.fields.emplace_back(p, static_cast<std::size_t>(q - p));
      need_field = false;
      p = q;
    }
  }

  std::string_view text_;
  std::string file_;
  std::size_t pos_ = 0;
  long number_ = 0;  // lines read so far
};

// ---------------------------------------------------------------------------------------------
// Numbers

std::string plural(long n, const char* word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

std::string quoted(std::string_view s) {
  if (s.size() > 40) return "'" + std::string(s.substr(0, 40)) + "...'";
  return "'" + std::string(s) + "'";
}

/// Strict parse of a whole field as a double (decimal or scientific notation, optional sign).
/// finite: reject nan / inf. Errors name `what` ("x coordinate", ...).
double parse_double(const Lines& in, const Line& line, std::string_view f, const char* what,
                    bool finite = true) {
  std::string_view s = f;
  if (s.size() > 1 && s[0] == '+' && s[1] != '+' && s[1] != '-') s.remove_prefix(1);
  double v = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ptr != s.data() + s.size() || ec == std::errc::invalid_argument)
    in.fail(line.number, std::string("expected a number for the ") + what + ", found " + quoted(f));
  if (ec == std::errc::result_out_of_range) {
    // Overflow or underflow: strtod tells which (it rounds underflow to 0 or a subnormal).
    v = std::strtod(std::string(s).c_str(), nullptr);
    if (!std::isfinite(v))
      in.fail(line.number, std::string("the ") + what + " " + quoted(f) +
                               " is not finite (too large for a double)");
  }
  if (finite && !std::isfinite(v))
    in.fail(line.number, std::string("the ") + what + " " + quoted(f) + " is not finite");
  return v;
}

/// Strict parse of a whole field as an integer (optional sign).
long parse_int(const Lines& in, const Line& line, std::string_view f, const char* what) {
  std::string_view s = f;
  if (s.size() > 1 && s[0] == '+' && s[1] != '-') s.remove_prefix(1);
  long v = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size())
    in.fail(line.number,
            std::string("expected an integer for the ") + what + ", found " + quoted(f));
  return v;
}

bool is_number(std::string_view f) {
  if (f.size() > 1 && f[0] == '+') f.remove_prefix(1);
  double v;
  const auto [ptr, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
  return ec != std::errc::invalid_argument && ptr == f.data() + f.size();
}

// ---------------------------------------------------------------------------------------------
// Point lists: .xyz, .txt, .csv

/// A header line ("x,y,z", "lon lat height"): every field a word, none a number.
bool is_header(const Line& line) {
  for (std::string_view f : line.fields) {
    const unsigned char c = static_cast<unsigned char>(f[0]);
    if (!(std::isalpha(c) || c == '_' || c == '"' || c == '\'') || is_number(f)) return false;
  }
  return true;
}

/// The point lines of one piece of an .xyz text, for parse_xyz_pieces.
struct XyzPiece {
  std::vector<Point2> pts;
  std::vector<double> z;
  std::vector<long> line;  // 1-based within the piece
  std::size_t width = 0;   // of its first point line (0: none)
  long lines = 0;
  bool content = false;  // a line with content (a header or a point)
  bool ok = true;        // no error, every point line as wide as the first
};

/// parse_xyz of a large text, its pieces (whole lines) parsed in parallel; nullopt when
/// anything is off (an error, widths that differ, no point, a header-like first line not in
/// the first piece), for the sequential reader to report exactly as it does.
std::optional<Domain> parse_xyz_pieces(std::string_view text, const std::string& name,
                                       std::size_t piece_bytes) {
  std::vector<std::size_t> start{0};
  while (start.back() + piece_bytes < text.size()) {
    const std::size_t nl = text.find('\n', start.back() + piece_bytes);
    if (nl == std::string_view::npos || nl + 1 >= text.size()) break;
    start.push_back(nl + 1);
  }
  start.push_back(text.size());
  const std::size_t m = start.size() - 1;
  std::vector<XyzPiece> pieces(m);
  tbb::parallel_for(std::size_t{0}, m, [&](std::size_t i) {
    XyzPiece& pc = pieces[i];
    const std::string_view part = text.substr(start[i], start[i + 1] - start[i]);
    if (i > 0 && part.substr(0, 3) == "\xEF\xBB\xBF") {  // Lines would strip it: not a mark here
      pc.ok = false;
      return;
    }
    try {
      Lines in(part, name);
      Line line;
      while (in.next(line)) {
        if (!pc.content) {
          pc.content = true;
          if (i == 0 && is_header(line)) continue;
        }
        const std::size_t w = line.fields.size();
        if (pc.width == 0) {
          if (w != 2 && w != 3) throw InputError("width", name, line.number);
          pc.width = w;
        } else if (w != pc.width) {
          throw InputError("width", name, line.number);
        }
        const double x = parse_double(in, line, line.fields[0], "x coordinate");
        const double y = parse_double(in, line, line.fields[1], "y coordinate");
        pc.pts.push_back({x, y});
        if (w == 3) pc.z.push_back(parse_double(in, line, line.fields[2], "elevation z"));
        pc.line.push_back(line.number);
      }
      pc.lines = in.last_line();
    } catch (const InputError&) {
      pc.ok = false;
    }
  });
  if (!pieces[0].content) return std::nullopt;  // the file's first content line is elsewhere
  std::size_t width = 0, n = 0;
  std::vector<std::size_t> first(m + 1, 0);
  std::vector<long> line_base(m + 1, 0);
  for (std::size_t i = 0; i < m; ++i) {
    const XyzPiece& pc = pieces[i];
    if (!pc.ok || (pc.width != 0 && width != 0 && pc.width != width)) return std::nullopt;
    if (width == 0) width = pc.width;
    n += pc.pts.size();
    first[i + 1] = n;
    line_base[i + 1] = line_base[i] + pc.lines;
  }
  if (n == 0) return std::nullopt;
  std::vector<Point2> pts(n);
  std::vector<double> z(width == 3 ? n : 0);
  SourceInfo src;
  src.file = name;
  src.vertex_line.resize(n);
  src.end_line = line_base[m];
  tbb::parallel_for(std::size_t{0}, m, [&](std::size_t i) {
    const XyzPiece& pc = pieces[i];
    std::copy(pc.pts.begin(), pc.pts.end(), pts.begin() + static_cast<std::ptrdiff_t>(first[i]));
    std::copy(pc.z.begin(), pc.z.end(),
              z.begin() + static_cast<std::ptrdiff_t>(pc.z.empty() ? 0 : first[i]));
    for (std::size_t j = 0; j < pc.line.size(); ++j)
      src.vertex_line[first[i] + j] = line_base[i] + pc.line[j];
  });
  std::vector<XyzPiece>().swap(pieces);
  return make_point_set(std::move(pts), std::move(z), src);
}

Domain parse_xyz(std::string_view text, const std::string& name) {
  // Large files in pieces, in parallel (the same points, lines and errors).
  constexpr std::size_t kPiece = std::size_t{1} << 22;
  if (text.size() >= 2 * kPiece)
    if (std::optional<Domain> d = parse_xyz_pieces(text, name, kPiece)) return std::move(*d);
  Lines in(text, name);
  Line line;
  std::vector<Point2> pts;
  std::vector<double> z;
  SourceInfo src;
  src.file = name;
  std::size_t width = 0;
  long width_line = 0;
  bool first = true, header = false;
  while (in.next(line)) {
    if (first) {
      first = false;
      if (is_header(line)) {
        header = true;
        continue;
      }
    }
    const std::size_t w = line.fields.size();
    if (width == 0) {
      if (w != 2 && w != 3)
        in.fail(line.number, "expected 2 or 3 values 'x y [z]', found " + std::to_string(w));
      width = w;
      width_line = line.number;
    } else if (w != width) {
      in.fail(line.number, "expected " + std::to_string(width) +
                               (width == 2 ? " values 'x y'" : " values 'x y z'") +
                               " like the first point (line " + std::to_string(width_line) +
                               "), found " + std::to_string(w));
    }
    const double x = parse_double(in, line, line.fields[0], "x coordinate");
    const double y = parse_double(in, line, line.fields[1], "y coordinate");
    pts.push_back({x, y});
    if (width == 3) z.push_back(parse_double(in, line, line.fields[2], "elevation z"));
    src.vertex_line.push_back(line.number);
  }
  if (pts.empty())
    in.fail(in.last_line(), header ? "no points: the file has only a header line"
                                   : "no points: the file " + in.emptiness());
  src.end_line = in.last_line();
  return make_point_set(std::move(pts), std::move(z), src);
}

// ---------------------------------------------------------------------------------------------
// Triangle's .node and .poly

/// Reads consecutive numbers "<first> <first+1> ..." with first 0 or 1.
struct Numbering {
  const char* what;  // "vertex", "segment", "hole"
  long first = -1;
  long count = 0;
  void check(const Lines& in, const Line& line, std::string_view f) {
    const long id = parse_int(in, line, f, (std::string(what) + " number").c_str());
    if (first < 0) {
      if (id != 0 && id != 1)
        in.fail(line.number, "the first " + std::string(what) + " is numbered " +
                                 std::to_string(id) + "; numbering must start at 0 or 1");
      first = id;
    } else if (id != first + count) {
      in.fail(line.number, "expected " + std::string(what) + " number " +
                               std::to_string(first + count) +
                               " (numbers are consecutive), found " + std::to_string(id));
    }
    ++count;
  }
};

struct Vertices {
  std::vector<Point2> points;
  std::vector<double> z;
  std::vector<long> lines;
  long first_number = 0;  // 0 or 1
  long header_line = 0;
  std::size_t values_per_line = 0;
};

/// Reads a vertex section: header "<#vertices> [<dimension 2> [<#attributes> [<#markers>]]]"
/// (Triangle's defaults for missing fields: 2, 0, 0) and the vertex lines. Returns false when the
/// header announces 0 vertices and zero_ok (a .poly whose vertices are in a .node file).
bool read_vertices(Lines& in, Vertices& out, bool zero_ok) {
  Line line;
  if (!in.next(line))
    in.fail(in.last_line(), "no points: the file " + in.emptiness() +
                                " (expected the header '<#vertices> <dimension> <#attributes> "
                                "<#boundary markers>')");
  out.header_line = line.number;
  const std::size_t w = line.fields.size();
  if (w > 4)
    in.fail(line.number,
            "expected the header '<#vertices> <dimension> <#attributes> "
            "<#boundary markers>', found " +
                std::to_string(w) + " values");
  const long n = parse_int(in, line, line.fields[0], "number of vertices");
  if (n < 0) in.fail(line.number, "the number of vertices is negative");
  const long dim = w > 1 ? parse_int(in, line, line.fields[1], "dimension") : 2;
  const long nattr = w > 2 ? parse_int(in, line, line.fields[2], "number of attributes") : 0;
  const long nmark = w > 3 ? parse_int(in, line, line.fields[3], "number of boundary markers") : 0;
  if (n == 0) {
    if (zero_ok) return false;
    in.fail(line.number, "no points: the header announces 0 vertices");
  }
  if (dim != 2) in.fail(line.number, "the dimension must be 2, found " + std::to_string(dim));
  if (nattr < 0) in.fail(line.number, "the number of attributes is negative");
  if (nmark != 0 && nmark != 1)
    in.fail(line.number,
            "the number of boundary markers must be 0 or 1, found " + std::to_string(nmark));
  if (nattr > 1000) in.fail(line.number, "too many attributes (" + std::to_string(nattr) + ")");

  const std::size_t width = 3 + static_cast<std::size_t>(nattr + nmark);
  out.values_per_line = width;
  std::string shape = "<vertex #> <x> <y>";
  if (nattr >= 1) shape += " <z>";
  for (long a = 2; a <= nattr; ++a) shape += " <attribute " + std::to_string(a) + ">";
  if (nmark) shape += " <boundary marker>";
  const std::string expected = "expected " + std::to_string(width) + " values '" + shape +
                               "' (line " + std::to_string(line.number) + " announces " +
                               plural(nattr, "attribute") + " and " +
                               plural(nmark, "boundary marker") + ")";

  Numbering ids{"vertex"};
  out.points.reserve(static_cast<std::size_t>(std::min<long>(n, 1 << 24)));
  if (nattr >= 1) out.z.reserve(out.points.capacity());
  for (long i = 0; i < n; ++i) {
    if (!in.next(line))
      in.fail(in.last_line(), "the file ends after " + std::to_string(i) + " of the " +
                                  std::to_string(n) + " vertices announced on line " +
                                  std::to_string(out.header_line));
    if (line.fields.size() != width)
      in.fail(line.number,
              expected + ", found " + std::to_string(line.fields.size()) +
                  (line.fields.size() <= 2
                       ? " (fewer vertices than the " + std::to_string(n) + " announced on line " +
                             std::to_string(out.header_line) + "?)"
                       : std::string()));
    ids.check(in, line, line.fields[0]);
    const double x = parse_double(in, line, line.fields[1], "x coordinate");
    const double y = parse_double(in, line, line.fields[2], "y coordinate");
    out.points.push_back({x, y});
    if (nattr >= 1) out.z.push_back(parse_double(in, line, line.fields[3], "elevation z"));
    for (long a = 1; a < nattr; ++a)
      parse_double(in, line, line.fields[3 + static_cast<std::size_t>(a)], "attribute", false);
    if (nmark) parse_int(in, line, line.fields[width - 1], "boundary marker");
    out.lines.push_back(line.number);
  }
  out.first_number = ids.first;
  return true;
}

/// Nothing may follow the last section.
void expect_end(Lines& in, const char* after) {
  Line line;
  if (in.next(line)) in.fail(line.number, std::string("unexpected line after ") + after);
}

std::string read_file(const std::string& path);

Domain parse_node(std::string_view text, const std::string& name) {
  Lines in(text, name);
  Vertices v;
  read_vertices(in, v, false);
  expect_end(in, "the last vertex (more vertices than the header announces?)");
  SourceInfo src;
  src.file = name;
  src.vertex_line = std::move(v.lines);
  src.end_line = in.last_line();
  return make_point_set(std::move(v.points), std::move(v.z), src);
}

/// The .node file beside a .poly: same base name.
std::string node_path_of(const std::string& poly) {
  const std::size_t slash = poly.find_last_of('/');
  const std::size_t dot = poly.find_last_of('.');
  if (dot != std::string::npos && (slash == std::string::npos || dot > slash))
    return poly.substr(0, dot) + ".node";
  return poly + ".node";
}

/// `vertex_file`, when not null, is set to the .node file the vertices were read from (left
/// as is when they are in the .poly itself).
Domain parse_poly(std::string_view text, const std::string& name,
                  std::string* vertex_file = nullptr) {
  Lines in(text, name);
  Vertices v;
  SourceInfo src;
  src.file = name;
  Line line;
  std::string node_text;  // keeps the .node text alive while its lines are read
  if (!read_vertices(in, v, true)) {
    // Triangle: a .poly announcing 0 vertices takes them from the .node file of its base name.
    if (name == "-")
      in.fail(v.header_line,
              "the header announces 0 vertices, so the vertices are in a .node file, but "
              "standard input has no file name to find it by");
    const std::string node = node_path_of(name);
    try {
      node_text = read_file(node);
    } catch (const InputError& e) {
      in.fail(v.header_line, "the header announces 0 vertices, so the vertices are in " + node +
                                 ", which cannot be read (" + e.description() + ")");
    }
    Lines nin(node_text, node);
    read_vertices(nin, v, false);
    expect_end(nin, "the last vertex (more vertices than the header announces?)");
    src.vertex_file = node;
    if (vertex_file != nullptr) *vertex_file = node;
    src.end_line = nin.last_line();  // for errors about all the vertices
  }
  const std::size_t n = v.points.size();
  src.vertex_line = std::move(v.lines);

  std::vector<std::pair<int, int>> segments;
  std::vector<Point2> holes;
  // Segments: "<#segments> [<#boundary markers>]", then "<segment #> <a> <b> [<marker>]".
  // A missing segment section means no segments (and no holes).
  if (in.next(line)) {
    const std::size_t w = line.fields.size();
    if (w > 2) {
      std::string msg = "expected the segment header '<#segments> <#boundary markers>', found " +
                        std::to_string(w) + " values";
      if (w == v.values_per_line && src.vertex_file.empty())
        msg += " (more vertices than the " + std::to_string(n) + " announced on line " +
               std::to_string(v.header_line) + "?)";
      in.fail(line.number, msg);
    }
    const long m = parse_int(in, line, line.fields[0], "number of segments");
    if (m < 0) in.fail(line.number, "the number of segments is negative");
    const long nmark =
        w > 1 ? parse_int(in, line, line.fields[1], "number of boundary markers") : 0;
    if (nmark != 0 && nmark != 1)
      in.fail(line.number,
              "the number of boundary markers must be 0 or 1, found " + std::to_string(nmark));
    const long seg_header = line.number;
    const std::size_t width = 3 + static_cast<std::size_t>(nmark);
    const std::string expected =
        "expected " + std::to_string(width) + " values '<segment #> <vertex> <vertex>" +
        (nmark ? " <boundary marker>'" : "'") + " (line " + std::to_string(seg_header) +
        " announces " + plural(nmark, "boundary marker") + ")";
    Numbering ids{"segment"};
    const long lo = v.first_number, hi = v.first_number + static_cast<long>(n) - 1;
    for (long i = 0; i < m; ++i) {
      if (!in.next(line))
        in.fail(in.last_line(), "the file ends after " + std::to_string(i) + " of the " +
                                    std::to_string(m) + " segments announced on line " +
                                    std::to_string(seg_header));
      if (line.fields.size() != width)
        in.fail(line.number, expected + ", found " + std::to_string(line.fields.size()));
      ids.check(in, line, line.fields[0]);
      int ends[2];
      for (int e = 0; e < 2; ++e) {
        const long id = parse_int(in, line, line.fields[1 + static_cast<std::size_t>(e)],
                                  "segment endpoint (a vertex number)");
        if (id < lo || id > hi)
          in.fail(line.number, "segment endpoint " + std::to_string(id) +
                                   " is not a vertex (the vertices are numbered " +
                                   std::to_string(lo) + " to " + std::to_string(hi) + ")");
        ends[e] = static_cast<int>(id - lo);
      }
      if (nmark) parse_int(in, line, line.fields[3], "boundary marker");
      segments.emplace_back(ends[0], ends[1]);
      src.segment_line.push_back(line.number);
    }
    // Holes: "<#holes>", then "<hole #> <x> <y>". Missing: no holes.
    if (in.next(line)) {
      if (line.fields.size() != 1)
        in.fail(line.number,
                "expected the hole header '<#holes>', found " + std::to_string(line.fields.size()) +
                    " values" +
                    (line.fields.size() == width
                         ? " (more segments than the " + std::to_string(m) + " announced on line " +
                               std::to_string(seg_header) + "?)"
                         : std::string()));
      const long h = parse_int(in, line, line.fields[0], "number of holes");
      if (h < 0) in.fail(line.number, "the number of holes is negative");
      const long hole_header = line.number;
      Numbering hids{"hole"};
      for (long i = 0; i < h; ++i) {
        if (!in.next(line))
          in.fail(in.last_line(), "the file ends after " + std::to_string(i) + " of the " +
                                      std::to_string(h) + " holes announced on line " +
                                      std::to_string(hole_header));
        if (line.fields.size() != 3)
          in.fail(line.number, "expected 3 values '<hole #> <x> <y>', found " +
                                   std::to_string(line.fields.size()));
        hids.check(in, line, line.fields[0]);
        const double x = parse_double(in, line, line.fields[1], "x coordinate of the hole");
        const double y = parse_double(in, line, line.fields[2], "y coordinate of the hole");
        holes.push_back({x, y});
        src.hole_line.push_back(line.number);
      }
      // Optional regional attributes and area constraints (ignored):
      // "<#regions>", then "<region #> <x> <y> <attribute> [<maximum area>]".
      if (in.next(line)) {
        if (line.fields.size() != 1)
          in.fail(line.number,
                  "expected the regional attribute header '<#regions>', found " +
                      std::to_string(line.fields.size()) + " values" +
                      (line.fields.size() == 3
                           ? " (more holes than the " + std::to_string(h) + " announced on line " +
                                 std::to_string(hole_header) + "?)"
                           : std::string()));
        const long r = parse_int(in, line, line.fields[0], "number of regions");
        if (r < 0) in.fail(line.number, "the number of regions is negative");
        const long region_header = line.number;
        for (long i = 0; i < r; ++i) {
          if (!in.next(line))
            in.fail(in.last_line(), "the file ends after " + std::to_string(i) + " of the " +
                                        std::to_string(r) + " regions announced on line " +
                                        std::to_string(region_header));
          if (line.fields.size() != 4 && line.fields.size() != 5)
            in.fail(line.number,
                    "expected 4 or 5 values '<region #> <x> <y> <attribute> [<maximum area>]', "
                    "found " +
                        std::to_string(line.fields.size()));
          for (std::string_view f : line.fields)
            parse_double(in, line, f, "regional attribute value", false);
        }
        expect_end(in, "the regional attributes (the last section of a .poly file)");
      }
    }
  }
  if (src.vertex_file.empty()) src.end_line = in.last_line();
  return Domain::from_segments(std::move(v.points), std::move(v.z), std::move(segments),
                               std::move(holes), src);
}

Domain parse(std::string_view text, InputFormat format, const std::string& name,
             std::string* vertex_file = nullptr) {
  switch (format) {
    case InputFormat::Poly:
      return parse_poly(text, name, vertex_file);
    case InputFormat::Node:
      return parse_node(text, name);
    case InputFormat::Xyz:
      break;
    case InputFormat::Raster:
    case InputFormat::Las:
      throw InputError(std::string(format == InputFormat::Las ? "LAS" : "raster") +
                           " input is read from a file, not from a stream or standard input",
                       name, 0);
  }
  return parse_xyz(text, name);
}

/// Appends the rest of f to data.
void read_stream(std::FILE* f, const std::string& name, std::string& data) {
  char buf[1 << 16];
  std::size_t got;
  while ((got = std::fread(buf, 1, sizeof buf, f)) > 0) data.append(buf, got);
  if (std::ferror(f)) {
    const int err = errno;
    throw InputError(std::string("cannot read: ") + std::strerror(err), name, 0);
  }
}

std::string read_file(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) {
    const int err = errno;
    throw InputError(std::string("cannot open: ") + std::strerror(err), path, 0);
  }
  std::string data;
  try {
    struct stat st;
    if (fstat(fileno(f), &st) == 0) {
      if (S_ISDIR(st.st_mode))
        throw InputError(std::string("cannot read: ") + std::strerror(EISDIR), path, 0);
      if (S_ISREG(st.st_mode) && st.st_size > 0) {
        // One read into a buffer of the file's size.
        data.resize(static_cast<std::size_t>(st.st_size));
        data.resize(std::fread(data.data(), 1, data.size(), f));
      }
    }
    read_stream(f, path, data);
  } catch (...) {
    std::fclose(f);
    throw;
  }
  std::fclose(f);
  return data;
}

}  // namespace

InputFormat input_format_from_name(const std::string& name_or_extension) {
  std::string s = lower(name_or_extension);
  if (!s.empty() && s[0] == '.') s.erase(0, 1);
  if (s == "poly") return InputFormat::Poly;
  if (s == "node") return InputFormat::Node;
  if (s == "xyz" || s == "txt" || s == "csv") return InputFormat::Xyz;
  if (s == "raster" || s == "tif" || s == "tiff" || s == "asc" || s == "img" || s == "vrt" ||
      s == "dem")
    return InputFormat::Raster;
  if (s == "las") return InputFormat::Las;
  if (s == "laz")
    throw InputError(
        "'.laz' is compressed LAS, which hodt does not read: decompress it first (laszip -i "
        "IN.laz -o OUT.las, or pdal translate IN.laz OUT.las)");
  throw InputError("unknown input format '" + name_or_extension + "' (valid: " + kValidNames + ")");
}

InputFormat input_format_of_path(const std::string& path) {
  if (path == "-")
    throw InputError(std::string("standard input needs an input format (") + kValidNames + ")",
                     path, 0);
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash) ||
      dot + 1 == path.size())
    throw InputError(std::string("no file extension to choose the input format by (valid: ") +
                         kValidExtensions + "; or name the format)",
                     path, 0);
  const std::string ext = path.substr(dot);
  try {
    return input_format_from_name(ext);
  } catch (const InputError& e) {
    if (lower(ext) == ".laz") throw InputError(e.description(), path, 0);
    throw InputError("unknown input extension '" + ext + "' (valid: " + kValidExtensions + ")",
                     path, 0);
  }
}

Domain read_domain(const std::string& path, const std::string& format_name) {
  std::vector<std::string> files;
  return read_domain(path, format_name, files);
}

Domain read_domain(const std::string& path, const std::string& format_name,
                   std::vector<std::string>& files) {
  files.assign(1, path);
  if (path == "-") {
    if (format_name.empty())
      throw InputError(std::string("standard input needs an input format (") + kValidNames + ")",
                       path, 0);
    const InputFormat format = input_format_from_name(format_name);
    std::string text;
    read_stream(stdin, path, text);
    return parse(text, format, path);
  }
  const InputFormat format =
      format_name.empty() ? input_format_of_path(path) : input_format_from_name(format_name);
  if (format == InputFormat::Raster || format == InputFormat::Las) {
    // Binary formats, read by the terrain readers (with the read under way's options if any).
    const ReadOptions defaults;
    ReadInfo info;
    Domain d =
        read_domain(path, format_name, t_options ? *t_options : defaults, t_info ? *t_info : info);
    files.assign(1, path);
    return d;
  }
  std::string vertex_file;
  Domain d = parse(read_file(path), format, path, &vertex_file);
  if (!vertex_file.empty()) files.push_back(vertex_file);
  return d;
}

Domain read_domain(const std::string& path, const std::string& format_name,
                   const ReadOptions& options, ReadInfo& info) {
  info = ReadInfo{};
  struct Scope {
    Scope(const ReadOptions* o, ReadInfo* i) { t_options = o, t_info = i; }
    ~Scope() { t_options = nullptr, t_info = nullptr; }
  } scope(&options, &info);
  if (path == "-" && format_name.empty()) return read_domain(path, format_name, info.files);
  const InputFormat format =
      format_name.empty() ? input_format_of_path(path) : input_format_from_name(format_name);
  if (format == InputFormat::Raster || format == InputFormat::Las) {
    if (path == "-")
      throw InputError(std::string(format == InputFormat::Las ? "LAS" : "raster") +
                           " input is read from a file, not standard input",
                       path, 0);
    info.files.assign(1, path);
    detail::RawPoints raw = format == InputFormat::Las ? detail::read_las(path, options)
                                                       : detail::read_raster(path, options);
    return make_point_set(std::move(raw.points), std::move(raw.z), std::move(raw.src),
                          std::move(raw.crs));
  }
  // A polygon's segments name its vertices by number: merging two would change the boundary.
  if (format == InputFormat::Poly && options.duplicates != Duplicates::Error)
    throw InputError(
        "--duplicates merges the points of a point input (.node, .xyz, .txt, .csv, a raster, "
        "LAS), not the vertices of a polygon (.poly), whose segments name them",
        path, 0);
  return read_domain(path, format_name, info.files);
}

Domain read_domain(std::istream& in, InputFormat format, const std::string& name) {
  std::string data;
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0)
    data.append(buf, static_cast<std::size_t>(in.gcount()));
  if (in.bad()) throw InputError("cannot read the input stream", name, 0);
  return parse(data, format, name);
}

}  // namespace hodt
