// The fixed-edge partition of a point set (Silveira & van Kreveld, Section 6).
//
// Fixed order-k edges are Delaunay edges (a non-Delaunay edge is crossed by a Delaunay one,
// and Delaunay edges are useful at every order), so the regions are unions of Delaunay
// triangles: a union-find over the triangles across the non-fixed Delaunay edges labels them.
// A union-find over the vertices along the fixed edges labels the components of the fixed
// graph (a vertex with no fixed edge is a component by itself).
//
// Invariant used for the components of a region R: the lowest-leftmost vertex of R's closure
// lies on R's outer boundary (the outer walk bounds a polygon holding R and its holes, whose
// lowest-leftmost point is on the walk). So the outer component is that vertex's component,
// and every other component met at a corner of R's triangles lies strictly inside R.
//
// The outer walk follows the half-edges of R's triangles that are fixed: from a fixed
// half-edge u -> v (R on its left), the next one leaves v; turning about v through R's
// triangles (crossing non-fixed edges only) reaches it. Each triangle corner is turned over at
// most once per walk, so all walks together cost O(n).
#include "hodt/regions.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

#include "hodt/error.hpp"
#include "hodt/predicates.hpp"

namespace hodt {

namespace {

inline int next_in_triangle(int h) { return h - h % 3 + (h % 3 + 1) % 3; }

// Lowest-leftmost order of points (exact: comparisons of the input doubles only).
inline bool point_less(const Point2& p, const Point2& q) {
  return p.x < q.x || (p.x == q.x && p.y < q.y);
}

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[x] != x) {
      parent[x] = parent[parent[x]];  // path halving
      x = parent[x];
    }
    return x;
  }
  void unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a == b) return;
    if (a > b) std::swap(a, b);  // the smaller index is the root: labels do not depend on luck
    parent[b] = a;
  }
};

// Items 0..m-1 grouped by key (0..keys-1), in increasing item order within a key.
struct Groups {
  std::vector<int> begin;  // size keys + 1
  std::vector<int> items;
  Groups(const std::vector<int>& key, int keys) : begin(static_cast<std::size_t>(keys) + 1, 0) {
    for (int k : key) ++begin[k + 1];
    for (int k = 0; k < keys; ++k) begin[k + 1] += begin[k];
    items.resize(key.size());
    std::vector<int> pos(begin.begin(), begin.end() - 1);
    for (int i = 0; i < static_cast<int>(key.size()); ++i) items[pos[key[i]]++] = i;
  }
};

}  // namespace

struct FixedEdgePartition::Labels {
  std::vector<char> fixed;    // per half-edge
  std::vector<int> region;    // per triangle, 0..regions-1 (by first triangle)
  int regions = 0;
  std::vector<int> component;  // per vertex, 0..components-1 (by first vertex)
  int components = 0;
};

FixedEdgePartition::FixedEdgePartition(const OrderK& ok) : FixedEdgePartition(ok, ok.delaunay()) {}

