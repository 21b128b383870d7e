// SPDX-License-Identifier: GPL-3.0-or-later
#include "reference/polygon_nd_reference.hpp"

#include <gmpxx.h>

#include <algorithm>
#include <limits>
#include <map>
#include <stdexcept>
#include <utility>

namespace hodt::reference {

namespace {

std::array<int, 2> key(int a, int b) {
  return {std::min(a, b), std::max(a, b)};
}

/// Twice the signed area of (a, b, c), exact.
mpq_class area2(const Point2& a, const Point2& b, const Point2& c) {
  const mpq_class ax(a.x), ay(a.y), bx(b.x), by(b.y), cx(c.x), cy(c.y);
  return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

const Point2& at(const std::vector<Point2>& pts, int i) {
  return pts[static_cast<std::size_t>(i)];
}

}  // namespace

std::vector<std::array<int, 2>> ref_edges(const RefTriangulation& t) {
  std::vector<std::array<int, 2>> e;
  for (const auto& x : t) {
    e.push_back(key(x.a, x.b));
    e.push_back(key(x.b, x.c));
    e.push_back(key(x.c, x.a));
  }
  std::sort(e.begin(), e.end());
  e.erase(std::unique(e.begin(), e.end()), e.end());
  return e;
}

std::vector<RefQuad> ref_interior_quads(const RefTriangulation& t) {
  // For every directed side u->v of a counter-clockwise triangle: the third corner (left of
  // u->v). An interior edge a-b has both a->b and b->a.
  std::map<std::pair<int, int>, int> left;
  for (const auto& x : t) {
    const int v[3] = {x.a, x.b, x.c};
    for (int i = 0; i < 3; ++i) {
      const auto ins = left.emplace(std::make_pair(v[i], v[(i + 1) % 3]), v[(i + 2) % 3]);
      if (!ins.second) throw std::logic_error("ref_interior_quads: directed side twice");
    }
  }
  std::vector<RefQuad> q;
  for (const auto& [uv, c] : left) {
    const auto [u, v] = uv;
    if (u > v) continue;
    const auto it = left.find({v, u});
    if (it == left.end()) continue;
    q.push_back({u, v, c, it->second});  // (u, v, c) ccw; (v, u, d) ccw
  }
  return q;
}

std::vector<int> ref_degrees(std::size_t n, const RefTriangulation& t) {
  std::vector<int> deg(n, 0);
  for (const auto& e : ref_edges(t)) {
    ++deg[static_cast<std::size_t>(e[0])];
    ++deg[static_cast<std::size_t>(e[1])];
  }
  return deg;
}

std::vector<int> ref_local_minima(const std::vector<double>& z, const RefTriangulation& t) {
  const std::size_t n = z.size();
  std::vector<char> has_neighbour(n, 0), minimum(n, 1);
  for (const auto& e : ref_edges(t)) {
    const auto u = static_cast<std::size_t>(e[0]), v = static_cast<std::size_t>(e[1]);
    has_neighbour[u] = has_neighbour[v] = 1;
    // u stays a minimum only if v is strictly higher, and vice versa.
    if (!(z[v] > z[u])) minimum[u] = 0;
    if (!(z[u] > z[v])) minimum[v] = 0;
  }
  std::vector<int> r;
  for (std::size_t i = 0; i < n; ++i)
    if (has_neighbour[i] && minimum[i]) r.push_back(static_cast<int>(i));
  return r;
}

int ref_max_degree(std::size_t n, const RefTriangulation& t) {
  const auto d = ref_degrees(n, t);
  return d.empty() ? 0 : *std::max_element(d.begin(), d.end());
}

double ref_max_area_ratio(const std::vector<Point2>& pts, const RefTriangulation& t) {
  mpq_class best = 1;
  for (const auto& q : ref_interior_quads(t)) {
    mpq_class s = area2(at(pts, q.a), at(pts, q.b), at(pts, q.c));
    mpq_class u = area2(at(pts, q.b), at(pts, q.a), at(pts, q.d));
    if (sgn(s) <= 0 || sgn(u) <= 0) throw std::logic_error("ref_max_area_ratio: bad quad");
    const mpq_class r = s > u ? mpq_class(s / u) : mpq_class(u / s);
    if (r > best) best = r;
  }
  return best.get_d();
}

bool ref_lifted_below(const std::vector<Point2>& pts, const std::vector<double>& z, int a, int b,
                      int c, int d) {
  const Point2 &pa = at(pts, a), &pb = at(pts, b), &pc = at(pts, c), &pd = at(pts, d);
  // d = la a + lb b + lc c with barycentric la = [d b c] / [a b c], lb = [a d c] / [a b c],
  // lc = [a b d] / [a b c]; the plane's height over d is la za + lb zb + lc zc.
  const mpq_class o = area2(pa, pb, pc);
  if (sgn(o) == 0) throw std::logic_error("ref_lifted_below: collinear a, b, c");
  const mpq_class la = area2(pd, pb, pc) / o, lb = area2(pa, pd, pc) / o,
                  lc = area2(pa, pb, pd) / o;
  const auto h = [&](int i) { return mpq_class(z[static_cast<std::size_t>(i)]); };
  const mpq_class plane = la * h(a) + lb * h(b) + lc * h(c);
  return h(d) < plane;
}

int ref_convex_edges(const std::vector<Point2>& pts, const std::vector<double>& z,
                     const RefTriangulation& t) {
  int n = 0;
  for (const auto& q : ref_interior_quads(t))
    if (ref_lifted_below(pts, z, q.a, q.b, q.c, q.d)) ++n;
  return n;
}

double ref_pair_value(const RefPairMeasure& m, const std::vector<Point2>& pts,
                      const std::vector<double>& z, const RefTriangulation& t) {
  const auto quads = ref_interior_quads(t);
  if (quads.empty()) return m.no_edge_value;
  double v = 0;
  bool first = true;
  for (const auto& q : quads) {
    const double c = m.cost(pts, z, q);
    if (first) {
      v = c;
      first = false;
    } else if (m.combine == RefPairCombine::Sum) {
      v += c;
    } else if (m.combine == RefPairCombine::Max) {
      v = std::max(v, c);
    } else {
      v = std::min(v, c);
    }
  }
  return v;
}

const std::vector<std::string>& ref_nd_names() {
  static const std::vector<std::string> names = {"min-max-degree", "min-local-minima",
                                                 "min-max-area-ratio", "max-convex-edges"};
  return names;
}

bool ref_nd_maximise(const std::string& name) {
  if (name == "max-convex-edges") return true;
  if (name == "min-max-degree" || name == "min-local-minima" || name == "min-max-area-ratio")
    return false;
  throw std::invalid_argument("unknown reference non-decomposable measure " + name);
}

double ref_nd_value(const std::string& name, const std::vector<Point2>& pts,
                    const std::vector<double>& z, const RefTriangulation& t) {
  if (name == "min-max-degree") return ref_max_degree(pts.size(), t);
  if (name == "min-local-minima") return static_cast<double>(ref_local_minima(z, t).size());
  if (name == "min-max-area-ratio") return ref_max_area_ratio(pts, t);
  if (name == "max-convex-edges") return ref_convex_edges(pts, z, t);
  throw std::invalid_argument("unknown reference non-decomposable measure " + name);
}

int ref_max_order(const RefTriangulation& t) {
  int m = 0;
  for (const auto& x : t) m = std::max(m, x.order);
  return m;
}

std::vector<double> ref_all_values(const BrutePolygon& brute,
                                   const std::function<double(const RefTriangulation&)>& value) {
  std::vector<double> v;
  v.reserve(brute.triangulations().size());
  for (const auto& t : brute.triangulations()) v.push_back(value(t));
  return v;
}

RefOptimum ref_optimum(const BrutePolygon& brute, const std::vector<double>& values, bool maximise,
                       std::optional<int> k) {
  RefOptimum r;
  r.lowest_order = brute.lowest_order();
  const auto& all = brute.triangulations();
  if (values.size() != all.size()) throw std::invalid_argument("ref_optimum: one value each");
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (k && ref_max_order(all[i]) > *k) continue;
    ++r.eligible;
    const double v = values[i];
    if (!r.found || (maximise ? v > r.value : v < r.value)) {
      r.found = true;
      r.value = v;
      r.best = i;
      r.optimal_count = 1;
    } else if (v == r.value) {
      ++r.optimal_count;
    }
  }
  return r;
}

bool ref_has_edge(const RefTriangulation& t, int a, int b) {
  for (const auto& x : t) {
    const int v[3] = {x.a, x.b, x.c};
    for (int i = 0; i < 3; ++i)
      if ((v[i] == a && v[(i + 1) % 3] == b) || (v[i] == b && v[(i + 1) % 3] == a)) return true;
  }
  return false;
}

RefCompletion ref_completion(const BrutePolygon& brute,
                             const std::vector<std::array<int, 2>>& pairs) {
  RefCompletion r;
  const auto& all = brute.triangulations();
  const int n = static_cast<int>(brute.size());
  // A pair is a diagonal iff it is an interior edge of some triangulation.
  std::vector<std::vector<RefQuad>> quads;
  quads.reserve(all.size());
  for (const auto& t : all) quads.push_back(ref_interior_quads(t));
  const auto interior = [&](std::size_t ti, const std::array<int, 2>& p) {
    const auto k = key(p[0], p[1]);
    for (const auto& q : quads[ti])
      if (key(q.a, q.b) == k) return true;
    return false;
  };
  std::vector<char> is_diag(pairs.size(), 0);
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const auto& p = pairs[i];
    const bool in_range = p[0] >= 0 && p[0] < n && p[1] >= 0 && p[1] < n && p[0] != p[1];
    for (std::size_t ti = 0; in_range && ti < all.size() && !is_diag[i]; ++ti)
      if (interior(ti, p)) is_diag[i] = 1;
    if (!is_diag[i]) r.not_diagonal.push_back(static_cast<int>(i));
  }
  for (std::size_t i = 0; i < pairs.size(); ++i)
    for (std::size_t j = i + 1; j < pairs.size(); ++j) {
      if (!is_diag[i] || !is_diag[j]) continue;
      bool together = false;
      for (std::size_t ti = 0; ti < all.size() && !together; ++ti)
        together = interior(ti, pairs[i]) && interior(ti, pairs[j]);
      if (!together) r.crossing.push_back({static_cast<int>(i), static_cast<int>(j)});
    }
  for (std::size_t ti = 0; ti < all.size(); ++ti) {
    bool ok = true;
    for (const auto& p : pairs)
      if (!interior(ti, p)) {
        ok = false;
        break;
      }
    if (!ok) continue;
    ++r.count;
    const int mo = ref_max_order(all[ti]);
    if (!r.found || mo < r.order) {
      r.found = true;
      r.order = mo;
      r.best = ti;
      r.optimal_count = 1;
    } else if (mo == r.order) {
      ++r.optimal_count;
    }
  }
  return r;
}

}  // namespace hodt::reference
