// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// \file triangulation_harness.hpp
/// The triangulation readers (read_json.cpp, read_ele.cpp): the bytes as the file of
/// `hodt order --triangulation`, read, then checked against a fixed point set as hodt order
/// does (the kite of tests/data/cli-kite.xyz), and the orders of a valid one computed.

#include "fuzz.hpp"
#include "hodt/triangulation.hpp"
#include "hodt/triangulation_io.hpp"

namespace hodt::fuzz {

inline const Domain& kite() {
  static const Domain d = Domain::point_set({{0, 0}, {10, 0}, {5, 1}, {5, -1}, {5, -4}, {5, 4}});
  return d;
}

inline void read_triangulation(const std::uint8_t* data, std::size_t size,
                               const std::string& name) {
  const std::string text(bytes(data, size));
  guarded(
      [&] {
        TriangulationFile file = parse_triangulation(text, name);
        check(file.source.file == name, "the triangulation names another file");
        orient_counter_clockwise(kite().points(), file.triangles);
        validate_triangulation(kite(), file.triangles, file.source);
        const Triangulation t = make_triangulation(kite().points(), std::move(file.triangles));
        check(t.orders.size() == t.triangles.size(), "an order per triangle");
      },
      name, text);
}

}  // namespace hodt::fuzz
