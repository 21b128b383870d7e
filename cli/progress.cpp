// SPDX-License-Identifier: GPL-3.0-or-later
// The progress bar text shared by the commands (progress.hpp).
#include "progress.hpp"

#include <algorithm>

namespace hodt::cli {

std::string bar_text(double f, int width) {
  const int full = std::clamp(static_cast<int>(f * width), 0, width);
  std::string bar(static_cast<std::size_t>(full), '#');
  bar.resize(static_cast<std::size_t>(width), '.');
  return bar;
}

}  // namespace hodt::cli
