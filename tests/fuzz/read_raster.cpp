// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzz harness: hodt's raster reader on a file in GDAL's in-memory file system, with the band,
// window and stride options taken from the input's first bytes (the rest is the file: GDAL's
// drivers guess the format, AAIGrid and GTiff seeds). An InputError is the right answer to a
// bad raster or bad options and must name the input; points and heights must be finite.
// Built and run by make fuzz (tests/fuzz/harnesses).
#include <cpl_vsi.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "../../src/io/terrain_internal.hpp"
#include "hodt/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 6) return 0;
  hodt::ReadOptions o;
  o.band = 1 + data[0] % 3;
  o.stride = 1 + data[1] % 4;
  if (data[2] & 1) o.srcwin = {data[2] >> 4, data[3] % 16, 1 + data[4] % 16, 1 + data[5] % 16};
  const std::string name = "/vsimem/fuzz_input";
  VSILFILE* f = VSIFileFromMemBuffer(name.c_str(), const_cast<GByte*>(data + 6), size - 6, FALSE);
  if (!f) return 0;
  VSIFCloseL(f);
  try {
    const hodt::detail::RawPoints p = hodt::detail::read_raster(name, o);
    if (p.points.empty() || p.points.size() != p.z.size()) std::abort();
    for (std::size_t i = 0; i < p.points.size(); ++i)
      if (!std::isfinite(p.z[i])) std::abort();
  } catch (const hodt::InputError& e) {
    if (e.file() != name) {
      std::fprintf(stderr, "finding: an error that does not name the input: %s\n", e.what());
      std::abort();
    }
  }
  VSIUnlink(name.c_str());
  return 0;
}
