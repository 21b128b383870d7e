// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal: the geometry of a region's boundary walk (Silveira & van Kreveld, Section 5): the
// exact angle and orientation tests on walk occurrences, the face walk of a planar graph, and
// the chord test of a walk. Shared by the region enumeration (domain_regions.cpp) and the walk
// solvers of each measure family. The small tests are inline: they run in the innermost loops
// of the small-walk DP.
#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "../detail/orientation.hpp"
#include "../detail/segments.hpp"
#include "chord_graph.hpp"
#include "hodt/predicates.hpp"

namespace hodt::detail {

using Edge = std::array<int, 2>;

inline Edge sorted_edge(int a, int b) {
  return a < b ? Edge{a, b} : Edge{b, a};
}

/// a is higher than b: larger y, then larger x.
inline bool higher(const Point2& a, const Point2& b) {
  return a.y > b.y || (a.y == b.y && a.x > b.x);
}

/// a before b in counter-clockwise angular order around o, from the direction +x (exact).
inline bool ccw_before(const Point2& o, const Point2& a, const Point2& b) {
  const bool ha = a.y > o.y || (a.y == o.y && a.x > o.x);
  const bool hb = b.y > o.y || (b.y == o.y && b.x > o.x);
  if (ha != hb) return ha;
  return orient(o, a, b) == Sign::Positive;
}

/// The walk around the face of the planar graph `edges` that has the directed edge
/// from -> to on its boundary with the face on its left.
std::vector<int> face_walk(const std::vector<Point2>& pts, const std::vector<Edge>& edges, int from,
                           int to);

/// Walks up to this length are solved by the small-walk DP (small_walk_dp.cpp: a dense table
/// and the edge scan of WalkChords); longer ones through build_walk_graph.
constexpr std::size_t kSmallWalk = 48;

/// Decides the chords of one walk: interior angles at both occurrences, then a free segment
/// (crossing no walk edge, through no vertex): by scanning the edges for a short walk (at most
/// kSmallWalk positions), by a constrained Delaunay triangulation of the walk for a long one.
/// `pts` and `walk` must outlive it. Const calls are safe from several threads.
class WalkChords {
 public:
  WalkChords(const std::vector<Point2>& pts, const std::vector<int>& walk);
  /// Positions s < t, t > s + 1, of the walk may be joined by a chord.
  bool operator()(int s, int t) const;

 private:
  const std::vector<Point2>& pts_;
  const std::vector<int>& walk_;
  std::vector<Edge> edges_;
  std::vector<int> verts_;
  std::optional<DiagonalOracle> oracle_;
};

}  // namespace hodt::detail
