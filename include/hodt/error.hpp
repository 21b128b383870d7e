// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// \file error.hpp
/// The three tiers of failure in hodt: caller mistakes throw InputError, outcomes that are
/// not errors come back as a status, broken internal invariants trip HODT_ASSERT.

#include <stdexcept>
#include <string>

namespace hodt {

/// Base of every exception thrown by the library.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Bad input: the message names the offending indices, and file and line when known.
/// `what()` is the full message: "FILE:LINE: description" when a location is known.
class InputError : public Error {
 public:
  /// \param description what is wrong, naming the culprit indices where there are some
  /// \param file the input file ("" when unknown); \param line 1-based line (0 when unknown)
  explicit InputError(const std::string& description, std::string file = {}, long line = 0);
  const std::string& description() const noexcept { return description_; }
  const std::string& file() const noexcept { return file_; }
  long line() const noexcept { return line_; }

 private:
  std::string description_;
  std::string file_;
  long line_;
};

/// A broken internal invariant (a bug in hodt, never the caller's fault).
class InternalError : public Error {
 public:
  using Error::Error;
};

namespace detail {
[[noreturn]] void assert_fail(const char* expr, const char* file, int line);
}  // namespace detail

}  // namespace hodt

#if defined(HODT_ENABLE_ASSERTS) || !defined(NDEBUG)
#define HODT_ASSERT(expr) \
  ((expr) ? static_cast<void>(0) : ::hodt::detail::assert_fail(#expr, __FILE__, __LINE__))
#else
#define HODT_ASSERT(expr) static_cast<void>(0)
#endif
