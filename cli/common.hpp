// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// \file common.hpp
/// What the subcommands of the `hodt` command line share: the usage error, the --k value, the
/// input and output options, and loading the input domain.

#include <CLI/CLI.hpp>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "hodt/domain.hpp"
#include "hodt/io.hpp"
#include "hodt/measure.hpp"
#include "hodt/threads.hpp"
#include "hodt/triangulate.hpp"
#include "output.hpp"

namespace hodt::cli {

/// A usage mistake (bad option value, unimplemented command): exit 2, message as is.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The value of --k: a non-negative integer or "inf".
struct KArg {
  bool inf = false;
  int value = 0;
  Json json() const { return inf ? Json("inf") : Json(value); }
  std::string text() const { return inf ? std::string("inf") : std::to_string(value); }
  /// The max_k to build OrderK with (OrderK clamps it to n - 3).
  int build_k(std::size_t n) const;
};

/// Parses --k. \throws UsageError unless `s` is a non-negative integer (at most 9 digits) or
/// "inf".
KArg parse_k(const std::string& s);

/// --measure: the registry's entry. \throws UsageError for an unknown name (listing the known).
const MeasureInfo& parse_measure(const std::string& name);

/// --region-solver: auto, enumerate or milp. \throws UsageError
RegionSolver parse_region_solver(const std::string& s);

/// --time-limit: a finite non-negative number of seconds (0: none). \throws UsageError
double parse_time_limit(const std::string& s);

/// Options every computing subcommand takes.
struct Common {
  std::string input;
  std::string input_format;
  std::string output;
  bool pretty = false;
  // Terrain inputs (rasters, LAS), duplicates and the CRS (add_io_options adds them).
  int band = 1;
  std::vector<long> srcwin;
  long stride = 1;
  std::string keep_class;
  std::string returns = "all";
  std::string duplicates;  ///< "" when not given (the rule is then "error")
  std::string a_srs;
  bool allow_geographic = false;
  /// What load() learnt: the CRS (WKT, --a_srs applied) and the merged duplicates.
  mutable ReadInfo read_info;
};

/// The JSON fields of the input: "crs" when known, "merged_duplicates" with --duplicates.
Json input_json(const Common& c);

/// The help paragraph on the input formats.
extern const char* const kFormatsHelp;

/// Adds the positional INPUT.
void add_input(CLI::App* sub, Common& c);
/// Adds --input-format, -o/--output and --pretty.
void add_io_options(CLI::App* sub, Common& c, bool pretty = true);
/// Adds the required --k.
void add_k(CLI::App* sub, std::string& k);

/// The check of an integer option that CLI11 converts (--max-components, --threads): decimal
/// digits only. Unchecked, CLI11 reads "-1" into a 64-bit unsigned option as its largest value
/// (no limit, where an error is due) and "010" as 8 (octal); leading zeros are dropped here, so
/// the digits are read in base 10.
CLI::Validator non_negative_integer();

/// Adds --threads T (decimal digits; default 0: all cores) for the order-k structure and the
/// other parallel steps of a command, whose results do not depend on it.
void add_threads(CLI::App* sub, unsigned& threads);

/// Reads and validates the input domain of `c`, then refuses, before any work, the output
/// c.output when it cannot be written or is one of the files read (check_outputs).
/// \throws UsageError, InputError
Domain load(const Common& c);

/// Same, checking the files `outputs` instead of c.output against the files read and the
/// `other_inputs` the command reads besides the domain.
Domain load(const Common& c, const std::vector<std::string>& outputs,
            const std::vector<std::string>& other_inputs);

/// `s` on one line: trailing white space dropped, line breaks turned to spaces.
std::string one_line(std::string s);

}  // namespace hodt::cli
