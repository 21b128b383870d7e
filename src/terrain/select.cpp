// SPDX-License-Identifier: GPL-3.0-or-later
// Greedy insertion (Garland & Heckbert 1995, as hmm and pydelatin do): the vertices of a
// terrain TIN chosen by vertical error, on CGAL's Delaunay triangulation (exact predicates).
#include "hodt/select.hpp"

#include <CGAL/Convex_hull_traits_adapter_2.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/convex_hull_2.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <queue>
#include <string>
#include <tuple>

#include "hodt/error.hpp"
#include "hodt/predicates.hpp"

namespace hodt {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P = K::Point_2;

struct FaceInfo {
  std::uint64_t stamp = 0;
  std::vector<int> pts;  // the input points (not chosen) in the closed face
};
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
using Fb = CGAL::Triangulation_face_base_with_info_2<FaceInfo, K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Dt = CGAL::Delaunay_triangulation_2<K, Tds>;
using Face = Dt::Face_handle;

/// The lifted plane of a face, for the vertical distance of the points inside it: the
/// barycentric formula of the face's corners in CGAL's order, its constants computed once.
struct Plane {
  double ax, ay, ux, uy, vx, vy, det, za, dzb, dzc;
  Plane(const std::vector<double>& z, Face f) {
    const P &pa = f->vertex(0)->point(), &pb = f->vertex(1)->point(), &pc = f->vertex(2)->point();
    ax = pa.x(), ay = pa.y();
    ux = pb.x() - ax, uy = pb.y() - ay, vx = pc.x() - ax, vy = pc.y() - ay;
    det = ux * vy - uy * vx;
    za = z[static_cast<std::size_t>(f->vertex(0)->info())];
    dzb = z[static_cast<std::size_t>(f->vertex(1)->info())] - za;
    dzc = z[static_cast<std::size_t>(f->vertex(2)->info())] - za;
  }
  /// The vertical distance of the point (x, y, zr) to the plane.
  double error(double x, double y, double zr) const {
    const double wx = x - ax, wy = y - ay;
    const double lb = (wx * vy - wy * vx) / det, lc = (ux * wy - uy * wx) / det;
    return std::fabs(zr - (za + lb * dzb + lc * dzc));
  }
};

struct Entry {
  double err;
  int index;
  Face face;
  std::uint64_t stamp;
  bool operator<(const Entry& o) const {  // the largest error first, then the smallest index
    if (err != o.err) return err < o.err;
    return index > o.index;
  }
};

}  // namespace

