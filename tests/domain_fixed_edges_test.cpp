// SPDX-License-Identifier: GPL-3.0-or-later
// The fixed edges of a polygon domain with points, segments and holes (domain_fixed_edges.hpp):
// against a brute force (every empty order-<=k triangle in the domain, O(n^3) triples, checked
// by an exact point-in-polygon test of its centroid, and every candidate edge of CGAL's own
// constrained Delaunay triangulation), against the point set's fixed edges when the polygon is
// the convex hull, and the optima of the hull polygon against those of the point set.
#include "../src/solve/domain_fixed_edges.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "../src/detail/cdt_faces.hpp"
#include "hodt/domain.hpp"
#include "hodt/error.hpp"
#include "hodt/generate.hpp"
#include "hodt/measure.hpp"
#include "hodt/order_k.hpp"
#include "hodt/solve_domain.hpp"

namespace {

using hodt::Point2;
using hodt::Sign;
using Edge = std::array<int, 2>;

int sgn(Sign s) {
  return static_cast<int>(s);
}
Point2 scaled(const Point2& p, double f) {
  return {p.x * f, p.y * f};
}

/// +1 strictly inside the closed polygon `poly` (points, in order), 0 on it, -1 outside;
/// exact (orientation predicates and coordinate comparisons).
int point_in_polygon(const std::vector<Point2>& poly, const Point2& p) {
  int wn = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Point2 &u = poly[i], &v = poly[(i + 1) % poly.size()];
    const int o = sgn(hodt::orientation(u, v, p));
    if (o == 0 && std::min(u.x, v.x) <= p.x && p.x <= std::max(u.x, v.x) &&
        std::min(u.y, v.y) <= p.y && p.y <= std::max(u.y, v.y))
      return 0;
    if (u.y <= p.y && p.y < v.y && o > 0) ++wn;
    if (v.y <= p.y && p.y < u.y && o < 0) --wn;
  }
  return wn != 0 ? 1 : -1;
}

bool proper_cross(const std::vector<Point2>& p, Edge e, Edge f) {
  const auto o = [&](int a, int b, int c) {
    return sgn(hodt::orientation(p[static_cast<std::size_t>(a)], p[static_cast<std::size_t>(b)],
                                 p[static_cast<std::size_t>(c)]));
  };
  return o(e[0], e[1], f[0]) * o(e[0], e[1], f[1]) < 0 &&
         o(f[0], f[1], e[0]) * o(f[0], f[1], e[1]) < 0;
}

/// A test domain: small-integer coordinates (exact sums: centroids scaled by 3), the outer
/// boundary, interior points, segments and hole cycles (each a triangle of segments with no
/// point inside and the hole point inside).
struct Case {
  std::vector<Point2> pts;
  std::vector<int> boundary;
  std::vector<std::pair<int, int>> segments;
  std::vector<std::vector<int>> hole_cycles;
  std::vector<Point2> holes;
  std::string code() const {
    std::ostringstream s;
    s << "pts";
    for (const auto& p : pts) s << " (" << p.x << "," << p.y << ")";
    s << " boundary";
    for (int b : boundary) s << " " << b;
    s << " segments";
    for (const auto& [a, b] : segments) s << " " << a << "-" << b;
    s << " holes " << holes.size();
    return s.str();
  }
};

