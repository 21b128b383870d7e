// SPDX-License-Identifier: GPL-3.0-or-later
// The MILP region solver (src/solve/region_milp) against independent answers:
//  - a whole small domain taken as one region (a point set: its hull walk with every inner
//    point an isolated component; a polygon with points and segments: its boundary and the
//    components of its segments and points) against the brute force of
//    tests/reference/domain_brute_force, every decomposable measure, k = 0..4 and unlimited,
//    on seeded random, grid (collinear, cocircular) and circle inputs;
//  - the fixed-edge regions of seeded random and grid point sets (n = 20..60, k = 1..7), each
//    region solved by the MILP and joined, against solve_domain (the Theorem 5 enumeration
//    and the walk DP), every measure: the same existence and value (1e-9 relative).
//  - the coupled program of the non-decomposable measures (solve_coupled_milp) on the same
//    whole small domains with z, every measure of the contract, k = 0..4: from an incumbent
//    worse than everything it finds the brute force's optimum, and from the optimum it proves
//    that nothing is better.
// Each returned triangulation is checked by validate_triangulation with its value recomputed.

#include "../src/solve/region_milp.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <numeric>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "hodt/domain.hpp"
#include "hodt/generate.hpp"
#include "hodt/measure.hpp"
#include "hodt/order_k.hpp"
#include "hodt/regions.hpp"
#include "hodt/solve_domain.hpp"
#include "hodt/triangulation.hpp"
#include "reference/domain_brute_force.hpp"
#include "reference/polygon_brute_force.hpp"
#include "reference/polygon_nd_reference.hpp"

