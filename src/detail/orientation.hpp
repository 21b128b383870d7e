// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal: the library's one filtered orientation predicate, inline for the hot loops (the
// region walks, the diagonal oracle, the segment sweep of Domain). Exact: it returns
// hodt::orientation's sign.
//
// det = l - r with l = (b.x - a.x)(c.y - a.y), r = (b.y - a.y)(c.x - a.x), in doubles. Without
// underflow or overflow, |det - det_exact| <= (3 + 16 eps) eps (|l| + |r|), eps = 2^-53
// (Shewchuk, "Adaptive precision floating-point arithmetic and fast robust geometric
// predicates", 1997, orient2d's first error bound; the base point of the differences may be any
// of the three corners). The filter uses 4 eps (|l| + |r|) and decides only when |l| + |r| >=
// 2^-960, so a product that underflows (absolute error <= 2^-1075) stays inside the margin
// eps (|l| + |r|) >= 2^-1013; an overflow gives inf or NaN, which fails the comparisons. Every
// undecided case goes to hodt::orientation (CGAL's filtered exact predicate).
#include <cmath>

#include "hodt/predicates.hpp"

namespace hodt::detail {

/// hodt::orientation(a, b, c), with the filter above inlined.
inline Sign orient(const Point2& a, const Point2& b, const Point2& c) {
  const double l = (b.x - a.x) * (c.y - a.y);
  const double r = (b.y - a.y) * (c.x - a.x);
  const double det = l - r;
  const double sum = std::abs(l) + std::abs(r);
  constexpr double kBound = 4.0 * 0x1p-53;
  constexpr double kSmallest = 0x1p-960;
  if (sum >= kSmallest) {
    const double bound = kBound * sum;
    if (det > bound) return Sign::Positive;
    if (-det > bound) return Sign::Negative;
  }
  return orientation(a, b, c);
}

/// The opposite sign.
constexpr Sign flip(Sign s) {
  return static_cast<Sign>(-static_cast<int>(s));
}

}  // namespace hodt::detail