/// The brute force: the fixed edges (CDT edges with the domain on a side, not properly crossed
/// by an edge of any empty order-<=k triangle lying in the domain that survives the pruning:
/// one side without a triangle beyond it while the domain is there).
std::vector<Edge> brute_fixed(const Case& c, int k) {
  const auto& p = c.pts;
  const std::size_t n = p.size();
  // Exact centroids: 9 (u + v + w) / 3 = p3[u] + p3[v] + p3[w], against polygons scaled by 9.
  std::vector<Point2> p3(n);
  for (std::size_t i = 0; i < n; ++i) p3[i] = scaled(p[i], 3);
  std::vector<Point2> outer9;
  for (int b : c.boundary) outer9.push_back(scaled(p[static_cast<std::size_t>(b)], 9));
  std::vector<std::vector<Point2>> holes9;
  for (const auto& h : c.hole_cycles) {
    holes9.emplace_back();
    for (int v : h) holes9.back().push_back(scaled(p[static_cast<std::size_t>(v)], 9));
  }
  std::vector<Edge> cons;
  for (std::size_t i = 0; i < c.boundary.size(); ++i)
    cons.push_back({c.boundary[i], c.boundary[(i + 1) % c.boundary.size()]});
  for (const auto& [a, b] : c.segments) cons.push_back({a, b});
  // The centroid of (u, v, w) strictly inside the boundary, strictly outside every hole cycle.
  const auto in_domain = [&](int u, int v, int w) {
    const Point2 g{p3[static_cast<std::size_t>(u)].x + p3[static_cast<std::size_t>(v)].x +
                       p3[static_cast<std::size_t>(w)].x,
                   p3[static_cast<std::size_t>(u)].y + p3[static_cast<std::size_t>(v)].y +
                       p3[static_cast<std::size_t>(w)].y};
    if (point_in_polygon(outer9, g) <= 0) return false;
    for (const auto& h : holes9)
      if (point_in_polygon(h, g) >= 0) return false;
    return true;
  };
  const auto at = [&](int i) { return p[static_cast<std::size_t>(i)]; };
  std::vector<std::array<int, 3>> tris;  // empty order-<=k triangles in the domain, ccw
  for (int a = 0; a < static_cast<int>(n); ++a)
    for (int b = a + 1; b < static_cast<int>(n); ++b)
      for (int d = b + 1; d < static_cast<int>(n); ++d) {
        int o = sgn(hodt::orientation(at(a), at(b), at(d)));
        if (o == 0) continue;
        const int u = a, v = o > 0 ? b : d, w = o > 0 ? d : b;  // counter-clockwise
        bool ok = true;
        int order = 0;
        for (int x = 0; x < static_cast<int>(n) && ok; ++x) {
          if (x == u || x == v || x == w) continue;
          if (sgn(hodt::orientation(at(u), at(v), at(x))) >= 0 &&
              sgn(hodt::orientation(at(v), at(w), at(x))) >= 0 &&
              sgn(hodt::orientation(at(w), at(u), at(x))) >= 0)
            ok = false;  // in the closed triangle
          if (sgn(hodt::in_circle(at(u), at(v), at(w), at(x))) > 0) ++order;
        }
        if (!ok || order > k) continue;
        const Edge sides[3] = {{u, v}, {v, w}, {w, u}};
        for (const auto& s : sides)
          for (const auto& e : cons)
            if (proper_cross(p, s, e)) ok = false;
        if (!ok) continue;
        if (!in_domain(u, v, w)) continue;
        tris.push_back({u, v, w});
      }
  // Pruning, by rounds until nothing changes: a triangle stays while each of its sides is on
  // the outer boundary or a hole cycle (the domain on the triangle's side only) or has another
  // staying triangle on its other side.
  std::set<Edge> outside_beyond;
  for (std::size_t i = 0; i < c.boundary.size(); ++i)
    outside_beyond.insert({c.boundary[i], c.boundary[(i + 1) % c.boundary.size()]});
  for (const auto& h : c.hole_cycles)
    for (std::size_t i = 0; i < h.size(); ++i) outside_beyond.insert({h[(i + 1) % h.size()], h[i]});
  std::vector<char> alive(tris.size(), 1);
  for (bool changed = true; changed;) {
    changed = false;
    std::set<Edge> directed;  // the sides of the staying triangles, counter-clockwise
    for (std::size_t i = 0; i < tris.size(); ++i)
      if (alive[i])
        for (int j = 0; j < 3; ++j) directed.insert({tris[i][j], tris[i][(j + 1) % 3]});
    for (std::size_t i = 0; i < tris.size(); ++i) {
      if (!alive[i]) continue;
      for (int j = 0; j < 3; ++j) {
        const Edge side{tris[i][j], tris[i][(j + 1) % 3]};
        if (!outside_beyond.count(side) && !directed.count({side[1], side[0]})) {
          alive[i] = 0;
          changed = true;
          break;
        }
      }
    }
  }
  std::set<Edge> crossing_edges;  // edges of the staying triangles
  for (std::size_t i = 0; i < tris.size(); ++i)
    if (alive[i])
      for (int j = 0; j < 3; ++j) {
        const int a = tris[i][j], b = tris[i][(j + 1) % 3];
        crossing_edges.insert({std::min(a, b), std::max(a, b)});
      }
  // CGAL's constrained Delaunay triangulation: its edges with a triangle in the domain on a
  // side (centroid test as above) are the candidates.
  using CDT = hodt::detail::cdt::CDT;
  using K = hodt::detail::cdt::K;
  CDT t;
  std::vector<CDT::Vertex_handle> vh(n);
  for (std::size_t i = 0; i < n; ++i) {
    vh[i] = t.insert(K::Point_2(p[i].x, p[i].y));
    vh[i]->info() = static_cast<int>(i);
  }
  for (const auto& e : cons)
    t.insert_constraint(vh[static_cast<std::size_t>(e[0])], vh[static_cast<std::size_t>(e[1])]);
  const auto face_in = [&](CDT::Face_handle f) {
    return !t.is_infinite(f) &&
           in_domain(f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info());
  };
  std::vector<Edge> fixed;
  for (auto e = t.finite_edges_begin(); e != t.finite_edges_end(); ++e) {
    const CDT::Face_handle f = e->first, g = f->neighbor(e->second);
    if (!face_in(f) && !face_in(g)) continue;
    const int a = f->vertex(CDT::ccw(e->second))->info(), b = f->vertex(CDT::cw(e->second))->info();
    const Edge ed{std::min(a, b), std::max(a, b)};
    bool crossed = false;
    for (const auto& x : crossing_edges)
      if (proper_cross(p, ed, x)) crossed = true;
    if (!crossed) fixed.push_back(ed);
  }
  std::sort(fixed.begin(), fixed.end());
  return fixed;
}

