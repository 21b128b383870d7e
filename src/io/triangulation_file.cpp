// SPDX-License-Identifier: GPL-3.0-or-later
// Readers of triangulation files (JSON, Triangle's .ele) and of diagonals files; see
// triangulation_io.hpp for the formats.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <climits>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "hodt/error.hpp"
#include "hodt/triangulation_io.hpp"

namespace hodt {

namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  if (s.size() < suffix.size()) return false;
  return std::equal(suffix.rbegin(), suffix.rend(), s.rbegin(), [](char a, char b) {
    return std::tolower(static_cast<unsigned char>(a)) == b;
  });
}

long line_count(const std::string& text) {
  long lines = 1 + static_cast<long>(std::count(text.begin(), text.end(), '\n'));
  if (!text.empty() && text.back() == '\n') --lines;
  return std::max(lines, 1L);
}

long line_of_offset(const std::string& text, std::size_t offset) {
  offset = std::min(offset, text.size());
  return 1 + static_cast<long>(
                 std::count(text.begin(), text.begin() + static_cast<long>(offset), '\n'));
}

/// Lines of the '[' opening each element of the top-level "triangles" array of valid JSON.
std::vector<long> json_triangle_lines(const std::string& s) {
  std::vector<long> lines;
  long line = 1;
  int depth = 0;
  std::string key;  // last key read at depth 1
  bool in_triangles = false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c == '\n') {
      ++line;
    } else if (c == '"') {
      std::string str;
      for (++i; i < s.size() && s[i] != '"'; ++i) {
        if (s[i] == '\\')
          ++i;  // skip the escaped character
        else
          str += s[i];
      }
      if (depth == 1) {
        std::size_t j = i + 1;
        while (j < s.size() && std::isspace(static_cast<unsigned char>(s[j]))) ++j;
        if (j < s.size() && s[j] == ':') key = str;
      }
    } else if (c == '{' || c == '[') {
      ++depth;
      if (c == '[' && depth == 2 && key == "triangles")
        in_triangles = true;
      else if (in_triangles && depth == 3)
        lines.push_back(line);
    } else if (c == '}' || c == ']') {
      if (depth == 2) in_triangles = false;
      --depth;
    }
  }
  return lines;
}

/// A JSON value for a message: as written when it is short, else its start and "...". Nested
/// values are shown to a depth of 3 only: dump() recurses, and the stack would not hold a
/// deeply nested array of a file (a million '[').
std::string shown(const nlohmann::json& v, int depth = 0) {
  constexpr std::size_t kShort = 60;
  if (v.is_structured()) {
    if (depth >= 3) return v.is_array() ? "[...]" : "{...}";
    std::string s = v.is_array() ? "[" : "{";
    bool first = true;
    for (auto it = v.begin(); it != v.end(); ++it) {
      if (s.size() > kShort) {
        s += ",...";
        break;
      }
      if (!first) s += ",";
      first = false;
      if (v.is_object()) s += shown(nlohmann::json(it.key()), depth + 1) + ":";
      s += shown(*it, depth + 1);
    }
    return s + (v.is_array() ? "]" : "}");
  }
  const std::string s = v.dump(-1, ' ', true);  // ASCII: cut anywhere
  return s.size() > kShort ? s.substr(0, kShort) + "..." : s;
}

/// Finds where a JSON text goes wrong: nlohmann's exceptions other than parse_error (a number
/// that overflows a double: out_of_range.406) carry no position, its SAX parser reports one.
struct JsonErrorPosition : nlohmann::json_sax<nlohmann::json> {
  std::size_t position = 0;
  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override { return true; }
  bool key(string_t&) override { return true; }
  bool end_object() override { return true; }
  bool start_array(std::size_t) override { return true; }
  bool end_array() override { return true; }
  bool parse_error(std::size_t p, const std::string&, const nlohmann::json::exception&) override {
    position = p;
    return false;
  }
};

