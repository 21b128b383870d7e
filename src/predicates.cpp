#include "hodt/predicates.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

namespace hodt {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
inline K::Point_2 cg(const Point2& p) { return {p.x, p.y}; }
inline Sign to_sign(int s) { return s > 0 ? Sign::Positive : (s < 0 ? Sign::Negative : Sign::Zero); }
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

bool on_segment(const Point2& a, const Point2& b, const Point2& p) {
  if (CGAL::orientation(cg(a), cg(b), cg(p)) != CGAL::COLLINEAR) return false;
  return CGAL::collinear_are_ordered_along_line(cg(a), cg(p), cg(b));
}

}  // namespace hodt