namespace {

using hodt::Point2;
using Seg = std::array<int, 2>;

bool close(double a, double b) {
  if (a == b) return true;
  return std::fabs(a - b) <= 1e-9 * std::max({1.0, std::fabs(a), std::fabs(b)});
}

std::vector<std::string> measure_names() {
  std::vector<std::string> out;
  for (const auto& n : hodt::decomposable_measure_names())
    if (!hodt::decomposable_measure(n).needs_z) out.push_back(n);
  return out;
}

/// A domain as one region: outer walk counter-clockwise from its lowest-leftmost vertex, the
/// components of the segments and the points not on the walk.
struct WholeRegion {
  std::vector<int> boundary;
  std::vector<hodt::RegionComponent> components;
  std::vector<Seg> outer;  // sorted domain boundary edges
};

WholeRegion whole_region(const std::vector<Point2>& pts, std::vector<int> walk,
                         const std::vector<Seg>& segs) {
  WholeRegion w;
  // Counter-clockwise (signed area), then rotated to the lowest-leftmost vertex.
  double area = 0;
  for (std::size_t i = 0; i < walk.size(); ++i) {
    const Point2 &p = pts[static_cast<std::size_t>(walk[i])],
                 &q = pts[static_cast<std::size_t>(walk[(i + 1) % walk.size()])];
    area += p.x * q.y - p.y * q.x;
  }
  if (area < 0) std::reverse(walk.begin(), walk.end());
  const auto lower = [&](int a, int b) {
    const Point2 &p = pts[static_cast<std::size_t>(a)], &q = pts[static_cast<std::size_t>(b)];
    return p.x < q.x || (p.x == q.x && p.y < q.y);
  };
  std::rotate(walk.begin(), std::min_element(walk.begin(), walk.end(), lower), walk.end());
  w.boundary = walk;
  for (std::size_t i = 0; i < walk.size(); ++i) {
    const int a = walk[i], b = walk[(i + 1) % walk.size()];
    w.outer.push_back({std::min(a, b), std::max(a, b)});
  }
  std::sort(w.outer.begin(), w.outer.end());
  const int n = static_cast<int>(pts.size());
  std::vector<char> on_walk(static_cast<std::size_t>(n), 0);
  for (const int v : walk) on_walk[static_cast<std::size_t>(v)] = 1;
  std::vector<int> parent(static_cast<std::size_t>(n));
  std::iota(parent.begin(), parent.end(), 0);
  const auto find = [&](int x) {
    while (parent[static_cast<std::size_t>(x)] != x) x = parent[static_cast<std::size_t>(x)];
    return x;
  };
  for (const auto& s : segs) parent[static_cast<std::size_t>(find(s[0]))] = find(s[1]);
  std::map<int, hodt::RegionComponent> comps;
  for (int v = 0; v < n; ++v)
    if (!on_walk[static_cast<std::size_t>(v)]) comps[find(v)].vertices.push_back(v);
  for (const auto& s : segs)
    comps[find(s[0])].edges.push_back({std::min(s[0], s[1]), std::max(s[0], s[1])});
  for (auto& [r, c] : comps) {
    std::sort(c.edges.begin(), c.edges.end());
    w.components.push_back(c);
  }
  return w;
}

struct Case {
  std::string label;
  std::vector<Point2> pts;
  std::vector<int> boundary;  // empty: point set
  std::vector<Seg> segs;
};

hodt::Domain domain_of(const Case& c) {
  if (c.boundary.empty()) return hodt::Domain::point_set(c.pts);
  std::vector<std::pair<int, int>> segs;
  for (std::size_t i = 0; i < c.boundary.size(); ++i)
    segs.emplace_back(c.boundary[i], c.boundary[(i + 1) % c.boundary.size()]);
  for (const auto& s : c.segs) segs.emplace_back(s[0], s[1]);
  return hodt::Domain::from_segments(c.pts, {}, segs, {});
}

std::vector<Point2> distinct_random(std::mt19937_64& rng, std::size_t n, int grid) {
  std::vector<Point2> p;
  std::uniform_int_distribution<int> d(0, grid - 1);
  while (p.size() < n) {
    const Point2 q{static_cast<double>(d(rng)), static_cast<double>(d(rng))};
    if (std::find(p.begin(), p.end(), q) == p.end()) p.push_back(q);
  }
  return p;
}

bool degenerate(const std::vector<Point2>& p) {
  for (std::size_t c = 2; c < p.size(); ++c)
    if (hodt::orientation(p[0], p[1], p[c]) != hodt::Sign::Zero) return false;
  return true;
}

std::vector<Case> small_cases() {
  std::vector<Case> out;
  std::mt19937_64 rng(1515);
  // Point sets: random on fine and coarse grids (collinear and cocircular points), a circle.
  for (int i = 0; i < 40; ++i) {
    const std::size_t n = 5 + static_cast<std::size_t>(i % 5);
    Case c{"points " + std::to_string(i), distinct_random(rng, n, i % 2 ? 1000 : 4), {}, {}};
    if (degenerate(c.pts)) continue;
    out.push_back(c);
  }
  {
    Case c{"circle + centre", {}, {}, {}};
    for (int i = 0; i < 8; ++i) {
      const double a[8][2] = {{5, 0}, {3, 4}, {0, 5}, {-4, 3}, {-5, 0}, {-3, -4}, {0, -5}, {4, -3}};
      c.pts.push_back({a[i][0], a[i][1]});
    }
    c.pts.push_back({0, 0});
    out.push_back(c);
  }
  // Polygons with points (and a segment) inside: a convex or concave outline, inner points.
  const std::vector<std::vector<Point2>> outlines = {
      {{0, 0}, {8, 0}, {8, 8}, {0, 8}},
      {{0, 0}, {10, 0}, {10, 10}, {5, 4}, {0, 10}},
      {{0, 0}, {6, 0}, {9, 4}, {6, 8}, {0, 8}, {-3, 4}},
  };
  for (int i = 0; i < 30; ++i) {
    const auto& poly = outlines[static_cast<std::size_t>(i) % outlines.size()];
    Case c{"polygon " + std::to_string(i), poly, {}, {}};
    for (std::size_t j = 0; j < poly.size(); ++j) c.boundary.push_back(static_cast<int>(j));
    const std::size_t want = 1 + static_cast<std::size_t>(i % 4);
    std::uniform_int_distribution<int> d(1, 7);
    for (int tries = 0; tries < 200 && c.pts.size() < poly.size() + want; ++tries) {
      const Point2 q{static_cast<double>(d(rng)), static_cast<double>(d(rng))};
      if (std::find(c.pts.begin(), c.pts.end(), q) != c.pts.end()) continue;
      if (hodt::reference::exact_point_in_polygon(poly, q) != 1) continue;
      c.pts.push_back(q);
    }
    const int h = static_cast<int>(poly.size()), n = static_cast<int>(c.pts.size());
    if (i % 3 == 0 && n - h >= 2) {  // one segment between two inner points, if it is clean
      const int a = h, b = h + 1;
      bool ok = true;
      for (int v = 0; v < n && ok; ++v)
        if (v != a && v != b &&
            hodt::reference::exact_on_segment(c.pts[static_cast<std::size_t>(a)],
                                              c.pts[static_cast<std::size_t>(b)],
                                              c.pts[static_cast<std::size_t>(v)]))
          ok = false;
      for (int j = 0; j < h && ok; ++j)
        if (hodt::reference::exact_segments_meet(
                c.pts[static_cast<std::size_t>(a)], c.pts[static_cast<std::size_t>(b)],
                poly[static_cast<std::size_t>(j)], poly[static_cast<std::size_t>((j + 1) % h)]))
          ok = false;
      if (ok) c.segs.push_back({a, b});
    }
    out.push_back(c);
  }
  return out;
}

/// The MILP over the whole domain as one region, for measure m and order k.
hodt::detail::RegionMilpResult milp_whole(const Case& c, const hodt::OrderK& ok,
                                          const hodt::Measure& m, int k, const WholeRegion& w,
                                          bool branch_always) {
  static const std::vector<double> no_z;
  const auto on_boundary = [&](int a, int b) {
    return std::binary_search(w.outer.begin(), w.outer.end(), Seg{std::min(a, b), std::max(a, b)});
  };
  hodt::detail::RegionMilpOptions o;
  o.branch_always = branch_always;
  return hodt::detail::solve_region_milp(c.pts, no_z, ok, k, m, on_boundary, w.boundary,
                                         w.components, o);
}

TEST(RegionMilp, WholeSmallDomainsMatchTheBruteForce) {
  std::size_t cases = 0, found = 0, not_found = 0, with_components = 0, branched = 0, index = 0;
  for (const Case& c : small_cases()) {
    // Every third input also through CBC's branch and bound (the LP shortcut off).
    const bool branch_always = index++ % 3 == 0;
    const hodt::Domain dom = domain_of(c);
    const hodt::reference::BruteDomain brute(c.pts, c.boundary, c.segs);
    const int n = static_cast<int>(c.pts.size());
    const hodt::OrderK ok(c.pts, n - 3);
    std::vector<int> walk = c.boundary;
    if (walk.empty()) walk = ok.delaunay().hull;
    const WholeRegion w = whole_region(c.pts, walk, c.segs);
    for (const auto& name : measure_names()) {
      const hodt::Measure& m = hodt::decomposable_measure(name);
      const auto& rm = hodt::reference::reference_measure(name);
      for (int k = 0; k <= 5; ++k) {
        const int kk = k == 5 ? n - 3 : std::min(k, n - 3);
        const auto want = brute.optimum(rm, k == 5 ? std::nullopt : std::optional<int>(kk));
        const auto got = milp_whole(c, ok, m, kk, w, branch_always);
        ++cases;
        if (!w.components.empty()) ++with_components;
        if (!got.lp_integral) ++branched;
        const std::string what = c.label + " " + name + " k=" + std::to_string(kk) + "\n" +
                                 hodt::reference::domain_as_code(c.pts, c.boundary, c.segs);
        ASSERT_EQ(got.found, want.found) << what;
        if (!want.found) {
          EXPECT_TRUE(got.infeasible) << what;
          ++not_found;
          continue;
        }
        ++found;
        EXPECT_TRUE(got.optimal) << what;
        EXPECT_TRUE(close(got.value, want.value))
            << what << "\nmilp " << got.value << " brute " << want.value;
        hodt::Triangulation t;
        t.triangles = got.triangles;
        t.orders = got.orders;
        for (const int o : t.orders) t.max_order = std::max(t.max_order, o);
        EXPECT_NO_THROW(hodt::validate_triangulation(dom, t.triangles)) << what;
        EXPECT_LE(t.max_order, kk) << what;
        EXPECT_TRUE(close(hodt::measure_value(m, dom, t), want.value)) << what;
      }
    }
  }
  EXPECT_GT(found, 1000u);
  EXPECT_GT(not_found, 20u);
  EXPECT_GT(with_components, 500u);
  EXPECT_GT(branched, 1000u);
  std::printf("cases %zu found %zu not found %zu branched %zu\n", cases, found, not_found,
              branched);
}

/// solve_domain with --region-solver milp (every region by the 0/1 program) and auto with the
/// enumeration limit at 0 (every region with components by it) on whole small inputs.
TEST(RegionMilp, SolveDomainMilpMatchesTheBruteForce) {
  std::size_t found = 0, milp_regions = 0, index = 0;
  for (const Case& c : small_cases()) {
    if (index++ % 2) continue;  // every other input (the first test has them all)
    const hodt::Domain dom = domain_of(c);
    const hodt::reference::BruteDomain brute(c.pts, c.boundary, c.segs);
    const int n = static_cast<int>(c.pts.size());
    const hodt::OrderK ok(c.pts, n - 3);
    for (const auto& name : measure_names()) {
      const hodt::Measure& m = hodt::decomposable_measure(name);
      const auto& rm = hodt::reference::reference_measure(name);
      for (int k = 0; k <= 4; ++k) {
        const int kk = std::min(k, n - 3);
        const auto want = brute.optimum(rm, kk);
        for (int mode = 0; mode < 2; ++mode) {
          hodt::DomainSolveOptions o;
          o.threads = 1;
          o.region_solver = mode == 0 ? hodt::DomainSolveOptions::RegionSolver::Milp
                                      : hodt::DomainSolveOptions::RegionSolver::Auto;
          o.enumerate_limit = 0;
          const auto got = hodt::solve_domain(dom, ok, kk, m, o);
          const std::string what = c.label + " " + name + " k=" + std::to_string(kk) + " mode " +
                                   std::to_string(mode) + "\n" +
                                   hodt::reference::domain_as_code(c.pts, c.boundary, c.segs);
          ASSERT_EQ(got.status == hodt::DomainSolveResult::Status::Found, want.found) << what;
          if (!want.found) {
            if (got.result.lowest_order)
              EXPECT_EQ(*got.result.lowest_order, want.lowest_order) << what;
            continue;
          }
          ++found;
          milp_regions += got.milp_regions;
          EXPECT_TRUE(got.proven_optimal) << what;
          EXPECT_TRUE(close(got.result.value, want.value))
              << what << "\n"
              << got.result.value << " vs " << want.value;
          EXPECT_NO_THROW(hodt::validate_triangulation(dom, got.result.triangulation.triangles))
              << what;
          EXPECT_LE(got.result.triangulation.max_order, kk) << what;
        }
      }
    }
  }
  EXPECT_GT(found, 1000u);
  EXPECT_GT(milp_regions, 800u);
}

/// Whether {a, b} is an edge of the convex hull of an OrderK's points (its Delaunay hull walk):
/// the domain boundary of a point set.
class HullEdges {
 public:
  explicit HullEdges(const hodt::OrderK& ok) {
    const auto& hv = ok.delaunay().hull;
    for (std::size_t j = 0; j < hv.size(); ++j)
      edges_.push_back(
          {std::min(hv[j], hv[(j + 1) % hv.size()]), std::max(hv[j], hv[(j + 1) % hv.size()])});
    std::sort(edges_.begin(), edges_.end());
  }
  bool operator()(int a, int b) const {
    return std::binary_search(edges_.begin(), edges_.end(), Seg{std::min(a, b), std::max(a, b)});
  }

