#include "common.hpp"

#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <climits>
#include <iterator>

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

const char* const kFormatsHelp =
    "Input (by extension; '-' reads stdin, then --input-format names the format):\n"
    "  .poly .node   Triangle's formats (.poly: vertices, segments, holes; the first vertex\n"
    "                attribute is the elevation z; a .poly without segments is a point set)\n"
    "  .xyz .txt .csv  one point 'x y [z]' a line, white space or commas, '#' comments\n"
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

void with_threads(unsigned threads, const std::function<void()>& f) {
  if (threads == 0) return f();
  const std::size_t limit =
      tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
  tbb::task_arena arena(
      static_cast<int>(std::min<std::size_t>(threads, std::max<std::size_t>(limit, 1))));
  arena.execute(f);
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
}

void add_k(CLI::App* sub, std::string& k) {
  sub->add_option("--k", k, "Order: a non-negative integer, or 'inf'")->required()->type_name("K");
}

Domain load(const Common& c) {
  return load(c, {c.output}, {});
}

Domain load(const Common& c, const std::vector<std::string>& outputs,
            const std::vector<std::string>& other_inputs) {
  if (!c.input_format.empty()) {
    static const char* kNames[] = {"poly", "node", "xyz", "txt", "csv"};
    if (std::find(std::begin(kNames), std::end(kNames), c.input_format) == std::end(kNames))
      throw UsageError("--input-format: unknown format '" + c.input_format +
                       "' (expected poly, node, xyz, txt or csv)");
  }
  if (c.input == "-" && c.input_format.empty())
    throw UsageError(
        "INPUT: reading stdin ('-') needs --input-format NAME (poly, node, xyz, "
        "txt or csv)");
  std::vector<std::string> inputs;
  Domain d = read_domain(c.input, c.input_format, inputs);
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
