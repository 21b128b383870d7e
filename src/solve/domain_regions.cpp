// SPDX-License-Identifier: GPL-3.0-or-later
// The region phase of solve_domain (domain_regions.hpp): Silveira & van Kreveld, Section 5,
// Theorem 5, for a region with components, and Section 6 for the regions of a point set.
//
// A region is turned into a weakly simple polygon by one connection edge per component, from
// its highest vertex u to a higher vertex z (an OrderK edge, inside the region, crossing
// nothing). Components are processed from the highest u down, so z is on the outer boundary or
// on a component already connected, and the connections form a forest hanging from the outer
// boundary. The boundary walk of the cut region is the face traversal of its planar graph
// (outer walk, component edges, connections; angles compared exactly), and the DP of Equation
// (1) runs over walk positions (chord_graph.hpp: build_walk_graph). A chord (s, t) is usable
// when the segment leaves walk[s] inside the interior angle of occurrence s, arrives at walk[t]
// inside that of occurrence t, crosses no edge of the walk and passes through no vertex: then it
// lies inside the cut region, and every triangulation of the region that contains the
// connections is a triangulation of the walk (and conversely). The best over all combinations
// of connections is optimal: every order-k triangulation has, for each component, an edge from
// u to a higher vertex (u is surrounded by its neighbours), which is one of the candidates.
// The combinations are enumerated as the paper describes (connections.hpp): consecutive ones
// differ in one edge (a mixed-radix Gray order), and the crossing counters of the candidate
// edges are updated incrementally, so a combination's connections are known to be pairwise
// non-crossing in O(1) instead of O(h^2) segment tests.
//
// Regions: fixed edges are in every order-k triangulation, so an order-k triangulation is the
// union of order-k triangulations of the regions, which are independent; orders count every
// input point (the OrderK's). Point sets: the regions of FixedEdgePartition, triangle sides on
// the convex hull are the domain boundary. Polygons with points, segments and holes: every
// face of the segments (those of the holes left out) cut by the domain's own fixed order-k
// edges (domain_fixed_edges.hpp).
#include "domain_regions.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <mutex>
#include <numeric>

#include "connections.hpp"
#include "domain_fixed_edges.hpp"
#include "hodt/error.hpp"

