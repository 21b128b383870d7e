// SPDX-License-Identifier: GPL-3.0-or-later
// The fixed edges of a polygon domain (domain_fixed_edges.hpp).
//
// The CDT of all points with the boundary and the segments as constraints is copied into plain
// arrays (per triangle its corners, neighbours and constrained sides) and its triangles are
// labelled kept (inside the boundary, not in a hole's face) or not, by floods across the
// unconstrained sides. Each OrderK edge ab that bounds an empty order-<=k triangle is walked
// through the CDT from a to b (exact orientations): the CDT sides it properly crosses are
// recorded; a constrained one, or a vertex on the open segment, makes the edge unusable. An
// empty triangle whose three edges cross no constraint has its open interior inside one face of
// the segments (a segment meeting it would cross one of its sides: the triangle holds no point),
// the face of the CDT triangles on its side of any of its edges; it lies in the domain when
// that face is kept. The sides crossed by an edge of such a triangle are not fixed; every other
// CDT side with a kept triangle on it is. The regions are then the classes of kept CDT
// triangles across the sides that are not fixed, and each is turned into its outer walk and
// components as the point-set partition does.
#include "domain_fixed_edges.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <numeric>

#include "../detail/cdt_faces.hpp"
#include "../detail/orientation.hpp"
#include "hodt/error.hpp"

