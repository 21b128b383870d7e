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

#include "chord_graph.hpp"
#include "hodt/predicates.hpp"
#include "orient_filter.hpp"

namespace hodt::detail {

using Edge = std::array<int, 2>;

inline Edge sorted_edge(int a, int b) { return a < b ? Edge{a, b} : Edge{b, a}; }

/// hodt::orientation, with its floating-point filter inlined (orient_filter.hpp; exact).
inline Sign orient(const Point2& a, const Point2& b, const Point2& c) {
  return detail::orientation_filtered(a, b, c);
}

/// a is higher than b: larger y, then larger x.
inline bool higher(const Point2& a, const Point2& b) { return a.y > b.y || (a.y == b.y && a.x > b.x); }

/// For collinear v, a, b (a, b != v): a and b lie on the same ray from v. Exact.
inline bool same_ray(const Point2& v, const Point2& a, const Point2& b) {
  return (a.x > v.x) == (b.x > v.x) && (a.x < v.x) == (b.x < v.x) && (a.y > v.y) == (b.y > v.y) &&
         (a.y < v.y) == (b.y < v.y);
}

/// Direction d (a point) strictly inside the interior angle at v of the walk p -> v -> x
/// (interior on the left: counter-clockwise from the ray v->x to the ray v->p). `tip`: p and x
/// are the same vertex (v ends an edge dangling into the interior: all but that ray).
inline bool inside_angle(const Point2& v, const Point2& p, const Point2& x, bool tip, const Point2& d) {
  const Sign ox = orient(v, x, d);
  if (tip) return !(ox == Sign::Zero && same_ray(v, x, d));
  const Sign turn = orient(v, x, p);
  const Sign op = orient(v, p, d);
  if (turn == Sign::Positive) return ox == Sign::Positive && op == Sign::Negative;
  if (turn == Sign::Negative) return ox == Sign::Positive || op == Sign::Negative;
  // p, v, x collinear, p opposite x (a straight angle): the left half-plane of v->x.
  return ox == Sign::Positive;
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

/// Segments e and f (input indices of pts) share a point other than a common end, or overlap
/// along a common end (collinear, the same direction). Exact.
bool segments_cross(const std::vector<Point2>& pts, const Edge& e, const Edge& f);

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
