// SPDX-License-Identifier: GPL-3.0-or-later
// The non-decomposable measures of Section 4 by name (the pair measures of Theorem 4 built in:
// min-max-area-ratio, max-convex-edges) and their values on a given triangulation: local
// minima, the largest vertex degree, a pair measure over the interior edges.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <numeric>
#include <span>
#include <utility>
#include <vector>

#include "../detail/check_input.hpp"
#include "hodt/error.hpp"
#include "hodt/nondecomposable.hpp"

namespace hodt {

namespace {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;

// Exact where the plain formula cancels (nearly collinear corners) or under- or overflows.
double twice_area(const Point2& a, const Point2& b, const Point2& c) {
  return std::abs(twice_signed_area(a, b, c));
}

PairMeasure make_pair(const char* name, Combine c, Sense s, bool needs_z, double none,
                      bool integral, std::function<double(const QuadView&)> f) {
  PairMeasure m;
  m.name = name;
  m.combine = c;
  m.sense = s;
  m.needs_z = needs_z;
  m.no_edge_value = none;
  m.integral = integral;
  m.cost = std::move(f);
  return m;
}

const std::vector<PairMeasure>& pair_builtins() {
  static const std::vector<PairMeasure> all = [] {
    std::vector<PairMeasure> v;
    v.push_back(make_pair("min-max-area-ratio", Combine::Max, Sense::Minimize, false, 1.0, false,
                          [](const QuadView& q) {
                            const double s = twice_area(q.p(q.a), q.p(q.b), q.p(q.c));
                            const double t = twice_area(q.p(q.b), q.p(q.a), q.p(q.d));
                            return std::max(s, t) / std::min(s, t);
                          }));
    v.push_back(make_pair(
        "max-convex-edges", Combine::Sum, Sense::Maximize, true, 0.0, true, [](const QuadView& q) {
          // (a, b, c) is counter-clockwise in the plane, so the positive side
          // of the lifted plane through a, b, c is above it.
          const auto L = [&](int v) { return Epick::Point_3(q.p(v).x, q.p(v).y, q.height(v)); };
          return CGAL::orientation(L(q.a), L(q.b), L(q.c), L(q.d)) == CGAL::NEGATIVE ? 1.0 : 0.0;
        }));
    return v;
  }();
  return all;
}

std::vector<std::array<int, 2>> unique_edges(const Triangulation& t) {
  std::vector<std::array<int, 2>> e;
  e.reserve(3 * t.triangles.size());
  for (const auto& tr : t.triangles)
    for (int i = 0; i < 3; ++i) {
      const int a = tr[static_cast<std::size_t>(i)], b = tr[static_cast<std::size_t>((i + 1) % 3)];
      e.push_back({std::min(a, b), std::max(a, b)});
    }
  std::sort(e.begin(), e.end());
  e.erase(std::unique(e.begin(), e.end()), e.end());
  return e;
}

void need_triangles(const Triangulation& t) {
  if (t.triangles.empty()) throw InputError("the triangulation has no triangle");
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Names and values

const PairMeasure& pair_measure(const std::string& name) {
  for (const auto& m : pair_builtins())
    if (m.name == name) return m;
  std::string valid;
  for (const auto& m : pair_builtins()) valid += (valid.empty() ? "" : ", ") + m.name;
  throw InputError("unknown pair measure '" + name + "' (valid: " + valid + ")");
}

std::vector<std::string> pair_measure_names() {
  std::vector<std::string> v;
  for (const auto& m : pair_builtins()) v.push_back(m.name);
  return v;
}

std::vector<std::string> nondecomposable_measure_names() {
  std::vector<std::string> v;
  for (const auto& m : measures())
    if (m.kind != MeasureKind::Decomposable) v.push_back(m.name);
  return v;
}

bool nondecomposable_needs_z(const std::string& name) {
  return measure_info(name).needs_z;
}

Sense nondecomposable_sense(const std::string& name) {
  return measure_info(name).sense;
}

std::vector<int> local_minima(const Domain& domain, const Triangulation& t) {
  detail::check_measure_input(domain, "min-local-minima", true);
  need_triangles(t);
  const auto& z = domain.z();
  std::vector<char> used(domain.size(), 0), killed(domain.size(), 0);
  for (const auto& [a, b] : unique_edges(t)) {
    used[static_cast<std::size_t>(a)] = used[static_cast<std::size_t>(b)] = 1;
    if (z[static_cast<std::size_t>(b)] <= z[static_cast<std::size_t>(a)])
      killed[static_cast<std::size_t>(a)] = 1;
    if (z[static_cast<std::size_t>(a)] <= z[static_cast<std::size_t>(b)])
      killed[static_cast<std::size_t>(b)] = 1;
  }
  std::vector<int> out;
  for (std::size_t v = 0; v < domain.size(); ++v)
    if (used[v] && !killed[v]) out.push_back(static_cast<int>(v));
  return out;
}

int max_vertex_degree(const Domain& domain, const Triangulation& t) {
  need_triangles(t);
  std::vector<int> deg(domain.size(), 0);
  for (const auto& [a, b] : unique_edges(t)) {
    ++deg[static_cast<std::size_t>(a)];
    ++deg[static_cast<std::size_t>(b)];
  }
  return *std::max_element(deg.begin(), deg.end());
}

double pair_measure_value(const PairMeasure& m, const Domain& domain, const Triangulation& t) {
  detail::check_measure_input(domain, m.name, m.needs_z);
  need_triangles(t);
  // Directed edge a->b of a counter-clockwise triangle -> its third corner (left of a->b).
  std::vector<std::pair<std::pair<int, int>, int>> dir;
  dir.reserve(3 * t.triangles.size());
  for (const auto& tr : t.triangles)
    for (int i = 0; i < 3; ++i)
      dir.push_back({{tr[static_cast<std::size_t>(i)], tr[static_cast<std::size_t>((i + 1) % 3)]},
                     tr[static_cast<std::size_t>((i + 2) % 3)]});
  std::sort(dir.begin(), dir.end());
  double v = identity(m.combine);
  bool any = false;
  for (const auto& [e, c] : dir) {
    const auto [a, b] = e;
    if (a > b) continue;
    const auto it =
        std::lower_bound(dir.begin(), dir.end(), std::make_pair(std::make_pair(b, a), INT_MIN));
    if (it == dir.end() || it->first != std::make_pair(b, a)) continue;
    v = combine(m.combine, v, m.cost(QuadView{&domain.points(), &domain.z(), a, b, c, it->second}));
    any = true;
  }
  return any ? v : m.no_edge_value;
}

double nondecomposable_value(const std::string& name, const Domain& domain,
                             const Triangulation& t) {
  return measure_value(measure_info(name), domain, t);
}

}  // namespace hodt