namespace hodt::detail {

namespace {

/// The CDT as arrays. Side i of triangle t is opposite v[t][i], from v[t][i+1] to v[t][i+2]
/// (t on its left); half-edge h = 3t + i.
struct Cdt {
  std::vector<std::array<int, 3>> v, nb;  // nb: -1 on the convex hull
  std::vector<std::array<char, 3>> cons;
  std::vector<char> kept;
  std::vector<int> twin;          // per half-edge, -1 on the convex hull
  std::vector<int> vt_begin, vt;  // triangles at each vertex (CSR)
  std::size_t size() const { return v.size(); }
};

int index_of(const std::array<int, 3>& t, int x) {
  return t[0] == x ? 0 : t[1] == x ? 1 : 2;
}

Cdt build_cdt(const Domain& d) {
  using K = cdt::K;
  using CDT = cdt::CDT;
  const auto& pts = d.points();
  CDT tr;
  std::vector<std::pair<K::Point_2, int>> input;
  input.reserve(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i)
    input.emplace_back(K::Point_2(pts[i].x, pts[i].y), static_cast<int>(i));
  tr.insert(input.begin(), input.end());
  std::vector<CDT::Vertex_handle> vh(pts.size());
  for (auto x = tr.finite_vertices_begin(); x != tr.finite_vertices_end(); ++x)
    vh[static_cast<std::size_t>(x->info())] = x;
  const auto& b = d.boundary();
  for (std::size_t i = 0; i < b.size(); ++i)
    tr.insert_constraint(vh[static_cast<std::size_t>(b[i])],
                         vh[static_cast<std::size_t>(b[(i + 1) % b.size()])]);
  for (const auto& [u, w] : d.segments())
    tr.insert_constraint(vh[static_cast<std::size_t>(u)], vh[static_cast<std::size_t>(w)]);
  HODT_ASSERT(tr.number_of_vertices() == pts.size());
  Cdt c;
  for (auto f = tr.all_faces_begin(); f != tr.all_faces_end(); ++f) f->info() = -1;
  int count = 0;
  for (auto f = tr.finite_faces_begin(); f != tr.finite_faces_end(); ++f) f->info() = count++;
  const auto T = static_cast<std::size_t>(count);
  c.v.resize(T);
  c.nb.resize(T);
  c.cons.resize(T);
  for (auto f = tr.finite_faces_begin(); f != tr.finite_faces_end(); ++f) {
    const auto t = static_cast<std::size_t>(f->info());
    for (int i = 0; i < 3; ++i) {
      c.v[t][static_cast<std::size_t>(i)] = f->vertex(i)->info();
      c.nb[t][static_cast<std::size_t>(i)] = f->neighbor(i)->info();
      c.cons[t][static_cast<std::size_t>(i)] = f->is_constrained(i) ? 1 : 0;
    }
  }
  // Kept: not reached from the outside or from a hole point across unconstrained sides.
  std::vector<char> out(T, 0);
  std::vector<int> stack;
  const auto flood = [&](int start) {
    if (out[static_cast<std::size_t>(start)]) return;
    out[static_cast<std::size_t>(start)] = 1;
    stack.push_back(start);
    while (!stack.empty()) {
      const auto t = static_cast<std::size_t>(stack.back());
      stack.pop_back();
      for (std::size_t i = 0; i < 3; ++i) {
        const int g = c.nb[t][i];
        if (g < 0 || c.cons[t][i] || out[static_cast<std::size_t>(g)]) continue;
        out[static_cast<std::size_t>(g)] = 1;
        stack.push_back(g);
      }
    }
  };
  for (std::size_t t = 0; t < T; ++t)
    for (std::size_t i = 0; i < 3; ++i)
      if (c.nb[t][i] < 0 && !c.cons[t][i]) flood(static_cast<int>(t));
  for (const Point2& h : d.holes()) {
    const CDT::Face_handle f = tr.locate(K::Point_2(h.x, h.y));
    if (!tr.is_infinite(f)) flood(f->info());  // a hole point on a segment is rejected by Domain
  }
  c.kept.resize(T);
  for (std::size_t t = 0; t < T; ++t) c.kept[t] = out[t] ? 0 : 1;
  c.twin.assign(3 * T, -1);
  for (std::size_t t = 0; t < T; ++t)
    for (std::size_t i = 0; i < 3; ++i) {
      const int g = c.nb[t][i];
      if (g < 0) continue;
      const auto& gn = c.nb[static_cast<std::size_t>(g)];
      const int j = gn[0] == static_cast<int>(t) ? 0 : gn[1] == static_cast<int>(t) ? 1 : 2;
      c.twin[3 * t + i] = 3 * g + j;
    }
  c.vt_begin.assign(pts.size() + 1, 0);
  for (const auto& tv : c.v)
    for (const int x : tv) ++c.vt_begin[static_cast<std::size_t>(x) + 1];
  for (std::size_t i = 0; i < pts.size(); ++i) c.vt_begin[i + 1] += c.vt_begin[i];
  c.vt.resize(static_cast<std::size_t>(c.vt_begin.back()));
  std::vector<int> pos(c.vt_begin.begin(), c.vt_begin.end() - 1);
  for (std::size_t t = 0; t < T; ++t)
    for (const int x : c.v[t])
      c.vt[static_cast<std::size_t>(pos[static_cast<std::size_t>(x)]++)] = static_cast<int>(t);
  return c;
}

/// What the walk of an OrderK edge a -> b (a < b) found.
struct EdgeWalk {
  enum : std::uint8_t { kOk, kConstraint, kDegenerate } status = kOk;
  bool left_kept = false, right_kept = false;  // the domain on its left / right
};

/// An empty order-<=k triangle lying in the domain: its three OrderK edges and its side of
/// each (0: left of edge(e)[0] -> edge(e)[1]).
struct Tri {
  std::uint32_t e[3];
  std::uint8_t side[3];
};

/// Walks the segment a -> b through the CDT; appends the half-edges it properly crosses to
/// `crossed`.
EdgeWalk walk(const Cdt& c, const std::vector<Point2>& pts, int a, int b,
              std::vector<int>& crossed) {
  EdgeWalk r;
  const Point2 &pa = pts[static_cast<std::size_t>(a)], &pb = pts[static_cast<std::size_t>(b)];
  const auto kept = [&](int t) { return t >= 0 && c.kept[static_cast<std::size_t>(t)]; };
  int t = -1, i = -1, L = -1, R = -1;
  for (int j = c.vt_begin[static_cast<std::size_t>(a)];
       j < c.vt_begin[static_cast<std::size_t>(a) + 1]; ++j) {
    const int f = c.vt[static_cast<std::size_t>(j)];
    const auto& tv = c.v[static_cast<std::size_t>(f)];
    const int ia = index_of(tv, a);
    const int p = tv[static_cast<std::size_t>((ia + 1) % 3)],
              q = tv[static_cast<std::size_t>((ia + 2) % 3)];
    if (p == b) {  // side a -> p is side (ia + 2) of f, f on its left
      r.left_kept = kept(f);
      r.right_kept =
          kept(c.nb[static_cast<std::size_t>(f)][static_cast<std::size_t>((ia + 2) % 3)]);
      return r;
    }
    if (q == b) {  // side q -> a is side (ia + 1) of f, f on the right of a -> q
      r.right_kept = kept(f);
      r.left_kept = kept(c.nb[static_cast<std::size_t>(f)][static_cast<std::size_t>((ia + 1) % 3)]);
      return r;
    }
    if (orient(pa, pts[static_cast<std::size_t>(p)], pb) == Sign::Positive &&
        orient(pa, pts[static_cast<std::size_t>(q)], pb) == Sign::Negative) {
      t = f, i = ia, R = p, L = q;
      break;
    }
  }
  if (t < 0) {  // along a side of the wedges: a vertex on the open segment ab
    r.status = EdgeWalk::kDegenerate;
    return r;
  }
  r.left_kept = r.right_kept = kept(t);
  for (;;) {
    const std::size_t h = 3 * static_cast<std::size_t>(t) + static_cast<std::size_t>(i);
    crossed.push_back(static_cast<int>(h));
    if (c.cons[static_cast<std::size_t>(t)][static_cast<std::size_t>(i)]) {
      r.status = EdgeWalk::kConstraint;
      return r;
    }
    const int g = c.nb[static_cast<std::size_t>(t)][static_cast<std::size_t>(i)];
    HODT_ASSERT(g >= 0);
    const auto& gv = c.v[static_cast<std::size_t>(g)];
    const int w = gv[0] != L && gv[0] != R ? gv[0] : gv[1] != L && gv[1] != R ? gv[1] : gv[2];
    if (w == b) return r;
    const Sign o = orient(pa, pb, pts[static_cast<std::size_t>(w)]);
    if (o == Sign::Zero) {
      r.status = EdgeWalk::kDegenerate;
      return r;
    }
    if (o == Sign::Positive) {  // w on the left: the walk leaves through side R w
      i = index_of(gv, L);
      L = w;
    } else {
      i = index_of(gv, R);
      R = w;
    }
    t = g;
  }
}

}  // namespace

DomainPartition domain_partition(const Domain& d, const OrderK& ok, int k) {
  HODT_ASSERT(!ok.restricted() && k <= ok.max_k());
  const auto& pts = d.points();
  const Cdt c = build_cdt(d);
  const std::size_t E = ok.edge_count(), T = c.size();

  // 1. Walk every OrderK edge that bounds an empty order-<=k triangle.
  const auto bounds_triangle = [&](std::size_t e) {
    for (int s = 0; s < 2; ++s)
      for (const ThirdPoint& tp : ok.third_points(e, s))
        if (tp.order <= k) return true;
    return false;
  };
  std::vector<EdgeWalk> ew(E);
  std::vector<char> needed(E, 0);
  constexpr std::size_t kBlock = 1 << 12;
  const std::size_t blocks = (E + kBlock - 1) / kBlock;
  std::vector<std::vector<int>> crossed(blocks);  // per block, the edges' crossings in order
  std::vector<std::uint32_t> cross_end(E, 0);     // end of edge e's crossings in its block
  tbb::parallel_for(std::size_t{0}, blocks, [&](std::size_t blk) {
    auto& out = crossed[blk];
    const std::size_t last = std::min(E, (blk + 1) * kBlock);
    for (std::size_t e = blk * kBlock; e < last; ++e) {
      if (bounds_triangle(e)) {
        needed[e] = 1;
        const auto [a, b] = ok.edge(e);
        ew[e] = walk(c, pts, a, b, out);
      }
      cross_end[e] = static_cast<std::uint32_t>(out.size());
    }
  });

  // 2. The triangles lying in the domain: each from its edge (a, b) of its two lowest corners,
  // per block of edges in order (the list does not depend on the threads).
  std::vector<std::vector<Tri>> found(blocks);
  tbb::parallel_for(std::size_t{0}, blocks, [&](std::size_t blk) {
    const std::size_t last = std::min(E, (blk + 1) * kBlock);
    for (std::size_t e = blk * kBlock; e < last; ++e) {
      if (!needed[e] || ew[e].status != EdgeWalk::kOk) continue;
      const auto [a, b] = ok.edge(e);
      for (int s = 0; s < 2; ++s) {
        if (!(s == 0 ? ew[e].left_kept : ew[e].right_kept)) continue;
        for (const ThirdPoint& tp : ok.third_points(e, s)) {
          if (tp.order > k || tp.c < b) continue;
          // Counter-clockwise (a, b, c) for the left side, (b, a, c) for the right: sides
          // w -> x and x -> u have the triangle on their left.
          const int u = s == 0 ? a : b, w = s == 0 ? b : a, x = tp.c;
          Tri t{{static_cast<std::uint32_t>(e), 0, 0}, {static_cast<std::uint8_t>(s), 0, 0}};
          bool in = true;
          const int ends[2][2] = {{w, x}, {x, u}};
          for (int j = 0; j < 2 && in; ++j) {
            const auto f = ok.find_edge(ends[j][0], ends[j][1]);
            HODT_ASSERT(f.has_value());
            const EdgeWalk& o = ew[*f];
            const bool left = ends[j][0] < ends[j][1];
            in = o.status == EdgeWalk::kOk && (left ? o.left_kept : o.right_kept);
            t.e[j + 1] = static_cast<std::uint32_t>(*f);
            t.side[j + 1] = left ? 0 : 1;
          }
          if (in) found[blk].push_back(t);
        }
      }
    }
  });
  std::vector<Tri> tris;
  {
    std::size_t total = 0;
    for (const auto& f : found) total += f.size();
    tris.reserve(total);
    for (auto& f : found) {
      tris.insert(tris.end(), f.begin(), f.end());
      std::vector<Tri>().swap(f);
    }
  }
  // Pruning: a triangle of a triangulation of the domain has on each side another triangle or
  // the outside of the domain. Triangles without are removed until none is left (a worklist),
  // which leaves fewer edges to cross the candidates: every triangle of every order-k
  // triangulation of the domain stays.
  const auto in_side = [&](std::size_t e, int s) {
    return s == 0 ? ew[e].left_kept : ew[e].right_kept;
  };
  std::vector<std::uint32_t> side_begin(2 * E + 1, 0), side_tris(3 * tris.size());
  for (const Tri& t : tris)
    for (int j = 0; j < 3; ++j) ++side_begin[2 * t.e[j] + t.side[j] + 1];
  for (std::size_t i = 0; i < 2 * E; ++i) side_begin[i + 1] += side_begin[i];
  {
    std::vector<std::uint32_t> pos(side_begin.begin(), side_begin.end() - 1);
    for (std::size_t i = 0; i < tris.size(); ++i)
      for (int j = 0; j < 3; ++j)
        side_tris[pos[2 * tris[i].e[j] + tris[i].side[j]]++] = static_cast<std::uint32_t>(i);
  }
  std::vector<std::uint32_t> alive_on(2 * E);
  for (std::size_t i = 0; i < 2 * E; ++i) alive_on[i] = side_begin[i + 1] - side_begin[i];
  std::vector<char> alive(tris.size(), 1);
  std::vector<std::uint32_t> work;
  for (std::size_t i = 0; i < tris.size(); ++i)
    for (int j = 0; j < 3; ++j) {
      const std::size_t e = tris[i].e[j];
      const int o = 1 - tris[i].side[j];
      if (in_side(e, o) && alive_on[2 * e + static_cast<std::size_t>(o)] == 0) {
        work.push_back(static_cast<std::uint32_t>(i));
        break;
      }
    }
  while (!work.empty()) {
    const std::uint32_t i = work.back();
    work.pop_back();
    if (!alive[i]) continue;
    alive[i] = 0;
    for (int j = 0; j < 3; ++j) {
      const std::size_t e = tris[i].e[j];
      const std::size_t key = 2 * e + tris[i].side[j], other = 2 * e + 1 - tris[i].side[j];
      if (--alive_on[key] != 0) continue;
      for (std::uint32_t q = side_begin[other]; q < side_begin[other + 1]; ++q)
        if (alive[side_tris[q]]) work.push_back(side_tris[q]);
    }
  }
  std::vector<unsigned char> used(E, 0);
  for (std::size_t i = 0; i < tris.size(); ++i)
    if (alive[i])
      for (int j = 0; j < 3; ++j) used[tris[i].e[j]] = 1;
  std::vector<Tri>().swap(tris);
  std::vector<std::uint32_t>().swap(side_tris);

  // 3. The CDT sides crossed by a used edge are not fixed.
  std::vector<std::atomic<unsigned char>> crossed_side(3 * T);
  for (auto& x : crossed_side) x.store(0, std::memory_order_relaxed);
  tbb::parallel_for(std::size_t{0}, blocks, [&](std::size_t blk) {
    const std::size_t first = blk * kBlock, last = std::min(E, (blk + 1) * kBlock);
    for (std::size_t e = first; e < last; ++e) {
      if (!used[e]) continue;
      const std::uint32_t from = e == first ? 0 : cross_end[e - 1];
      for (std::uint32_t j = from; j < cross_end[e]; ++j) {
        const int h = crossed[blk][j];
        crossed_side[static_cast<std::size_t>(h)].store(1, std::memory_order_relaxed);
        const int tw = c.twin[static_cast<std::size_t>(h)];
        if (tw >= 0) crossed_side[static_cast<std::size_t>(tw)].store(1, std::memory_order_relaxed);
      }
    }
  });
  const auto fixed_side = [&](std::size_t h) {
    return !crossed_side[h].load(std::memory_order_relaxed);
  };
  const auto ends = [&](std::size_t h) {
    const auto& tv = c.v[h / 3];
    return std::array<int, 2>{tv[(h % 3 + 1) % 3], tv[(h % 3 + 2) % 3]};
  };

  DomainPartition res;
  // 4. Regions: kept triangles joined across the sides that are not fixed.
  std::vector<int> region(T, -1);
  std::vector<int> stack;
  int regions = 0;
  for (std::size_t t0 = 0; t0 < T; ++t0) {
    if (!c.kept[t0] || region[t0] >= 0) continue;
    region[t0] = regions;
    stack.push_back(static_cast<int>(t0));
    while (!stack.empty()) {
      const auto t = static_cast<std::size_t>(stack.back());
      stack.pop_back();
      for (std::size_t i = 0; i < 3; ++i) {
        if (fixed_side(3 * t + i)) continue;
        const int g = c.nb[t][i];
        HODT_ASSERT(g >= 0 && c.kept[static_cast<std::size_t>(g)]);
        if (region[static_cast<std::size_t>(g)] >= 0) continue;
        region[static_cast<std::size_t>(g)] = regions;
        stack.push_back(g);
      }
    }
    ++regions;
  }
  // Per region: its triangles (CSR), then its fixed sides (the region on their left).
  const auto R = static_cast<std::size_t>(regions);
  std::vector<int> rt_begin(R + 1, 0), rt(0);
  for (std::size_t t = 0; t < T; ++t)
    if (region[t] >= 0) ++rt_begin[static_cast<std::size_t>(region[t]) + 1];
  for (std::size_t r = 0; r < R; ++r) rt_begin[r + 1] += rt_begin[r];
  rt.resize(static_cast<std::size_t>(rt_begin.back()));
  {
    std::vector<int> pos(rt_begin.begin(), rt_begin.end() - 1);
    for (std::size_t t = 0; t < T; ++t)
      if (region[t] >= 0)
        rt[static_cast<std::size_t>(pos[static_cast<std::size_t>(region[t])]++)] =
            static_cast<int>(t);
  }
  for (std::size_t h = 0; h < 3 * T; ++h) {
    if (!c.kept[h / 3] || !fixed_side(h)) continue;
    const auto [a, b] = ends(h);
    const int tw = c.twin[h];
    if (tw < 0 || !c.kept[static_cast<std::size_t>(tw) / 3]) {
      res.domain_boundary.push_back(sorted_edge(a, b));
      res.fixed.push_back(sorted_edge(a, b));
    } else if (a < b) {
      res.fixed.push_back({a, b});
    }
  }
  std::sort(res.fixed.begin(), res.fixed.end());
  std::sort(res.domain_boundary.begin(), res.domain_boundary.end());

  res.regions.resize(R);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, R, 64), [&](const auto& range) {
    std::vector<int> vs, parent, slot;
    std::vector<std::pair<int, int>> sd;
    std::vector<Edge> edges;
    for (std::size_t ri = range.begin(); ri != range.end(); ++ri) {
      vs.clear();
      sd.clear();
      for (int j = rt_begin[ri]; j < rt_begin[ri + 1]; ++j) {
        const auto t = static_cast<std::size_t>(rt[static_cast<std::size_t>(j)]);
        for (std::size_t i = 0; i < 3; ++i) {
          vs.push_back(c.v[t][i]);
          if (fixed_side(3 * t + i)) {
            const auto [a, b] = ends(3 * t + i);
            sd.emplace_back(a, b);  // a -> b has the region on its left
          }
        }
      }
      std::sort(vs.begin(), vs.end());
      vs.erase(std::unique(vs.begin(), vs.end()), vs.end());
      edges.clear();
      for (const auto& [a, b] : sd) edges.push_back(sorted_edge(a, b));
      std::sort(edges.begin(), edges.end());
      edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
      // The lowest-leftmost vertex is on the outer walk; start there, the region on the left.
      const auto lower = [&](int x, int y) {
        const Point2 &p = pts[static_cast<std::size_t>(x)], &q = pts[static_cast<std::size_t>(y)];
        return p.x < q.x || (p.x == q.x && p.y < q.y);
      };
      const int v0 = *std::min_element(vs.begin(), vs.end(), lower);
      const auto st =
          std::find_if(sd.begin(), sd.end(), [&](const auto& e) { return e.first == v0; });
      HODT_ASSERT(st != sd.end());
      Region& r = res.regions[ri];
      r.size = static_cast<std::size_t>(rt_begin[ri + 1] - rt_begin[ri]);
      r.boundary = face_walk(pts, edges, st->first, st->second);
      // Components: the other pieces of the region's fixed sides, and its free vertices.
      parent.resize(vs.size());
      std::iota(parent.begin(), parent.end(), 0);
      const auto id = [&](int x) {
        return static_cast<int>(std::lower_bound(vs.begin(), vs.end(), x) - vs.begin());
      };
      const auto find = [&](int x) {
        while (parent[static_cast<std::size_t>(x)] != x)
          x = parent[static_cast<std::size_t>(x)] =
              parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
        return x;
      };
      for (const auto& e : edges) parent[static_cast<std::size_t>(find(id(e[0])))] = find(id(e[1]));
      const int outer = find(id(v0));
      slot.assign(vs.size(), -1);
      for (std::size_t i = 0; i < vs.size(); ++i) {
        const int root = find(static_cast<int>(i));
        if (root == outer) continue;
        if (slot[static_cast<std::size_t>(root)] < 0) {
          slot[static_cast<std::size_t>(root)] = static_cast<int>(r.components.size());
          r.components.emplace_back();
        }
        r.components[static_cast<std::size_t>(slot[static_cast<std::size_t>(root)])]
            .vertices.push_back(vs[i]);
      }
      for (const auto& e : edges) {
        const int root = find(id(e[0]));
        if (root != outer)
          r.components[static_cast<std::size_t>(slot[static_cast<std::size_t>(root)])]
              .edges.push_back(e);
      }
    }
  });
  return res;
}

}  // namespace hodt::detail
