// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzz harness: read_domain of a point list, from memory. .xyz, .txt and .csv are one format
// and one reader (white space or commas, `#` comments, an optional header line); the seed
// corpus holds files of all three.
#include <sstream>

#include "fuzz.hpp"
#include "hodt/io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(hodt::fuzz::bytes(data, size));
  const std::string name = "input.xyz";
  hodt::fuzz::guarded(
      [&] {
        std::istringstream in(text);
        hodt::fuzz::check_domain(hodt::read_domain(in, hodt::InputFormat::Xyz, name));
      },
      name, text);
  return 0;
}
