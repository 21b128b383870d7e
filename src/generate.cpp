// SPDX-License-Identifier: GPL-3.0-or-later
// Seeded random inputs. See generate.hpp.
//
// random_simple_polygon: space partitioning (Auer & Held, "Heuristics for the generation
// of random polygons", 1996). Two random points s1, s2 split the points by the line s1 s2; each
// side gets a chain s1 -> s2 (resp. s2 -> s1). A chain from f to l through a set S is built by
// picking a random s in S, a line through s and a random point of the open segment f l, and
// recursing on the two sides: f -> s and s -> l. Each chain lies in the convex hull of its set, and
// the hulls of the two sides of a split meet only at s (points on the split line go to the side of
// their ray from s), so the polygon is simple by induction. Exact integer predicates throughout
// (coordinates are integers scaled by 2^-53). The polygons are in general neither convex nor
// star-shaped. O(n log n) expected.
//
// Simple polygons in detail, on integer coordinates with exact __int128 predicates. Invariant of a
// chain task (S, f, l): the chain it emits runs from f to l through every point of S exactly once
// and lies in conv(S). A task picks s in S \ {f, l} and a line L through s with f strictly on one
// side and l strictly on the other; the points of L other than s go to the side of their ray from
// s. Then conv(S') and conv(S'') meet in conv(S' on L) and conv(S'' on L), two segments on opposite
// rays from s: only s. So the two sub-chains f -> s and s -> l meet only at s and their
// concatenation is simple.
//
// random_delaunay_polygon: peeling. Start from all Delaunay triangles of P (its convex
// hull) and repeatedly remove a triangle, picked uniformly at random among the candidates (seeded),
// that has exactly one edge on the boundary of the current region and whose third vertex is not on
// it yet: the region stays a triangulated topological disk and that vertex joins its boundary. This
// can get stuck (every such triangle's third vertex already on the boundary) with points left
// inside, and for random points it nearly always does beyond a few hundred points, leaving about 1%
// of them inside. So: for n <= 200, P = random_points(n, seed) is tried first (8 random orders;
// when one peels every point, the vertices are exactly those points); else, or when all stick, P is
// those points plus n / 16 + 8 further random points (and again more after two stuck tries), peeled
// until stuck or done, and then random ears (triangles with two boundary edges) are cut off until
// exactly n boundary vertices are left. Points left inside are not vertices. Deterministic: the
// triangles are put in a canonical order before peeling, and the Delaunay triangulation of random
// points is unique (no four cocircular points, with probability 1). The polygons are in general
// neither convex nor star-shaped. O(n log n) expected, dominated by the Delaunay triangulation.
//
// Delaunay polygons in detail: peel the Delaunay triangulation. The region R (a set of
// Delaunay triangles) starts as all of them, a triangulated disk (the convex hull). Removing a
// triangle of R with exactly one edge on the boundary of R and its third vertex w not on it keeps R
// a disk with a simple boundary cycle (the boundary edge is replaced by the path through w), and it
// keeps every point a vertex of R while moving w to the boundary. When every point is on the
// boundary the boundary cycle is the polygon; the triangles left are an order-0 triangulation of
// it.

#include "hodt/generate.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <random>
#include <set>
#include <stdexcept>
#include <unordered_set>

#include "hodt/delaunay.hpp"
#include "hodt/error.hpp"