FixedEdgePartition::FixedEdgePartition(const OrderK& ok, DelaunayTriangulation dt)
    : ok_(&ok), dt_(std::move(dt)) {
  const int n = static_cast<int>(ok.size());
  const auto& tri = dt_.triangles;
  const int H = static_cast<int>(3 * tri.size());
  auto from = [&](int h) { return tri[h / 3][h % 3]; };
  auto to = [&](int h) { return tri[h / 3][(h % 3 + 1) % 3]; };
  const auto& P = ok.points();
  for (const auto& t : tri) {
    for (int v : t)
      if (v < 0 || v >= n)
        throw std::invalid_argument("FixedEdgePartition: triangle vertex " + std::to_string(v) +
                                    " out of range");
    if (orientation(P[t[0]], P[t[1]], P[t[2]]) != Sign::Positive)
      throw std::invalid_argument("FixedEdgePartition: triangle (" + std::to_string(t[0]) + ", " +
                                  std::to_string(t[1]) + ", " + std::to_string(t[2]) +
                                  ") is not counter-clockwise");
  }
  // Half-edges grouped by their first vertex, sorted by the second: twins by binary search.
  std::vector<int> key(static_cast<std::size_t>(H));
  for (int h = 0; h < H; ++h) key[h] = from(h);
  Groups out(key, n);
  for (int v = 0; v < n; ++v)
    std::sort(out.items.begin() + out.begin[v], out.items.begin() + out.begin[v + 1],
              [&](int g, int h) { return to(g) < to(h); });
  twin_.assign(static_cast<std::size_t>(H), -1);
  ok_edge_.assign(static_cast<std::size_t>(H), 0);
  int hull_half_edges = 0;
  for (int h = 0; h < H; ++h) {
    const int a = from(h), b = to(h);
    const auto lo = out.items.begin() + out.begin[b], hi = out.items.begin() + out.begin[b + 1];
    const auto it = std::lower_bound(lo, hi, a, [&](int g, int v) { return to(g) < v; });
    if (it != hi && to(*it) == a) twin_[h] = *it;
    const auto dup = std::lower_bound(out.items.begin() + out.begin[a],
                                      out.items.begin() + out.begin[a + 1], b,
                                      [&](int g, int v) { return to(g) < v; });
    if (*dup != h || (dup + 1 != out.items.begin() + out.begin[a + 1] && to(dup[1]) == b))
      throw std::invalid_argument("FixedEdgePartition: half-edge " + std::to_string(a) + "->" +
                                  std::to_string(b) + " in two triangles");
    if (twin_[h] < 0) ++hull_half_edges;
    const auto e = ok.find_edge(a, b);
    if (!e)
      throw std::invalid_argument("FixedEdgePartition: Delaunay edge " + std::to_string(a) + "-" +
                                  std::to_string(b) + " is not an edge of the OrderK");
    ok_edge_[h] = *e;
  }
  if (hull_half_edges != static_cast<int>(dt_.hull.size()))
    throw std::invalid_argument("FixedEdgePartition: not a triangulation of the convex hull");
  // Every fixed edge of ok must be an edge of dt (it is when dt is a Delaunay triangulation).
  std::size_t fixed_in_dt = 0, fixed_in_ok = 0;
  for (int h = 0; h < H; ++h)
    if ((twin_[h] < 0 || h < twin_[h]) && ok.is_fixed(ok_edge_[h], 0)) ++fixed_in_dt;
  for (std::size_t e = 0; e < ok.edge_count(); ++e)
    if (ok.is_fixed(e, 0)) ++fixed_in_ok;
  if (fixed_in_dt != fixed_in_ok)
    throw std::invalid_argument(
        "FixedEdgePartition: a fixed edge is missing from the triangulation (not Delaunay?)");
}

int FixedEdgePartition::max_k() const noexcept { return ok_->max_k(); }

FixedEdgePartition::Labels FixedEdgePartition::label(int k) const {
  HODT_ASSERT(k >= 0 && k <= ok_->max_k());
  const int n = static_cast<int>(ok_->size());
  const auto& tri = dt_.triangles;
  const int T = static_cast<int>(tri.size());
  const int H = 3 * T;
  Labels L;
  L.fixed.assign(static_cast<std::size_t>(H), 0);
  UnionFind tuf(static_cast<std::size_t>(T));
  UnionFind vuf(static_cast<std::size_t>(n));
  for (int h = 0; h < H; ++h) {
    const int g = twin_[h];
    if (g >= 0 && g < h) continue;  // each edge once
    const bool fixed = ok_->is_fixed(ok_edge_[h], k);
    HODT_ASSERT(fixed || g >= 0);  // hull edges are fixed
    if (fixed) {
      L.fixed[h] = 1;
      if (g >= 0) L.fixed[g] = 1;
      vuf.unite(tri[h / 3][h % 3], tri[h / 3][(h % 3 + 1) % 3]);
    } else {
      tuf.unite(h / 3, g / 3);
    }
  }
  // Compact labels, numbered by first triangle / vertex (roots are the smallest members).
  L.region.resize(static_cast<std::size_t>(T));
  for (int t = 0; t < T; ++t) {
    const int r = tuf.find(t);
    L.region[t] = r == t ? L.regions++ : L.region[r];
  }
  L.component.resize(static_cast<std::size_t>(n));
  for (int v = 0; v < n; ++v) {
    const int r = vuf.find(v);
    L.component[v] = r == v ? L.components++ : L.component[r];
  }
  return L;
}

