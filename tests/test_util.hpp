// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Helpers shared by the test files.

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "hodt/error.hpp"
#include "hodt/solve_polygon.hpp"

namespace hodt::test {

/// The signed area of the polygon p (positive when counter-clockwise), in long
/// double.
inline double signed_area(const std::vector<Point2>& p) {
  long double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Point2& u = p[i];
    const Point2& v = p[(i + 1) % p.size()];
    a += static_cast<long double>(u.x) * v.y - static_cast<long double>(u.y) * v.x;
  }
  return static_cast<double>(a / 2);
}

/// Runs f, expects it to throw hodt::InputError, and returns the error (a dummy after
/// recording a failure when nothing is thrown).
template <class F>
InputError input_error(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError thrown";
  return InputError("none");
}

/// A solver's answer on one line for failure messages: "none, lowest order L" or "value V,
/// triangles (a,b,c)oORDER ...", with 17 significant digits.
inline std::string describe(const SolveResult& r) {
  std::ostringstream s;
  s.precision(17);
  if (!r.found) {
    s << "none, lowest order " << (r.lowest_order ? std::to_string(*r.lowest_order) : "unset");
  } else {
    s << "value " << r.value << ", triangles";
    for (std::size_t i = 0; i < r.triangulation.triangles.size(); ++i) {
      const auto& t = r.triangulation.triangles[i];
      s << " (" << t[0] << "," << t[1] << "," << t[2] << ")";
      if (i < r.triangulation.orders.size()) s << "o" << r.triangulation.orders[i];
    }
  }
  return s.str();
}

}  // namespace hodt::test