/// A random case: an outer grid polygon, points strictly inside it, a few segments between
/// them and hole triangles. Empty when the draw is not a valid domain.
std::optional<Case> random_case(std::uint64_t seed, std::size_t grid, std::size_t outer,
                                std::size_t inner, std::size_t nseg, std::size_t nholes) {
  Case c;
  std::mt19937_64 rng(seed);
  c.pts = hodt::random_grid_polygon(outer, grid, seed);
  for (std::size_t i = 0; i < c.pts.size(); ++i) c.boundary.push_back(static_cast<int>(i));
  std::set<std::pair<double, double>> used;
  for (const auto& q : c.pts) used.insert({q.x, q.y});
  std::uniform_int_distribution<int> coord(0, static_cast<int>(grid) - 1);
  const std::vector<Point2> outer_pts = c.pts;
  for (int tries = 0; tries < 2000 && c.pts.size() < outer + inner; ++tries) {
    const Point2 q{static_cast<double>(coord(rng)), static_cast<double>(coord(rng))};
    if (used.count({q.x, q.y}) || point_in_polygon(outer_pts, q) <= 0) continue;
    used.insert({q.x, q.y});
    c.pts.push_back(q);
  }
  const int n = static_cast<int>(c.pts.size());
  if (n == static_cast<int>(outer)) return std::nullopt;
  std::uniform_int_distribution<int> pick(static_cast<int>(outer), n - 1);
  const auto crosses_any = [&](Edge e) {
    for (std::size_t i = 0; i < c.boundary.size(); ++i)
      if (proper_cross(c.pts, e, {c.boundary[i], c.boundary[(i + 1) % c.boundary.size()]}))
        return true;
    for (const auto& [a, b] : c.segments)
      if ((a == e[0] && b == e[1]) || (a == e[1] && b == e[0]) || proper_cross(c.pts, e, {a, b}))
        return true;
    return false;
  };
  for (std::size_t h = 0; h < nholes; ++h) {
    const int a = pick(rng), b = pick(rng), d = pick(rng);
    if (a == b || b == d || a == d) continue;
    const int o = sgn(hodt::orientation(c.pts[static_cast<std::size_t>(a)],
                                        c.pts[static_cast<std::size_t>(b)],
                                        c.pts[static_cast<std::size_t>(d)]));
    if (o == 0) continue;
    const std::vector<int> cyc = o > 0 ? std::vector<int>{a, b, d} : std::vector<int>{a, d, b};
    std::vector<Point2> tri;
    for (int v : cyc) tri.push_back(c.pts[static_cast<std::size_t>(v)]);
    bool empty = true;
    for (int x = 0; x < n; ++x)
      if (x != a && x != b && x != d &&
          point_in_polygon(tri, c.pts[static_cast<std::size_t>(x)]) >= 0)
        empty = false;
    for (const auto& hc : c.hole_cycles)
      for (int v : hc)
        if (v == a || v == b || v == d) empty = false;
    if (!empty || crosses_any({a, b}) || crosses_any({b, d}) || crosses_any({d, a})) continue;
    c.segments.push_back({a, b});
    c.segments.push_back({b, d});
    c.segments.push_back({d, a});
    c.hole_cycles.push_back(cyc);
    c.holes.push_back({(tri[0].x + tri[1].x + tri[2].x) / 3, (tri[0].y + tri[1].y + tri[2].y) / 3});
  }
  for (std::size_t s = 0; s < nseg; ++s) {
    const int a = pick(rng), b = pick(rng);
    if (a == b || crosses_any({a, b})) continue;
    bool through = false;  // a point on the open segment
    for (int x = 0; x < n; ++x)
      if (x != a && x != b &&
          sgn(hodt::orientation(c.pts[static_cast<std::size_t>(a)],
                                c.pts[static_cast<std::size_t>(b)],
                                c.pts[static_cast<std::size_t>(x)])) == 0 &&
          point_in_polygon({c.pts[static_cast<std::size_t>(a)], c.pts[static_cast<std::size_t>(b)]},
                           c.pts[static_cast<std::size_t>(x)]) == 0)
        through = true;
    if (!through) c.segments.push_back({a, b});
  }
  return c;
}

