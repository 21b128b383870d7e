// SPDX-License-Identifier: GPL-3.0-or-later
#include "hodt/predicates.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <gmpxx.h>

#include <cmath>

namespace hodt {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
inline K::Point_2 cg(const Point2& p) {
  return {p.x, p.y};
}
inline Sign to_sign(int s) {
  return s > 0 ? Sign::Positive : (s < 0 ? Sign::Negative : Sign::Zero);
}
}  // namespace

Sign orientation(const Point2& a, const Point2& b, const Point2& c) {
  return to_sign(static_cast<int>(CGAL::orientation(cg(a), cg(b), cg(c))));
}

Sign in_circle(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const int o = static_cast<int>(CGAL::orientation(cg(a), cg(b), cg(c)));
  if (o == 0) return Sign::Zero;
  const int s = static_cast<int>(CGAL::side_of_oriented_circle(cg(a), cg(b), cg(c), cg(d)));
  return to_sign(o * s);
}

double twice_signed_area(const Point2& a, const Point2& b, const Point2& c, int e) {
  // The differences times 2^e: exact, or with an absolute error below 2^-1074 where one
  // underflows (far inside the margin below).
  const double s = std::ldexp(1.0, e);
  const double l = ((b.x - a.x) * s) * ((c.y - a.y) * s), r = ((b.y - a.y) * s) * ((c.x - a.x) * s);
  const double det = l - r, sum = std::abs(l) + std::abs(r);
  // |det - exact| <= 4 eps sum without underflow or overflow (as in src/detail/orientation.hpp);
  // kept when that is at most 2^-40 |det|, i.e. when 2^-40 |det| >= 2^-51 sum.
  if (sum >= 0x1p-960 && sum <= 0x1p960 && std::abs(det) * 0x1p-40 >= 0x1p-51 * sum) return det;
  // Exactly, from the input doubles (each converts exactly to a rational).
  const mpq_class ax(a.x), ay(a.y), bx(b.x), by(b.y), cx(c.x), cy(c.y);
  mpq_class exact = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
  if (e > 0) exact <<= static_cast<unsigned long>(2 * e);
  if (e < 0) exact >>= static_cast<unsigned long>(-2 * e);
  return exact.get_d();
}

bool on_segment(const Point2& a, const Point2& b, const Point2& p) {
  if (CGAL::orientation(cg(a), cg(b), cg(p)) != CGAL::COLLINEAR) return false;
  return CGAL::collinear_are_ordered_along_line(cg(a), cg(p), cg(b));
}

}  // namespace hodt