namespace hodt::detail {

namespace {

int highest(const std::vector<Point2>& pts, const RegionComponent& c) {
  int u = c.vertices.front();
  for (const int v : c.vertices)
    if (higher(pts[static_cast<std::size_t>(v)], pts[static_cast<std::size_t>(u)])) u = v;
  return u;
}

/// The OrderK neighbours of the vertices `need`: edges of order-<=k triangles; for a point set
/// only the useful order-k edges (a region's triangulation is part of an order-k triangulation
/// of the whole set, so its edges are useful), which are fewer. Each block of edges is scanned
/// in parallel and the blocks are appended in edge order, so each list is in edge order.
void fill_neighbours(Context& cx, std::vector<int> need, bool useful_only,
                     const DomainSolveOptions& options) {
  if (need.empty()) {  // no component anywhere: no list (the loop below would scan every edge)
    cx.nb_vertex.clear();
    cx.nb_begin.assign(1, 0);
    cx.nb.clear();
    return;
  }
  std::sort(need.begin(), need.end());
  need.erase(std::unique(need.begin(), need.end()), need.end());
  cx.nb_vertex = need;
  std::vector<int> slot(cx.pts.size(), -1);  // per vertex: its index in need, -1 if not needed
  for (std::size_t i = 0; i < need.size(); ++i)
    slot[static_cast<std::size_t>(need[i])] = static_cast<int>(i);
  constexpr std::size_t kBlock = std::size_t{1} << 16;
  const std::size_t blocks = (cx.ok.edge_count() + kBlock - 1) / kBlock;
  std::vector<std::vector<std::array<int, 2>>> found(blocks);  // (slot, neighbour)
  with_threads(options.threads, [&] {
    tbb::parallel_for(std::size_t{0}, blocks, [&](std::size_t blk) {
      const std::size_t last = std::min(cx.ok.edge_count(), (blk + 1) * kBlock);
      for (std::size_t e = blk * kBlock; e < last; ++e) {
        if (useful_only && cx.ok.useful_order(e) > cx.k) continue;
        const auto [a, b] = cx.ok.edge(e);
        if (const int i = slot[static_cast<std::size_t>(a)]; i >= 0) found[blk].push_back({i, b});
        if (const int i = slot[static_cast<std::size_t>(b)]; i >= 0) found[blk].push_back({i, a});
      }
    });
  });
  cx.nb_begin.assign(need.size() + 1, 0);
  for (const auto& f : found)
    for (const auto& [i, v] : f) ++cx.nb_begin[static_cast<std::size_t>(i) + 1];
  for (std::size_t i = 0; i < need.size(); ++i) cx.nb_begin[i + 1] += cx.nb_begin[i];
  cx.nb.resize(static_cast<std::size_t>(cx.nb_begin.back()));
  std::vector<int> pos(cx.nb_begin.begin(), cx.nb_begin.end() - 1);
  for (const auto& f : found)
    for (const auto& [i, v] : f)
      cx.nb[static_cast<std::size_t>(pos[static_cast<std::size_t>(i)]++)] = v;
}

}  // namespace

/// Best triangulation of a region with components: every combination of connections.
RegionOut solve_region(const WalkSolver& solver, const RegionIn& r) {
  const Context& cx = solver.cx;
  const std::vector<int>& bnd = *r.boundary;
  if (solver.take_whole(r, -1)) return solver.solve_whole(r);
  if (r.components->empty()) return solver.solve_boundary(bnd, r.id);
  // Components from the highest top vertex down; candidates: OrderK edges to higher vertices
  // that are free segments of the region (outer walk and component edges as constraints).
  std::vector<std::pair<int, const RegionComponent*>> comps;
  for (const auto& c : *r.components) comps.emplace_back(highest(cx.pts, c), &c);
  std::sort(comps.begin(), comps.end(), [&](const auto& a, const auto& b) {
    return higher(cx.pts[static_cast<std::size_t>(a.first)],
                  cx.pts[static_cast<std::size_t>(b.first)]);
  });
  std::vector<Edge> base;
  for (std::size_t i = 0; i < bnd.size(); ++i)
    base.push_back(sorted_edge(bnd[i], bnd[(i + 1) % bnd.size()]));
  std::vector<int> verts = bnd;
  for (const auto& [u, c] : comps) {
    base.insert(base.end(), c->edges.begin(), c->edges.end());
    verts.insert(verts.end(), c->vertices.begin(), c->vertices.end());
  }
  std::sort(base.begin(), base.end());
  base.erase(std::unique(base.begin(), base.end()), base.end());
  std::sort(verts.begin(), verts.end());
  verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
  const detail::DiagonalOracle free_seg(cx.pts, verts, base);
  std::vector<std::vector<Edge>> cand(comps.size());
  for (std::size_t i = 0; i < comps.size(); ++i) {
    const int u = comps[i].first;
    for (const int zv : cx.neighbours(u)) {
      if (!higher(cx.pts[static_cast<std::size_t>(zv)], cx.pts[static_cast<std::size_t>(u)]))
        continue;
      if (!std::binary_search(verts.begin(), verts.end(), zv)) continue;
      if (std::binary_search(base.begin(), base.end(), sorted_edge(u, zv))) continue;
      if (free_seg.is_diagonal(u, zv)) cand[i].push_back({u, zv});
    }
    if (cand[i].empty()) return {};  // u cannot be joined by an order-k edge
  }
  double combinations = 1;
  for (const auto& c : cand) combinations *= static_cast<double>(c.size());
  if (solver.take_whole(r, combinations)) return solver.solve_whole(r);
  // The combinations in Gray order with incremental crossing counters (connections.hpp).
  std::vector<std::size_t> radix(comps.size());
  for (std::size_t i = 0; i < comps.size(); ++i) radix[i] = cand[i].size();
  detail::ConnectionCombos combos(std::move(radix),
                                  [&](std::size_t i, std::size_t a, std::size_t j, std::size_t b) {
                                    return segments_cross(cx.pts, cand[i][a], cand[j][b]);
                                  });
  const std::vector<std::size_t>& pick = combos.pick();
  RegionOut best;
  std::vector<Edge> edges;
  for (;;) {
    if (combos.valid()) {
      edges = base;
      for (std::size_t i = 0; i < comps.size(); ++i)
        edges.push_back(sorted_edge(cand[i][pick[i]][0], cand[i][pick[i]][1]));
      const std::vector<int> walk = face_walk(cx.pts, edges, bnd[0], bnd[1]);
      RegionOut o = solver.solve(walk, r.id);
      if (o.found) solver.merge(best, std::move(o));
    }
    if (!combos.next()) break;
  }
  return best;
}

bool prepare_regions(const Domain& domain, Context& cx, std::vector<Region>& regions,
                     std::vector<RegionIn>& in, DomainSolveResult& res,
                     const DomainSolveOptions& options) {
  if (domain.is_point_set()) {
    // The Delaunay triangulation's hull: every point on the convex hull, collinear ones
    // included, counter-clockwise (as convex_hull_with_collinear gives it, without a sort).
    const std::vector<int>& hull = cx.ok.delaunay().hull;
    for (std::size_t i = 0; i < hull.size(); ++i)
      cx.domain_boundary.push_back(sorted_edge(hull[i], hull[(i + 1) % hull.size()]));
    with_threads(options.threads, [&] { regions = FixedEdgePartition(cx.ok).regions(cx.k); });
  } else {
    // Each face of the segments cut by the domain's own fixed edges (domain_fixed_edges.hpp).
    with_threads(options.threads, [&] {
      DomainPartition p = domain_partition(domain, cx.ok, cx.k);
      regions = std::move(p.regions);
      cx.domain_boundary = std::move(p.domain_boundary);
    });
  }
  for (const auto& r : regions)
    in.push_back({&r.boundary, &r.components, static_cast<int>(in.size())});
  std::sort(cx.domain_boundary.begin(), cx.domain_boundary.end());
  cx.domain_boundary.erase(std::unique(cx.domain_boundary.begin(), cx.domain_boundary.end()),
                           cx.domain_boundary.end());
  cx.boundary_vertex.assign(cx.pts.size(), 0);
  for (const Edge& e : cx.domain_boundary)
    cx.boundary_vertex[static_cast<std::size_t>(e[0])] =
        cx.boundary_vertex[static_cast<std::size_t>(e[1])] = 1;
  res.regions = in.size();
  std::vector<int> need;
  for (std::size_t i = 0; i < in.size(); ++i) {
    const auto& comps = *in[i].components;
    res.max_components = std::max(res.max_components, comps.size());
    if (comps.size() > options.max_components && res.culprit_boundary.empty()) {
      res.status = DomainSolveResult::Status::TooManyComponents;
      res.culprit_boundary = *in[i].boundary;
      res.culprit_components = comps.size();
    }
    for (const auto& c : comps) need.push_back(highest(cx.pts, c));
  }
  if (res.status == DomainSolveResult::Status::TooManyComponents) return false;
  fill_neighbours(cx, std::move(need), domain.is_point_set(), options);
  return true;
}

// Largest first: they take longest.
std::vector<RegionOut> solve_regions(const WalkSolver& solver, const std::vector<RegionIn>& in,
                                     const DomainSolveOptions& options) {
  // Decreasing size, ties in region order: a stable counting sort (sizes are at most n).
  std::vector<std::size_t> size(in.size());
  std::size_t largest = 0;
  for (std::size_t i = 0; i < in.size(); ++i) {
    size[i] = in[i].boundary->size() + in[i].components->size();
    largest = std::max(largest, size[i]);
  }
  std::vector<std::size_t> first(largest + 2, 0);  // first[largest - s]: first slot of size s
  for (const std::size_t s : size) ++first[largest - s + 1];
  for (std::size_t s = 1; s < first.size(); ++s) first[s] += first[s - 1];
  std::vector<std::size_t> order(in.size());
  for (std::size_t i = 0; i < in.size(); ++i) order[first[largest - size[i]]++] = i;
  std::vector<RegionOut> out(in.size());
  std::atomic<std::size_t> done{0};
  std::mutex progress_mutex;
  const auto work = [&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, order.size(), 64), [&](const auto& range) {
      for (std::size_t j = range.begin(); j != range.end(); ++j)
        out[order[j]] = solve_region(solver, in[order[j]]);
      const std::size_t d = done += range.size();
      if (options.progress) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        options.progress(d, order.size());
      }
    });
  };
  with_threads(options.threads, work);
  return out;
}

