// SPDX-License-Identifier: GPL-3.0-or-later
// Brute-force reference for optimal polygon triangulations. See polygon_brute_force.hpp.
//
// Method:
//  1. The input doubles become GMP rationals (exactly). A pair (a, b) of non-adjacent vertices
//     is a diagonal when no other vertex lies on the closed segment ab, no polygon edge that
//     shares no endpoint with ab meets the closed segment, and the midpoint of ab is strictly
//     inside the polygon (crossing number of a horizontal ray, exact).
//  2. A triple i < q < j is a candidate triangle of the sub-polygon p_i..p_j when it is
//     counter-clockwise (non-degenerate), its three sides are edges or diagonals, no other
//     vertex lies in the closed triangle, and its centroid is strictly inside the polygon.
//     (With sides that cross no boundary and no vertex in it, the open triangle holds no
//     boundary point, so it is inside or outside the polygon as its centroid is.)
//  3. All triangulations of p_i..p_j: for each candidate (i, q, j), every triangulation of
//     p_i..p_q combined with every triangulation of p_q..p_j (memoised per (i, j)).
//  4. Orders: every vertex against every circumcircle, exact in-circle determinant.
//  5. Optimum: every triangulation evaluated (costs computed once per triangle and measure).

#include "reference/polygon_brute_force.hpp"

#include <gmpxx.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <stdexcept>