Selection select_points(const Domain& d, const SelectionOptions& o) {
  if (!d.has_z()) throw InputError("--max-error/--max-points need elevations (z)");
  const std::size_t n = d.size();
  std::vector<P> pts(n);
  for (std::size_t i = 0; i < n; ++i) pts[i] = P(d.points()[i].x, d.points()[i].y);
  // The corners of the convex hull (its strictly convex vertices).
  std::vector<int> idx(n);
  for (std::size_t i = 0; i < n; ++i) idx[i] = static_cast<int>(i);
  std::vector<int> hull;
  using Traits = CGAL::Convex_hull_traits_adapter_2<K, CGAL::Pointer_property_map<P>::type>;
  CGAL::convex_hull_2(idx.begin(), idx.end(), std::back_inserter(hull),
                      Traits(CGAL::make_property_map(pts)));
  std::sort(hull.begin(), hull.end());
  if (o.max_points != 0 && o.max_points < hull.size())
    throw InputError("--max-points " + std::to_string(o.max_points) + " is below the " +
                     std::to_string(hull.size()) +
                     " corners of the convex hull, which are always "
                     "chosen");
  std::vector<char> chosen(n, 0);
  Dt dt;
  for (int h : hull) {
    dt.insert(pts[static_cast<std::size_t>(h)])->info() = h;
    chosen[static_cast<std::size_t>(h)] = 1;
  }
  std::size_t count = hull.size();
  const std::vector<double>& z = d.z();
  std::uint64_t stamp = 0;
  std::priority_queue<Entry> pq;
  // Queues the face's worst point (ties: the smallest index), found over its points.
  const auto rank = [&](Face f) {
    f->info().stamp = ++stamp;
    if (f->info().pts.empty()) return;
    const Plane plane(z, f);
    double worst = -1;
    int at = -1;
    for (int r : f->info().pts) {
      const auto ur = static_cast<std::size_t>(r);
      const double e = plane.error(pts[ur].x(), pts[ur].y(), z[ur]);
      if (e > worst || (e == worst && r < at)) worst = e, at = r;
    }
    pq.push({worst, at, f, f->info().stamp});
  };
  {
    Face hint;
    for (std::size_t i = 0; i < n; ++i) {
      if (chosen[i]) continue;
      Dt::Locate_type lt;
      int li;
      Face f = dt.locate(pts[i], lt, li, hint);
      if (lt == Dt::EDGE && dt.is_infinite(f)) f = f->neighbor(li);
      HODT_ASSERT(!dt.is_infinite(f) && lt != Dt::OUTSIDE_CONVEX_HULL && lt != Dt::VERTEX);
      f->info().pts.push_back(static_cast<int>(i));
      hint = f;
    }
    for (Face f : dt.finite_face_handles()) rank(f);
  }
  Selection out;
  std::vector<int> pool;
  // The finite faces around the inserted vertex v in CGAL's counter-clockwise order: each
  // with its corners after v (a, then b), its plane and its worst point so far.
  // A ray from v to a fan corner q: which side of it a point lies on, by CGAL's semi-static
  // filter for Orientation_2 (the same differences, products and error bound) with the ray's
  // differences computed once, and CGAL's exact predicate when the filter cannot decide.
  struct Ray {
    const P* q;
    double dx, dy, adx, ady;
  };
  const K::Orientation_2 orient = K().orientation_2_object();
  const auto side = [&orient](const P& pv, const Ray& ray, const P& pr) {
    const double prx = pr.x() - pv.x(), pry = pr.y() - pv.y();
    const double det = ray.dx * pry - prx * ray.dy;
    double maxx = std::max(ray.adx, std::fabs(prx)), maxy = std::max(ray.ady, std::fabs(pry));
    if (maxx > maxy) std::swap(maxx, maxy);
    if (maxx >= 1e-146 && maxy < 1e153) {
      const double eps = 8.8872057372592798e-16 * maxx * maxy;
      if (det > eps) return CGAL::LEFT_TURN;
      if (det < -eps) return CGAL::RIGHT_TURN;
    }
    return orient(pv, *ray.q, pr);
  };
  // The finite faces around the inserted vertex v in CGAL's counter-clockwise order: each
  // with its corners after v (a, then b), its plane and its worst point so far.
  struct Fan {
    Face face;
    Ray a, b;
    bool follows;  // a is the previous fan face's b (no infinite face between them)
    Plane plane;
    double worst;
    int at;
  };
  std::vector<Fan> fan;
  while (!pq.empty()) {
    const Entry top = pq.top();
    if (top.face->info().stamp != top.stamp) {
      pq.pop();
      continue;
    }
    if (o.max_error >= 0 && top.err <= o.max_error) break;
    if (o.max_points != 0 && count >= o.max_points) break;
    pq.pop();
    const Dt::Vertex_handle v = dt.insert(pts[static_cast<std::size_t>(top.index)], top.face);
    v->info() = top.index;
    chosen[static_cast<std::size_t>(top.index)] = 1;
    ++count;
    // Every face around v is new or was rebuilt by the insertion's flips, and every face the
    // insertion destroyed is one of them (CGAL reuses faces): their points are re-bucketed.
    fan.clear();
    pool.clear();
    const P& pv = v->point();
    const auto ray = [&pv](const P& q) {
      const double dx = q.x() - pv.x(), dy = q.y() - pv.y();
      return Ray{&q, dx, dy, std::fabs(dx), std::fabs(dy)};
    };
    auto fc = dt.incident_faces(v), done = fc;
    bool after_finite = false, closed = true;
    do {
      Face f = fc;
      pool.insert(pool.end(), f->info().pts.begin(), f->info().pts.end());
      f->info().pts.clear();
      if (dt.is_infinite(f)) {
        after_finite = false, closed = false;
        continue;
      }
      const int j = f->index(v);
      fan.push_back({f, ray(f->vertex(Dt::ccw(j))->point()), ray(f->vertex(Dt::cw(j))->point()),
                     after_finite, Plane(z, f), -1.0, -1});
      after_finite = true;
    } while (++fc != done);
    const std::size_t m = fan.size();
    std::size_t last = 0;  // the face of the previous point: the next is often in it too
    for (std::size_t k = 0; k < pool.size(); ++k) {
      if (k + 16 < pool.size()) {
        const auto ahead = static_cast<std::size_t>(pool[k + 16]);
        __builtin_prefetch(&pts[ahead]);
        __builtin_prefetch(&z[ahead]);
      }
      const int r = pool[k];
      const auto ur = static_cast<std::size_t>(r);
      if (top.index == r) continue;  // the other points of a destroyed face are not chosen
      const P& pr = pts[ur];
      // r lies in the union of the fan's closed faces (the insertion's cavity) and is not v,
      // so it lies in the closed face (v, a, b) exactly when it lies in the closed wedge
      // between the rays v->a and v->b (less than a half-turn): r goes to the first such face
      // of the fan, as to the first closed face containing it. The previous point's face is
      // tried first; r on its ray a also lies in the face before it, which then comes first
      // (with no infinite face, the first face's ray a is the last face's ray b).
      Fan* home = nullptr;
      if (const CGAL::Orientation at_a = side(pv, fan[last].a, pr); at_a != CGAL::RIGHT_TURN) {
        if (const CGAL::Orientation at_b = side(pv, fan[last].b, pr); at_b != CGAL::LEFT_TURN) {
          std::size_t at = last;
          if (at_a == CGAL::COLLINEAR && last > 0 && fan[last].follows)
            at = last - 1;
          else if (at_b == CGAL::COLLINEAR && closed && last == m - 1)
            at = 0;
          home = &fan[at];
        }
      }
      if (home == nullptr) {
        CGAL::Orientation at_b = CGAL::COLLINEAR;
        for (std::size_t i = 0; i < m; ++i) {
          const Fan& w = fan[i];
          const CGAL::Orientation at_a = w.follows ? at_b : side(pv, w.a, pr);
          at_b = side(pv, w.b, pr);
          if (at_a != CGAL::RIGHT_TURN && at_b != CGAL::LEFT_TURN) {
            home = &fan[i];
            break;
          }
        }
      }
      last = static_cast<std::size_t>(home - fan.data());
      HODT_ASSERT(home != nullptr);
      const double e = home->plane.error(pr.x(), pr.y(), z[ur]);
      if (e > home->worst || (e == home->worst && r < home->at)) home->worst = e, home->at = r;
      home->face->info().pts.push_back(r);
    }
    for (Fan& w : fan) {
      w.face->info().stamp = ++stamp;
      if (w.at >= 0) pq.push({w.worst, w.at, w.face, w.face->info().stamp});
    }
  }
  while (!pq.empty() && pq.top().face->info().stamp != pq.top().stamp) pq.pop();
  out.max_error_delaunay = pq.empty() ? 0.0 : pq.top().err;
  for (std::size_t i = 0; i < n; ++i)
    if (chosen[i]) out.chosen.push_back(static_cast<int>(i));
  return out;
}