// Each region copied into its own range in parallel.
bool join_regions(const std::vector<RegionOut>& out, Triangulation& t,
                  const DomainSolveOptions& options) {
  t = {};
  std::vector<std::size_t> tri_at(out.size() + 1, 0), order_at(out.size() + 1, 0);
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (!out[i].found) return false;
    tri_at[i + 1] = tri_at[i] + out[i].triangles.size();
    order_at[i + 1] = order_at[i] + out[i].orders.size();
  }
  t.triangles.resize(tri_at.back());
  t.orders.resize(order_at.back());
  with_threads(options.threads, [&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, out.size(), 1 << 10), [&](const auto& r) {
      for (std::size_t i = r.begin(); i != r.end(); ++i) {
        std::copy(out[i].triangles.begin(), out[i].triangles.end(),
                  t.triangles.begin() + static_cast<std::ptrdiff_t>(tri_at[i]));
        std::copy(out[i].orders.begin(), out[i].orders.end(),
                  t.orders.begin() + static_cast<std::ptrdiff_t>(order_at[i]));
      }
    });
  });
  for (const int o : t.orders) t.max_order = std::max(t.max_order, o);
  return true;
}

/// measure_value(m, domain, t) of the joined triangulation, bitwise equal: the same costs
/// (computed in parallel) folded in the same triangle order. For a point set the edges on
/// exactly one triangle of a triangulation of its convex hull are the hull's sides between
/// consecutive hull points, `cx.domain_boundary`, so the boundary flags need no edge sort;
/// other domains go through measure_value.
double joined_value(const Context& cx, const Measure& m, const Domain& domain,
                    const Triangulation& t, const DomainSolveOptions& options) {
  if (!domain.is_point_set() || t.triangles.empty() || t.orders.size() != t.triangles.size() ||
      &cx.pts != &domain.points() || &cx.z != &domain.z())
    return measure_value(m, domain, t);
  // The costs of one block of triangles at a time, in parallel, then folded.
  const std::size_t T = t.triangles.size();
  std::vector<double> cost(std::min<std::size_t>(T, std::size_t{1} << 16));
  double value = 0;
  with_threads(options.threads, [&] {
    for (std::size_t b = 0; b < T; b += cost.size()) {
      const std::size_t count = std::min(cost.size(), T - b);
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, 1 << 10), [&](const auto& r) {
        for (std::size_t j = r.begin(); j != r.end(); ++j) {
          const auto& tr = t.triangles[b + j];
          TriangleView v{&cx.pts, &cx.z, tr[0], tr[1], tr[2], t.orders[b + j], {}};
          for (int e = 0; e < 3; ++e) {
            const int a = tr[static_cast<std::size_t>(e)],
                      c = tr[static_cast<std::size_t>((e + 1) % 3)];
            v.boundary_edge[e] = cx.on_boundary(a, c);
          }
          cost[j] = m.cost(v);
        }
      });
      for (std::size_t j = 0; j < count; ++j)
        value = b + j == 0 ? cost[0] : combine(m, value, cost[j]);
    }
  });
  return value;
}

}  // namespace hodt::detail
