// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// \file fuzz.hpp
/// What the libFuzzer harnesses of tests/fuzz share. A harness feeds its bytes to one input
/// surface; a hodt::InputError is the right answer to bad input, and must name the input and a
/// line of it (or none). Anything else is a finding and aborts, so that libFuzzer keeps the
/// input: another exception type (an InternalError is a broken invariant), a crash, a sanitizer
/// report, a hang, or a harness's own check that fails (fuzz::check).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "hodt/domain.hpp"
#include "hodt/error.hpp"
#include "hodt/predicates.hpp"

namespace hodt::fuzz {

/// A failed check of a harness: prints the message and aborts (libFuzzer saves the input).
[[noreturn]] inline void finding(const std::string& what) {
  std::fprintf(stderr, "hodt fuzz finding: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

inline void check(bool ok, const std::string& what) {
  if (!ok) finding(what);
}

/// Lines of a text as the readers count them (a last line without '\n' counts).
inline long line_count(std::string_view text) {
  long lines = 1;
  for (char c : text) lines += c == '\n';
  return lines;
}

/// Checks that an InputError of reading `text` as `name` names that file (or `other`, a second
/// file read with it, or no file) and a line of the text (or 0: no line).
inline void check_location(const InputError& e, const std::string& name, std::string_view text,
                           const std::string& other = {}, std::string_view other_text = {}) {
  if (e.file().empty()) return;
  if (e.file() == name) {
    check(e.line() >= 0 && e.line() <= line_count(text),
          "line " + std::to_string(e.line()) + " of " + std::to_string(line_count(text)) + ": " +
              e.what());
    return;
  }
  check(!other.empty() && e.file() == other,
        std::string("the error names another file: ") + e.what());
  check(e.line() >= 0 && e.line() <= line_count(other_text),
        "line " + std::to_string(e.line()) + " of " + std::to_string(line_count(other_text)) +
            ": " + e.what());
}

/// Runs f(); an InputError is checked by check_location, anything else is a finding.
template <class F>
void guarded(F&& f, const std::string& name, std::string_view text, const std::string& other = {},
             std::string_view other_text = {}) {
  try {
    f();
  } catch (const InputError& e) {
    check_location(e, name, text, other, other_text);
  } catch (const std::exception& e) {
    finding(std::string("an exception that is not an InputError: ") + e.what());
  } catch (...) {
    finding("an exception that is not a std::exception");
  }
}

/// Checks the invariants a Domain promises (domain.hpp) that a reader could get wrong: at least
/// 3 points, finite, pairwise distinct, not all collinear; z empty or one finite value a point;
/// boundary and segment indices in range, the boundary without repeats, no segment a point.
inline void check_domain(const Domain& d) {
  const auto& p = d.points();
  const int n = static_cast<int>(p.size());
  check(n >= 3, "a domain of " + std::to_string(n) + " points");
  for (const Point2& q : p) check(std::isfinite(q.x) && std::isfinite(q.y), "a point not finite");
  check(d.z().empty() || d.z().size() == p.size(), "z of another size than the points");
  for (double z : d.z()) check(std::isfinite(z), "a z not finite");
  std::vector<Point2> sorted = p;
  std::sort(sorted.begin(), sorted.end(), [](const Point2& a, const Point2& b) {
    return a.x < b.x || (a.x == b.x && a.y < b.y);
  });
  check(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end(), "two equal points");
  bool collinear = true;
  for (int i = 2; i < n && collinear; ++i)
    collinear = orientation(p[0], p[1], p[static_cast<std::size_t>(i)]) == Sign::Zero;
  check(!collinear, "all points collinear");
  std::vector<int> b = d.boundary();
  for (int v : b) check(v >= 0 && v < n, "a boundary index out of range");
  std::sort(b.begin(), b.end());
  check(std::adjacent_find(b.begin(), b.end()) == b.end(), "a boundary vertex twice");
  for (const auto& [a, c] : d.segments())
    check(a >= 0 && a < n && c >= 0 && c < n && a != c, "a bad segment");
}

/// A directory of the harness's own for the files it reads from disk, removed at exit.
inline const std::string& scratch_dir() {
  static const std::string* dir = [] {  // never destroyed: the exit handler reads it
    std::string tmpl = (std::filesystem::temp_directory_path() / "hodt-fuzz-XXXXXX").string();
    if (!mkdtemp(tmpl.data())) finding("mkdtemp failed");
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(scratch_dir(), ec);
    });
    return new std::string(tmpl);
  }();
  return *dir;
}

inline std::string_view bytes(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

}  // namespace hodt::fuzz