double max_vertical_error(const Domain& all, const std::vector<int>& chosen,
                          const Triangulation& t) {
  // The input points bucketed in a grid of about n cells; each triangle tests the points of
  // the cells its bounding box meets (closed triangle, exact orientation tests).
  const std::size_t n = all.size();
  double x0 = all.points()[0].x, x1 = x0, y0 = all.points()[0].y, y1 = y0;
  for (const Point2& p : all.points()) {
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
  const long side = std::max<long>(1, static_cast<long>(std::sqrt(static_cast<double>(n))));
  const double cw = (x1 - x0) / static_cast<double>(side),
               ch = (y1 - y0) / static_cast<double>(side);
  const auto cell = [&](double v, double lo, double w) {
    if (!(w > 0)) return 0L;
    const double c = std::floor((v - lo) / w);
    return std::clamp(static_cast<long>(c), 0L, side - 1);
  };
  std::vector<std::size_t> start(static_cast<std::size_t>(side * side) + 1, 0), items(n);
  for (const Point2& p : all.points())
    ++start[static_cast<std::size_t>(cell(p.y, y0, ch) * side + cell(p.x, x0, cw)) + 1];
  for (std::size_t i = 1; i < start.size(); ++i) start[i] += start[i - 1];
  {
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) {
      const Point2& p = all.points()[i];
      items[fill[static_cast<std::size_t>(cell(p.y, y0, ch) * side + cell(p.x, x0, cw))]++] = i;
    }
  }
  const auto& z = all.z();
  std::vector<char> seen(n, 0);
  double worst = 0;
  for (const auto& tri : t.triangles) {
    const int a = chosen[static_cast<std::size_t>(tri[0])],
              b = chosen[static_cast<std::size_t>(tri[1])],
              c = chosen[static_cast<std::size_t>(tri[2])];
    const Point2 &pa = all.point(a), &pb = all.point(b), &pc = all.point(c);
    const long cx0 = cell(std::min({pa.x, pb.x, pc.x}), x0, cw),
               cx1 = cell(std::max({pa.x, pb.x, pc.x}), x0, cw);
    const long cy0 = cell(std::min({pa.y, pb.y, pc.y}), y0, ch),
               cy1 = cell(std::max({pa.y, pb.y, pc.y}), y0, ch);
    const double ux = pb.x - pa.x, uy = pb.y - pa.y, vx = pc.x - pa.x, vy = pc.y - pa.y;
    const double det = ux * vy - uy * vx;
    const double za = z[static_cast<std::size_t>(a)];
    for (long cy = cy0; cy <= cy1; ++cy)
      for (long cx = cx0; cx <= cx1; ++cx) {
        const auto k = static_cast<std::size_t>(cy * side + cx);
        for (std::size_t j = start[k]; j < start[k + 1]; ++j) {
          const std::size_t i = items[j];
          const Point2& p = all.points()[i];
          if (orientation(pa, pb, p) == Sign::Negative ||
              orientation(pb, pc, p) == Sign::Negative || orientation(pc, pa, p) == Sign::Negative)
            continue;
          seen[i] = 1;
          const double wx = p.x - pa.x, wy = p.y - pa.y;
          const double lb = (wx * vy - wy * vx) / det, lc = (ux * wy - uy * wx) / det;
          const double e = std::fabs(z[i] - (za + lb * (z[static_cast<std::size_t>(b)] - za) +
                                             lc * (z[static_cast<std::size_t>(c)] - za)));
          worst = std::max(worst, e);
        }
      }
  }
  for (std::size_t i = 0; i < n; ++i)
    if (!seen[i]) throw InternalError("an input point lies in no triangle of the returned TIN");
  return worst;
}

SelectedDomain select_domain(const Domain& input, const SelectionOptions& options) {
  if (!input.is_point_set()) throw InputError("select_domain: the input is not a point set");
  if (!input.has_z()) throw InputError("select_domain: the input has no elevations (z)");
  SelectedDomain r;
  r.selection = select_points(input, options);
  std::vector<Point2> pts;
  std::vector<double> z;
  pts.reserve(r.selection.chosen.size());
  z.reserve(r.selection.chosen.size());
  for (int i : r.selection.chosen) {
    pts.push_back(input.point(i));
    z.push_back(input.z()[static_cast<std::size_t>(i)]);
  }
  r.domain = Domain::point_set(std::move(pts), std::move(z));
  return r;
}

}  // namespace hodt
