#pragma once
/// \file io.hpp
/// Readers for the input formats of the command-line contract, chosen by extension:
/// `.poly` and `.node` (Triangle's formats), `.xyz`, `.txt`, `.csv` (one point `x y [z]` a
/// line, white space or commas, `#` comments). `-` reads standard input (then the format must
/// be named).

#include <iosfwd>
#include <string>
#include <vector>

#include "hodt/domain.hpp"

namespace hodt {

/// Input formats.
enum class InputFormat { Poly, Node, Xyz };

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

/// Reads and validates a domain from a stream; `name` is used in messages (and, for a .poly
/// announcing 0 vertices, names the file beside which the .node file is looked for).
Domain read_domain(std::istream& in, InputFormat format, const std::string& name);

}  // namespace hodt