RegionFigures FixedEdgePartition::figures(int k) const {
  const Labels L = label(k);
  const auto& tri = dt_.triangles;
  const Groups by_region(L.region, L.regions);
  std::vector<int> seen(static_cast<std::size_t>(L.components), -1);
  RegionFigures f;
  f.count = static_cast<std::size_t>(L.regions);
  std::size_t total_size = 0, total_components = 0;
  for (int r = 0; r < L.regions; ++r) {
    const std::size_t size = static_cast<std::size_t>(by_region.begin[r + 1] - by_region.begin[r]);
    std::size_t met = 0;
    for (int i = by_region.begin[r]; i < by_region.begin[r + 1]; ++i)
      for (int v : tri[by_region.items[i]]) {
        const int c = L.component[v];
        if (seen[c] != r) {
          seen[c] = r;
          ++met;
        }
      }
    HODT_ASSERT(met >= 1);
    const std::size_t inside = met - 1;  // all but the outer boundary's component
    total_size += size;
    total_components += inside;
    f.max_size = std::max(f.max_size, size);
    f.max_components = std::max(f.max_components, inside);
  }
  if (f.count > 0) {
    f.avg_size = static_cast<double>(total_size) / static_cast<double>(f.count);
    f.avg_components = static_cast<double>(total_components) / static_cast<double>(f.count);
  }
  return f;
}