namespace hodt::reference {
namespace {

struct Q2 {
  mpq_class x, y;
};

int orient(const Q2& a, const Q2& b, const Q2& c) {
  const mpq_class d = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  return sgn(d);
}

// p on the closed segment [a, b] (a != b).
bool on_closed_segment(const Q2& a, const Q2& b, const Q2& p) {
  if (orient(a, b, p) != 0) return false;
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

// Closed segments [a, b] and [c, d] have a common point.
bool segments_meet(const Q2& a, const Q2& b, const Q2& c, const Q2& d) {
  const int o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return on_closed_segment(a, b, c) || on_closed_segment(a, b, d) || on_closed_segment(c, d, a) ||
         on_closed_segment(c, d, b);
}

// +1 strictly inside the circle through a, b, c (not collinear), 0 on it, -1 outside.
int in_circle(const Q2& a, const Q2& b, const Q2& c, const Q2& d) {
  const mpq_class ax = a.x - d.x, ay = a.y - d.y, bx = b.x - d.x, by = b.y - d.y, cx = c.x - d.x,
                  cy = c.y - d.y;
  const mpq_class det = (ax * ax + ay * ay) * (bx * cy - by * cx) -
                        (bx * bx + by * by) * (ax * cy - ay * cx) +
                        (cx * cx + cy * cy) * (ax * by - ay * bx);
  return sgn(det) * orient(a, b, c);
}

// p strictly inside the polygon (p on no edge: the caller guarantees it).
bool strictly_inside(const std::vector<Q2>& poly, const Q2& p) {
  bool in = false;
  const std::size_t n = poly.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Q2& u = poly[i];
    const Q2& v = poly[j];
    if ((u.y > p.y) != (v.y > p.y)) {
      // x of the crossing with the horizontal line through p, compared with p.x: the crossing
      // is right of p when p is on the left of the upward-directed edge.
      const Q2& lo = u.y < v.y ? u : v;
      const Q2& hi = u.y < v.y ? v : u;
      if (orient(lo, hi, p) > 0) in = !in;
    }
  }
  return in;
}

double len(const Point2& p, const Point2& q) {
  return std::hypot(q.x - p.x, q.y - p.y);
}

struct Shape {
  double l[3];  // edge lengths: corner i to corner i + 1
  double area;
  double ang[3];  // degrees, at corner i
  double radius;
};

Shape shape(const std::vector<Point2>& pts, const RefTriangle& t) {
  const Point2 p[3] = {pts[static_cast<std::size_t>(t.a)], pts[static_cast<std::size_t>(t.b)],
                       pts[static_cast<std::size_t>(t.c)]};
  Shape s{};
  for (int i = 0; i < 3; ++i) s.l[i] = len(p[i], p[(i + 1) % 3]);
  const double cr = (p[1].x - p[0].x) * (p[2].y - p[0].y) - (p[1].y - p[0].y) * (p[2].x - p[0].x);
  s.area = std::fabs(cr) / 2;
  for (int i = 0; i < 3; ++i) {
    const Point2& o = p[i];
    const Point2& u = p[(i + 1) % 3];
    const Point2& v = p[(i + 2) % 3];
    const double ux = u.x - o.x, uy = u.y - o.y, vx = v.x - o.x, vy = v.y - o.y;
    s.ang[i] = std::atan2(std::fabs(ux * vy - uy * vx), ux * vx + uy * vy) * 57.29577951308232;
  }
  s.radius = s.l[0] * s.l[1] * s.l[2] / (4 * s.area);
  return s;
}

double max3(const double* v) {
  return std::max(v[0], std::max(v[1], v[2]));
}
double min3(const double* v) {
  return std::min(v[0], std::min(v[1], v[2]));
}

std::vector<RefMeasure> make_measures() {
  using P = const std::vector<Point2>&;
  using T = const RefTriangle&;
  std::vector<RefMeasure> m;
  m.push_back({"min-weight", RefCombine::Sum, false, [](P p, T t) {
                 const Shape s = shape(p, t);
                 double w = 0;
                 for (int i = 0; i < 3; ++i) w += t.boundary_edge[i] ? s.l[i] : s.l[i] / 2;
                 return w;
               }});
  m.push_back(
      {"min-max-edge", RefCombine::Max, false, [](P p, T t) { return max3(shape(p, t).l); }});
  m.push_back(
      {"max-min-edge", RefCombine::Min, true, [](P p, T t) { return min3(shape(p, t).l); }});
  m.push_back(
      {"max-min-angle", RefCombine::Min, true, [](P p, T t) { return min3(shape(p, t).ang); }});
  m.push_back(
      {"min-max-angle", RefCombine::Max, false, [](P p, T t) { return max3(shape(p, t).ang); }});
  m.push_back({"min-max-area", RefCombine::Max, false, [](P p, T t) { return shape(p, t).area; }});
  m.push_back({"max-min-area", RefCombine::Min, true, [](P p, T t) { return shape(p, t).area; }});
  m.push_back({"min-max-circumradius", RefCombine::Max, false,
               [](P p, T t) { return shape(p, t).radius; }});
  m.push_back(
      {"max-min-circumradius", RefCombine::Min, true, [](P p, T t) { return shape(p, t).radius; }});
  m.push_back({"min-max-radius-edge", RefCombine::Max, false, [](P p, T t) {
                 const Shape s = shape(p, t);
                 return s.radius / min3(s.l);
               }});
  m.push_back({"min-max-order", RefCombine::Max, false,
               [](P, T t) { return static_cast<double>(t.order); }});
  return m;
}

double combine(RefCombine c, double acc, double v) {
  switch (c) {
    case RefCombine::Sum:
      return acc + v;
    case RefCombine::Max:
      return std::max(acc, v);
    case RefCombine::Min:
      return std::min(acc, v);
  }
  return acc;
}

double identity(RefCombine c) {
  switch (c) {
    case RefCombine::Sum:
      return 0;
    case RefCombine::Max:
      return -std::numeric_limits<double>::infinity();
    case RefCombine::Min:
      return std::numeric_limits<double>::infinity();
  }
  return 0;
}

}  // namespace

const std::vector<RefMeasure>& reference_measures() {
  static const std::vector<RefMeasure> all = make_measures();
  return all;
}

const RefMeasure& reference_measure(const std::string& name) {
  for (const auto& m : reference_measures())
    if (m.name == name) return m;
  throw std::invalid_argument("unknown reference measure " + name);
}

BrutePolygon::BrutePolygon(std::vector<Point2> polygon) : pts_(std::move(polygon)) {
  const int n = static_cast<int>(pts_.size());
  if (n < 3 || n > 13) throw std::invalid_argument("BrutePolygon: need 3 <= n <= 13");
  std::vector<Q2> q(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(pts_[static_cast<std::size_t>(i)].x) ||
        !std::isfinite(pts_[static_cast<std::size_t>(i)].y))
      throw std::invalid_argument("BrutePolygon: coordinates must be finite");
    q[static_cast<std::size_t>(i)] = {mpq_class(pts_[static_cast<std::size_t>(i)].x),
                                      mpq_class(pts_[static_cast<std::size_t>(i)].y)};
  }
  // Orientation: work on a counter-clockwise index order ord (ord[r] = input index).
  mpq_class area2 = 0;
  for (int i = 0; i < n; ++i) {
    const Q2& u = q[static_cast<std::size_t>(i)];
    const Q2& v = q[static_cast<std::size_t>((i + 1) % n)];
    area2 += u.x * v.y - u.y * v.x;
  }
  if (sgn(area2) == 0) throw std::invalid_argument("BrutePolygon: zero area");
  std::vector<int> ord(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) ord[static_cast<std::size_t>(i)] = sgn(area2) > 0 ? i : n - 1 - i;
  std::vector<Q2> cq(static_cast<std::size_t>(n));
  for (int r = 0; r < n; ++r)
    cq[static_cast<std::size_t>(r)] = q[static_cast<std::size_t>(ord[static_cast<std::size_t>(r)])];
  auto at = [&](int r) -> const Q2& { return cq[static_cast<std::size_t>(r)]; };
  auto adjacent = [&](int a, int b) { return (a + 1) % n == b || (b + 1) % n == a; };

