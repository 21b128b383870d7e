// SPDX-License-Identifier: GPL-3.0-or-later
// The decomposable measures of the command-line contract ("Measures"): each is a triangle cost,
// a combine operator and a sense (Silveira & van Kreveld, Section 3: value(T) = combine of
// mu(t) over the triangles t of T). measure_value recomputes a triangulation's value.
#include "hodt/measure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <numbers>

#include "detail/check_input.hpp"
#include "hodt/error.hpp"

namespace hodt {

namespace {

double dist(const Point2& p, const Point2& q) {
  return std::hypot(p.x - q.x, p.y - q.y);
}

/// Lengths of edge i (corner i to corner i + 1).
std::array<double, 3> edge_lengths(const TriangleView& t) {
  return {dist(t.p(0), t.p(1)), dist(t.p(1), t.p(2)), dist(t.p(2), t.p(0))};
}

double twice_area(const TriangleView& t) {
  return std::abs(twice_signed_area(t.p(0), t.p(1), t.p(2)));
}

// A power of two 2^e that brings the largest of the values to [1, 2) (1 when all are 0), so
// that the products below neither overflow nor underflow at extreme coordinate scales (1e200,
// 1e-160): lengths scale by 2^e, areas by 2^2e, angles and ratios not at all.
int unit_exponent(std::initializer_list<double> values) {
  double m = 0;
  for (double v : values) m = std::max(m, std::abs(v));
  return m > 0 && std::isfinite(m) ? std::clamp(-std::ilogb(m), -1000, 1000) : 0;
}

/// Interior angle at corner i in degrees (atan2 of cross and dot: accurate near 0 and 180; the
/// cross product is the triangle's doubled area, exact where the plain formula cancels).
double angle_deg(const TriangleView& t, int i) {
  const Point2 &o = t.p(i), &u = t.p((i + 1) % 3), &v = t.p((i + 2) % 3);
  const double ux = u.x - o.x, uy = u.y - o.y, vx = v.x - o.x, vy = v.y - o.y;
  const int e = unit_exponent({ux, uy, vx, vy});
  const double cross = std::abs(twice_signed_area(o, u, v, e));
  const double dot = std::ldexp(ux, e) * std::ldexp(vx, e) + std::ldexp(uy, e) * std::ldexp(vy, e);
  return std::atan2(cross, dot) * (180.0 / std::numbers::pi);
}

// The circumradius l0 l1 l2 / (2 * doubled area) times 2^e, for the triangle's edge lengths l
// and e = unit_exponent(l): computed at unit scale (see unit_exponent).
double circumradius_scaled(const TriangleView& t, const std::array<double, 3>& l, int e) {
  const double a = std::abs(twice_signed_area(t.p(0), t.p(1), t.p(2), e));
  return std::ldexp(l[0], e) * std::ldexp(l[1], e) * std::ldexp(l[2], e) / (2.0 * a);
}
double circumradius(const TriangleView& t) {
  const auto l = edge_lengths(t);
  const int e = unit_exponent({l[0], l[1], l[2]});
  return std::ldexp(circumradius_scaled(t, l, e), -e);
}
// The circumradius over the shortest edge: scale-free, so both at unit scale.
double radius_edge(const TriangleView& t) {
  const auto l = edge_lengths(t);
  const int e = unit_exponent({l[0], l[1], l[2]});
  return circumradius_scaled(t, l, e) / std::ldexp(std::min({l[0], l[1], l[2]}), e);
}

double min_angle(const TriangleView& t) {
  return std::min({angle_deg(t, 0), angle_deg(t, 1), angle_deg(t, 2)});
}
double max_angle(const TriangleView& t) {
  return std::max({angle_deg(t, 0), angle_deg(t, 1), angle_deg(t, 2)});
}

Measure make(const char* name, Combine c, Sense s, std::function<double(const TriangleView&)> f,
             bool needs_order = false) {
  Measure m;
  m.name = name;
  m.combine = c;
  m.sense = s;
  m.needs_order = needs_order;
  m.cost = std::move(f);
  return m;
}

const std::vector<Measure>& builtins() {
  static const std::vector<Measure> all = [] {
    std::vector<Measure> v;
    v.push_back(make("min-weight", Combine::Sum, Sense::Minimize, [](const TriangleView& t) {
      // Interior edges are shared by two triangles: half each; boundary edges count in full.
      const auto l = edge_lengths(t);
      double s = 0;
      for (int i = 0; i < 3; ++i) s += t.boundary_edge[i] ? l[i] : 0.5 * l[i];
      return s;
    }));
    v.push_back(make("min-max-edge", Combine::Max, Sense::Minimize, [](const TriangleView& t) {
      const auto l = edge_lengths(t);
      return std::max({l[0], l[1], l[2]});
    }));
    v.push_back(make("max-min-edge", Combine::Min, Sense::Maximize, [](const TriangleView& t) {
      const auto l = edge_lengths(t);
      return std::min({l[0], l[1], l[2]});
    }));
    v.push_back(make("max-min-angle", Combine::Min, Sense::Maximize, min_angle));
    v.push_back(make("min-max-angle", Combine::Max, Sense::Minimize, max_angle));
    v.push_back(make("min-max-area", Combine::Max, Sense::Minimize,
                     [](const TriangleView& t) { return 0.5 * twice_area(t); }));
    v.push_back(make("max-min-area", Combine::Min, Sense::Maximize,
                     [](const TriangleView& t) { return 0.5 * twice_area(t); }));
    v.push_back(make("min-max-circumradius", Combine::Max, Sense::Minimize, circumradius));
    v.push_back(make("max-min-circumradius", Combine::Min, Sense::Maximize, circumradius));
    v.push_back(make("min-max-radius-edge", Combine::Max, Sense::Minimize, radius_edge));
    v.push_back(make(
        "min-max-order", Combine::Max, Sense::Minimize,
        [](const TriangleView& t) { return static_cast<double>(t.order); }, true));
    return v;
  }();
  return all;
}

}  // namespace

const Measure& decomposable_measure(const std::string& name) {
  for (const Measure& m : builtins())
    if (m.name == name) return m;
  std::string valid;
  for (const Measure& m : builtins()) valid += (valid.empty() ? "" : ", ") + m.name;
  throw InputError("unknown decomposable measure '" + name + "' (valid: " + valid + ")");
}

std::vector<std::string> decomposable_measure_names() {
  std::vector<std::string> out;
  for (const Measure& m : builtins()) out.push_back(m.name);
  return out;
}

double identity(Combine c) {
  switch (c) {
    case Combine::Sum:
      return 0.0;
    case Combine::Max:
      return -std::numeric_limits<double>::infinity();
    case Combine::Min:
      return std::numeric_limits<double>::infinity();
  }
  return 0.0;
}

double combine(Combine c, double a, double b) {
  switch (c) {
    case Combine::Sum:
      return a + b;
    case Combine::Max:
      return std::max(a, b);
    case Combine::Min:
      return std::min(a, b);
  }
  return a;
}

bool better(Sense s, double a, double b) {
  return s == Sense::Minimize ? a < b : a > b;
}

bool better(const Measure& m, double a, double b) {
  return better(m.sense, a, b);
}

double combine(const Measure& m, double a, double b) {
  return combine(m.combine, a, b);
}

double measure_value(const Measure& m, const Domain& domain, const Triangulation& t) {
  detail::check_measure_input(domain, m.name, m.needs_z);
  if (t.triangles.empty()) throw InputError("measure_value: the triangulation has no triangle");
  const std::size_t nt = t.triangles.size();
  std::vector<int> orders;
  if (t.orders.size() == nt) {
    orders = t.orders;
  } else if (m.needs_order) {
    orders = triangle_orders(domain.points(), t.triangles);
  } else {
    orders.assign(nt, -1);
  }
  // Boundary edges: polygon edges for a simple polygon, else edges on one triangle only.
  std::vector<int> pos;
  std::vector<std::uint64_t> single;  // sorted keys of edges on exactly one triangle
  const auto key = [](int a, int b) {
    if (a > b) std::swap(a, b);
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
           static_cast<std::uint32_t>(b);
  };
  const int n = static_cast<int>(domain.size());
  if (domain.is_simple_polygon()) {
    pos.assign(domain.size(), 0);
    for (int i = 0; i < n; ++i) pos[static_cast<std::size_t>(domain.boundary()[i])] = i;
  } else {
    std::vector<std::uint64_t> all;
    all.reserve(3 * nt);
    for (const auto& tr : t.triangles)
      for (int i = 0; i < 3; ++i) all.push_back(key(tr[i], tr[(i + 1) % 3]));
    std::sort(all.begin(), all.end());
    for (std::size_t i = 0; i < all.size();) {
      std::size_t j = i;
      while (j < all.size() && all[j] == all[i]) ++j;
      if (j - i == 1) single.push_back(all[i]);
      i = j;
    }
  }
  const auto on_boundary = [&](int a, int b) {
    if (!pos.empty()) {
      const int d = std::abs(pos[static_cast<std::size_t>(a)] - pos[static_cast<std::size_t>(b)]);
      return d == 1 || d == n - 1;
    }
    return std::binary_search(single.begin(), single.end(), key(a, b));
  };
  double value = 0;
  for (std::size_t i = 0; i < nt; ++i) {
    const auto& tr = t.triangles[i];
    TriangleView v{&domain.points(), &domain.z(), tr[0], tr[1], tr[2], orders[i], {}};
    for (int e = 0; e < 3; ++e) v.boundary_edge[e] = on_boundary(tr[e], tr[(e + 1) % 3]);
    const double c = m.cost(v);
    value = i == 0 ? c : combine(m, value, c);
  }
  return value;
}

}  // namespace hodt
