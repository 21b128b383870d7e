// SPDX-License-Identifier: GPL-3.0-or-later
// The geometry of a region's boundary walk (region_walk.hpp). The face walk sorts each
// vertex's neighbours counter-clockwise by exact angle comparisons (half-plane, then
// orientation) and turns to the first edge clockwise at every vertex. The chord test of a short
// walk scans the walk's edges and vertices; a long walk builds a DiagonalOracle over its
// vertices with its edges constrained.
#include "region_walk.hpp"

#include <algorithm>

#include "hodt/error.hpp"

namespace hodt::detail {

std::vector<int> face_walk(const std::vector<Point2>& pts, const std::vector<Edge>& edges, int from,
                           int to) {
  // Local adjacency, each list in counter-clockwise order.
  std::vector<int> verts;
  verts.reserve(2 * edges.size());
  for (const auto& e : edges) verts.insert(verts.end(), {e[0], e[1]});
  std::sort(verts.begin(), verts.end());
  verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
  const auto id = [&](int v) {
    return static_cast<std::size_t>(std::lower_bound(verts.begin(), verts.end(), v) -
                                    verts.begin());
  };
  std::vector<std::vector<int>> nb(verts.size());
  for (const auto& e : edges) {
    nb[id(e[0])].push_back(e[1]);
    nb[id(e[1])].push_back(e[0]);
  }
  for (std::size_t i = 0; i < verts.size(); ++i) {
    const Point2& o = pts[static_cast<std::size_t>(verts[i])];
    std::sort(nb[i].begin(), nb[i].end(), [&](int a, int b) {
      return ccw_before(o, pts[static_cast<std::size_t>(a)], pts[static_cast<std::size_t>(b)]);
    });
  }
  std::vector<int> walk;
  int w = from, v = to;
  walk.push_back(from);
  for (std::size_t guard = 0;; ++guard) {
    HODT_ASSERT(guard <= 2 * edges.size());
    // Arriving at v from w: the next edge is the first clockwise from v -> w.
    const auto& list = nb[id(v)];
    const auto it = std::find(list.begin(), list.end(), w);
    HODT_ASSERT(it != list.end());
    const std::size_t i = static_cast<std::size_t>(it - list.begin());
    const int x = list[(i + list.size() - 1) % list.size()];
    if (v == from && x == to) break;
    walk.push_back(v);
    w = v;
    v = x;
  }
  return walk;
}

WalkChords::WalkChords(const std::vector<Point2>& pts, const std::vector<int>& walk)
    : pts_(pts), walk_(walk) {
  for (std::size_t i = 0; i < walk.size(); ++i)
    edges_.push_back(sorted_edge(walk[i], walk[(i + 1) % walk.size()]));
  std::sort(edges_.begin(), edges_.end());
  edges_.erase(std::unique(edges_.begin(), edges_.end()), edges_.end());
  verts_ = walk;
  std::sort(verts_.begin(), verts_.end());
  verts_.erase(std::unique(verts_.begin(), verts_.end()), verts_.end());
  if (walk.size() > kSmallWalk) oracle_.emplace(pts, verts_, edges_);
}

bool WalkChords::operator()(int s, int t) const {
  const int L = static_cast<int>(walk_.size());
  const int a = walk_[static_cast<std::size_t>(s)], b = walk_[static_cast<std::size_t>(t)];
  const auto P = [&](int v) -> const Point2& { return pts_[static_cast<std::size_t>(v)]; };
  const auto W = [&](int i) { return walk_[static_cast<std::size_t>((i + L) % L)]; };
  if (!inside_angle(P(a), P(W(s - 1)), P(W(s + 1)), W(s - 1) == W(s + 1), P(b))) return false;
  if (!inside_angle(P(b), P(W(t - 1)), P(W(t + 1)), W(t - 1) == W(t + 1), P(a))) return false;
  if (oracle_) return oracle_->is_diagonal(a, b);
  if (std::binary_search(edges_.begin(), edges_.end(), sorted_edge(a, b))) return false;
  for (const int w : verts_)
    if (w != a && w != b && orient(P(a), P(b), P(w)) == Sign::Zero && on_segment(P(a), P(b), P(w)))
      return false;
  for (const auto& [u, v] : edges_) {
    if (u == a || u == b || v == a || v == b) continue;
    const Sign o1 = orient(P(a), P(b), P(u)), o2 = orient(P(a), P(b), P(v));
    if (o1 == Sign::Zero || o2 == Sign::Zero || o1 == o2) continue;
    const Sign o3 = orient(P(u), P(v), P(a)), o4 = orient(P(u), P(v), P(b));
    if (o3 != Sign::Zero && o4 != Sign::Zero && o3 != o4) return false;
  }
  return true;
}

}  // namespace hodt::detail