  // 1. Edges and diagonals (in ccw ranks).
  std::vector<char> dg(static_cast<std::size_t>(n * n), 0);
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      bool ok;
      if (adjacent(a, b)) {
        ok = true;
      } else {
        ok = true;
        for (int v = 0; v < n && ok; ++v)
          if (v != a && v != b && on_closed_segment(at(a), at(b), at(v))) ok = false;
        for (int e = 0; e < n && ok; ++e) {
          const int f = (e + 1) % n;
          if (e == a || e == b || f == a || f == b) continue;
          if (segments_meet(at(a), at(b), at(e), at(f))) ok = false;
        }
        if (ok) {
          const Q2 mid{(at(a).x + at(b).x) / 2, (at(a).y + at(b).y) / 2};
          ok = strictly_inside(cq, mid);
        }
      }
      dg[static_cast<std::size_t>(a * n + b)] = dg[static_cast<std::size_t>(b * n + a)] = ok;
    }
  auto ed = [&](int a, int b) { return dg[static_cast<std::size_t>(a * n + b)] != 0; };

  // 2. Candidate triangles (i < q < j in ranks), with order and emptiness.
  struct Cand {
    bool ok = false;
    RefTriangle t{};
  };
  std::vector<Cand> cand(static_cast<std::size_t>(n * n * n));
  auto cidx = [&](int i, int m, int j) { return static_cast<std::size_t>((i * n + m) * n + j); };
  for (int i = 0; i < n; ++i)
    for (int m = i + 1; m < n; ++m)
      for (int j = m + 1; j < n; ++j) {
        if (!ed(i, m) || !ed(m, j) || !ed(i, j)) continue;
        if (orient(at(i), at(m), at(j)) <= 0) continue;
        bool empty = true;
        int order = 0;
        for (int v = 0; v < n; ++v) {
          if (v == i || v == m || v == j) continue;
          if (orient(at(i), at(m), at(v)) >= 0 && orient(at(m), at(j), at(v)) >= 0 &&
              orient(at(j), at(i), at(v)) >= 0)
            empty = false;
          if (in_circle(at(i), at(m), at(j), at(v)) > 0) ++order;
        }
        if (!empty) continue;
        const Q2 g{(at(i).x + at(m).x + at(j).x) / 3, (at(i).y + at(m).y + at(j).y) / 3};
        if (!strictly_inside(cq, g)) continue;
        Cand& c = cand[cidx(i, m, j)];
        c.ok = true;
        // Input indices; counter-clockwise in the plane.
        c.t.a = ord[static_cast<std::size_t>(i)];
        c.t.b = ord[static_cast<std::size_t>(m)];
        c.t.c = ord[static_cast<std::size_t>(j)];
        c.t.order = order;
        c.t.empty = empty;
        c.t.boundary_edge[0] = adjacent(i, m);
        c.t.boundary_edge[1] = adjacent(m, j);
        c.t.boundary_edge[2] = adjacent(j, i);
      }

  // 3. Enumeration, memoised on (i, j).
  std::map<std::pair<int, int>, std::vector<std::vector<RefTriangle>>> memo;
  std::function<const std::vector<std::vector<RefTriangle>>&(int, int)> all =
      [&](int i, int j) -> const std::vector<std::vector<RefTriangle>>& {
    auto key = std::make_pair(i, j);
    auto it = memo.find(key);
    if (it != memo.end()) return it->second;
    std::vector<std::vector<RefTriangle>> res;
    if (j == i + 1) {
      res.emplace_back();
    } else {
      for (int m = i + 1; m < j; ++m) {
        const Cand& c = cand[cidx(i, m, j)];
        if (!c.ok) continue;
        const auto& left = all(i, m);
        const auto& right = all(m, j);
        for (const auto& l : left)
          for (const auto& r : right) {
            std::vector<RefTriangle> t;
            t.reserve(l.size() + r.size() + 1);
            t.push_back(c.t);
            t.insert(t.end(), l.begin(), l.end());
            t.insert(t.end(), r.begin(), r.end());
            res.push_back(std::move(t));
          }
      }
    }
    return memo.emplace(key, std::move(res)).first->second;
  };
  tris_ = all(0, n - 1);
  if (tris_.empty()) throw std::invalid_argument("BrutePolygon: no triangulation (not simple?)");

  diag_.assign(static_cast<std::size_t>(n * n), 0);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      diag_[static_cast<std::size_t>(ord[static_cast<std::size_t>(a)] * n +
                                     ord[static_cast<std::size_t>(b)])] =
          dg[static_cast<std::size_t>(a * n + b)];
  lowest_order_ = std::numeric_limits<int>::max();
  max_order_.reserve(tris_.size());
  for (const auto& t : tris_) {
    int mo = 0;
    for (const auto& x : t) mo = std::max(mo, x.order);
    max_order_.push_back(mo);
    lowest_order_ = std::min(lowest_order_, mo);
  }
}

