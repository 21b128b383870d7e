// SPDX-License-Identifier: GPL-3.0-or-later
// The shared exact geometry of src/detail/ (orientation.hpp's filtered orient, segments.hpp's
// closed_segments_meet, segments_cross and inside_angle) and hodt::orientation / on_segment,
// against an independent evaluation in exact rationals (GMP's mpq_class holds every double
// exactly): random inputs, nearly collinear ones (a few ulps off a line), integer grids (many
// collinear and coincident points, shared ends, overlaps) and tiny and huge scales, where the
// double products underflow or overflow.
#include "hodt/predicates.hpp"

#include <gmpxx.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "../src/detail/orientation.hpp"
#include "../src/detail/segments.hpp"

namespace {

using hodt::Point2;
using hodt::Sign;

// ---- the exact reference -----------------------------------------------------------------

struct Q {
  mpq_class x, y;
};
Q q(const Point2& p) {
  return {mpq_class(p.x), mpq_class(p.y)};
}
Q sub(const Q& a, const Q& b) {
  return {a.x - b.x, a.y - b.y};
}
mpq_class cross(const Q& u, const Q& v) {
  return u.x * v.y - u.y * v.x;
}
mpq_class dot(const Q& u, const Q& v) {
  return u.x * v.x + u.y * v.y;
}
Sign sign(const mpq_class& v) {
  const int s = sgn(v);
  return s > 0 ? Sign::Positive : s < 0 ? Sign::Negative : Sign::Zero;
}
Sign exact_orient(const Point2& a, const Point2& b, const Point2& c) {
  return sign(cross(sub(q(b), q(a)), sub(q(c), q(a))));
}

/// p on the closed segment [a, b] (a == b allowed: p == a), by the parameter of p along it.
bool exact_on_segment(const Point2& a, const Point2& b, const Point2& p) {
  const Q A = q(a), B = q(b), P = q(p);
  const Q ab = sub(B, A), ap = sub(P, A);
  if (cross(ab, ap) != 0) return false;
  const mpq_class len = dot(ab, ab);
  if (len == 0) return ap.x == 0 && ap.y == 0;
  const mpq_class t = dot(ap, ab);  // the parameter times |ab|^2
  return t >= 0 && t <= len;
}

/// The closed segments ab and cd meet: solve a + s (b - a) = c + t (d - c) (Cramer) when they
/// are not parallel; else the collinear ones overlap when an end of one lies on the other.
bool exact_meet(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const Q A = q(a), B = q(b), C = q(c), D = q(d);
  const Q r = sub(B, A), s = sub(D, C), ac = sub(C, A);
  const mpq_class den = cross(r, s);
  if (den != 0) {
    const mpq_class sp = cross(ac, s) / den, tp = cross(ac, r) / den;
    return sp >= 0 && sp <= 1 && tp >= 0 && tp <= 1;
  }
  return exact_on_segment(a, b, c) || exact_on_segment(a, b, d) || exact_on_segment(c, d, a) ||
         exact_on_segment(c, d, b);
}

/// The half of the plane a direction u != 0 points into: 0 for angles in [0, pi), 1 for
/// [pi, 2 pi).
int half(const Q& u) {
  return (u.y < 0 || (u.y == 0 && u.x < 0)) ? 1 : 0;
}
/// sign(ccw angle from u to w - ccw angle from u to v), each in [0, 2 pi) (u, v, w nonzero),
/// by (half, cross) in the frame where u has angle 0.
int compare_ccw(const Q& u, const Q& v, const Q& w) {
  // Turn the frame so that u is the direction of angle 0: rotate v and w by -angle(u) (the
  // rotation by the conjugate of u, which scales every length by |u|: angles are kept).
  const auto rot = [&](const Q& p) { return Q{p.x * u.x + p.y * u.y, p.y * u.x - p.x * u.y}; };
  const Q rv = rot(v), rw = rot(w);
  const int hv = half(rv), hw = half(rw);
  if (hv != hw) return hw < hv ? -1 : 1;
  const int c = sgn(cross(rv, rw));  // > 0: w after v
  return c > 0 ? 1 : c < 0 ? -1 : 0;
}

/// d strictly inside the interior angle at v of p -> v -> x (counter-clockwise from the ray
/// v->x to the ray v->p); tip: every direction but the ray v->x.
bool exact_inside_angle(const Point2& v, const Point2& p, const Point2& x, bool tip,
                        const Point2& d) {
  const Q V = q(v), X = sub(q(x), V), P = sub(q(p), V), D = sub(q(d), V);
  const bool on_x = cross(X, D) == 0 && dot(X, D) > 0;
  if (tip) return !on_x;
  if (on_x) return false;
  // The angle from x to d (not 0) is below the angle from x to p.
  return compare_ccw(X, P, D) < 0;
}

std::string text(const std::vector<Point2>& ps) {
  std::ostringstream s;
  s.precision(17);
  for (const Point2& p : ps) s << "(" << p.x << ", " << p.y << ") ";
  return s.str();
}

// ---- inputs --------------------------------------------------------------------------------

/// Points for the tests, by kind: 0 uniform in [-1, 1]^2; 1 on a 5 x 5 integer grid; 2 on a
/// 3 x 3 grid (coincident points often); 3 uniform times a tiny scale; 4 grid times a huge
/// scale.
struct Points {
  std::mt19937_64 rng;
  explicit Points(std::uint64_t seed) : rng(seed) {}
  Point2 operator()(int kind) {
    std::uniform_real_distribution<double> u(-1, 1);
    std::uniform_int_distribution<int> g5(0, 4), g3(0, 2);
    switch (kind) {
      case 0:
        return {u(rng), u(rng)};
      case 1:
        return {double(g5(rng)), double(g5(rng))};
      case 2:
        return {double(g3(rng)), double(g3(rng))};
      case 3:
        return {std::ldexp(u(rng), -1000), std::ldexp(u(rng), -1000)};
      default:
        return {std::ldexp(double(g5(rng)), 1000), std::ldexp(double(g5(rng)), 1000)};
    }
  }
  /// A point a few ulps off the line ab (or on it).
  Point2 near_line(const Point2& a, const Point2& b) {
    std::uniform_real_distribution<double> u(-1, 2);
    const double t = u(rng);
    Point2 c{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
    const int steps = static_cast<int>(rng() % 4);
    for (int s = 0; s < steps; ++s) c.x = std::nextafter(c.x, (rng() & 1) ? 2.0 : -2.0);
    return c;
  }
};

constexpr int kKinds = 5;

// ---- orientation ---------------------------------------------------------------------------

TEST(Predicates, OrientationIsTheExactSign) {
  Points pts(1);
  int zero = 0;
  for (int kind = 0; kind < kKinds; ++kind)
    for (int i = 0; i < 10000; ++i) {
      const Point2 a = pts(kind), b = pts(kind);
      const Point2 c = (i % 2 && kind == 0) ? pts.near_line(a, b) : pts(kind);
      const Sign want = exact_orient(a, b, c);
      zero += want == Sign::Zero;
      ASSERT_EQ(hodt::detail::orient(a, b, c), want) << text({a, b, c});
      ASSERT_EQ(hodt::orientation(a, b, c), want) << text({a, b, c});
      ASSERT_EQ(hodt::detail::flip(want), exact_orient(b, a, c));
    }
  EXPECT_GT(zero, 2500);  // the degenerate cases are exercised
}

// Products of huge or tiny coordinates overflow or underflow in doubles: the filter must not
// decide them.
TEST(Predicates, OrientationBeyondTheDoubleProducts) {
  std::mt19937_64 rng(2);
  std::uniform_int_distribution<int> g(-20, 20);
  for (const int e : {-1070, -1000, -600, 500, 900, 1000})
    for (int i = 0; i < 5000; ++i) {
      const auto P = [&] { return Point2{std::ldexp(g(rng), e), std::ldexp(g(rng), e)}; };
      const Point2 a = P(), b = P(), c = P();
      ASSERT_EQ(hodt::detail::orient(a, b, c), exact_orient(a, b, c))
          << e << " " << text({a, b, c});
    }
}

TEST(Predicates, OnSegmentIsExact) {
  Points pts(3);
  int on = 0;
  for (int kind = 0; kind < kKinds; ++kind)
    for (int i = 0; i < 10000; ++i) {
      const Point2 a = pts(kind), b = pts(kind);
      if (a.x == b.x && a.y == b.y) continue;  // a != b (the precondition)
      const Point2 p = kind == 0 ? pts.near_line(a, b) : pts(kind);
      const bool want = exact_on_segment(a, b, p);
      on += want;
      ASSERT_EQ(hodt::on_segment(a, b, p), want) << text({a, b, p});
    }
  EXPECT_GT(on, 1000);
}

// ---- segments ------------------------------------------------------------------------------

TEST(Predicates, ClosedSegmentsMeetExactly) {
  Points pts(4);
  int meet = 0, apart = 0;
  for (int kind = 0; kind < kKinds; ++kind)
    for (int i = 0; i < 10000; ++i) {
      const Point2 a = pts(kind), b = pts(kind);
      Point2 c = pts(kind), d = pts(kind);
      if (kind == 0 && i % 3 == 0) c = pts.near_line(a, b);  // touching, or nearly
      if (kind == 0 && i % 3 == 1) {
        c = pts.near_line(a, b);
        d = pts.near_line(a, b);  // nearly collinear overlaps
      }
      // Segments, not points (the precondition of on_segment, which decides the collinear ends).
      if ((a.x == b.x && a.y == b.y) || (c.x == d.x && c.y == d.y)) continue;
      const bool want = exact_meet(a, b, c, d);
      (want ? meet : apart)++;
      ASSERT_EQ(hodt::detail::closed_segments_meet(a, b, c, d), want) << text({a, b, c, d});
      ASSERT_EQ(hodt::detail::closed_segments_meet(c, d, b, a), want) << text({a, b, c, d});
    }
  EXPECT_GT(meet, 5000);
  EXPECT_GT(apart, 5000);
}

TEST(Predicates, SegmentsCrossExactly) {
  // Edges between distinct points (grids and random ones): with a common end, they cross when
  // collinear in the same direction from it (overlap); else when the closed segments meet.
  Points gen(5);
  int cross_count = 0, shared = 0;
  for (int round = 0; round < 40; ++round) {
    std::vector<Point2> pts;
    const int kind = round % kKinds;
    for (int i = 0; i < 10; ++i) {
      const Point2 p = gen(kind);
      bool dup = false;
      for (const Point2& o : pts) dup |= o.x == p.x && o.y == p.y;
      if (!dup) pts.push_back(p);
    }
    const int n = static_cast<int>(pts.size());
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b)
        for (int c = 0; c < n; ++c)
          for (int d = c + 1; d < n; ++d) {
            if (a == c && b == d) continue;
            const auto P = [&](int v) { return pts[static_cast<std::size_t>(v)]; };
            bool want;
            const bool common = a == c || a == d || b == c || b == d;
            if (common) {
              ++shared;
              const int m = (a == c || a == d) ? a : b;
              const int u = a == m ? b : a, w = c == m ? d : c;
              const Q U = sub(q(P(u)), q(P(m))), W = sub(q(P(w)), q(P(m)));
              want = cross(U, W) == 0 && dot(U, W) > 0;
            } else {
              want = exact_meet(P(a), P(b), P(c), P(d));
            }
            cross_count += want;
            ASSERT_EQ(hodt::detail::segments_cross(pts, {a, b}, {c, d}), want)
                << text({P(a), P(b), P(c), P(d)});
          }
  }
  EXPECT_GT(cross_count, 1000);
  EXPECT_GT(shared, 1000);
}

// ---- the interior angle at a boundary corner -----------------------------------------------

TEST(Predicates, InsideAngleIsExact) {
  Points pts(6);
  int inside = 0, outside = 0;
  for (int kind = 0; kind < kKinds; ++kind)
    for (int i = 0; i < 10000; ++i) {
      const Point2 v = pts(kind), p = pts(kind), x = pts(kind);
      Point2 d = pts(kind);
      if (kind == 0 && i % 2) d = pts.near_line(v, i % 4 == 1 ? x : p);  // on or near a side
      const auto same = [](const Point2& s, const Point2& t) { return s.x == t.x && s.y == t.y; };
      if (same(v, p) || same(v, x) || same(v, d)) continue;
      const bool tip = same(p, x);
      // p and x on the same ray from v (not the same point): not a corner of a boundary.
      if (!tip && exact_orient(v, x, p) == Sign::Zero && dot(sub(q(x), q(v)), sub(q(p), q(v))) > 0)
        continue;
      const bool want = exact_inside_angle(v, p, x, tip, d);
      (want ? inside : outside)++;
      ASSERT_EQ(hodt::detail::inside_angle(v, p, x, tip, d), want)
          << (tip ? "tip " : "") << text({v, p, x, d});
    }
  EXPECT_GT(inside, 5000);
  EXPECT_GT(outside, 5000);
}

}  // namespace
