// SPDX-License-Identifier: GPL-3.0-or-later
// Brute-force reference for optimal triangulations of point sets and of polygons with points
// and segments inside. See domain_brute_force.hpp.
//
// Method:
//  1. The input doubles become GMP rationals (exactly); the orientation of every ordered
//     triple is tabulated once. Everything below is decided from that table, from exact
//     in-circle tests, and from exact point-in-polygon tests (crossing number, with the
//     crossing abscissa computed as a rational).
//  2. Outer boundary, as directed edges u->v with the domain on the left: for a point set the
//     pairs (u, v) with every other point left of or on the line uv and no point on the closed
//     segment uv except u and v (the convex hull split at collinear points); for a polygon its
//     edges, counter-clockwise. Constraints: the outer edges and the interior segments.
//  3. Candidate triangles: every non-collinear triple, counter-clockwise, that is empty (no
//     other point in the closed triangle), none of whose sides properly crosses a constraint,
//     and (polygon) whose centroid is strictly inside the polygon. Why this is "inside the
//     domain and crossing no constraint": a constraint meeting the open triangle must cross
//     one of its sides properly (its endpoints are input points, not in the closed triangle
//     unless corners; no input point lies on a constraint's relative interior), so with no
//     proper crossing the open triangle misses the boundary and lies inside or outside as its
//     centroid does.
//  4. Enumeration by covering: the "open" directed edges are those whose left side must still
//     be covered (initially one outer edge). Take the last open edge u->v; every triangulation
//     has exactly one triangle on its left, so try every candidate (u, v, c) that overlaps no
//     chosen triangle (two empty triangles overlap iff they are equal, are on the same side of
//     a common edge, or have properly crossing sides), add it, mark its three directed edges
//     covered, and open the reverse of each of its edges that is not an outer edge and not
//     covered yet. Distinct choices give distinct triangle sets, and every triangulation is
//     reached (its triangle on the open edge is always a compatible candidate), so each is
//     listed exactly once. When nothing is open, the union of the chosen triangles has only
//     outer edges on its boundary, so it is the whole domain.
//  5. Self-checks of every triangulation found (std::logic_error when one fails): the exact
//     total area equals the domain's, every constraint is an edge, every point is a vertex,
//     and no triangulation is listed twice.
//  6. Orders: every other point against the circumcircle (exact in-circle determinant).
//     Optimum: every triangulation evaluated with the reference_measures() cost functions.

#include "reference/domain_brute_force.hpp"

#include <gmpxx.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <stdexcept>
#include <utility>

