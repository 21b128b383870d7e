// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal, GDAL builds only: GDAL's last error message as one line of hodt's messages.
#include <cpl_error.h>

#include <string>

namespace hodt::detail {

/// GDAL's last error message on one line, or `fallback` when it has none.
inline std::string gdal_message(const std::string& fallback) {
  std::string m = CPLGetLastErrorMsg();
  for (char& c : m)
    if (c == '\n' || c == '\r') c = ' ';
  return m.empty() ? fallback : m;
}

}  // namespace hodt::detail
