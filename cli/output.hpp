// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// \file output.hpp
/// Writing results: JSON text (compact or pretty), SVG pictures, and files written whole or
/// not at all.

#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "hodt/predicates.hpp"

namespace hodt::cli {

using Json = nlohmann::ordered_json;  ///< keeps keys in the order of the contract

/// JSON text with a final newline. Compact: one line, no spaces. Pretty: objects and arrays of
/// arrays indented by two, arrays of numbers on one line.
std::string json_text(const Json& j, bool pretty);

/// Edges as the JSON array [[a,b],...].
Json pairs_json(const std::vector<std::array<int, 2>>& edges);

/// The descriptor a path names: 0, 1, 2 for /dev/stdin, /dev/stdout, /dev/stderr, N for
/// /dev/fd/N and /proc/self/fd/N; -1 for any other path.
int named_descriptor(const std::string& path);
/// Standard output: "", "-", and the paths of descriptor 1.
bool is_stdout(const std::string& path);
/// True when writing `path` creates or replaces a regular file (through a temporary file):
/// not standard output or a descriptor, not a device, FIFO or socket.
bool writes_regular_file(const std::string& path);

/// Writes `text` to stdout when `path` is empty, "-" or /dev/stdout, else to `path`. A new or
/// regular file is written through a temporary file in its directory renamed over it (the file is
/// complete or untouched), with the permission bits of the file it replaces; a symbolic link is
/// followed (its target is replaced, the link stays). A device, FIFO or socket is written in
/// place, since replacing it would destroy it; /dev/stderr, /dev/fd/N and /proc/self/fd/N are
/// written to that descriptor, as the shell opened it (a 2>> redirection keeps appending).
/// A failure before the renames leaves no temporary file; only a rename that fails after
/// others succeeded cannot be undone (two outputs are then not both or neither).
/// \throws hodt::InputError naming `path` when it cannot be written (a write, flush or close
/// error included).
void write_output(const std::string& text, const std::string& path);

/// One output of a command: its path ("" or "-": standard output) and its text.
struct OutputFile {
  std::string path;
  std::string text;
};

/// Refuses, before the work that produces them, outputs that cannot be written or would
/// destroy a file: a directory, a file in a directory that does not exist or takes no new
/// file, a file that is one of `inputs` (the files the command reads), two outputs that are
/// the same regular file. Standard output (as for write_output) and standard input ("-") are
/// skipped. \throws hodt::InputError naming the output.
void check_outputs(const std::vector<std::string>& outputs,
                   const std::vector<std::string>& inputs = {});

/// Writes every file as write_output does, all of them or none: the temporary files of all
/// are written, then the devices and FIFOs, then the temporary files renamed; a failure
/// before the renames removes the temporary files and leaves every file as it was. Standard
/// output is written last. \throws hodt::InputError naming the file that failed.
void write_outputs(const std::vector<OutputFile>& files);

/// An SVG picture of a point set with two edge sets: `light` drawn thin and pale, `heavy`
/// drawn thick and dark on top, and the points; `title` is written at the top.
/// Bounding box of a non-empty point list, for the pictures.
struct Bounds {
  double x0, x1, y0, y1;
};
Bounds bounds_of(const std::vector<Point2>& points);
/// The pictures compute extents and pixel positions in long double (LD), whose range holds the
/// difference of any two doubles; kTinyExtent stands for a zero extent.
inline long double LD(double v) {
  return static_cast<long double>(v);
}
inline constexpr long double kTinyExtent = 1e-4900L;

std::string edges_svg(const std::vector<Point2>& points,
                      const std::vector<std::array<int, 2>>& light,
                      const std::vector<std::array<int, 2>>& heavy, const std::string& title);

}  // namespace hodt::cli