namespace hodt {
namespace {

using i128 = __int128;

struct IPoint {
  std::int64_t x, y;
};

/// Uniform integer in [0, m) from one raw draw (multiply-high: deterministic, bias < m / 2^64).
std::uint64_t below(std::mt19937_64& rng, std::uint64_t m) {
  return static_cast<std::uint64_t>((static_cast<unsigned __int128>(rng()) * m) >> 64);
}

constexpr double kScale = 1.0 / 9007199254740992.0;  // 2^-53

std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t stream) {
  // splitmix64 of (seed, stream): distinct generators get unrelated streams.
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

/// n pairwise distinct integer points, each from draw() (later copies of a repeated point are
/// drawn again, in index order).
template <class Draw>
std::vector<IPoint> distinct_points_from(std::size_t n, Draw draw) {
  std::vector<IPoint> p(n);
  for (auto& q : p) q = draw();
  // Redraw the later copies of repeated points until none is left (practically never at 2^53).
  for (;;) {
    std::vector<std::size_t> order(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      if (p[a].x != p[b].x) return p[a].x < p[b].x;
      if (p[a].y != p[b].y) return p[a].y < p[b].y;
      return a < b;
    });
    std::vector<std::size_t> again;
    for (std::size_t i = 1; i < n; ++i)
      if (p[order[i]].x == p[order[i - 1]].x && p[order[i]].y == p[order[i - 1]].y)
        again.push_back(order[i]);
    if (again.empty()) return p;
    std::sort(again.begin(), again.end());
    for (std::size_t i : again) p[i] = draw();
  }
}

/// n pairwise distinct integer points with coordinates in [0, range) (range <= 2^53).
std::vector<IPoint> distinct_points(std::size_t n, std::uint64_t range, std::mt19937_64& rng) {
  return distinct_points_from(n, [&] {
    IPoint q;
    q.x = static_cast<std::int64_t>(below(rng, range));
    q.y = static_cast<std::int64_t>(below(rng, range));
    return q;
  });
}

/// Cross product (b - a) x (c - a), exact (coordinates below 2^62 in magnitude differences).
i128 cross3(const IPoint& a, const IPoint& b, const IPoint& c) {
  return static_cast<i128>(b.x - a.x) * (c.y - a.y) - static_cast<i128>(b.y - a.y) * (c.x - a.x);
}
i128 dot3(const IPoint& a, const IPoint& b, const IPoint& c) {
  return static_cast<i128>(b.x - a.x) * (c.x - a.x) + static_cast<i128>(b.y - a.y) * (c.y - a.y);
}

/// A polygon through all points (vertex order), or nullopt on a degenerate dead end.
/// \pre coordinates in [0, 2^53), pairwise distinct, at least 3 points.
std::optional<std::vector<int>> space_partition_polygon(const std::vector<IPoint>& pts,
                                                        std::mt19937_64& rng) {
  const std::size_t n = pts.size();
  const int s1 = static_cast<int>(below(rng, n));
  int s2 = static_cast<int>(below(rng, n - 1));
  if (s2 >= s1) ++s2;
  // No point may lie on the open segment s1 s2: move s2 to the collinear point nearest s1.
  {
    i128 best = dot3(pts[s1], pts[s2], pts[s2]);
    for (std::size_t i = 0; i < n; ++i) {
      if (static_cast<int>(i) == s1 || cross3(pts[s1], pts[s2], pts[i]) != 0) continue;
      const i128 t = dot3(pts[s1], pts[s2], pts[i]);
      if (t > 0 && t < best) {
        best = t;
        s2 = static_cast<int>(i);
      }
    }
  }
  // Split: left of s1->s2 (and points of the line beyond s2) make the chain s1 -> s2, the rest
  // (right, and points of the line before s1) the chain s2 -> s1.
  std::vector<int> idx;
  idx.reserve(n - 2);
  std::vector<int> right;
  const i128 len2 = dot3(pts[s1], pts[s2], pts[s2]);
  for (std::size_t i = 0; i < n; ++i) {
    const int v = static_cast<int>(i);
    if (v == s1 || v == s2) continue;
    const i128 c = cross3(pts[s1], pts[s2], pts[i]);
    if (c > 0 || (c == 0 && dot3(pts[s1], pts[s2], pts[i]) > len2))
      idx.push_back(v);
    else
      right.push_back(v);
  }
  const std::size_t mid0 = idx.size();
  idx.insert(idx.end(), right.begin(), right.end());
  right.clear();
  right.shrink_to_fit();

  struct Task {
    std::size_t lo, hi;  // idx[lo, hi): the points of the chain other than its ends
    int f, l;            // the chain runs f -> l; emits f and the inner points, not l
  };
  std::vector<Task> stack;
  stack.push_back({mid0, idx.size(), s2, s1});
  stack.push_back({0, mid0, s1, s2});
  std::vector<int> out;
  out.reserve(n);
  while (!stack.empty()) {
    const Task t = stack.back();
    stack.pop_back();
    if (t.lo == t.hi) {
      out.push_back(t.f);
      continue;
    }
    const IPoint& f = pts[t.f];
    const IPoint& l = pts[t.l];
    const std::size_t m = t.hi - t.lo;
    const std::size_t start = below(rng, m);
    std::size_t pick = 0;
    bool picked = false;
    i128 dx = 0, dy = 0;  // direction of the split line through s
    for (std::size_t j = 0; j < m; ++j) {
      const std::size_t at = t.lo + (start + j) % m;
      const IPoint& s = pts[idx[at]];
      const i128 o = cross3(f, l, s);
      if (o != 0) {
        // s + d / 2^16 is a point of the open segment f l: the line separates f from l.
        const i128 u = 1 + static_cast<i128>(below(rng, 65535));
        dx = static_cast<i128>(f.x - s.x) * (65536 - u) + static_cast<i128>(l.x - s.x) * u;
        dy = static_cast<i128>(f.y - s.y) * (65536 - u) + static_cast<i128>(l.y - s.y) * u;
      } else if (dot3(f, l, s) > 0 && dot3(l, f, s) > 0) {
        dx = -(static_cast<i128>(l.y) - f.y);  // s inside the segment: cross it at s
        dy = static_cast<i128>(l.x) - f.x;
      } else {
        continue;  // s on the line f l outside the segment: no line through s separates
      }
      pick = at;
      picked = true;
      break;
    }
    if (!picked) return std::nullopt;
    std::swap(idx[t.lo], idx[pick]);
    const int sv = idx[t.lo];
    const IPoint s = pts[sv];
    auto side = [&](const IPoint& p) { return dx * (p.y - s.y) - dy * (p.x - s.x); };
    if (side(f) < 0) {
      dx = -dx;
      dy = -dy;
    }
    // Partition idx[lo+1, hi): f's side first (with the points of the line on d's ray).
    std::size_t a = t.lo + 1, b = t.hi;
    while (a < b) {
      const IPoint& p = pts[idx[a]];
      const i128 sd = side(p);
      const bool first = sd > 0 || (sd == 0 && dx * (p.x - s.x) + dy * (p.y - s.y) > 0);
      if (first)
        ++a;
      else
        std::swap(idx[a], idx[--b]);
    }
    stack.push_back({a, t.hi, sv, t.l});
    stack.push_back({t.lo + 1, a, t.f, sv});
  }
  // Counter-clockwise: at the lowest vertex (lexicographic) the polygon turns left.
  std::size_t low = 0;
  for (std::size_t i = 1; i < n; ++i) {
    const IPoint& p = pts[out[i]];
    const IPoint& q = pts[out[low]];
    if (p.x < q.x || (p.x == q.x && p.y < q.y)) low = i;
  }
  const i128 turn = cross3(pts[out[(low + n - 1) % n]], pts[out[low]], pts[out[(low + 1) % n]]);
  if (turn < 0) std::reverse(out.begin(), out.end());
  if (turn == 0) return std::nullopt;  // (impossible for a simple polygon; defensive)
  return out;
}

bool all_collinear(const std::vector<IPoint>& p) {
  for (std::size_t i = 2; i < p.size(); ++i)
    if (cross3(p[0], p[1], p[i]) != 0) return false;
  return true;
}

/// Peels the Delaunay triangulation `tri` (neighbours `nb`, -1 across the hull) of n points at
/// random, then removes random ears (triangles with two boundary edges) while more than
/// `target` points are on the boundary. Returns the boundary cycle (counter-clockwise), or
/// nullopt when fewer than `target` points reached the boundary (stuck: every triangle with
/// exactly one boundary edge has its third vertex on the boundary already) or no ear is left.
/// With target = n it succeeds only when every point is a vertex.
std::optional<std::vector<int>> peel_delaunay(const std::vector<std::array<int, 3>>& tri,
                                              const std::vector<std::array<int, 3>>& nb,
                                              std::size_t n, std::size_t target,
                                              std::mt19937_64& rng) {
  const std::size_t m = tri.size();
  std::vector<char> alive(m, 1), on_boundary(n, 0);
  std::size_t boundary_count = 0;
  std::vector<int> cand;
  for (std::size_t t = 0; t < m; ++t)
    for (int i = 0; i < 3; ++i)
      if (nb[t][i] < 0) {
        for (int v : {tri[t][i], tri[t][(i + 1) % 3]})
          if (!on_boundary[v]) {
            on_boundary[v] = 1;
            ++boundary_count;
          }
        if (cand.empty() || cand.back() != static_cast<int>(t)) cand.push_back(static_cast<int>(t));
      }
  auto is_boundary = [&](int t, int i) {
    const int o = nb[t][i];
    return o < 0 || !alive[o];
  };
  auto pop_random = [&](std::vector<int>& from) {
    const std::size_t at = below(rng, from.size());
    const int t = from[at];
    from[at] = from.back();
    from.pop_back();
    return t;
  };
  while (boundary_count < n && !cand.empty()) {
    const int t = pop_random(cand);
    // Lazy check: a triangle becomes removable only when a neighbour goes, which queues it.
    if (!alive[t]) continue;
    int edges = 0, e = 0;
    for (int i = 0; i < 3; ++i)
      if (is_boundary(t, i)) {
        ++edges;
        e = i;
      }
    if (edges != 1) continue;
    const int w = tri[t][(e + 2) % 3];
    if (on_boundary[w]) continue;
    alive[t] = 0;
    on_boundary[w] = 1;
    ++boundary_count;
    for (int i = 0; i < 3; ++i)
      if (i != e && nb[t][i] >= 0) cand.push_back(nb[t][i]);
  }
  if (boundary_count < target) return std::nullopt;
  // Too many vertices: cut ears. An ear (u, w, x) with boundary edges u w, w x and an inner
  // edge x u leaves a disk without w; its neighbour across x u may become an ear.
  if (boundary_count > target) {
    for (std::size_t t = 0; t < m; ++t)
      if (alive[t]) cand.push_back(static_cast<int>(t));
    while (boundary_count > target && !cand.empty()) {
      const int t = pop_random(cand);
      if (!alive[t]) continue;
      int edges = 0, inner = 0;
      for (int i = 0; i < 3; ++i) {
        if (is_boundary(t, i))
          ++edges;
        else
          inner = i;
      }
      if (edges != 2) continue;
      alive[t] = 0;
      on_boundary[tri[t][(inner + 2) % 3]] = 0;
      --boundary_count;
      cand.push_back(nb[t][inner]);
    }
    if (boundary_count > target) return std::nullopt;
  }
  // The boundary edges of the triangles left, oriented as in their (counter-clockwise)
  // triangles, form the boundary cycle counter-clockwise.
  std::vector<int> next(n, -1);
  int start = -1;
  for (std::size_t t = 0; t < m; ++t) {
    if (!alive[t]) continue;
    for (int i = 0; i < 3; ++i)
      if (is_boundary(static_cast<int>(t), i)) {
        next[tri[t][i]] = tri[t][(i + 1) % 3];
        if (start < 0 || tri[t][i] < start) start = tri[t][i];
      }
  }
  std::vector<int> out;
  out.reserve(target);
  int v = start;
  do {
    out.push_back(v);
    v = next[v];
  } while (v != start && v >= 0 && out.size() <= target);
  if (v != start || out.size() != target)
    throw std::logic_error("random_delaunay_polygon: broken boundary cycle");
  return out;
}

// Fractal value noise.
double lattice(std::int64_t ix, std::int64_t iy, int octave, std::uint64_t seed) {
  const std::uint64_t h = mix_seed(seed ^ (static_cast<std::uint64_t>(ix) * 0xD1B54A32D192ED03ULL) ^
                                       (static_cast<std::uint64_t>(iy) * 0xABC98388FB8FAC03ULL),
                                   static_cast<std::uint64_t>(octave));
  return static_cast<double>(h >> 11) * kScale;
}

double value_noise(double x, double y, int octave, std::uint64_t seed) {
  const double fx = std::floor(x), fy = std::floor(y);
  const auto ix = static_cast<std::int64_t>(fx), iy = static_cast<std::int64_t>(fy);
  const double tx = x - fx, ty = y - fy;
  const double sx = tx * tx * (3 - 2 * tx), sy = ty * ty * (3 - 2 * ty);
  const double v00 = lattice(ix, iy, octave, seed), v10 = lattice(ix + 1, iy, octave, seed);
  const double v01 = lattice(ix, iy + 1, octave, seed), v11 = lattice(ix + 1, iy + 1, octave, seed);
  const double a = v00 + (v10 - v00) * sx, b = v01 + (v11 - v01) * sx;
  return a + (b - a) * sy;
}

}  // namespace

