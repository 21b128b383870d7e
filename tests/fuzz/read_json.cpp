// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzz harness: the JSON triangulation of `hodt order --triangulation` (triangulation_harness.hpp).
#include "triangulation_harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  hodt::fuzz::read_triangulation(data, size, "input.json");
  return 0;
}
