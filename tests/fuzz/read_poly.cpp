// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzz harness: read_domain of a .poly file (Triangle's format), from memory. A .poly that
// announces 0 vertices finds no .node here (read_node_poly.cpp gives it one).
#include <sstream>

#include "fuzz.hpp"
#include "hodt/io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(hodt::fuzz::bytes(data, size));
  const std::string name = "/nonexistent/input.poly";
  hodt::fuzz::guarded(
      [&] {
        std::istringstream in(text);
        hodt::fuzz::check_domain(hodt::read_domain(in, hodt::InputFormat::Poly, name));
      },
      name, text);
  return 0;
}
