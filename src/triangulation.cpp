// SPDX-License-Identifier: GPL-3.0-or-later
// Triangulations: triangle orders by a local walk over the Delaunay triangulation, and the
// exact check that a list of triangles triangulates a domain.
//
// Orders: the points of a closed disk induce a connected subgraph of every Delaunay
// triangulation, so a search from a triangle's corners that only steps to neighbours inside or
// on the circumcircle reaches every point inside it. Each visited point is tested once with the
// exact in_circle predicate.
//
// Validation without areas: with every triangle counter-clockwise and every directed edge used
// at most once, the boundary of the formal sum of the triangles is the set of directed edges
// whose reverse is not used. If that set is exactly the domain's boundary cycle
// (counter-clockwise), the number of triangles covering a point off the edges is the winding
// number of that cycle around it: 1 inside the domain, 0 outside. So the triangles cover the
// domain exactly once; with every vertex used, no vertex can lie inside an edge or a triangle
// (its triangles would cover that spot twice).
//
// With holes the triangles' boundary may also run along segments: they must cover a union of
// faces of the segments, and a side of a boundary edge or segment has a triangle exactly when
// the Domain keeps the face there (Domain::boundary_edge_hole / segment_side_hole: Triangle's
// semantics, islands included), and no triangle covers a hole point.
#include "hodt/triangulation.hpp"

#include <algorithm>
#include <numeric>
#include <sstream>
#include <tuple>

#include "hodt/delaunay.hpp"
#include "hodt/error.hpp"

namespace hodt {

namespace {

std::string tri_name(std::size_t i, const std::array<int, 3>& t) {
  std::ostringstream s;
  s << "triangle " << i << " (" << t[0] << ", " << t[1] << ", " << t[2] << ")";
  return s.str();
}

std::string edge_name(int a, int b) {
  return "(" + std::to_string(a) + ", " + std::to_string(b) + ")";
}

/// Throws InputError with the location of a triangle, or of the whole triangulation.
class Reporter {
 public:
  explicit Reporter(const TriangulationSource& src) : src_(src) {}
  [[noreturn]] void triangle(std::size_t i, const std::string& what) const {
    long line = src_.end_line;
    if (i < src_.triangle_line.size()) line = src_.triangle_line[i];
    throw InputError(what, src_.file, line);
  }
  [[noreturn]] void whole(const std::string& what) const {
    throw InputError(what, src_.file, src_.end_line);
  }