namespace hodt::reference {
namespace {

struct QP {
  mpq_class x, y;
};

QP to_q(const Point2& p) {
  return {mpq_class(p.x), mpq_class(p.y)};
}

int orientation(const QP& a, const QP& b, const QP& c) {
  const mpq_class d = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  return sgn(d);
}

// p on the closed segment [a, b].
bool on_segment(const QP& a, const QP& b, const QP& p) {
  if (orientation(a, b, p) != 0) return false;
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

// +1 when d is strictly inside the circle through a, b, c (not collinear), 0 on it, -1 outside.
int circle_side(const QP& a, const QP& b, const QP& c, const QP& d) {
  const mpq_class a1 = a.x - d.x, a2 = a.y - d.y, a3 = a1 * a1 + a2 * a2;
  const mpq_class b1 = b.x - d.x, b2 = b.y - d.y, b3 = b1 * b1 + b2 * b2;
  const mpq_class c1 = c.x - d.x, c2 = c.y - d.y, c3 = c1 * c1 + c2 * c2;
  // 3x3 determinant | a1 a2 a3 ; b1 b2 b3 ; c1 c2 c3 |, positive for d inside a ccw circle.
  const mpq_class det =
      a1 * (b2 * c3 - b3 * c2) - a2 * (b1 * c3 - b3 * c1) + a3 * (b1 * c2 - b2 * c1);
  return sgn(det) * orientation(a, b, c);
}

// +1 strictly inside the polygon, 0 on its boundary, -1 outside.
int in_polygon(const std::vector<QP>& poly, const QP& p) {
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i)
    if (on_segment(poly[i], poly[(i + 1) % n], p)) return 0;
  int crossings = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const QP& u = poly[i];
    const QP& v = poly[(i + 1) % n];
    if ((u.y > p.y) == (v.y > p.y)) continue;
    const mpq_class x = u.x + (p.y - u.y) * (v.x - u.x) / (v.y - u.y);
    if (x > p.x) ++crossings;
  }
  return crossings % 2 == 1 ? 1 : -1;
}

double identity_of(RefCombine c) {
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

double combine_with(RefCombine c, double acc, double v) {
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

bool near(double a, double b) {
  if (a == b) return true;  // also equal infinities
  return std::fabs(a - b) <= 1e-9 * std::max({1.0, std::fabs(a), std::fabs(b)});
}

std::array<int, 3> sorted3(int a, int b, int c) {
  std::array<int, 3> t{a, b, c};
  std::sort(t.begin(), t.end());
  return t;
}

}  // namespace

BruteDomain::BruteDomain(std::vector<Point2> points, std::vector<int> boundary,
                         std::vector<std::array<int, 2>> segments)
    : pts_(std::move(points)) {
  const int n = static_cast<int>(pts_.size());
  if (n < 3 || n > 12) throw std::invalid_argument("BruteDomain: need 3 <= n <= 12");
  auto uz = [](int i) { return static_cast<std::size_t>(i); };
  std::vector<QP> q;
  for (const auto& p : pts_) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y))
      throw std::invalid_argument("BruteDomain: coordinates must be finite");
    q.push_back(to_q(p));
  }
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b)
      if (q[uz(a)].x == q[uz(b)].x && q[uz(a)].y == q[uz(b)].y)
        throw std::invalid_argument("BruteDomain: repeated point");

  // 1. Orientation table.
  std::vector<signed char> ot(uz(n * n * n), 0);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      for (int c = 0; c < n; ++c)
        if (a != b && b != c && a != c)
          ot[uz((a * n + b) * n + c)] =
              static_cast<signed char>(orientation(q[uz(a)], q[uz(b)], q[uz(c)]));
  auto O = [&](int a, int b, int c) { return static_cast<int>(ot[uz((a * n + b) * n + c)]); };
  {
    bool any = false;
    for (int c = 2; c < n && !any; ++c) any = O(0, 1, c) != 0;
    if (!any) throw std::invalid_argument("BruteDomain: all points collinear");
  }
  // Some other point on the closed segment ab.
  auto blocked = [&](int a, int b) {
    for (int c = 0; c < n; ++c)
      if (c != a && c != b && O(a, b, c) == 0 && on_segment(q[uz(a)], q[uz(b)], q[uz(c)]))
        return true;
    return false;
  };
  // Relative interiors of ab and cd cross in one point (no endpoint involved).
  auto proper = [&](int a, int b, int c, int d) {
    if (a == c || a == d || b == c || b == d) return false;
    return O(a, b, c) * O(a, b, d) < 0 && O(c, d, a) * O(c, d, b) < 0;
  };

  // 2. Outer boundary and constraints.
  std::vector<char> outer(uz(n * n), 0);
  std::vector<std::array<int, 2>> constraints;
  std::vector<QP> polyq;  // polygon, counter-clockwise (empty for a point set)
  point_set_ = boundary.empty();
  if (point_set_) {
    if (!segments.empty()) throw std::invalid_argument("BruteDomain: segments need a boundary");
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b) {
        if (a == b) continue;
        bool ok = true, strict = false;
        for (int c = 0; c < n && ok; ++c) {
          if (c == a || c == b) continue;
          const int o = O(a, b, c);
          if (o < 0) ok = false;
          if (o > 0) strict = true;
        }
        if (ok && strict && !blocked(a, b)) outer_.push_back({a, b});
      }
    // The hull edges must form one cycle through each hull point once.
    std::vector<int> next(uz(n), -1);
    for (const auto& e : outer_) {
      if (next[uz(e[0])] != -1)
        throw std::logic_error("BruteDomain: hull vertex with two out-edges");
      next[uz(e[0])] = e[1];
    }
    std::size_t len = 0;
    int v = outer_.at(0)[0];
    do {
      v = next[uz(v)];
      if (v < 0 || ++len > outer_.size())
        throw std::logic_error("BruteDomain: hull is not a cycle");
    } while (v != outer_[0][0]);
    if (len != outer_.size()) throw std::logic_error("BruteDomain: hull is not one cycle");
  } else {
    const int h = static_cast<int>(boundary.size());
    if (h < 3) throw std::invalid_argument("BruteDomain: boundary needs 3 vertices");
    std::vector<char> on_b(uz(n), 0);
    for (int v : boundary) {
      if (v < 0 || v >= n || on_b[uz(v)])
        throw std::invalid_argument("BruteDomain: bad boundary index");
      on_b[uz(v)] = 1;
    }
    mpq_class area2 = 0;
    for (int i = 0; i < h; ++i) {
      const QP& u = q[uz(boundary[uz(i)])];
      const QP& w = q[uz(boundary[uz((i + 1) % h)])];
      area2 += u.x * w.y - u.y * w.x;
    }
    if (sgn(area2) == 0) throw std::invalid_argument("BruteDomain: boundary of zero area");
    if (sgn(area2) < 0) std::reverse(boundary.begin(), boundary.end());
    for (int i = 0; i < h; ++i) {
      const int a = boundary[uz(i)], b = boundary[uz((i + 1) % h)];
      if (blocked(a, b)) throw std::invalid_argument("BruteDomain: a point on a boundary edge");
      outer_.push_back({a, b});
      polyq.push_back(q[uz(a)]);
    }
    for (int i = 0; i < h; ++i)
      for (int j = i + 2; j < h; ++j) {
        if (i == 0 && j == h - 1) continue;
        const auto& e = outer_[uz(i)];
        const auto& f = outer_[uz(j)];
        if (exact_segments_meet(pts_[uz(e[0])], pts_[uz(e[1])], pts_[uz(f[0])], pts_[uz(f[1])]))
          throw std::invalid_argument("BruteDomain: boundary is not simple");
      }
    for (int v = 0; v < n; ++v)
      if (!on_b[uz(v)] && in_polygon(polyq, q[uz(v)]) != 1)
        throw std::invalid_argument("BruteDomain: a point not strictly inside the polygon");
    for (const auto& s : segments) {
      if (s[0] < 0 || s[0] >= n || s[1] < 0 || s[1] >= n || s[0] == s[1])
        throw std::invalid_argument("BruteDomain: bad segment");
      if (blocked(s[0], s[1])) throw std::invalid_argument("BruteDomain: a point on a segment");
      for (const auto& e : outer_)
        if (proper(s[0], s[1], e[0], e[1]))
          throw std::invalid_argument("BruteDomain: segment crosses boundary");
      for (const auto& t : segments)
        if (proper(s[0], s[1], t[0], t[1]))
          throw std::invalid_argument("BruteDomain: segments cross");
      const QP mid{(q[uz(s[0])].x + q[uz(s[1])].x) / 2, (q[uz(s[0])].y + q[uz(s[1])].y) / 2};
      if (in_polygon(polyq, mid) != 1) throw std::invalid_argument("BruteDomain: segment outside");
    }
  }
  for (const auto& e : outer_) {
    outer[uz(e[0] * n + e[1])] = 1;
    constraints.push_back(e);
  }
  for (const auto& s : segments) constraints.push_back(s);
  mpq_class domain_area2 = 0;
  for (const auto& e : outer_)
    domain_area2 += q[uz(e[0])].x * q[uz(e[1])].y - q[uz(e[0])].y * q[uz(e[1])].x;

  // 3. Candidate triangles.
  std::vector<mpq_class> cand_area2;
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b)
      for (int c = b + 1; c < n; ++c) {
        const int o = O(a, b, c);
        if (o == 0) continue;
        const int t[3] = {a, o > 0 ? b : c, o > 0 ? c : b};  // counter-clockwise
        bool ok = true;
        for (int d = 0; d < n && ok; ++d) {
          if (d == a || d == b || d == c) continue;
          if (O(t[0], t[1], d) >= 0 && O(t[1], t[2], d) >= 0 && O(t[2], t[0], d) >= 0) ok = false;
        }
        for (int i = 0; i < 3 && ok; ++i)
          for (const auto& s : constraints)
            if (proper(t[i], t[(i + 1) % 3], s[0], s[1])) ok = false;
        if (!ok) continue;
        if (!point_set_) {
          const QP g{(q[uz(a)].x + q[uz(b)].x + q[uz(c)].x) / 3,
                     (q[uz(a)].y + q[uz(b)].y + q[uz(c)].y) / 3};
          const int side = in_polygon(polyq, g);
          if (side == 0)
            throw std::logic_error("BruteDomain: centroid of a candidate on the boundary");
          if (side < 0) continue;
        }
        RefTriangle r{};
        r.a = t[0];
        r.b = t[1];
        r.c = t[2];
        r.empty = true;
        r.order = 0;
        for (int d = 0; d < n; ++d)
          if (d != a && d != b && d != c && circle_side(q[uz(a)], q[uz(b)], q[uz(c)], q[uz(d)]) > 0)
            ++r.order;
        for (int i = 0; i < 3; ++i) {
          const int u = t[i], v = t[(i + 1) % 3];
          r.boundary_edge[i] = outer[uz(u * n + v)] != 0;
          if (outer[uz(v * n + u)])
            throw std::logic_error("BruteDomain: candidate outside the domain");
        }
        cand_.push_back(r);
        const QP& p0 = q[uz(t[0])];
        const QP& p1 = q[uz(t[1])];
        const QP& p2 = q[uz(t[2])];
        cand_area2.push_back((p1.x - p0.x) * (p2.y - p0.y) - (p1.y - p0.y) * (p2.x - p0.x));
      }
  const std::size_t T = cand_.size();
  auto corners = [&](std::size_t i) {
    return std::array<int, 3>{cand_[i].a, cand_[i].b, cand_[i].c};
  };
  // Conflicts: equal, same side of a common directed edge, or properly crossing sides.
  std::vector<char> conflict(T * T, 0);
  for (std::size_t i = 0; i < T; ++i)
    for (std::size_t j = 0; j < T; ++j) {
      if (i == j) {
        conflict[i * T + j] = 1;
        continue;
      }
      const auto s = corners(i), t = corners(j);
      bool c = false;
      for (int x = 0; x < 3 && !c; ++x)
        for (int y = 0; y < 3 && !c; ++y) {
          const int a = s[uz(x)], b = s[uz((x + 1) % 3)], u = t[uz(y)], v = t[uz((y + 1) % 3)];
          if (a == u && b == v) c = true;
          if (proper(a, b, u, v)) c = true;
        }
      conflict[i * T + j] = c;
    }
  std::map<std::pair<int, int>, std::vector<std::size_t>> by_edge;  // left of u->v
  for (std::size_t i = 0; i < T; ++i) {
    const auto s = corners(i);
    for (int x = 0; x < 3; ++x) by_edge[{s[uz(x)], s[uz((x + 1) % 3)]}].push_back(i);
  }

  // 4. Enumeration.
  std::map<std::vector<std::array<int, 3>>, std::size_t> seen;
  std::vector<std::vector<std::size_t>> found;
  std::vector<std::size_t> chosen;
  std::function<void(std::vector<std::pair<int, int>>, std::vector<char>)> step =
      [&](std::vector<std::pair<int, int>> open, std::vector<char> covered) {
        if (open.empty()) {
          found.push_back(chosen);
          return;
        }
        const auto e = open.back();
        const auto it = by_edge.find(e);
        if (it == by_edge.end()) return;
        for (std::size_t t : it->second) {
          bool ok = true;
          for (std::size_t c : chosen)
            if (conflict[t * T + c]) {
              ok = false;
              break;
            }
          if (!ok) continue;
          auto open2 = open;
          auto covered2 = covered;
          const auto s = corners(t);
          for (int x = 0; x < 3; ++x) {
            const int u = s[uz(x)], v = s[uz((x + 1) % 3)];
            if (covered2[uz(u * n + v)]) throw std::logic_error("BruteDomain: edge covered twice");
            covered2[uz(u * n + v)] = 1;
            open2.erase(std::remove(open2.begin(), open2.end(), std::make_pair(u, v)), open2.end());
            if (!outer[uz(u * n + v)] && !covered2[uz(v * n + u)] &&
                std::find(open2.begin(), open2.end(), std::make_pair(v, u)) == open2.end())
              open2.emplace_back(v, u);
          }
          chosen.push_back(t);
          step(std::move(open2), std::move(covered2));
          chosen.pop_back();
        }
      };
  step({{outer_[0][0], outer_[0][1]}}, std::vector<char>(uz(n * n), 0));
  if (found.empty()) throw std::invalid_argument("BruteDomain: no triangulation");

  // 5. Self-checks and results.
  lowest_order_ = std::numeric_limits<int>::max();
  for (const auto& f : found) {
    mpq_class area2 = 0;
    std::vector<char> used(uz(n), 0), edge(uz(n * n), 0);
    std::vector<RefTriangle> tri;
    std::vector<std::array<int, 3>> key;
    int mo = 0;
    for (std::size_t t : f) {
      area2 += cand_area2[t];
      const auto s = corners(t);
      for (int x = 0; x < 3; ++x) {
        const int u = s[uz(x)], v = s[uz((x + 1) % 3)];
        used[uz(u)] = 1;
        edge[uz(u * n + v)] = edge[uz(v * n + u)] = 1;
      }
      tri.push_back(cand_[t]);
      key.push_back(sorted3(s[0], s[1], s[2]));
      mo = std::max(mo, cand_[t].order);
    }
    if (area2 != domain_area2)
      throw std::logic_error("BruteDomain: triangles do not cover the domain");
    for (const auto& c : constraints)
      if (!edge[uz(c[0] * n + c[1])])
        throw std::logic_error("BruteDomain: a constraint is not an edge");
    for (int v = 0; v < n; ++v)
      if (!used[uz(v)]) throw std::logic_error("BruteDomain: a point is not a vertex");
    std::sort(key.begin(), key.end());
    if (!seen.emplace(key, tris_.size()).second)
      throw std::logic_error("BruteDomain: listed twice");
    tris_.push_back(std::move(tri));
    keys_.push_back(std::move(key));
    max_order_.push_back(mo);
    lowest_order_ = std::min(lowest_order_, mo);
  }
}