std::optional<hodt::Domain> domain_of(const Case& c) {
  std::vector<std::pair<int, int>> segs;
  for (std::size_t i = 0; i < c.boundary.size(); ++i)
    segs.push_back({c.boundary[i], c.boundary[(i + 1) % c.boundary.size()]});
  segs.insert(segs.end(), c.segments.begin(), c.segments.end());
  try {
    return hodt::Domain::from_segments(c.pts, {}, segs, c.holes);
  } catch (const hodt::InputError&) {
    return std::nullopt;
  }
}

/// The fixed edges of `p` (the regions' walks and component edges, the walks' sides once) and
/// checks of the partition's shape: every fixed edge is on some region, sizes add up.
std::vector<Edge> edges_of_regions(const hodt::detail::DomainPartition& p) {
  std::set<Edge> s;
  for (const auto& r : p.regions) {
    for (std::size_t i = 0; i < r.boundary.size(); ++i) {
      const int a = r.boundary[i], b = r.boundary[(i + 1) % r.boundary.size()];
      s.insert({std::min(a, b), std::max(a, b)});
    }
    for (const auto& comp : r.components) s.insert(comp.edges.begin(), comp.edges.end());
  }
  return {s.begin(), s.end()};
}

TEST(DomainFixedEdgesTest, AgreesWithBruteForce) {
  std::size_t checked = 0, with_holes = 0, nontrivial = 0;
  for (std::uint64_t seed = 0; seed < 150; ++seed) {
    const std::size_t grid = seed % 3 == 0 ? 6 : 12;  // small grids: collinear, cocircular
    const auto c = random_case(seed, grid, 4 + seed % 6, 3 + seed % 7, seed % 4, seed % 3);
    if (!c) continue;
    const auto d = domain_of(*c);
    if (!d) continue;
    const int kmax = 4;
    const hodt::OrderK ok(d->points(), kmax);
    for (int k = 0; k <= std::min(kmax, ok.max_k()); ++k) {
      const auto part = hodt::detail::domain_partition(*d, ok, k);
      const auto expect = brute_fixed(*c, k);
      ASSERT_EQ(part.fixed, expect) << "seed " << seed << " k " << k << " " << c->code();
      EXPECT_EQ(edges_of_regions(part), part.fixed) << "seed " << seed << " k " << k;
      if (part.regions.size() > 1) ++nontrivial;
    }
    ++checked;
    if (!c->holes.empty()) ++with_holes;
  }
  EXPECT_GT(checked, 60u);
  EXPECT_GT(with_holes, 10u);
  EXPECT_GT(nontrivial, 100u);
}