std::vector<Region> FixedEdgePartition::regions(int k, std::vector<int>* triangle_region) const {
  const Labels L = label(k);
  const auto& P = ok_->points();
  const auto& tri = dt_.triangles;
  const int n = static_cast<int>(P.size());
  const int H = static_cast<int>(3 * tri.size());
  auto from = [&](int h) { return tri[h / 3][h % 3]; };
  auto to = [&](int h) { return tri[h / 3][(h % 3 + 1) % 3]; };

  // The components' vertices and fixed edges.
  const Groups comp_vertices(L.component, L.components);
  std::vector<std::vector<std::array<int, 2>>> comp_edges(static_cast<std::size_t>(L.components));
  for (int h = 0; h < H; ++h)
    if (L.fixed[h] && (twin_[h] < 0 || h < twin_[h])) {
      const int a = from(h), b = to(h);
      comp_edges[L.component[a]].push_back({std::min(a, b), std::max(a, b)});
    }
  std::vector<int> comp_lowest(static_cast<std::size_t>(L.components), -1);  // lowest-leftmost
  for (int v = 0; v < n; ++v) {
    int& c = comp_lowest[L.component[v]];
    if (c < 0 || point_less(P[v], P[c])) c = v;
  }

  const Groups by_region(L.region, L.regions);
  std::vector<int> seen(static_cast<std::size_t>(L.components), -1);
  std::vector<Region> out(static_cast<std::size_t>(L.regions));
  for (int r = 0; r < L.regions; ++r) {
    Region& R = out[r];
    R.size = static_cast<std::size_t>(by_region.begin[r + 1] - by_region.begin[r]);
    int lowest = -1;
    std::vector<int> met;
    for (int i = by_region.begin[r]; i < by_region.begin[r + 1]; ++i)
      for (int v : tri[by_region.items[i]]) {
        if (lowest < 0 || point_less(P[v], P[lowest])) lowest = v;
        const int c = L.component[v];
        if (seen[c] != r) {
          seen[c] = r;
          met.push_back(c);
        }
      }
    const int outer = L.component[lowest];
    // The walk starts on a fixed half-edge of R leaving the lowest vertex.
    int start = -1;
    for (int i = by_region.begin[r]; i < by_region.begin[r + 1] && start < 0; ++i)
      for (int j = 0; j < 3; ++j) {
        const int h = 3 * by_region.items[i] + j;
        if (from(h) == lowest && L.fixed[h]) {
          start = h;
          break;
        }
      }
    HODT_ASSERT(start >= 0);
    int h = start;
    do {
      R.boundary.push_back(from(h));
      int g = next_in_triangle(h);
      while (!L.fixed[g]) g = next_in_triangle(twin_[g]);
      HODT_ASSERT(L.region[g / 3] == r);
      h = g;
      HODT_ASSERT(R.boundary.size() <= static_cast<std::size_t>(H));
    } while (h != start);
    // Canonical start when the lowest vertex is visited more than once: the rotation that is
    // lexicographically least by coordinates.
    const std::size_t m = R.boundary.size();
    std::size_t best = 0;
    for (std::size_t i = 1; i < m; ++i) {
      if (R.boundary[i] != lowest) continue;
      for (std::size_t s = 1; s < m; ++s) {
        const Point2& p = P[R.boundary[(i + s) % m]];
        const Point2& q = P[R.boundary[(best + s) % m]];
        if (point_less(p, q)) {
          best = i;
          break;
        }
        if (point_less(q, p)) break;
      }
    }
    std::rotate(R.boundary.begin(), R.boundary.begin() + static_cast<std::ptrdiff_t>(best),
                R.boundary.end());
    // Components strictly inside: every other component met.
    std::vector<int> inner;
    for (int c : met)
      if (c != outer) inner.push_back(c);
    std::sort(inner.begin(), inner.end(),
              [&](int a, int b) { return point_less(P[comp_lowest[a]], P[comp_lowest[b]]); });
    for (int c : inner) {
      RegionComponent rc;
      rc.vertices.assign(comp_vertices.items.begin() + comp_vertices.begin[c],
                         comp_vertices.items.begin() + comp_vertices.begin[c + 1]);
      rc.edges = comp_edges[c];
      std::sort(rc.edges.begin(), rc.edges.end());
      R.components.push_back(std::move(rc));
    }
  }

  // Sort by the boundary walks, point by point.
  std::vector<int> order(out.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const auto& x = out[a].boundary;
    const auto& y = out[b].boundary;
    return std::lexicographical_compare(x.begin(), x.end(), y.begin(), y.end(),
                                        [&](int u, int v) { return point_less(P[u], P[v]); });
  });
  std::vector<Region> sorted;
  sorted.reserve(out.size());
  std::vector<int> rank(out.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    rank[order[i]] = static_cast<int>(i);
    sorted.push_back(std::move(out[order[i]]));
  }
  if (triangle_region != nullptr) {
    triangle_region->resize(tri.size());
    for (std::size_t t = 0; t < tri.size(); ++t) (*triangle_region)[t] = rank[L.region[t]];
  }
  return sorted;
}

RegionFigures figures_of(const std::vector<Region>& regions) {
  RegionFigures f;
  f.count = regions.size();
  std::size_t total_size = 0, total_components = 0;
  for (const Region& r : regions) {
    total_size += r.size;
    total_components += r.components.size();
    f.max_size = std::max(f.max_size, r.size);
    f.max_components = std::max(f.max_components, r.components.size());
  }
  if (f.count > 0) {
    f.avg_size = static_cast<double>(total_size) / static_cast<double>(f.count);
    f.avg_components = static_cast<double>(total_components) / static_cast<double>(f.count);
  }
  return f;
}

}  // namespace hodt