std::vector<Point2> random_points(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(mix_seed(seed, 0));
  const auto ip = distinct_points(n, std::uint64_t{1} << 53, rng);
  std::vector<Point2> out(n);
  for (std::size_t i = 0; i < n; ++i)
    out[i] = {static_cast<double>(ip[i].x) * kScale, static_cast<double>(ip[i].y) * kScale};
  return out;
}

std::vector<Point2> random_disk_points(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(mix_seed(seed, 6));
  constexpr std::int64_t kHalf = std::int64_t{1} << 52;
  constexpr i128 kR2 = static_cast<i128>(1) << 104;  // (2^52)^2: the unit circle, excluded
  const auto ip = distinct_points_from(n, [&] {
    for (;;) {
      const IPoint q{static_cast<std::int64_t>(rng() >> 11) - kHalf,
                     static_cast<std::int64_t>(rng() >> 11) - kHalf};
      if (static_cast<i128>(q.x) * q.x + static_cast<i128>(q.y) * q.y < kR2) return q;
    }
  });
  constexpr double kStep = 2 * kScale;  // 2^-52
  std::vector<Point2> out(n);
  for (std::size_t i = 0; i < n; ++i)
    out[i] = {static_cast<double>(ip[i].x) * kStep, static_cast<double>(ip[i].y) * kStep};
  return out;
}

