// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzz harness: read_domain of a .node file (Triangle's format), from memory.
#include <sstream>

#include "fuzz.hpp"
#include "hodt/io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(hodt::fuzz::bytes(data, size));
  const std::string name = "input.node";
  hodt::fuzz::guarded(
      [&] {
        std::istringstream in(text);
        hodt::fuzz::check_domain(hodt::read_domain(in, hodt::InputFormat::Node, name));
      },
      name, text);
  return 0;
}