TriangulationFile parse_json(const std::string& text, const std::string& name) {
  TriangulationFile out;
  out.source.file = name;
  out.source.end_line = line_count(text);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    // "[json.exception.parse_error.101] parse error at line 1, column 2: syntax error ...",
    // "[json.exception.out_of_range.406] number overflow parsing '8e587'"
    std::string msg = e.what();
    std::size_t byte = 0;
    if (const auto* pe = dynamic_cast<const nlohmann::json::parse_error*>(&e)) {
      const auto colon = msg.find(": ", msg.find("parse error"));
      if (colon != std::string::npos) msg = msg.substr(colon + 2);
      byte = pe->byte;
    } else {
      const auto id = msg.find("] ");
      if (msg.rfind("[json.exception.", 0) == 0 && id != std::string::npos)
        msg = msg.substr(id + 2);
      JsonErrorPosition where;
      nlohmann::json::sax_parse(text, &where);
      byte = where.position;
    }
    const long line = byte == 0 ? 1 : line_of_offset(text, byte - 1);
    throw InputError("invalid JSON: " + msg, name, line);
  }
  if (!j.is_object() || !j.contains("triangles"))
    throw InputError(
        "expected a JSON object with a \"triangles\" array (as written by hodt "
        "triangulate)",
        name, 1);
  const auto& arr = j["triangles"];
  if (!arr.is_array()) throw InputError("\"triangles\" is not an array", name, 1);
  std::vector<long> lines = json_triangle_lines(text);
  out.source.triangle_line = lines;
  out.triangles.reserve(arr.size());
  for (std::size_t i = 0; i < arr.size(); ++i) {
    const long line = i < lines.size() ? lines[i] : out.source.end_line;
    const auto& t = arr[i];
    if (!t.is_array() || t.size() != 3)
      throw InputError("triangle " + std::to_string(i) + ": expected [a, b, c], got " + shown(t),
                       name, line);
    std::array<int, 3> tri{};
    for (int k = 0; k < 3; ++k) {
      const auto& v = t[static_cast<std::size_t>(k)];
      // An unsigned value (above INT64_MAX too) is compared as unsigned, not wrapped.
      const bool in_int = v.is_number_unsigned()
                              ? v.get<std::uint64_t>() <= static_cast<std::uint64_t>(INT_MAX)
                              : v.is_number_integer() && v.get<long long>() >= INT_MIN &&
                                    v.get<long long>() <= INT_MAX;
      if (!in_int)
        throw InputError(
            "triangle " + std::to_string(i) + ": vertex " + shown(v) + " is not a vertex index",
            name, line);
      tri[static_cast<std::size_t>(k)] = static_cast<int>(v.get<long long>());
    }
    out.triangles.push_back(tri);
  }
  return out;
}

struct Line {
  long number;
  std::vector<std::string> tokens;
};

long long parse_integer(const std::string& tok, const std::string& what, const std::string& name,
                        long line) {
  long long v = 0;
  const auto r = std::from_chars(tok.data(), tok.data() + tok.size(), v);
  if (r.ec != std::errc() || r.ptr != tok.data() + tok.size())
    throw InputError("expected an integer " + what + ", got '" + tok + "'", name, line);
  return v;
}

TriangulationFile parse_ele(const std::string& text, const std::string& name) {
  TriangulationFile out;
  out.source.file = name;
  out.source.end_line = line_count(text);
  std::vector<Line> lines;
  {
    std::istringstream in(text);
    std::string raw;
    long number = 0;
    while (std::getline(in, raw)) {
      ++number;
      const auto hash = raw.find('#');
      if (hash != std::string::npos) raw.erase(hash);
      std::istringstream ls(raw);
      Line l{number, {}};
      for (std::string tok; ls >> tok;) l.tokens.push_back(tok);
      if (!l.tokens.empty()) lines.push_back(std::move(l));
    }
  }
  if (lines.empty()) throw InputError("empty triangulation file", name, 1);
  const Line& head = lines[0];
  const long long count =
      parse_integer(head.tokens[0], "(the number of triangles)", name, head.number);
  if (count < 0)
    throw InputError("negative number of triangles " + std::to_string(count), name, head.number);
  long long corners = 3;
  if (head.tokens.size() > 1)
    corners = parse_integer(head.tokens[1], "(nodes per triangle)", name, head.number);
  if (corners != 3 && corners != 6)
    throw InputError("nodes per triangle must be 3 or 6, got " + std::to_string(corners), name,
                     head.number);
  if (head.tokens.size() > 2)
    parse_integer(head.tokens[2], "(the number of attributes)", name, head.number);
  if (head.tokens.size() > 3)
    throw InputError("the header line has more than 3 numbers", name, head.number);
  if (static_cast<long long>(lines.size()) - 1 < count)
    throw InputError("the header announces " + std::to_string(count) +
                         " triangles but the file "
                         "has " +
                         std::to_string(lines.size() - 1),
                     name, out.source.end_line);
  if (static_cast<long long>(lines.size()) - 1 > count)
    throw InputError(
        "more lines than the " + std::to_string(count) + " triangles the header announces", name,
        lines[static_cast<std::size_t>(count) + 1].number);
  long long base = 0;
  for (long long i = 0; i < count; ++i) {
    const Line& l = lines[static_cast<std::size_t>(i) + 1];
    if (static_cast<long long>(l.tokens.size()) < 1 + corners)
      throw InputError(
          "expected a triangle number and " + std::to_string(corners) + " vertex numbers", name,
          l.number);
    const long long id = parse_integer(l.tokens[0], "(the triangle number)", name, l.number);
    if (i == 0) {
      if (id != 0 && id != 1)
        throw InputError(
            "the first triangle is numbered " + std::to_string(id) + ", expected 0 or 1", name,
            l.number);
      base = id;
    } else if (id != base + i) {
      throw InputError("triangle number " + std::to_string(id) + " out of sequence, expected " +
                           std::to_string(base + i),
                       name, l.number);
    }
    std::array<int, 3> tri{};
    for (int k = 0; k < 3; ++k) {
      const long long v = parse_integer(l.tokens[static_cast<std::size_t>(k) + 1],
                                        "(a vertex number)", name, l.number);
      if (v < base)
        throw InputError("vertex number " + std::to_string(v) + " below the file's first number " +
                             std::to_string(base),
                         name, l.number);
      if (v - base > INT_MAX)
        throw InputError("vertex number " + std::to_string(v) + " too large", name, l.number);
      tri[static_cast<std::size_t>(k)] = static_cast<int>(v - base);
    }
    out.triangles.push_back(tri);
    out.source.triangle_line.push_back(l.number);
  }
  return out;
}

}  // namespace

