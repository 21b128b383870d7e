// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// \file triangulation_io.hpp
/// Triangulation files: reading a triangulation (the JSON written by `hodt triangulate`, its
/// "triangles", or a Triangle .ele file) and a list of diagonals (`hodt complete`), and writing
/// a triangulation as the contract's JSON object, OFF, or Triangle's .ele/.node pair
/// (`docs/cli.md`, "Output"). Writers return the file's text; the caller writes it.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "hodt/domain.hpp"
#include "hodt/triangulation.hpp"

namespace hodt {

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

/// The diagonals of a file (`hodt complete --diagonals`): one pair "a b" of 0-based input
/// indices a line (white space or a comma between them); '#' starts a comment; blank lines are
/// skipped. "-" reads standard input.
struct DiagonalsFile {
  std::vector<std::array<int, 2>> pairs;
  std::vector<long> line;  ///< 1-based line of each pair
};

/// Reads the diagonals of the simple polygon `polygon`.
/// \throws InputError naming the file and line: a malformed line, an index out of range, a
/// pair joining a vertex to itself, a repeated pair (either way round), a polygon edge.
DiagonalsFile read_diagonals_file(const std::string& path, const Domain& polygon);

/// What the JSON object of a triangulation carries besides the triangulation itself.
struct ResultHeader {
  std::optional<int> k;         ///< the order limit; empty: no limit (written "inf")
  std::string measure;          ///< its name
  double value = 0;             ///< its value
  bool integral = false;        ///< write value and bound as integers (counts)
  std::optional<double> bound;  ///< set when the value is not proven optimal
  bool bound_is_upper = false;  ///< the bound is from above (a maximised measure)
  /// Without a bound: write "optimal":true (the value is proven optimal: hodt triangulate).
  bool optimal = false;
};

/// A number written so that reading it back gives the same double (shortest such text).
std::string exact_number(double v);

/// The contract's JSON object on one line, with a final newline:
/// {"k":K,"measure":M,"value":V,"vertices":[[x,y] or [x,y,z],...],"triangles":[[a,b,c],...],
///  "orders":[...],"max_order":m} and, when the header has a bound, "optimal":false and
/// "lower_bound" (or "upper_bound"), else "optimal":true when the header says so. Vertices carry z
/// exactly when the domain has it. The arrays are formatted in parallel blocks. O(n + T).
std::string triangulation_json(const Domain& d, const Triangulation& t, const ResultHeader& h);

/// An OFF file: "OFF", "<#vertices> <#faces> 0", the vertices "x y z" (z = 0 without
/// elevations), the faces "3 a b c" (0-based, counter-clockwise).
std::string triangulation_off(const Domain& d, const Triangulation& t);

/// Triangle's .ele: "<#triangles> 3 0", then "<i> <a> <b> <c>", numbered from 0 like the
/// matching .node. `comment` (one line) is written first, after '#'.
std::string triangulation_ele(const Triangulation& t, const std::string& comment);

/// Triangle's .node: "<#vertices> 2 <#attributes> 0", then "<i> <x> <y> [<z>]", numbered from 0
/// (the elevation, when the domain has one, is the single attribute).
std::string domain_node(const Domain& d, const std::string& comment);

}  // namespace hodt
