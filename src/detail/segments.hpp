// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal: the library's exact segment and angle tests (orientation.hpp's filtered predicate,
// on_segment for the collinear cases): whether two closed segments meet, whether two edges of
// a planar graph cross, and whether a direction lies inside the interior angle of a boundary
// corner.
#include <algorithm>
#include <array>
#include <vector>

#include "hodt/predicates.hpp"
#include "orientation.hpp"

namespace hodt::detail {

/// For collinear v, a, b (a, b != v): a and b lie on the same ray from v.
inline bool same_ray(const Point2& v, const Point2& a, const Point2& b) {
  return (a.x > v.x) == (b.x > v.x) && (a.x < v.x) == (b.x < v.x) && (a.y > v.y) == (b.y > v.y) &&
         (a.y < v.y) == (b.y < v.y);
}

/// Direction d (a point) strictly inside the interior angle at v of the boundary p -> v -> x
/// (interior on the left: counter-clockwise from the ray v->x to the ray v->p); a straight
/// angle is the left half-plane of v->x. `tip`: p and x are the same vertex (v ends an edge
/// dangling into the interior: all directions but that ray).
inline bool inside_angle(const Point2& v, const Point2& p, const Point2& x, bool tip,
                         const Point2& d) {
  const Sign ox = orient(v, x, d);
  if (tip) return !(ox == Sign::Zero && same_ray(v, x, d));
  const Sign turn = orient(v, x, p);
  const Sign op = orient(v, p, d);
  if (turn == Sign::Positive) return ox == Sign::Positive && op == Sign::Negative;
  if (turn == Sign::Negative) return ox == Sign::Positive || op == Sign::Negative;
  // p, v, x collinear, p opposite x (a straight angle): the left half-plane of v->x.
  return ox == Sign::Positive;
}

/// The closed segments ab and cd have a point in common.
inline bool closed_segments_meet(const Point2& a, const Point2& b, const Point2& c,
                                 const Point2& d) {
  if (std::max(a.x, b.x) < std::min(c.x, d.x) || std::max(c.x, d.x) < std::min(a.x, b.x) ||
      std::max(a.y, b.y) < std::min(c.y, d.y) || std::max(c.y, d.y) < std::min(a.y, b.y))
    return false;
  const Sign o1 = orient(a, b, c), o2 = orient(a, b, d);
  if (o1 == o2 && o1 != Sign::Zero) return false;
  const Sign o3 = orient(c, d, a), o4 = orient(c, d, b);
  if (o3 == o4 && o3 != Sign::Zero) return false;
  if (o1 != Sign::Zero && o2 != Sign::Zero && o3 != Sign::Zero && o4 != Sign::Zero)
    return true;  // proper crossing
  return (o1 == Sign::Zero && on_segment(a, b, c)) || (o2 == Sign::Zero && on_segment(a, b, d)) ||
         (o3 == Sign::Zero && on_segment(c, d, a)) || (o4 == Sign::Zero && on_segment(c, d, b));
}

/// Edges e and f (vertex indices of pts, e != f) cannot both be in a planar straight-line
/// graph: with no common end, the closed segments meet; with a common end, they overlap
/// (collinear, the same direction from it).
inline bool segments_cross(const std::vector<Point2>& pts, const std::array<int, 2>& e,
                           const std::array<int, 2>& f) {
  const auto P = [&](int v) -> const Point2& { return pts[static_cast<std::size_t>(v)]; };
  if (e[0] == f[0] || e[0] == f[1] || e[1] == f[0] || e[1] == f[1]) {
    const int c = e[0] == f[0] || e[0] == f[1] ? e[0] : e[1];
    const int a = e[0] == c ? e[1] : e[0], b = f[0] == c ? f[1] : f[0];
    return orient(P(c), P(a), P(b)) == Sign::Zero && same_ray(P(c), P(a), P(b));
  }
  return closed_segments_meet(P(e[0]), P(e[1]), P(f[0]), P(f[1]));
}

}  // namespace hodt::detail
