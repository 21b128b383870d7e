// SPDX-License-Identifier: GPL-3.0-or-later
#include "hodt/error.hpp"

namespace hodt {

namespace {
std::string format_location(const std::string& description, const std::string& file, long line) {
  if (file.empty()) return description;
  if (line <= 0) return file + ": " + description;
  return file + ":" + std::to_string(line) + ": " + description;
}
}  // namespace

InputError::InputError(const std::string& description, std::string file, long line)
    : Error(format_location(description, file, line)),
      description_(description),
      file_(std::move(file)),
      line_(line) {}

namespace detail {
void assert_fail(const char* expr, const char* file, int line) {
  throw InternalError(std::string("internal invariant broken: ") + expr + " at " + file + ":" +
                      std::to_string(line));
}
}  // namespace detail

}  // namespace hodt