bool BrutePolygon::is_edge_or_diagonal(int a, int b) const {
  const int n = static_cast<int>(pts_.size());
  return a != b && diag_[static_cast<std::size_t>(a * n + b)] != 0;
}

double BrutePolygon::value(const RefMeasure& m, const std::vector<RefTriangle>& t) const {
  double v = identity(m.combine);
  for (const auto& x : t) v = combine(m.combine, v, m.cost(pts_, x));
  return v;
}

BruteResult BrutePolygon::optimum(const RefMeasure& m, std::optional<int> k) const {
  BruteResult r;
  r.lowest_order = lowest_order_;
  // Costs once per distinct triangle (keyed by its sorted corners).
  std::map<std::array<int, 3>, double> cost;
  for (std::size_t i = 0; i < tris_.size(); ++i) {
    if (k && max_order_[i] > *k) continue;
    double v = identity(m.combine);
    for (const auto& x : tris_[i]) {
      std::array<int, 3> key{x.a, x.b, x.c};
      std::sort(key.begin(), key.end());
      auto it = cost.find(key);
      if (it == cost.end()) it = cost.emplace(key, m.cost(pts_, x)).first;
      v = combine(m.combine, v, it->second);
    }
    if (!r.found || (m.maximise ? v > r.value : v < r.value)) {
      r.found = true;
      r.value = v;
      r.triangulation = tris_[i];
    }
  }
  return r;
}

std::string polygon_as_code(const std::vector<Point2>& polygon) {
  std::string s = "{";
  char buf[96];
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%s{%a, %a}", i ? ", " : "", polygon[i].x, polygon[i].y);
    s += buf;
  }
  return s + "}";
}

}  // namespace hodt::reference