/// The polygon of the convex hull of `p` (every hull point a vertex, collinear ones too).
hodt::Domain hull_polygon(const std::vector<Point2>& p, const std::vector<int>& hull) {
  std::vector<std::pair<int, int>> segs;
  for (std::size_t i = 0; i < hull.size(); ++i)
    segs.push_back({hull[i], hull[(i + 1) % hull.size()]});
  return hodt::Domain::from_segments(p, {}, segs, {});
}

std::vector<Point2> grid_points(std::size_t g) {
  std::vector<Point2> p;
  for (std::size_t i = 0; i < g; ++i)
    for (std::size_t j = 0; j < g; ++j)
      p.push_back({static_cast<double>(i), static_cast<double>(j)});
  return p;
}

TEST(DomainFixedEdgesTest, HullPolygonHasThePointSetsFixedEdges) {
  std::vector<std::vector<Point2>> sets = {hodt::random_points(300, 1),
                                           hodt::random_points(2000, 2), grid_points(12),
                                           hodt::random_disk_points(500, 3)};
  {  // a grid with random points missing (collinear hull sides, cocircular quadruples)
    std::mt19937_64 rng(4);
    std::vector<Point2> g;
    for (const auto& q : grid_points(20))
      if (rng() % 3 != 0) g.push_back(q);
    sets.push_back(g);
  }
  for (std::size_t si = 0; si < sets.size(); ++si) {
    const auto& p = sets[si];
    const hodt::OrderK ok(p, 5);
    const hodt::Domain d = hull_polygon(p, ok.delaunay().hull);
    for (int k = 0; k <= 5; ++k) {
      const auto part = hodt::detail::domain_partition(d, ok, k);
      EXPECT_EQ(part.fixed, ok.fixed_edges(k)) << "set " << si << " k " << k;
      EXPECT_EQ(edges_of_regions(part), part.fixed) << "set " << si << " k " << k;
    }
  }
}

TEST(DomainFixedEdgesTest, HullPolygonHasThePointSetsOptima) {
  // Every measure at k in `all`, min-weight and max-min-angle also at k in `two`. (On the grid
  // some bottleneck measures take long from k = 4 on, for the point set already:
  // max-min-circumradius at k = 4 on the 10 x 10 grid runs for minutes.)
  struct Set {
    std::vector<Point2> p;
    std::vector<int> all, two;
  };
  std::vector<Set> sets = {{hodt::random_points(1000, 11), {0, 1, 2, 3, 4, 5}, {}},
                           {grid_points(10), {0, 1, 2, 3}, {4, 5}},
                           {hodt::random_points(10000, 12), {}, {0, 3, 5}}};
  hodt::DomainSolveOptions o;
  o.find_lowest_order = false;
  for (std::size_t si = 0; si < sets.size(); ++si) {
    const auto& p = sets[si].p;
    const hodt::OrderK ok(p, 5, 0);
    const hodt::Domain ps = hodt::Domain::point_set(p);
    const hodt::Domain poly = hull_polygon(p, ok.delaunay().hull);
    for (const auto& name : hodt::decomposable_measure_names()) {
      const hodt::Measure& m = hodt::decomposable_measure(name);
      if (m.needs_z) continue;
      std::vector<int> ks = sets[si].all;
      if (name == "min-weight" || name == "max-min-angle")
        ks.insert(ks.end(), sets[si].two.begin(), sets[si].two.end());
      for (const int k : ks) {
        const auto a = hodt::solve_domain(ps, ok, k, m, o);
        const auto b = hodt::solve_domain(poly, ok, k, m, o);
        ASSERT_EQ(a.result.found, b.result.found) << si << " " << name << " k " << k;
        if (!a.result.found) continue;
        EXPECT_NEAR(a.result.value, b.result.value, 1e-9 * std::max(1.0, std::abs(a.result.value)))
            << si << " " << name << " k " << k;
        EXPECT_EQ(a.regions, b.regions) << si << " " << name << " k " << k;
      }
    }
  }
}

}  // namespace