std::optional<std::size_t> BruteDomain::find(std::vector<std::array<int, 3>> triangles) const {
  for (auto& t : triangles) std::sort(t.begin(), t.end());
  std::sort(triangles.begin(), triangles.end());
  for (std::size_t i = 0; i < keys_.size(); ++i)
    if (keys_[i] == triangles) return i;
  return std::nullopt;
}

double BruteDomain::value(const RefMeasure& m, const std::vector<RefTriangle>& t) const {
  double v = identity_of(m.combine);
  for (const auto& x : t) v = combine_with(m.combine, v, m.cost(pts_, x));
  return v;
}

DomainOptimum BruteDomain::optimum(const RefMeasure& m, std::optional<int> k) const {
  DomainOptimum r;
  r.lowest_order = lowest_order_;
  std::map<std::array<int, 3>, double> cost;
  std::vector<double> vals(tris_.size(), 0);
  for (std::size_t i = 0; i < tris_.size(); ++i) {
    if (k && max_order_[i] > *k) continue;
    double v = identity_of(m.combine);
    for (const auto& x : tris_[i]) {
      const auto key = sorted3(x.a, x.b, x.c);
      auto it = cost.find(key);
      if (it == cost.end()) it = cost.emplace(key, m.cost(pts_, x)).first;
      v = combine_with(m.combine, v, it->second);
    }
    vals[i] = v;
    ++r.order_k_count;
    if (!r.found || (m.maximise ? v > r.value : v < r.value)) {
      r.found = true;
      r.value = v;
      r.triangulation = tris_[i];
    }
  }
  if (r.found)
    for (std::size_t i = 0; i < tris_.size(); ++i)
      if ((!k || max_order_[i] <= *k) && near(vals[i], r.value)) ++r.optimal_count;
  return r;
}

