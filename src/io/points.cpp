// SPDX-License-Identifier: GPL-3.0-or-later
// The merge of points with equal x and y (`--duplicates`), shared by every point input.
#include <algorithm>
#include <numeric>

#include "hodt/error.hpp"
#include "terrain_internal.hpp"

namespace hodt {

Duplicates duplicates_from_name(const std::string& name) {
  if (name == "error") return Duplicates::Error;
  if (name == "first") return Duplicates::First;
  if (name == "lowest") return Duplicates::Lowest;
  if (name == "highest") return Duplicates::Highest;
  if (name == "mean") return Duplicates::Mean;
  throw InputError("--duplicates: unknown rule '" + name +
                   "' (expected error, first, lowest, highest or mean)");
}

namespace detail {

std::size_t merge_duplicates(RawPoints& p, Duplicates rule) {
  if (rule == Duplicates::Error || p.points.size() < 2) return 0;
  const std::size_t n = p.points.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  // Equal x and y (exact comparison of the doubles; -0 equals 0 as a point), then input order.
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const Point2 &pa = p.points[a], &pb = p.points[b];
    if (pa.x != pb.x) return pa.x < pb.x;
    if (pa.y != pb.y) return pa.y < pb.y;
    return a < b;
  });
  std::vector<char> keep(n, 1);
  const bool has_z = !p.z.empty();
  std::size_t merged = 0;
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i + 1;
    while (j < n && p.points[order[j]].x == p.points[order[i]].x &&
           p.points[order[j]].y == p.points[order[i]].y)
      ++j;
    if (j - i > 1) {
      const std::size_t first = order[i];  // the earliest: its place and line are kept
      if (has_z) {
        double v = p.z[first];
        if (rule == Duplicates::Mean) {
          long double sum = 0;
          for (std::size_t t = i; t < j; ++t) sum += p.z[order[t]];
          v = static_cast<double>(sum / static_cast<long double>(j - i));
        } else {
          for (std::size_t t = i + 1; t < j; ++t) {
            const double w = p.z[order[t]];
            if (rule == Duplicates::Lowest) v = std::min(v, w);
            if (rule == Duplicates::Highest) v = std::max(v, w);
          }
        }
        p.z[first] = v;
      }
      for (std::size_t t = i + 1; t < j; ++t) keep[order[t]] = 0;
      merged += j - i - 1;
    }
    i = j;
  }
  if (merged == 0) return 0;
  std::size_t w = 0;
  const bool lines = p.src.vertex_line.size() == n;
  for (std::size_t i = 0; i < n; ++i) {
    if (!keep[i]) continue;
    p.points[w] = p.points[i];
    if (has_z) p.z[w] = p.z[i];
    if (lines) p.src.vertex_line[w] = p.src.vertex_line[i];
    ++w;
  }
  p.points.resize(w);
  if (has_z) p.z.resize(w);
  if (lines) p.src.vertex_line.resize(w);
  return merged;
}

}  // namespace detail
}  // namespace hodt
