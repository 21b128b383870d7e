#pragma once
/// \file triangulation_file.hpp
/// Reading a triangulation for `hodt order`: the JSON written by `hodt triangulate` (its
/// "triangles") or a Triangle .ele file.

#include <array>
#include <string>
#include <vector>

#include "hodt/triangulation.hpp"

namespace hodt::cli {

/// Triangles read from a file, with the line of each (for error messages).
struct TriangulationFile {
  std::vector<std::array<int, 3>> triangles;  ///< 0-based input indices, as in the file
  TriangulationSource source;
};

/// Reads a triangulation. The format is chosen by extension (.json, .ele), else by content (a
/// file starting with '{' is JSON). JSON: an object whose "triangles" is an array of
/// [a, b, c] (0-based). .ele: Triangle's format, "<#triangles> <nodes per triangle>
/// [<#attributes>]" then "<number> <a> <b> <c> ..." a line, `#` comments; the first
/// triangle's number (0 or 1) is the base of all numbers in the file, as in Triangle.
/// \throws hodt::InputError naming the file and line.
TriangulationFile read_triangulation_file(const std::string& path);

/// Same from text already read; `name` is used in messages.
TriangulationFile parse_triangulation(const std::string& text, const std::string& name);

}  // namespace hodt::cli