int exact_point_in_polygon(const std::vector<Point2>& poly, const Point2& p) {
  std::vector<QP> q;
  for (const auto& v : poly) q.push_back(to_q(v));
  return in_polygon(q, to_q(p));
}

bool exact_on_segment(const Point2& a, const Point2& b, const Point2& p) {
  return on_segment(to_q(a), to_q(b), to_q(p));
}

bool exact_segments_meet(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const QP A = to_q(a), B = to_q(b), C = to_q(c), D = to_q(d);
  const int o1 = orientation(A, B, C), o2 = orientation(A, B, D);
  const int o3 = orientation(C, D, A), o4 = orientation(C, D, B);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return on_segment(A, B, C) || on_segment(A, B, D) || on_segment(C, D, A) || on_segment(C, D, B);
}

std::string domain_as_code(const std::vector<Point2>& points, const std::vector<int>& boundary,
                           const std::vector<std::array<int, 2>>& segments) {
  std::string s = "points {";
  char buf[96];
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%s{%a, %a}", i ? ", " : "", points[i].x, points[i].y);
    s += buf;
  }
  s += "}";
  if (!boundary.empty()) {
    s += ", boundary {";
    for (std::size_t i = 0; i < boundary.size(); ++i)
      s += (i ? ", " : "") + std::to_string(boundary[i]);
    s += "}";
  }
  if (!segments.empty()) {
    s += ", segments {";
    for (std::size_t i = 0; i < segments.size(); ++i)
      s += std::string(i ? ", " : "") + "{" + std::to_string(segments[i][0]) + ", " +
           std::to_string(segments[i][1]) + "}";
    s += "}";
  }
  return s;
}

}  // namespace hodt::reference
