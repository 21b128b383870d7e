// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzz harness: the diagonals file of `hodt complete --diagonals`, read from disk for a fixed
// simple polygon (an L of 8 vertices), then completed to the lowest-order triangulation that
// contains them; a completion that does not validate or lacks a diagonal is a finding.
#include <unistd.h>

#include <algorithm>
#include <fstream>

#include "fuzz.hpp"
#include "hodt/nondecomposable.hpp"
#include "hodt/triangulation.hpp"
#include "hodt/triangulation_io.hpp"

namespace {

std::string path;

const hodt::Domain& polygon() {
  static const hodt::Domain d =
      hodt::Domain::polygon({{0, 0}, {4, 0}, {4, 1}, {2, 1}, {1, 2}, {1, 4}, {0, 4}, {0, 2}});
  return d;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  path = hodt::fuzz::scratch_dir() + "/diagonals.txt";
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = hodt::fuzz::bytes(data, size);
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    if (!out) hodt::fuzz::finding("cannot write " + path);
  }
  hodt::fuzz::guarded(
      [&] {
        const hodt::DiagonalsFile f = hodt::read_diagonals_file(path, polygon());
        hodt::fuzz::check(f.line.size() == f.pairs.size(), "a line per pair");
        const hodt::CompletionResult r = hodt::complete_polygon(polygon(), f.pairs);
        if (r.status != hodt::CompletionResult::Status::Found) return;
        try {
          hodt::validate_triangulation(polygon(), r.triangulation.triangles);
        } catch (const hodt::InputError& e) {
          hodt::fuzz::finding(std::string("the completion is invalid: ") + e.what());
        }
        hodt::fuzz::check(r.triangulation.max_order == r.order, "the completion's order");
        for (const auto& [a, b] : f.pairs) {
          bool has = false;
          for (const auto& t : r.triangulation.triangles)
            for (int i = 0; i < 3; ++i)
              has = has || (std::min(t[i], t[(i + 1) % 3]) == std::min(a, b) &&
                            std::max(t[i], t[(i + 1) % 3]) == std::max(a, b));
          hodt::fuzz::check(has, "the completion lacks a diagonal");
        }
      },
      path, text);
  return 0;
}
