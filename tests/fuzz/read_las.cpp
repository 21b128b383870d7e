// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzz harness: hodt's LAS reader on bytes in memory, with each class and returns filter. An
// InputError is the right answer to a bad file and must name it; anything else (another
// exception, a crash, a sanitizer report, a point that is not finite) is a finding.
// Built and run by make fuzz (tests/fuzz/harnesses).
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "../../src/io/terrain_internal.hpp"
#include "hodt/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string name = "input.las";
  hodt::ReadOptions o;
  // The first byte, when there is one past a header, picks the filters.
  if (size > 375) {
    o.returns = static_cast<hodt::Returns>(data[size - 1] % 3);
    if (data[size - 1] & 4) o.keep_class = {2, data[size - 1] >> 3};
  }
  try {
    const hodt::detail::RawPoints p = hodt::detail::read_las_bytes(data, size, name, o);
    if (p.points.empty() || p.points.size() != p.z.size()) {
      std::fprintf(stderr, "finding: %zu points, %zu z\n", p.points.size(), p.z.size());
      std::abort();
    }
    for (std::size_t i = 0; i < p.points.size(); ++i)
      if (!std::isfinite(p.points[i].x) || !std::isfinite(p.points[i].y) || !std::isfinite(p.z[i]))
        std::abort();
  } catch (const hodt::InputError& e) {
    if (e.file() != name) {
      std::fprintf(stderr, "finding: an error that does not name the input: %s\n", e.what());
      std::abort();
    }
  }
  return 0;
}