std::vector<Point2> random_simple_polygon(std::size_t n, std::uint64_t seed) {
  if (n < 3) throw InputError("random_simple_polygon: n must be at least 3");
  std::mt19937_64 rng(mix_seed(seed, 0));
  auto ip = distinct_points(n, std::uint64_t{1} << 53, rng);  // = random_points(n, seed)
  std::mt19937_64 order_rng(mix_seed(seed, 1));
  for (;;) {
    while (all_collinear(ip)) ip = distinct_points(n, std::uint64_t{1} << 53, rng);
    if (auto order = space_partition_polygon(ip, order_rng)) {
      std::vector<Point2> out(n);
      for (std::size_t i = 0; i < n; ++i) {
        const IPoint& q = ip[static_cast<std::size_t>((*order)[i])];
        out[i] = {static_cast<double>(q.x) * kScale, static_cast<double>(q.y) * kScale};
      }
      return out;
    }
  }
}

std::vector<Point2> random_delaunay_polygon(std::size_t n, std::uint64_t seed) {
  if (n < 3) throw InputError("random_delaunay_polygon: n must be at least 3");
  std::mt19937_64 rng(mix_seed(seed, 0));
  // First on random_points(n, seed) exactly; then on more points (see generate.hpp).
  std::vector<IPoint> ip = distinct_points(n, std::uint64_t{1} << 53, rng);
  std::mt19937_64 peel_rng(mix_seed(seed, 4));
  std::mt19937_64 extra_rng(mix_seed(seed, 5));
  auto add_points = [&] {  // a sixteenth more random points, distinct from all
    const std::size_t more = ip.size() / 16 + 8;
    const std::vector<IPoint> add = distinct_points(more, std::uint64_t{1} << 53, extra_rng);
    std::set<std::pair<std::int64_t, std::int64_t>> have;
    for (const auto& q : ip) have.insert({q.x, q.y});
    for (const auto& q : add)
      if (have.insert({q.x, q.y}).second) ip.push_back(q);
  };
  int round = 0;
  if (n > 200) {  // the exact points nearly always leave about 1% of them inside: skip them
    add_points();
    round = 1;
  }
  for (;; ++round) {
    while (all_collinear(ip)) ip = distinct_points(n, std::uint64_t{1} << 53, rng);
    const std::size_t count = ip.size();
    std::vector<Point2> pts(count);
    for (std::size_t i = 0; i < count; ++i)
      pts[i] = {static_cast<double>(ip[i].x) * kScale, static_cast<double>(ip[i].y) * kScale};
    const DelaunayTriangulation dt = delaunay(pts);
    // Canonical triangle list (each rotated to start at its smallest vertex, then sorted), so
    // the result does not depend on the order CGAL lists its faces in.
    std::vector<std::array<int, 3>> tri = dt.triangles;
    for (auto& t : tri) std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    std::sort(tri.begin(), tri.end());
    // Neighbours across edges: the directed edge (a, b) is the slot of b in a's adjacency.
    auto slot = [&](int a, int b) {
      for (int p = dt.adjacency_begin[a]; p < dt.adjacency_begin[a + 1]; ++p)
        if (dt.adjacency[p] == b) return p;
      throw std::logic_error("random_delaunay_polygon: edge not in the triangulation");
    };
    std::vector<int> owner(dt.adjacency.size(), -1);
    for (std::size_t t = 0; t < tri.size(); ++t)
      for (int i = 0; i < 3; ++i) owner[slot(tri[t][i], tri[t][(i + 1) % 3])] = static_cast<int>(t);
    std::vector<std::array<int, 3>> nb(tri.size());
    for (std::size_t t = 0; t < tri.size(); ++t)
      for (int i = 0; i < 3; ++i) nb[t][i] = owner[slot(tri[t][(i + 1) % 3], tri[t][i])];
    const int attempts = round == 0 ? 8 : 2;
    for (int attempt = 0; attempt < attempts; ++attempt) {
      if (auto order = peel_delaunay(tri, nb, count, n, peel_rng)) {
        std::vector<Point2> out(n);
        for (std::size_t i = 0; i < n; ++i) out[i] = pts[static_cast<std::size_t>((*order)[i])];
        return out;
      }
    }
    add_points();  // stuck
  }
}