 private:
  std::vector<Seg> edges_;
};

/// The fixed-edge regions of a point set, each solved by the MILP, joined.
TEST(RegionMilp, FixedEdgeRegionsMatchTheEnumeration) {
  std::mt19937_64 rng(715);
  std::size_t regions = 0, multi = 0, compared = 0, max_components = 0;
  const std::vector<std::string> names = measure_names();
  for (int i = 0; i < 16; ++i) {
    const std::size_t n = 20 + static_cast<std::size_t>(rng() % 41);
    const std::vector<Point2> pts = distinct_random(rng, n, i % 3 == 0 ? 12 : 100000);
    if (degenerate(pts)) continue;
    const hodt::Domain dom = hodt::Domain::point_set(pts);
    const hodt::OrderK ok(pts, 7);
    const hodt::FixedEdgePartition part(ok);
    const HullEdges on_boundary(ok);
    for (int k = 1; k <= 7; ++k) {
      const std::vector<hodt::Region> rs = part.regions(k);
      const std::string& name = names[static_cast<std::size_t>(i * 7 + k) % names.size()];
      const hodt::Measure& m = hodt::decomposable_measure(name);
      hodt::DomainSolveOptions o;
      o.max_components = 7;
      o.threads = 1;
      const auto want = hodt::solve_domain(dom, ok, k, m, o);
      if (want.status == hodt::DomainSolveResult::Status::TooManyComponents) continue;
      hodt::Triangulation t;
      bool all = true;
      for (const auto& r : rs) {
        ++regions;
        if (r.components.size() > 1) ++multi;
        max_components = std::max(max_components, r.components.size());
        static const std::vector<double> no_z;
        const auto got = hodt::detail::solve_region_milp(pts, no_z, ok, k, m, on_boundary,
                                                         r.boundary, r.components);
        if (!got.found) {
          std::ostringstream d;
          d << "region walk";
          for (const int v : r.boundary) d << ' ' << v;
          for (const auto& cc : r.components) {
            d << " | comp";
            for (const int v : cc.vertices) d << ' ' << v;
            d << " edges";
            for (const auto& e : cc.edges) d << ' ' << e[0] << '-' << e[1];
          }
          d << " candidates " << got.candidates << " rows " << got.rows;
          std::printf("%s\n", d.str().c_str());
          all = false;
          break;
        }
        ASSERT_TRUE(got.optimal);
        t.triangles.insert(t.triangles.end(), got.triangles.begin(), got.triangles.end());
        t.orders.insert(t.orders.end(), got.orders.begin(), got.orders.end());
      }
      const std::string what = "set " + std::to_string(i) + " n=" + std::to_string(n) + " " + name +
                               " k=" + std::to_string(k);
      ASSERT_EQ(all, want.status == hodt::DomainSolveResult::Status::Found) << what;
      if (!all) continue;
      for (const int o2 : t.orders) t.max_order = std::max(t.max_order, o2);
      ASSERT_NO_THROW(hodt::validate_triangulation(dom, t.triangles)) << what;
      const double v = hodt::measure_value(m, dom, t);
      EXPECT_TRUE(close(v, want.result.value))
          << what << " milp " << v << " enumeration " << want.result.value;
      ++compared;
    }
  }
  EXPECT_GT(regions, 200u);
  EXPECT_GT(multi, 10u);
  EXPECT_GT(compared, 80u);
  std::printf("regions %zu with >1 component %zu (max %zu), compared %zu\n", regions, multi,
              max_components, compared);
}

/// Small whole numbers: many ties (a neighbour as high leaves a vertex no minimum).
std::vector<double> small_heights(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<double> z(n);
  for (auto& v : z) v = static_cast<double>(rng() % 4);
  return z;
}

TEST(RegionMilp, CoupledProgramMatchesTheBruteForce) {
  // The coupled program of the non-decomposable measures (solve_coupled_milp) over a whole
  // small domain as one region, with an incumbent worse than every triangulation and a trivial
  // bound: it must find the optimum itself. Then with the optimum as the incumbent: it must
  // prove it (no better triangulation).
  std::size_t cases = 0, found = 0, index = 0;
  for (const Case& c : small_cases()) {
    const auto z = small_heights(c.pts.size(), 77 + index++);
    const hodt::reference::BruteDomain brute(c.pts, c.boundary, c.segs);
    const int n = static_cast<int>(c.pts.size());
    const hodt::OrderK ok(c.pts, n - 3);
    std::vector<int> walk = c.boundary;
    if (walk.empty()) walk = ok.delaunay().hull;
    const WholeRegion w = whole_region(c.pts, walk, c.segs);
    hodt::Domain dom = domain_of(c);
    {
      std::vector<std::pair<int, int>> segs;
      if (c.boundary.empty()) {
        dom = hodt::Domain::point_set(c.pts, z);
      } else {
        for (std::size_t i = 0; i < c.boundary.size(); ++i)
          segs.emplace_back(c.boundary[i], c.boundary[(i + 1) % c.boundary.size()]);
        for (const auto& sg : c.segs) segs.emplace_back(sg[0], sg[1]);
        dom = hodt::Domain::from_segments(c.pts, z, segs, {});
      }
    }
    hodt::detail::CoupledMilpInput in;
    in.regions.push_back({&w.boundary, &w.components});
    for (const auto& e : w.outer) in.fixed.push_back(e);
    for (const auto& comp : w.components)
      for (const auto& e : comp.edges) in.fixed.push_back(e);
    std::sort(in.fixed.begin(), in.fixed.end());
    const auto on_boundary = [&](int a, int b) {
      return std::binary_search(w.outer.begin(), w.outer.end(),
                                Seg{std::min(a, b), std::max(a, b)});
    };
    for (const std::string& name : hodt::reference::ref_nd_names()) {
      const bool maximise = hodt::reference::ref_nd_maximise(name);
      for (int k = 0; k <= 4; ++k) {
        const int kk = std::min(k, n - 3);
        bool any = false;
        double opt = 0;
        for (std::size_t i = 0; i < brute.triangulations().size(); ++i) {
          if (brute.max_order(i) > kk) continue;
          const double v = hodt::reference::ref_nd_value(name, c.pts, z, brute.triangulations()[i]);
          if (!any || (maximise ? v > opt : v < opt)) opt = v;
          any = true;
        }
        if (!any) continue;  // (no triangulation: the coupled program's precondition fails)
        const std::string what = c.label + " " + name + " k=" + std::to_string(kk) + "\n" +
                                 hodt::reference::domain_as_code(c.pts, c.boundary, c.segs);
        ++cases;
        if (name == "min-max-degree") {
          in.measure = hodt::detail::CoupledMeasure::MaxDegree;
          in.incumbent = n + 1, in.bound = 0;
        } else if (name == "min-local-minima") {
          in.measure = hodt::detail::CoupledMeasure::LocalMinima;
          in.incumbent = n + 1, in.bound = 0;
        } else {
          in.measure = hodt::detail::CoupledMeasure::Pair;
          in.pair = &hodt::pair_measure(name);
          in.incumbent = maximise ? -1 : std::numeric_limits<double>::infinity();
          in.bound = maximise ? 3.0 * n : 0;
        }
        const auto got = hodt::detail::solve_coupled_milp(c.pts, z, ok, kk, on_boundary, in);
        ASSERT_TRUE(got.optimal) << what;
        if (n == 3 && in.measure == hodt::detail::CoupledMeasure::Pair) continue;  // no edge
        if (!got.improved && in.measure == hodt::detail::CoupledMeasure::LocalMinima) {
          // Every vertex has a fixed edge to one at most as high: no program, no minimum.
          EXPECT_EQ(opt, 0) << what;
          continue;
        }
        ASSERT_TRUE(got.improved) << what;
        hodt::Triangulation t;
        t.triangles = got.triangles;
        t.orders = got.orders;
        for (const int o : t.orders) t.max_order = std::max(t.max_order, o);
        ASSERT_NO_THROW(hodt::validate_triangulation(dom, t.triangles)) << what;
        EXPECT_LE(t.max_order, kk) << what;
        const double v = hodt::nondecomposable_value(name, dom, t);
        // (The reference computes area ratios in its own way: equal up to rounding.)
        EXPECT_TRUE(close(v, opt)) << what << " value " << v << " optimum " << opt;
        EXPECT_EQ(got.bound, v) << what;
        ++found;
        // The optimum as the incumbent: proven, nothing better.
        hodt::detail::CoupledMilpInput again = in;
        again.incumbent = v;
        const auto proof = hodt::detail::solve_coupled_milp(c.pts, z, ok, kk, on_boundary, again);
        EXPECT_TRUE(proof.optimal) << what;
        EXPECT_FALSE(proof.improved) << what;
        EXPECT_EQ(proof.bound, v) << what;
      }
    }
  }
  std::printf("coupled program: %zu cases, %zu solved\n", cases, found);
  EXPECT_GT(found, 800u);
}

}  // namespace

