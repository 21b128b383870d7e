// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The internal order of the points: CGAL's Hilbert order (in parallel), and the power-of-two
// scaling to unit size. Included by build_full.cpp only.
#include <CGAL/algorithm.h>
#include <tbb/parallel_invoke.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "hodt/predicates.hpp"

namespace hodt::detail {
namespace {

// CGAL::hilbert_sort's order (median policy: its shuffle, then the same median splits with
// std::nth_element), on (point, index) records instead of indices into the points, so that a
// comparison reads no other array, and with the quarters of a large range sorted in parallel.
// The splits depend on the comparisons only, so the order is CGAL's for every thread count.
struct HilbertItem {
  double x, y;
  int i;
};
template <int X, bool Up>
struct HilbertLess {  // CGAL's Hilbert_cmp_2<K, X, Up>
  bool operator()(const HilbertItem& p, const HilbertItem& q) const {
    const double a = X == 0 ? p.x : p.y, b = X == 0 ? q.x : q.y;
    return Up ? b < a : a < b;
  }
};
template <int X, bool Up>
HilbertItem* hilbert_split(HilbertItem* begin, HilbertItem* end) {
  HilbertItem* middle = begin + (end - begin) / 2;
  std::nth_element(begin, middle, end, HilbertLess<X, Up>());
  return middle;
}
template <int X, bool UpX, bool UpY>
void hilbert_recurse(HilbertItem* m0, HilbertItem* m4) {
  constexpr int Y = 1 - X;
  if (m4 - m0 <= 1) return;
  HilbertItem* const m2 = hilbert_split<X, UpX>(m0, m4);
  HilbertItem *m1, *m3;
  if (m4 - m0 > 8192) {  // below, tasks cost more than they save
    tbb::parallel_invoke([&] { m1 = hilbert_split<Y, UpY>(m0, m2); },
                         [&] { m3 = hilbert_split<Y, !UpY>(m2, m4); });
    tbb::parallel_invoke([&] { hilbert_recurse<Y, UpY, UpX>(m0, m1); },
                         [&] { hilbert_recurse<X, UpX, UpY>(m1, m2); },
                         [&] { hilbert_recurse<X, UpX, UpY>(m2, m3); },
                         [&] { hilbert_recurse<Y, !UpY, !UpX>(m3, m4); });
    return;
  }
  m1 = hilbert_split<Y, UpY>(m0, m2);
  m3 = hilbert_split<Y, !UpY>(m2, m4);
  hilbert_recurse<Y, UpY, UpX>(m0, m1);
  hilbert_recurse<X, UpX, UpY>(m1, m2);
  hilbert_recurse<X, UpX, UpY>(m2, m3);
  hilbert_recurse<Y, !UpY, !UpX>(m3, m4);
}
void hilbert_sort(std::vector<HilbertItem>& items) {
  CGAL::cpp98::random_shuffle(items.begin(), items.end());  // CGAL::hilbert_sort's first step
  hilbert_recurse<0, false, false>(items.data(), items.data() + items.size());
}

// A power of two that brings the largest coordinate to [1, 2), or 1 when that would not be
// exact for every coordinate (one would become subnormal). Orientation and circle tests are
// invariant under such a scaling, so the build decides everything on the scaled points (P, CP)
// and gets the same answers; the floating-point filters then meet no underflow or overflow on
// inputs of extreme scale (1e-160, 1e200), which would send nearly every decision to the exact
// predicates.
double unit_scale(const std::vector<Point2>& points) {
  double m = 0;
  for (const Point2& p : points) m = std::max({m, std::fabs(p.x), std::fabs(p.y)});
  if (!(m > 0) || !std::isfinite(m)) return 1.0;
  const int e = std::clamp(-std::ilogb(m), -1000, 1000);
  if (e == 0) return 1.0;
  const double s = std::ldexp(1.0, e), inv = std::ldexp(1.0, -e);
  for (const Point2& p : points)
    if ((p.x * s) * inv != p.x || (p.y * s) * inv != p.y) return 1.0;
  return s;
}

}  // namespace
}  // namespace hodt::detail
