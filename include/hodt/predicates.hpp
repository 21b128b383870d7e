// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// \file predicates.hpp
/// Exact geometric predicates (CGAL's filtered kernel underneath). Every geometric decision in
/// hodt goes through these; no epsilon anywhere.

namespace hodt {

/// A point of the plane (input coordinates, never rounded).
struct Point2 {
  double x = 0;
  double y = 0;
  friend bool operator==(const Point2&, const Point2&) = default;
};

/// Sign of an exact determinant.
enum class Sign : int { Negative = -1, Zero = 0, Positive = 1 };

/// Orientation of (a, b, c): Positive when counter-clockwise (c left of a->b), Zero when
/// collinear, Negative when clockwise. Exact.
Sign orientation(const Point2& a, const Point2& b, const Point2& c);

/// Position of d against the circle through a, b, c, which must not be collinear:
/// Positive when d is strictly inside, Zero when on the circle, Negative when strictly outside.
/// (Independent of the orientation of a, b, c.) Exact.
Sign in_circle(const Point2& a, const Point2& b, const Point2& c, const Point2& d);

/// True when p lies on the closed segment [a, b] (a != b). Exact.
bool on_segment(const Point2& a, const Point2& b, const Point2& p);

/// Twice the signed area of (a, b, c) (positive when counter-clockwise) times 2^(2 e): the
/// exact value, rounded toward zero to a double (+-infinity above the largest double). The plain
/// floating-point formula is used where its error bound allows a relative error of at most
/// 2^-40; nearly collinear corners (where it loses every digit) and extreme scales (where its
/// products underflow or overflow) get the exact value. A scale 2^e (|e| <= 1000) that brings
/// the coordinate differences near 1 keeps the result representable at any input scale.
double twice_signed_area(const Point2& a, const Point2& b, const Point2& c, int e = 0);

}  // namespace hodt