 private:
  const TriangulationSource& src_;
};

/// Index range, repeated corners and collinear corners; returns nothing, throws.
void check_triangle_shape(const std::vector<Point2>& pts, const std::array<int, 3>& t,
                          std::size_t i, const Reporter& rep) {
  const int n = static_cast<int>(pts.size());
  for (int v : t)
    if (v < 0 || v >= n)
      rep.triangle(i, tri_name(i, t) + ": vertex index " + std::to_string(v) +
                          " out of range (the input has " + std::to_string(n) +
                          " points, indices 0 to " + std::to_string(n - 1) + ")");
  if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
    rep.triangle(i, tri_name(i, t) + ": repeated vertex");
  if (orientation(pts[t[0]], pts[t[1]], pts[t[2]]) == Sign::Zero)
    rep.triangle(i, tri_name(i, t) + ": degenerate, its corners are collinear");
}

bool in_closed_triangle(const std::vector<Point2>& pts, const std::array<int, 3>& t,
                        const Point2& p) {
  return orientation(pts[t[0]], pts[t[1]], p) != Sign::Negative &&
         orientation(pts[t[1]], pts[t[2]], p) != Sign::Negative &&
         orientation(pts[t[2]], pts[t[0]], p) != Sign::Negative;
}

/// True when the angular sector at v from direction u - v counter-clockwise to w - v (less
/// than half a turn: v, u, w counter-clockwise) contains the direction +x, half-open [u, w).
/// Exact: only coordinate comparisons.
bool sector_contains_plus_x(const Point2& v, const Point2& u, const Point2& w) {
  return (u.y < v.y && w.y > v.y) || (u.y == v.y && u.x > v.x);
}

struct DirectedEdge {
  int lo, hi;    // endpoints, lo < hi
  bool forward;  // the triangle runs lo -> hi
  int tri;
  bool operator<(const DirectedEdge& o) const {
    return std::tie(lo, hi, forward, tri) < std::tie(o.lo, o.hi, o.forward, o.tri);
  }
};

}  // namespace

std::vector<int> convex_hull_with_collinear(const std::vector<Point2>& pts) {
  const int n = static_cast<int>(pts.size());
  std::vector<int> idx(n);
  std::iota(idx.begin(), idx.end(), 0);
  std::sort(idx.begin(), idx.end(), [&](int a, int b) {
    return std::tie(pts[a].x, pts[a].y) < std::tie(pts[b].x, pts[b].y);
  });
  // Andrew's monotone chain, popping only on strict right turns so that collinear hull points
  // stay. Correct for input that is not all collinear.
  std::vector<int> hull;
  hull.reserve(2 * n);
  auto chain = [&](auto first, auto last) {
    const std::size_t base = hull.size();
    for (auto it = first; it != last; ++it) {
      while (hull.size() >= base + 2 &&
             orientation(pts[hull[hull.size() - 2]], pts[hull.back()], pts[*it]) == Sign::Negative)
        hull.pop_back();
      hull.push_back(*it);
    }
    hull.pop_back();  // the last point starts the other chain
  };
  chain(idx.begin(), idx.end());
  chain(idx.rbegin(), idx.rend());
  return hull;
}

std::vector<int> triangle_orders(const std::vector<Point2>& pts,
                                 const std::vector<std::array<int, 3>>& tris) {
  const TriangulationSource no_source;
  const Reporter rep(no_source);
  for (std::size_t i = 0; i < tris.size(); ++i) check_triangle_shape(pts, tris[i], i, rep);
  std::vector<int> orders(tris.size(), 0);
  if (tris.empty()) return orders;

  const DelaunayTriangulation dt = delaunay(pts);
  std::vector<int> stamp(pts.size(), -1);
  std::vector<int> stack;
  for (std::size_t i = 0; i < tris.size(); ++i) {
    const auto& t = tris[i];
    const Point2& a = pts[t[0]];
    const Point2& b = pts[t[1]];
    const Point2& c = pts[t[2]];
    const int mark = static_cast<int>(i);
    stack.assign(t.begin(), t.end());
    for (int v : t) stamp[v] = mark;
    int inside = 0;
    while (!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      for (int j = dt.adjacency_begin[v]; j < dt.adjacency_begin[v + 1]; ++j) {
        const int w = dt.adjacency[j];
        if (stamp[w] == mark) continue;
        stamp[w] = mark;
        const Sign s = in_circle(a, b, c, pts[w]);
        if (s == Sign::Negative) continue;
        if (s == Sign::Positive) ++inside;
        stack.push_back(w);  // on or inside the circle: its neighbours may be inside too
      }
    }
    orders[i] = inside;
  }
  return orders;
}

Triangulation make_triangulation(const std::vector<Point2>& pts,
                                 std::vector<std::array<int, 3>> tris) {
  Triangulation out;
  out.orders = triangle_orders(pts, tris);
  out.triangles = std::move(tris);
  out.max_order = out.orders.empty() ? 0 : *std::max_element(out.orders.begin(), out.orders.end());
  return out;
}

std::size_t orient_counter_clockwise(const std::vector<Point2>& pts,
                                     std::vector<std::array<int, 3>>& tris) {
  const int n = static_cast<int>(pts.size());
  std::size_t turned = 0;
  for (auto& t : tris) {
    if (std::any_of(t.begin(), t.end(), [n](int v) { return v < 0 || v >= n; })) continue;
    if (orientation(pts[t[0]], pts[t[1]], pts[t[2]]) == Sign::Negative) {
      std::swap(t[1], t[2]);
      ++turned;
    }
  }
  return turned;
}

void validate_triangulation(const Domain& domain, const std::vector<std::array<int, 3>>& tris,
                            const TriangulationSource& src) {
  const Reporter rep(src);
  const std::vector<Point2>& pts = domain.points();
  const int n = static_cast<int>(pts.size());
  if (tris.empty()) rep.whole("the triangulation has no triangle");

  // 1. Each triangle on its own.
  for (std::size_t i = 0; i < tris.size(); ++i) {
    check_triangle_shape(pts, tris[i], i, rep);
    const auto& t = tris[i];
    if (orientation(pts[t[0]], pts[t[1]], pts[t[2]]) != Sign::Positive)
      rep.triangle(i, tri_name(i, t) + ": clockwise, expected counter-clockwise");
  }

  // 2. Edges: at most two triangles, one on each side.
  std::vector<DirectedEdge> es;
  es.reserve(3 * tris.size());
  for (std::size_t i = 0; i < tris.size(); ++i)
    for (int j = 0; j < 3; ++j) {
      const int a = tris[i][j];
      const int b = tris[i][(j + 1) % 3];
      es.push_back({std::min(a, b), std::max(a, b), a < b, static_cast<int>(i)});
    }
  std::sort(es.begin(), es.end());

  // Boundary of the domain, as directed edges (counter-clockwise), sorted.
  const std::vector<int> cycle =
      domain.is_point_set() ? convex_hull_with_collinear(pts) : domain.boundary();
  std::vector<std::pair<int, int>> boundary;
  for (std::size_t i = 0; i < cycle.size(); ++i)
    boundary.emplace_back(cycle[i], cycle[(i + 1) % cycle.size()]);
  std::vector<std::pair<int, int>> boundary_sorted = boundary;
  std::sort(boundary_sorted.begin(), boundary_sorted.end());
  auto is_boundary = [&](int a, int b) {
    return std::binary_search(boundary_sorted.begin(), boundary_sorted.end(), std::pair{a, b});
  };
  std::vector<std::pair<int, int>> segments;
  for (auto [a, b] : domain.segments()) segments.emplace_back(std::min(a, b), std::max(a, b));
  std::sort(segments.begin(), segments.end());
  auto is_segment = [&](int lo, int hi) {
    return std::binary_search(segments.begin(), segments.end(), std::pair{lo, hi});
  };
  const bool has_holes = !domain.holes().empty();

  std::size_t edge_count = 0;
  std::vector<std::pair<int, int>> unpaired;  // directed, triangle on the left
  std::vector<std::pair<int, int>> paired;    // lo < hi, used on both sides
  // The triangle on the left of a -> b, -1 when none (es is sorted by lo, hi, forward).
  auto left_triangle = [&](int a, int b) {
    const DirectedEdge key{std::min(a, b), std::max(a, b), a < b, -1};
    const auto it = std::lower_bound(es.begin(), es.end(), key);
    return it != es.end() && it->lo == key.lo && it->hi == key.hi && it->forward == key.forward
               ? it->tri
               : -1;
  };
  for (std::size_t g = 0; g < es.size();) {
    std::size_t h = g;
    while (h < es.size() && es[h].lo == es[g].lo && es[h].hi == es[g].hi) ++h;
    ++edge_count;
    const int lo = es[g].lo;
    const int hi = es[g].hi;
    const std::size_t count = h - g;
    if (count > 2) {
      std::string list;
      for (std::size_t q = g; q < h; ++q) list += (q > g ? ", " : "") + std::to_string(es[q].tri);
      rep.triangle(static_cast<std::size_t>(es[g + 2].tri),
                   "edge " + edge_name(lo, hi) + " is in " + std::to_string(count) +
                       " triangles (" + list + "), at most two may share an edge");
    }
    if (count == 2) {
      const auto& e0 = es[g];
      const auto& e1 = es[g + 1];
      if (e0.forward == e1.forward)
        rep.triangle(static_cast<std::size_t>(e1.tri),
                     "triangles " + std::to_string(e0.tri) + " and " + std::to_string(e1.tri) +
                         " overlap: both lie on the same side of edge " + edge_name(lo, hi));
      // e0 is the backward one (false < true): it runs hi -> lo.
      for (const auto& e : {e0, e1}) {
        const int a = e.forward ? lo : hi;
        const int b = e.forward ? hi : lo;
        if (is_boundary(b, a))
          rep.triangle(static_cast<std::size_t>(e.tri),
                       tri_name(static_cast<std::size_t>(e.tri), tris[e.tri]) +
                           " lies outside the domain, across its boundary edge " + edge_name(b, a));
      }
      paired.emplace_back(lo, hi);
    } else if (count == 1) {
      const auto& e = es[g];
      const int a = e.forward ? lo : hi;
      const int b = e.forward ? hi : lo;
      const std::size_t ti = static_cast<std::size_t>(e.tri);
      if (is_boundary(a, b)) {
        // (checked with the boundary below)
      } else if (is_boundary(b, a)) {
        rep.triangle(ti, tri_name(ti, tris[ti]) +
                             " lies outside the domain, across its boundary edge " +
                             edge_name(b, a));
      } else if (has_holes && is_segment(lo, hi)) {
        // next to a hole: the sides of the segments are checked below
      } else {
        rep.triangle(ti, "edge " + edge_name(a, b) + " of " + tri_name(ti, tris[ti]) +
                             " is in no other triangle but is not on the boundary of the "
                             "domain (a gap or an overlap next to it)");
      }
      unpaired.emplace_back(a, b);
    }
    g = h;
  }
  // Every boundary edge has a triangle inside, unless a hole removes the face there. (A
  // triangle inside a boundary edge has it unpaired: outside triangles are rejected above.)
  for (std::size_t i = 0; i < boundary.size(); ++i) {
    const auto [a, b] = boundary[i];
    const int t = left_triangle(a, b);
    const int hole = domain.is_point_set() ? -1 : domain.boundary_edge_hole(i);
    if (hole < 0 && t < 0)
      rep.whole("boundary edge " + edge_name(a, b) + " of the domain is in no triangle");
    if (hole >= 0 && t >= 0)
      rep.triangle(static_cast<std::size_t>(t),
                   tri_name(static_cast<std::size_t>(t), tris[t]) +
                       " lies in the region that hole point " + std::to_string(hole) +
                       " removes, inside boundary edge " + edge_name(a, b));
  }
  // The vertices that touch a face of the domain that is kept: all but those on segments with
  // removed faces on every side (the outer ring's corners when a hole removes that ring).
  std::vector<char> touches_kept(n, 1);
  if (has_holes) {
    for (int v : cycle) touches_kept[v] = 0;
    for (auto [a, b] : domain.segments()) touches_kept[a] = touches_kept[b] = 0;
    for (std::size_t i = 0; i < boundary.size(); ++i)
      if (domain.boundary_edge_hole(i) < 0)
        touches_kept[boundary[i].first] = touches_kept[boundary[i].second] = 1;
    for (std::size_t s = 0; s < domain.segments().size(); ++s)
      if (domain.segment_side_hole(s, true) < 0 || domain.segment_side_hole(s, false) < 0)
        touches_kept[domain.segments()[s].first] = touches_kept[domain.segments()[s].second] = 1;
  }

  // 3. Vertices: every vertex used; around a vertex off the triangulation's boundary the
  // triangles turn exactly once (catches covering twice).
  std::vector<int> wraps(n, 0);
  std::vector<char> used(n, 0);
  std::vector<char> on_boundary(n, 0);
  for (auto [a, b] : unpaired) on_boundary[a] = on_boundary[b] = 1;
  for (const auto& t : tris)
    for (int j = 0; j < 3; ++j) {
      const int v = t[j];
      used[v] = 1;
      if (sector_contains_plus_x(pts[v], pts[t[(j + 1) % 3]], pts[t[(j + 2) % 3]])) ++wraps[v];
    }
  for (int v = 0; v < n; ++v) {
    if (!used[v]) {
      // Only a vertex with removed faces all around it is in no triangle (the Domain refuses
      // points inside holes, so these are on segments).
      if (!touches_kept[v]) continue;
      rep.whole("vertex " + std::to_string(v) + " is in no triangle");
    }
    if (!on_boundary[v] && wraps[v] != 1)
      rep.whole("the triangles around vertex " + std::to_string(v) + " wind " +
                std::to_string(wraps[v]) + " times around it, expected once (they overlap)");
  }

  // 4. Interior segments are edges; holes are left out.
  if (!has_holes) {
    std::sort(paired.begin(), paired.end());
    for (auto [lo, hi] : segments)
      if (!std::binary_search(paired.begin(), paired.end(), std::pair{lo, hi}))
        rep.whole("interior segment " + edge_name(lo, hi) +
                  " of the domain is not an edge of "
                  "the triangulation");
    // Euler's formula for a disk (implied by the checks above; kept as a cross-check).
    const long euler =
        static_cast<long>(n) - static_cast<long>(edge_count) + static_cast<long>(tris.size());
    if (euler != 1)
      rep.whole("the triangles do not form a disk: V - E + F = " + std::to_string(euler) +
                ", expected 1");
  } else {
    for (std::size_t h = 0; h < domain.holes().size(); ++h) {
      const Point2& p = domain.holes()[h];
      for (std::size_t i = 0; i < tris.size(); ++i)
        if (in_closed_triangle(pts, tris[i], p))
          rep.triangle(i, tri_name(i, tris[i]) + " covers hole point " + std::to_string(h));
    }
    // Each side of each segment: a triangle there exactly when the face on that side is kept
    // (Triangle's semantics, Domain::segment_side_hole). With the checks above the triangles
    // cover a union of faces of the segments; each face has a segment or a boundary edge on its
    // side, so this covers exactly the kept faces.
    for (std::size_t s = 0; s < domain.segments().size(); ++s) {
      const auto [a, b] = domain.segments()[s];
      const int left = left_triangle(a, b), right = left_triangle(b, a);
      const int left_hole = domain.segment_side_hole(s, true);
      const int right_hole = domain.segment_side_hole(s, false);
      if (left_hole < 0 && right_hole < 0 && left < 0 && right < 0)
        rep.whole("interior segment " + edge_name(std::min(a, b), std::max(a, b)) +
                  " of the domain is not an edge of the triangulation");
      if (left_hole < 0 && left < 0)
        rep.whole("the triangles leave a gap bounded by segment " + edge_name(a, b) +
                  " that holds no hole point");
      if (right_hole < 0 && right < 0)
        rep.whole("the triangles leave a gap bounded by segment " + edge_name(b, a) +
                  " that holds no hole point");
      for (const auto& [t, hole, u, w] :
           {std::array{left, left_hole, a, b}, std::array{right, right_hole, b, a}})
        if (hole >= 0 && t >= 0)
          rep.triangle(static_cast<std::size_t>(t),
                       tri_name(static_cast<std::size_t>(t), tris[t]) +
                           " lies in the region that hole point " + std::to_string(hole) +
                           " removes, next to segment " + edge_name(u, w));
    }
  }
}

}  // namespace hodt