TriangulationFile parse_triangulation(const std::string& text, const std::string& name) {
  bool json = false;
  if (ends_with(name, ".json")) {
    json = true;
  } else if (!ends_with(name, ".ele")) {
    const auto first = text.find_first_not_of(" \t\r\n");
    json = first != std::string::npos && text[first] == '{';
  }
  return json ? parse_json(text, name) : parse_ele(text, name);
}

TriangulationFile read_triangulation_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError("is a directory, not a triangulation file", path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot open the triangulation file", path);
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError("cannot read the triangulation file", path);
  return parse_triangulation(ss.str(), path);
}

namespace {

/// `s` without trailing white space.
std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == ' ' || s.back() == '\r')) s.pop_back();
  return s;
}

bool parse_int(const std::string& tok, long& v) {
  const char* b = tok.data();
  const char* e = b + tok.size();
  if (b != e && *b == '+') ++b;
  const auto [p, ec] = std::from_chars(b, e, v);
  return ec == std::errc() && p == e && b != e;
}

}  // namespace

DiagonalsFile read_diagonals_file(const std::string& path, const Domain& d) {
  std::ifstream file;
  std::istream* in = &std::cin;
  if (path != "-") {
    file.open(path);
    if (!file) throw InputError("cannot open the diagonals file", path, 0);
    in = &file;
  }
  const long n = static_cast<long>(d.size());
  // Polygon edges, both ways.
  std::vector<int> pos(d.size());
  const auto& bnd = d.boundary();
  for (std::size_t i = 0; i < bnd.size(); ++i)
    pos[static_cast<std::size_t>(bnd[i])] = static_cast<int>(i);
  DiagonalsFile out;
  std::map<std::pair<long, long>, long> seen;
  std::string text;
  for (long ln = 1; std::getline(*in, text); ++ln) {
    if (const auto h = text.find('#'); h != std::string::npos) text.erase(h);
    for (char& c : text)
      if (c == ',' || c == '\t' || c == '\r') c = ' ';
    std::istringstream ss(text);
    std::vector<std::string> tok;
    for (std::string t; ss >> t;) tok.push_back(t);
    if (tok.empty()) continue;
    long a = 0, b = 0;
    if (tok.size() != 2 || !parse_int(tok[0], a) || !parse_int(tok[1], b))
      throw InputError("expected two vertex indices 'a b', got '" + trimmed(text) + "'", path, ln);
    for (long v : {a, b})
      if (v < 0 || v >= n)
        throw InputError(
            "vertex index " + std::to_string(v) + " out of range 0.." + std::to_string(n - 1), path,
            ln);
    if (a == b)
      throw InputError(
          "(" + std::to_string(a) + ", " + std::to_string(b) + ") joins a vertex to itself", path,
          ln);
    const auto key = std::make_pair(std::min(a, b), std::max(a, b));
    if (const auto it = seen.find(key); it != seen.end())
      throw InputError("(" + std::to_string(a) + ", " + std::to_string(b) +
                           ") repeats the diagonal of line " + std::to_string(it->second),
                       path, ln);
    seen.emplace(key, ln);
    const long pa = pos[static_cast<std::size_t>(a)], pb = pos[static_cast<std::size_t>(b)];
    const long gap = pa > pb ? pa - pb : pb - pa;
    if (gap == 1 || gap == n - 1)
      throw InputError("(" + std::to_string(a) + ", " + std::to_string(b) +
                           ") is a polygon edge, not a diagonal",
                       path, ln);
    out.pairs.push_back({static_cast<int>(a), static_cast<int>(b)});
    out.line.push_back(ln);
  }
  if (in->bad()) throw InputError("read error", path, 0);
  return out;
}

}  // namespace hodt