/// Large regions of uniform points at high k, whose components have cycles with edges
/// inside them (another region's): every region has a triangulation (its Delaunay triangles),
/// so the MILP must find one, no worse than the Delaunay triangles for min-weight, and the
/// joined result is a triangulation of the hull. (A component edge inside one of its own
/// cycles was once taken as facing the region on both sides: 4000 points at k = 10 had "no
/// triangulation".)
TEST(RegionMilp, EveryRegionOfLargeSetsAtHighOrderIsSolved) {
  std::size_t cyclic = 0, inner_edges = 0;
  for (const std::uint64_t seed : {15u, 16u}) {
    const std::vector<Point2> pts = hodt::random_points(4000, seed);
    const hodt::Domain dom = hodt::Domain::point_set(pts);
    const int k = 10;
    const hodt::OrderK ok(pts, k);
    const hodt::FixedEdgePartition part(ok);
    const HullEdges on_boundary(ok);
    const hodt::Measure& m = hodt::decomposable_measure("min-weight");
    hodt::Triangulation t;
    for (const auto& r : part.regions(k)) {
      for (const auto& c : r.components) {
        if (c.edges.size() < c.vertices.size()) continue;
        ++cyclic;
        // Its outer walk takes fewer sides than 2 per edge when an edge lies inside a cycle
        // on both sides; count components with more edges than a plain cycle has.
        if (c.edges.size() > c.vertices.size()) ++inner_edges;
      }
      static const std::vector<double> no_z;
      const auto got = hodt::detail::solve_region_milp(pts, no_z, ok, k, m, on_boundary, r.boundary,
                                                       r.components);
      ASSERT_TRUE(got.found) << "seed " << seed << " region of " << r.boundary.size()
                             << " walk vertices, " << r.components.size() << " components";
      ASSERT_TRUE(got.optimal);
      t.triangles.insert(t.triangles.end(), got.triangles.begin(), got.triangles.end());
      t.orders.insert(t.orders.end(), got.orders.begin(), got.orders.end());
    }
    for (const int o : t.orders) t.max_order = std::max(t.max_order, o);
    ASSERT_NO_THROW(hodt::validate_triangulation(dom, t.triangles)) << "seed " << seed;
    EXPECT_LE(t.max_order, k);
    hodt::Triangulation del;
    del.triangles = ok.delaunay().triangles;
    const double dv = hodt::measure_value(m, dom, del), v = hodt::measure_value(m, dom, t);
    EXPECT_LE(v, dv * (1 + 1e-9)) << "seed " << seed;
  }
  EXPECT_GT(cyclic, 0u);
  EXPECT_GT(inner_edges, 0u);
}
