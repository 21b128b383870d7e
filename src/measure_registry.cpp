// SPDX-License-Identifier: GPL-3.0-or-later
// The one table of the contract's measures ("Measures"): name, solver family, sense, whether it
// needs z, whether its values are whole numbers, and the line `hodt triangulate --help` shows.
// Every part of hodt that needs a measure's properties reads them here (no name comparisons).
#include <algorithm>

#include "hodt/error.hpp"
#include "hodt/measure.hpp"
#include "hodt/nondecomposable.hpp"

namespace hodt {

namespace {

MeasureInfo dec(const char* name, bool integral, const char* line) {
  const Measure& m = decomposable_measure(name);
  return {m.name, MeasureKind::Decomposable, m.sense, m.needs_z, integral, line, &m, nullptr};
}

MeasureInfo pair(const char* name, const char* line) {
  const PairMeasure& m = pair_measure(name);
  return {m.name, MeasureKind::Pair, m.sense, m.needs_z, m.integral, line, nullptr, &m};
}

}  // namespace

const std::vector<MeasureInfo>& measures() {
  static const std::vector<MeasureInfo> all{
      dec("min-weight", false, "the total length of all edges (boundary edges included)"),
      dec("min-max-edge", false, "the longest edge"),
      dec("max-min-edge", false, "the shortest edge"),
      dec("max-min-angle", false, "the smallest interior angle (degrees)"),
      dec("min-max-angle", false, "the largest interior angle (degrees)"),
      dec("min-max-area", false, "the largest triangle area"),
      dec("max-min-area", false, "the smallest triangle area"),
      dec("min-max-circumradius", false, "the largest circumradius"),
      dec("max-min-circumradius", false, "the smallest circumradius"),
      dec("min-max-radius-edge", false, "the largest circumradius / shortest edge of a triangle"),
      dec("min-max-order", true, "the largest triangle order (--k is an upper bound)"),
      {"min-max-degree", MeasureKind::MaxDegree, Sense::Minimize, false, true,
       "the largest vertex degree (not decomposable)"},
      {"min-local-minima", MeasureKind::LocalMinima, Sense::Minimize, true, true,
       "vertices whose every neighbour is strictly higher (needs z)"},
      pair("min-max-area-ratio", "the largest larger/smaller area of two adjacent triangles"),
      pair("max-convex-edges", "interior edges where the lifted surface is convex (needs z)"),
  };
  return all;
}

const MeasureInfo* find_measure(std::string_view name) {
  const auto& all = measures();
  const auto it =
      std::find_if(all.begin(), all.end(), [&](const MeasureInfo& m) { return m.name == name; });
  return it == all.end() ? nullptr : &*it;
}

std::string measure_names_joined() {
  std::string s;
  for (const auto& m : measures()) s += (s.empty() ? "" : ", ") + m.name;
  return s;
}

const MeasureInfo& measure_info(std::string_view name) {
  if (const MeasureInfo* m = find_measure(name)) return *m;
  throw InputError("unknown measure '" + std::string(name) + "' (valid: " + measure_names_joined() +
                   ")");
}

double measure_value(const MeasureInfo& m, const Domain& domain, const Triangulation& t) {
  switch (m.kind) {
    case MeasureKind::Decomposable:
      return measure_value(*m.decomposable, domain, t);
    case MeasureKind::MaxDegree:
      return max_vertex_degree(domain, t);
    case MeasureKind::LocalMinima:
      return static_cast<double>(local_minima(domain, t).size());
    case MeasureKind::Pair:
      return pair_measure_value(*m.pair, domain, t);
  }
  throw InternalError("measure_value: unknown measure kind");
}

}  // namespace hodt