std::vector<Point2> random_grid_polygon(std::size_t n, std::size_t grid, std::uint64_t seed) {
  if (n < 3 || grid < 2 || grid > (std::size_t{1} << 26) ||
      static_cast<unsigned long long>(grid) * grid < n)
    throw InputError("random_grid_polygon: need n >= 3, 2 <= grid <= 2^26, n <= grid^2");
  std::mt19937_64 rng(mix_seed(seed, 2));
  const std::uint64_t cells = static_cast<std::uint64_t>(grid) * grid;
  auto draw = [&] {
    std::vector<IPoint> p;
    p.reserve(n);
    if (cells <= 4 * static_cast<std::uint64_t>(n) + 64) {
      std::vector<std::uint64_t> all(cells);
      for (std::uint64_t c = 0; c < cells; ++c) all[c] = c;
      for (std::size_t i = 0; i < n; ++i) {  // partial Fisher-Yates
        std::swap(all[i], all[i + below(rng, cells - i)]);
        p.push_back(
            {static_cast<std::int64_t>(all[i] % grid), static_cast<std::int64_t>(all[i] / grid)});
      }
    } else {
      std::unordered_set<std::uint64_t> used;
      while (p.size() < n) {
        const std::uint64_t c = below(rng, cells);
        if (used.insert(c).second)
          p.push_back({static_cast<std::int64_t>(c % grid), static_cast<std::int64_t>(c / grid)});
      }
    }
    return p;
  };
  for (;;) {
    auto ip = draw();
    if (all_collinear(ip)) continue;
    for (int attempt = 0; attempt < 64; ++attempt) {
      if (auto order = space_partition_polygon(ip, rng)) {
        std::vector<Point2> out(n);
        for (std::size_t i = 0; i < n; ++i) {
          const IPoint& q = ip[static_cast<std::size_t>((*order)[i])];
          out[i] = {static_cast<double>(q.x), static_cast<double>(q.y)};
        }
        return out;
      }
    }
  }
}

std::vector<double> terrain_elevations(const std::vector<Point2>& points, std::uint64_t seed) {
  std::vector<double> z(points.size());
  const std::uint64_t noise_seed = mix_seed(seed, 3);
  constexpr int kOctaves = 6;
  double total = 0;
  for (int o = 0; o < kOctaves; ++o) total += std::ldexp(1.0, -o);
  for (std::size_t i = 0; i < points.size(); ++i) {
    double v = 0;
    for (int o = 0; o < kOctaves; ++o) {
      const double freq = std::ldexp(3.0, o);  // 3, 6, 12, ... cells across the square
      v += std::ldexp(value_noise(points[i].x * freq, points[i].y * freq, o, noise_seed), -o);
    }
    z[i] = std::min(v / total, std::nextafter(1.0, 0.0));
  }
  return z;
}

Terrain random_terrain(std::size_t n, std::uint64_t seed) {
  Terrain t;
  t.points = random_points(n, seed);
  t.z = terrain_elevations(t.points, seed);
  return t;
}

}  // namespace hodt
