// SPDX-License-Identifier: GPL-3.0-or-later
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

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <atomic>
#include <numeric>
#include <stdexcept>
#include <string>

#include "hodt/error.hpp"
#include "hodt/predicates.hpp"

namespace hodt {

namespace {

inline int next_in_triangle(int h) {
  return h - h % 3 + (h % 3 + 1) % 3;
}

// Leftmost-then-lowest (lexicographic) order of points (exact: comparisons of the input doubles
// only); "lowest-leftmost" below means first in this order.
inline bool point_less(const Point2& p, const Point2& q) {
  return p.x < q.x || (p.x == q.x && p.y < q.y);
}

// A union-find whose unions may run concurrently: a root is linked below a smaller root by a
// compare-and-swap (tried again when another union changed it first), and a find halves the
// path, which only points a member to a smaller one. So each set's root is its smallest member
// (labels do not depend on luck), whatever the order of the unions.
struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    for (;;) {
      std::atomic_ref<int> px(parent[x]);
      int p = px.load(std::memory_order_relaxed);
      if (p == x) return x;
      const int g = std::atomic_ref<int>(parent[p]).load(std::memory_order_relaxed);
      if (g != p) px.compare_exchange_weak(p, g, std::memory_order_relaxed);  // path halving
      x = g;
    }
  }
  void unite(int a, int b) {
    for (;;) {
      a = find(a);
      b = find(b);
      if (a == b) return;
      if (a > b) std::swap(a, b);
      int root = b;
      if (std::atomic_ref<int>(parent[b]).compare_exchange_strong(root, a,
                                                                  std::memory_order_relaxed))
        return;
    }
  }
  // find once no union runs any more.
  int root(int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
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

// A CSR of per-region lists computed in parallel: f(r, out) appends region r's list to out, a
// buffer per block of regions; the blocks are then copied into place in region order.
template <class F>
void region_lists(int regions, std::vector<int>& begin, std::vector<int>& items, F&& f) {
  constexpr int kBlock = 1 << 12;
  const int blocks = (regions + kBlock - 1) / kBlock;
  std::vector<std::vector<int>> buf(static_cast<std::size_t>(blocks));
  begin.assign(static_cast<std::size_t>(regions) + 1, 0);
  tbb::parallel_for(0, blocks, [&](int b) {
    for (int r = b * kBlock; r < std::min(regions, (b + 1) * kBlock); ++r) {
      const std::size_t before = buf[b].size();
      f(r, buf[b]);
      begin[r + 1] = static_cast<int>(buf[b].size() - before);
    }
  });
  for (int r = 0; r < regions; ++r) begin[r + 1] += begin[r];
  items.resize(static_cast<std::size_t>(begin[regions]));
  tbb::parallel_for(0, blocks, [&](int b) {
    std::copy(buf[b].begin(), buf[b].end(), items.begin() + begin[b * kBlock]);
  });
}

}  // namespace

struct FixedEdgePartition::Labels {
  std::vector<char> fixed;  // per half-edge
  std::vector<int> region;  // per triangle, 0..regions-1 (by first triangle)
  int regions = 0;
  std::vector<int> component;  // per vertex, 0..components-1 (by first vertex)
  int components = 0;
};

FixedEdgePartition::FixedEdgePartition(const OrderK& ok) : ok_(&ok) {
  init();
}

FixedEdgePartition::FixedEdgePartition(const OrderK& ok, DelaunayTriangulation dt)
    : ok_(&ok), own_dt_(true), dt_(std::move(dt)) {
  init();
}

void FixedEdgePartition::init() {
  const OrderK& ok = *ok_;
  const bool trusted = !own_dt_;
  const DelaunayTriangulation& dt = delaunay();
  const int n = static_cast<int>(ok.size());
  const auto& tri = dt.triangles;
  const int H = static_cast<int>(3 * tri.size());
  auto from = [&](int h) { return tri[h / 3][h % 3]; };
  auto to = [&](int h) { return tri[h / 3][(h % 3 + 1) % 3]; };
  const auto& P = ok.points();
  for (const auto& t : tri) {
    for (int v : t)
      if (v < 0 || v >= n)
        throw InputError("FixedEdgePartition: triangle vertex " + std::to_string(v) +
                         " out of range");
    if (!trusted && orientation(P[t[0]], P[t[1]], P[t[2]]) != Sign::Positive)
      throw InputError("FixedEdgePartition: triangle (" + std::to_string(t[0]) + ", " +
                       std::to_string(t[1]) + ", " + std::to_string(t[2]) +
                       ") is not counter-clockwise");
  }
  if (trusted && ok.delaunay_twins().size() == static_cast<std::size_t>(H)) {
    return;  // a full build has both arrays already (twins() and edges() read them)
  }
  twin_.assign(static_cast<std::size_t>(H), -1);
  {
    // Half-edges grouped by their first vertex (a vertex has few): twins by a scan of the
    // group of the second vertex, over the second vertices stored alongside.
    std::vector<int> key(static_cast<std::size_t>(H));
    for (int h = 0; h < H; ++h) key[h] = from(h);
    const Groups out(key, n);
    std::vector<int> out_to(out.items.size());
    for (std::size_t i = 0; i < out.items.size(); ++i) out_to[i] = to(out.items[i]);
    for (int h = 0; h < H; ++h) {
      const int a = from(h), b = to(h);
      if (!trusted) {
        int count = 0;  // half-edges a -> b
        for (int i = out.begin[a]; i < out.begin[a + 1]; ++i) count += out_to[i] == b;
        if (count != 1)
          throw InputError("FixedEdgePartition: half-edge " + std::to_string(a) + "->" +
                           std::to_string(b) + " in two triangles");
      }
      if (twin_[h] >= 0) continue;
      for (int i = out.begin[b]; i < out.begin[b + 1]; ++i)
        if (out_to[i] == a) {
          twin_[h] = out.items[i];
          twin_[out.items[i]] = h;
          break;
        }
    }
  }
  ok_edge_.assign(static_cast<std::size_t>(H), 0);
  int hull_half_edges = 0;
  for (int h = 0; h < H; ++h) {
    const int g = twin_[h];
    if (g < 0) ++hull_half_edges;
    if (g >= 0 && g < h) continue;  // the OrderK edge was set with the twin
    const int a = from(h), b = to(h);
    const auto e = ok.find_edge(a, b);
    if (!e)
      throw InputError("FixedEdgePartition: Delaunay edge " + std::to_string(a) + "-" +
                       std::to_string(b) + " is not an edge of the OrderK");
    HODT_ASSERT(*e <= UINT32_MAX);
    ok_edge_[h] = static_cast<std::uint32_t>(*e);
    if (g >= 0) ok_edge_[g] = ok_edge_[h];
  }
  if (hull_half_edges != static_cast<int>(dt.hull.size()))
    throw InputError("FixedEdgePartition: not a triangulation of the convex hull");
  if (trusted) return;  // ok's own Delaunay triangulation has every fixed edge
  // Every fixed edge of ok must be an edge of dt (it is when dt is a Delaunay triangulation).
  std::size_t fixed_in_dt = 0, fixed_in_ok = 0;
  for (int h = 0; h < H; ++h)
    if ((twin_[h] < 0 || h < twin_[h]) && ok.is_fixed(ok_edge_[h], 0)) ++fixed_in_dt;
  for (std::size_t e = 0; e < ok.edge_count(); ++e)
    if (ok.is_fixed(e, 0)) ++fixed_in_ok;
  if (fixed_in_dt != fixed_in_ok)
    throw InputError(
        "FixedEdgePartition: a fixed edge is missing from the triangulation (not Delaunay?)");
}

int FixedEdgePartition::max_k() const noexcept {
  return ok_->max_k();
}

const std::vector<int>& FixedEdgePartition::twins() const noexcept {
  return twin_.empty() ? ok_->delaunay_twins() : twin_;
}
const std::vector<std::uint32_t>& FixedEdgePartition::edges() const noexcept {
  return ok_edge_.empty() ? ok_->delaunay_edges() : ok_edge_;
}

FixedEdgePartition::Labels FixedEdgePartition::label(int k) const {
  const std::vector<int>& twin = twins();
  const std::vector<std::uint32_t>& edge_of = edges();
  HODT_ASSERT(k >= 0 && k <= ok_->max_k());
  const int n = static_cast<int>(ok_->size());
  const auto& tri = delaunay().triangles;
  const int T = static_cast<int>(tri.size());
  const int H = 3 * T;
  Labels L;
  L.fixed.assign(static_cast<std::size_t>(H), 0);
  UnionFind tuf(static_cast<std::size_t>(T));
  UnionFind vuf(static_cast<std::size_t>(n));
  tbb::parallel_for(tbb::blocked_range<int>(0, H, 1 << 14), [&](const tbb::blocked_range<int>& r) {
    for (int h = r.begin(); h != r.end(); ++h) {
      const int g = twin[h];
      if (g >= 0 && g < h) continue;  // each edge once
      const bool fixed = ok_->is_fixed(edge_of[h], k);
      HODT_ASSERT(fixed || g >= 0);  // hull edges are fixed
      L.fixed[h] = fixed;
      if (g >= 0) L.fixed[g] = fixed;
      if (fixed)
        vuf.unite(tri[h / 3][h % 3], tri[h / 3][(h % 3 + 1) % 3]);
      else
        tuf.unite(h / 3, g / 3);
    }
  });
  // Compact labels, numbered by first triangle / vertex (roots are the smallest members).
  L.region.resize(static_cast<std::size_t>(T));
  for (int t = 0; t < T; ++t) {
    const int r = tuf.root(t);
    L.region[t] = r == t ? L.regions++ : L.region[r];
  }
  L.component.resize(static_cast<std::size_t>(n));
  for (int v = 0; v < n; ++v) {
    const int r = vuf.root(v);
    L.component[v] = r == v ? L.components++ : L.component[r];
  }
  return L;
}

RegionFigures FixedEdgePartition::figures(int k) const {
  const Labels L = label(k);
  const auto& tri = delaunay().triangles;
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
  const auto& tri = delaunay().triangles;
  const int H = static_cast<int>(3 * tri.size());
  auto from = [&](int h) { return tri[h / 3][h % 3]; };
  const std::vector<int>& twin = twins();

  // The regions' triangles; per region, the components met at its corners (the outer one
  // among them) and its lowest-leftmost vertex.
  const Groups by_region(L.region, L.regions);
  // Regions in parallel (a `seen` stamp array per thread).
  tbb::enumerable_thread_specific<std::vector<int>> seen_of(
      std::vector<int>(static_cast<std::size_t>(L.components), -1));
  std::vector<int> lowest_of(static_cast<std::size_t>(L.regions), -1);
  std::vector<int> inner_begin, inner;  // CSR: components met, other than the outer one
  region_lists(L.regions, inner_begin, inner, [&](int r, std::vector<int>& out) {
    std::vector<int>& seen = seen_of.local();
    const std::size_t met = out.size();
    int lowest = -1;
    for (int i = by_region.begin[r]; i < by_region.begin[r + 1]; ++i)
      for (int v : tri[by_region.items[i]]) {
        if (lowest < 0 || point_less(P[v], P[lowest])) lowest = v;
        const int c = L.component[v];
        if (seen[c] != r) {
          seen[c] = r;
          out.push_back(c);
        }
      }
    lowest_of[r] = lowest;
    const int outer = L.component[lowest];
    out.erase(std::remove(out.begin() + static_cast<std::ptrdiff_t>(met), out.end(), outer),
              out.end());
  });

  // Vertices, fixed edges and lowest-leftmost vertex of the components inside some region only
  // (the others are not listed): `slot` numbers them.
  std::vector<int> slot(static_cast<std::size_t>(L.components), -1);
  int inside = 0;
  for (int c : inner)
    if (slot[c] < 0) slot[c] = inside++;
  std::vector<std::vector<int>> comp_vertices(static_cast<std::size_t>(inside));
  std::vector<std::vector<std::array<int, 2>>> comp_edges(static_cast<std::size_t>(inside));
  std::vector<int> comp_lowest(static_cast<std::size_t>(inside), -1);
  if (inside > 0) {
    for (int v = 0; v < static_cast<int>(P.size()); ++v) {
      const int c = slot[L.component[v]];
      if (c < 0) continue;
      comp_vertices[c].push_back(v);  // increasing
      int& low = comp_lowest[c];
      if (low < 0 || point_less(P[v], P[low])) low = v;
    }
    for (int h = 0; h < H; ++h)
      if (L.fixed[h] && (twin[h] < 0 || h < twin[h])) {
        const int a = from(h), b = tri[h / 3][(h % 3 + 1) % 3];
        const int c = slot[L.component[a]];
        if (c >= 0) comp_edges[c].push_back({std::min(a, b), std::max(a, b)});
      }
    for (auto& e : comp_edges) std::sort(e.begin(), e.end());
  }

  // The outer walks, one after the other in `walks` (region r at walk_begin[r]), in parallel.
  std::vector<int> walk_begin, walks;
  region_lists(L.regions, walk_begin, walks, [&](int r, std::vector<int>& walk) {
    const int lowest = lowest_of[r];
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
    const std::size_t b0 = walk.size();
    int h = start;
    do {
      walk.push_back(from(h));
      int g = next_in_triangle(h);
      while (!L.fixed[g]) g = next_in_triangle(twin[g]);
      HODT_ASSERT(L.region[g / 3] == r);
      h = g;
      HODT_ASSERT(walk.size() - b0 <= static_cast<std::size_t>(H));
    } while (h != start);
    // Canonical start when the lowest vertex is visited more than once: the rotation that is
    // lexicographically least by coordinates.
    const int* w = walk.data() + b0;
    const std::size_t m = walk.size() - b0;
    std::size_t best = 0;
    for (std::size_t i = 1; i < m; ++i) {
      if (w[i] != lowest) continue;
      for (std::size_t s = 1; s < m; ++s) {
        const Point2& p = P[w[(i + s) % m]];
        const Point2& q = P[w[(best + s) % m]];
        if (point_less(p, q)) {
          best = i;
          break;
        }
        if (point_less(q, p)) break;
      }
    }
    std::rotate(walk.begin() + static_cast<std::ptrdiff_t>(b0),
                walk.begin() + static_cast<std::ptrdiff_t>(b0 + best), walk.end());
  });

  // Sort by the boundary walks, point by point (they start at their lowest vertex, so most
  // comparisons end at the first points, kept in the sorted records). No two regions have the
  // same walk (a half-edge is in one region), so the order is total: any sort gives it.
  struct Keyed {
    Point2 first;
    int r;
  };
  std::vector<Keyed> keyed(static_cast<std::size_t>(L.regions));
  for (int r = 0; r < L.regions; ++r) keyed[r] = {P[lowest_of[r]], r};
  tbb::parallel_sort(keyed.begin(), keyed.end(), [&](const Keyed& a, const Keyed& b) {
    if (point_less(a.first, b.first)) return true;
    if (point_less(b.first, a.first)) return false;
    return std::lexicographical_compare(
        walks.begin() + walk_begin[a.r], walks.begin() + walk_begin[a.r + 1],
        walks.begin() + walk_begin[b.r], walks.begin() + walk_begin[b.r + 1],
        [&](int u, int v) { return point_less(P[u], P[v]); });
  });

  std::vector<Region> sorted(static_cast<std::size_t>(L.regions));
  std::vector<int> rank(static_cast<std::size_t>(L.regions));
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, keyed.size(), 1 << 10),
      [&](const tbb::blocked_range<std::size_t>& range) {
        for (std::size_t i = range.begin(); i != range.end(); ++i) {
          const int r = keyed[i].r;
          rank[r] = static_cast<int>(i);
          Region& R = sorted[i];
          R.size = static_cast<std::size_t>(by_region.begin[r + 1] - by_region.begin[r]);
          R.boundary.assign(walks.begin() + walk_begin[r], walks.begin() + walk_begin[r + 1]);
          // Components strictly inside: every other component met, by lowest-leftmost vertex.
          const auto first = inner.begin() + inner_begin[r],
                     last = inner.begin() + inner_begin[r + 1];
          if (first == last) continue;
          std::sort(first, last, [&](int a, int b) {
            return point_less(P[comp_lowest[slot[a]]], P[comp_lowest[slot[b]]]);
          });
          R.components.reserve(static_cast<std::size_t>(last - first));
          for (auto it = first; it != last; ++it) {
            RegionComponent rc;
            rc.vertices = comp_vertices[slot[*it]];
            rc.edges = comp_edges[slot[*it]];
            R.components.push_back(std::move(rc));
          }
        }
      });
  if (triangle_region != nullptr) {
    triangle_region->resize(tri.size());
    tbb::parallel_for(std::size_t{0}, tri.size(),
                      [&](std::size_t t) { (*triangle_region)[t] = rank[L.region[t]]; });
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
