// SPDX-License-Identifier: GPL-3.0-or-later
/// \file domain.cpp
/// Validation of input domains (point sets, polygons, planar straight-line graphs).
///
/// Every geometric decision is exact: lexicographic comparisons of the input doubles and the
/// exact predicates of predicates.hpp. No epsilon.
///
/// Segment conflicts (crossings, a vertex inside a segment, overlaps) are found by a
/// Shamos-Hoey sweep over the lexicographic order of the points, O((n + m) log(n + m)):
/// invariant: the status holds the segments spanning the sweep position, ordered bottom to top,
/// and no two of them conflict left of the sweep position, so the order is well defined; a
/// conflict is reported as soon as the two segments become neighbours in the status or, for a
/// vertex lying inside a segment, when the sweep reaches the vertex. A second sweep over the
/// boundary edges alone answers "is this point inside the boundary" for all the other points at
/// once (the boundary edge directly below a point, and its direction, decide).

#include "hodt/domain.hpp"

#include <tbb/parallel_sort.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <set>
#include <string>

#include "detail/cdt_faces.hpp"
#include "detail/orientation.hpp"
#include "hodt/error.hpp"

namespace hodt {

namespace {

// ---------------------------------------------------------------------------------------------
// Exact predicates

bool lex_less(const Point2& a, const Point2& b) {
  return a.x < b.x || (a.x == b.x && a.y < b.y);
}

using detail::flip;
using detail::orient;

// ---------------------------------------------------------------------------------------------
// Messages

std::string num(double v) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

std::string pt(const Point2& p) {
  return "(" + num(p.x) + ", " + num(p.y) + ")";
}

long at(const std::vector<long>& lines, int i) {
  return i >= 0 && static_cast<std::size_t>(i) < lines.size() ? lines[static_cast<std::size_t>(i)]
                                                              : 0;
}

const std::string& vertex_file(const SourceInfo& src) {
  return src.vertex_file.empty() ? src.file : src.vertex_file;
}

[[noreturn]] void vertex_error(const SourceInfo& src, int v, const std::string& msg) {
  throw InputError(msg, vertex_file(src), at(src.vertex_line, v));
}
[[noreturn]] void hole_error(const SourceInfo& src, int h, const std::string& msg) {
  throw InputError(msg, src.file, at(src.hole_line, h));
}
[[noreturn]] void whole_error(const SourceInfo& src, const std::string& msg) {
  throw InputError(msg, src.vertex_file.empty() ? src.file : src.vertex_file, src.end_line);
}

// ---------------------------------------------------------------------------------------------
// Points

/// Checks z, finiteness, count, duplicates and collinearity; returns the vertex indices in
/// lexicographic (x, then y) order.
std::vector<int> validate_points(const std::vector<Point2>& pts, const std::vector<double>& z,
                                 const SourceInfo& src) {
  const int n = static_cast<int>(pts.size());
  if (!z.empty() && z.size() != pts.size())
    throw InputError(
        "elevations: " + std::to_string(z.size()) + " values for " + std::to_string(n) + " points",
        src.file, 0);
  for (int i = 0; i < n; ++i) {
    const Point2& p = pts[static_cast<std::size_t>(i)];
    if (!std::isfinite(p.x) || !std::isfinite(p.y))
      vertex_error(src, i, "vertex " + std::to_string(i) + ": coordinate is not finite " + pt(p));
    if (!z.empty() && !std::isfinite(z[static_cast<std::size_t>(i)]))
      vertex_error(src, i,
                   "vertex " + std::to_string(i) + ": elevation is not finite (z = " +
                       num(z[static_cast<std::size_t>(i)]) + ")");
  }
  if (n < 3) whole_error(src, "need at least 3 points, found " + std::to_string(n));

  struct Keyed {
    double x, y;
    int i;
  };
  std::vector<Keyed> sorted(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    sorted[static_cast<std::size_t>(i)] = {pts[static_cast<std::size_t>(i)].x,
                                           pts[static_cast<std::size_t>(i)].y, i};
  // A total order (the index breaks ties), so the parallel sort gives std::sort's result.
  tbb::parallel_sort(sorted.begin(), sorted.end(), [](const Keyed& a, const Keyed& b) {
    return a.x < b.x || (a.x == b.x && (a.y < b.y || (a.y == b.y && a.i < b.i)));
  });
  std::vector<int> order(static_cast<std::size_t>(n));
  for (std::size_t i = 0; i < sorted.size(); ++i) order[i] = sorted[i].i;
  // Report the duplicate that appears first in input order (the smallest second index).
  int dup_first = -1, dup_second = -1;
  for (std::size_t i = 0; i + 1 < sorted.size();) {
    std::size_t j = i + 1;
    while (j < sorted.size() && sorted[j].x == sorted[i].x && sorted[j].y == sorted[i].y) ++j;
    if (j - i >= 2 && (dup_second < 0 || sorted[i + 1].i < dup_second)) {
      dup_first = sorted[i].i;
      dup_second = sorted[i + 1].i;
    }
    i = j;
  }
  if (dup_second >= 0)
    vertex_error(src, dup_second,
                 "duplicate point: vertex " + std::to_string(dup_second) + " " +
                     pt(pts[static_cast<std::size_t>(dup_second)]) + " is the same as vertex " +
                     std::to_string(dup_first));

  const Point2& a = pts[0];
  const Point2& b = pts[1];
  bool collinear = true;
  for (int i = 2; i < n && collinear; ++i)
    if (orient(a, b, pts[static_cast<std::size_t>(i)]) != Sign::Zero) collinear = false;
  if (collinear) whole_error(src, "all " + std::to_string(n) + " points are collinear");
  return order;
}

// ---------------------------------------------------------------------------------------------
// Sweep

/// What the sweep found: two segments crossing, or a point inside a segment.
struct Hit {
  enum Kind { None, Cross, OnSegment } kind = None;
  int a = -1;  ///< Cross: a segment; OnSegment: the point
  int b = -1;  ///< the (other) segment
};

/// A segment as the sweep sees it: endpoint coordinates (kept in the status nodes, so that the
/// comparisons of a search touch one cache line per level), endpoint ranks in the sweep order
/// (equal ranks = same point) and the caller's segment id.
struct Active {
  Point2 l, r;
  int li, ri;
  int id;
};

/// Thrown by the status order when it meets two segments it cannot order (they conflict).
struct Collision {
  Active s, t;
};

/// A point looked up in the status.
struct PointKey {
  Point2 p;
};

/// The conflict between segments s and t, if any: they may share an endpoint, nothing else.
/// OnSegment hits name the point by its rank.
Hit conflict(const Active& s, const Active& t) {
  int shared = -1, u = -1, w = -1;  // shared endpoint, the other end of s, of t
  Point2 ps, pu, pw;
  if (s.li == t.li)
    shared = s.li, ps = s.l, u = s.ri, pu = s.r, w = t.ri, pw = t.r;
  else if (s.li == t.ri)
    shared = s.li, ps = s.l, u = s.ri, pu = s.r, w = t.li, pw = t.l;
  else if (s.ri == t.li)
    shared = s.ri, ps = s.r, u = s.li, pu = s.l, w = t.ri, pw = t.r;
  else if (s.ri == t.ri)
    shared = s.ri, ps = s.r, u = s.li, pu = s.l, w = t.li, pw = t.l;
  if (shared >= 0) {
    if (orient(ps, pu, pw) != Sign::Zero) return {};
    if (on_segment(ps, pw, pu)) return {Hit::OnSegment, u, t.id};
    if (on_segment(ps, pu, pw)) return {Hit::OnSegment, w, s.id};
    return {};
  }
  const Sign o1 = orient(s.l, s.r, t.l), o2 = orient(s.l, s.r, t.r);
  const Sign o3 = orient(t.l, t.r, s.l), o4 = orient(t.l, t.r, s.r);
  if (o1 == Sign::Zero && on_segment(s.l, s.r, t.l)) return {Hit::OnSegment, t.li, s.id};
  if (o2 == Sign::Zero && on_segment(s.l, s.r, t.r)) return {Hit::OnSegment, t.ri, s.id};
  if (o3 == Sign::Zero && on_segment(t.l, t.r, s.l)) return {Hit::OnSegment, s.li, t.id};
  if (o4 == Sign::Zero && on_segment(t.l, t.r, s.r)) return {Hit::OnSegment, s.ri, t.id};
  if (o1 != Sign::Zero && o2 == flip(o1) && o3 != Sign::Zero && o4 == flip(o3))
    return {Hit::Cross, s.id, t.id};
  return {};
}

/// Bottom-to-top order of the segments spanning the sweep position (see the file comment).
struct StatusLess {
  using is_transparent = void;

  bool operator()(const Active& a, const Active& b) const {
    if (a.id == b.id) return false;
    Sign o;
    if (a.li == b.li) {
      o = orient(b.l, b.r, a.r);
    } else if (b.li < a.li) {  // a starts later: compare its left end against b
      o = orient(b.l, b.r, a.l);
    } else {
      o = flip(orient(a.l, a.r, b.l));
    }
    if (o == Sign::Zero) throw Collision{a, b};
    return o == Sign::Negative;
  }
  /// Segment a is below point q.
  bool operator()(const Active& a, const PointKey& q) const {
    return orient(a.l, a.r, q.p) == Sign::Positive;
  }
  /// Point q is below segment a.
  bool operator()(const PointKey& q, const Active& a) const {
    return orient(a.l, a.r, q.p) == Sign::Negative;
  }
};

/// A segment between two point ids, given to the sweep (either orientation).
struct Seg {
  int a, b;
};

/// Sweeps the points P (ids in lexicographic `order`; equal points allowed only among points
/// that are no segment endpoint) and the segments S.
/// detect: report the first conflict (checks every point against the segment through it);
/// OnSegment hits name the point by its id.
/// query / below: for each point id with query[id], below[id] = the segment directly below it
/// (-1 when none). Without detect, S must be conflict-free.
Hit sweep(const std::vector<Point2>& P, const std::vector<Seg>& S, const std::vector<int>& order,
          bool detect, const std::vector<char>* query, std::vector<int>* below) {
  // Everything is renumbered by rank in the sweep order, so that the events run through the
  // arrays sequentially.
  const std::size_t np = order.size(), m = S.size();
  std::vector<int> rank(P.size());
  std::vector<Point2> R(np);
  for (std::size_t r = 0; r < np; ++r) {
    rank[static_cast<std::size_t>(order[r])] = static_cast<int>(r);
    R[r] = P[static_cast<std::size_t>(order[r])];
  }
  // Segments sorted by left rank (counting sort); ends: CSR of segment positions by right rank.
  std::vector<int> start_begin(np + 1, 0), end_begin(np + 1, 0);
  for (const Seg& g : S) {
    int l = rank[static_cast<std::size_t>(g.a)], r = rank[static_cast<std::size_t>(g.b)];
    if (r < l) std::swap(l, r);
    ++start_begin[static_cast<std::size_t>(l) + 1];
    ++end_begin[static_cast<std::size_t>(r) + 1];
  }
  for (std::size_t i = 0; i < np; ++i) {
    start_begin[i + 1] += start_begin[i];
    end_begin[i + 1] += end_begin[i];
  }
  std::vector<Active> segs(m);
  std::vector<int> ends(m);
  {
    std::vector<int> fs(start_begin.begin(), start_begin.end() - 1);
    for (std::size_t i = 0; i < m; ++i) {
      int l = rank[static_cast<std::size_t>(S[i].a)], r = rank[static_cast<std::size_t>(S[i].b)];
      if (r < l) std::swap(l, r);
      segs[static_cast<std::size_t>(fs[static_cast<std::size_t>(l)]++)] =
          Active{R[static_cast<std::size_t>(l)], R[static_cast<std::size_t>(r)], l, r,
                 static_cast<int>(i)};
    }
    std::vector<int> fe(end_begin.begin(), end_begin.end() - 1);
    for (std::size_t k = 0; k < m; ++k)
      ends[static_cast<std::size_t>(fe[static_cast<std::size_t>(segs[k].ri)]++)] =
          static_cast<int>(k);
  }
  std::vector<char> q_rank;
  if (query) {
    q_rank.resize(np);
    for (std::size_t r = 0; r < np; ++r) q_rank[r] = (*query)[static_cast<std::size_t>(order[r])];
  }

  using Status = std::set<Active, StatusLess>;
  Status status;
  const StatusLess less;
  std::vector<Status::iterator> where(m, status.end());
  std::vector<Status::iterator> fresh;
  auto by_id = [&](Hit h) {
    if (h.kind == Hit::OnSegment) h.a = order[static_cast<std::size_t>(h.a)];
    return h;
  };
  auto check = [&](Status::iterator x, Status::iterator y) -> Hit {
    if (!detect || x == status.end() || y == status.end()) return {};
    return by_id(conflict(*x, *y));
  };

  for (std::size_t p = 0; p < np; ++p) {
    // Removals. The segments ending at p are contiguous in the status (anything between two of
    // them touches p, and a segment through p next to one ending there is a conflict caught
    // when they became neighbours), so the last removal leaves `after` = the first segment
    // above p, and no segment can have p inside it unnoticed.
    const bool removed = end_begin[p] < end_begin[p + 1];
    Status::iterator after = status.end();
    for (int e = end_begin[p]; e < end_begin[p + 1]; ++e) {
      auto it = where[static_cast<std::size_t>(ends[static_cast<std::size_t>(e)])];
      after = std::next(it);
      const bool has_prev = it != status.begin();
      auto prev = has_prev ? std::prev(it) : status.end();
      status.erase(it);
      if (has_prev) {
        if (Hit h = check(prev, after); h.kind != Hit::None) return h;
      }
    }
    const bool q = query && q_rank[p];
    const int first_start = start_begin[p], last_start = start_begin[p + 1];
    if (!q && (first_start == last_start ? !detect || removed : false)) continue;
    // The first segment not below p: the segments starting at p go just before it.
    Status::iterator pos = after;
    if (q || !removed) {
      pos = status.lower_bound(PointKey{R[p]});
      if (detect && pos != status.end() && orient(pos->l, pos->r, R[p]) == Sign::Zero)
        return {Hit::OnSegment, order[p], pos->id};
      if (q)
        (*below)[static_cast<std::size_t>(order[p])] =
            pos == status.begin() ? -1 : std::prev(pos)->id;
    }
    fresh.clear();  // segments inserted at p so far, bottom to top
    for (int k = first_start; k < last_start; ++k) {
      const Active& key = segs[static_cast<std::size_t>(k)];
      Status::iterator it;
      try {
        if (last_start - first_start <= 16) {
          // Exact hint: the first segment above `key` (searched among those starting at p).
          std::size_t f = 0;
          while (f < fresh.size() && less(*fresh[f], key)) ++f;
          it = status.emplace_hint(f < fresh.size() ? fresh[f] : pos, key);
          fresh.insert(fresh.begin() + static_cast<std::ptrdiff_t>(f), it);
        } else {
          it = status.insert(key).first;
        }
      } catch (const Collision& c) {
        const Hit h = conflict(c.s, c.t);
        HODT_ASSERT(h.kind != Hit::None);
        return by_id(h);
      }
      where[static_cast<std::size_t>(k)] = it;
      if (it != status.begin()) {
        if (Hit h = check(std::prev(it), it); h.kind != Hit::None) return h;
      }
      if (Hit h = check(it, std::next(it)); h.kind != Hit::None) return h;
    }
  }
  return {};
}

// ---------------------------------------------------------------------------------------------
// Planar straight-line domains

/// Union-find with path halving.
struct Components {
  std::vector<int> parent;
  explicit Components(int n) : parent(static_cast<std::size_t>(n)) {
    std::iota(parent.begin(), parent.end(), 0);
  }
  int find(int v) {
    while (parent[static_cast<std::size_t>(v)] != v) {
      auto& pv = parent[static_cast<std::size_t>(v)];
      pv = parent[static_cast<std::size_t>(pv)];
      v = pv;
    }
    return v;
  }
  void unite(int a, int b) { parent[static_cast<std::size_t>(find(a))] = find(b); }
};

struct Pslg {
  std::vector<int> boundary;                  // counter-clockwise
  std::vector<std::pair<int, int>> interior;  // the other segments, input order
};

/// Validates points + segments + holes (points already validated, `order` their lexicographic
/// order). polygon: the segments are the edges of a polygon given by its vertex order (only
/// changes the wording of messages).
Pslg validate_pslg(const std::vector<Point2>& pts, const std::vector<int>& order,
                   const std::vector<std::pair<int, int>>& segs, const std::vector<Point2>& holes,
                   const SourceInfo& src, bool polygon) {
  const int n = static_cast<int>(pts.size());
  const int m = static_cast<int>(segs.size());
  const std::string seg_word = polygon ? "edge " : "segment ";
  auto seg_line = [&](int s) -> long {
    if (!src.segment_line.empty()) return at(src.segment_line, s);
    return polygon ? at(src.vertex_line, s) : 0;
  };
  auto seg_file = [&]() -> const std::string& {
    return src.segment_line.empty() && polygon ? vertex_file(src) : src.file;
  };
  auto seg_name = [&](int s) {
    const auto& e = segs[static_cast<std::size_t>(s)];
    return seg_word + std::to_string(s) + " (vertices " + std::to_string(e.first) + "-" +
           std::to_string(e.second) + ")";
  };
  auto seg_error = [&](int s, const std::string& msg) {
    throw InputError(msg, seg_file(), seg_line(s));
  };

  // Indices, loops, duplicates.
  for (int s = 0; s < m; ++s) {
    const auto [a, b] = segs[static_cast<std::size_t>(s)];
    if (a < 0 || a >= n || b < 0 || b >= n)
      seg_error(s, seg_word + std::to_string(s) + ": vertex index " +
                       std::to_string(a < 0 || a >= n ? a : b) + " out of range (" +
                       std::to_string(n) + " vertices, numbered 0 to " + std::to_string(n - 1) +
                       ")");
    if (a == b)
      seg_error(s,
                seg_word + std::to_string(s) + " joins vertex " + std::to_string(a) + " to itself");
  }
  if (!polygon) {  // (a polygon's edges are distinct)
    std::vector<std::pair<std::uint64_t, int>> by_ends(static_cast<std::size_t>(m));
    for (int s = 0; s < m; ++s) {
      const auto [a, b] = segs[static_cast<std::size_t>(s)];
      by_ends[static_cast<std::size_t>(s)] = {static_cast<std::uint64_t>(std::min(a, b)) << 32 |
                                                  static_cast<std::uint32_t>(std::max(a, b)),
                                              s};
    }
    std::sort(by_ends.begin(), by_ends.end());
    int first = -1, second = -1;  // the repeat that comes first in input order
    for (std::size_t i = 0; i < by_ends.size();) {
      std::size_t j = i + 1;
      while (j < by_ends.size() && by_ends[j].first == by_ends[i].first) ++j;
      if (j - i >= 2 && (second < 0 || by_ends[i + 1].second < second)) {
        first = by_ends[i].second;
        second = by_ends[i + 1].second;
      }
      i = j;
    }
    if (second >= 0)
      seg_error(second, seg_word + std::to_string(second) + " repeats " + seg_name(first));
  }

  // Degrees and connected components (graph only).
  std::vector<int> deg(static_cast<std::size_t>(n), 0);
  Components comp(n);
  for (const auto& [a, b] : segs) {
    ++deg[static_cast<std::size_t>(a)];
    ++deg[static_cast<std::size_t>(b)];
    comp.unite(a, b);
  }
  std::vector<int> root(static_cast<std::size_t>(n));
  for (int v = 0; v < n; ++v) root[static_cast<std::size_t>(v)] = comp.find(v);
  // A component is a simple cycle when it has segments and every vertex has degree 2.
  std::vector<char> not_cycle(static_cast<std::size_t>(n), 0);
  for (int v = 0; v < n; ++v)
    if (deg[static_cast<std::size_t>(v)] != 2) not_cycle[static_cast<std::size_t>(root[v])] = 1;
  const int lowest = order[0];  // the lexicographically smallest point: on the outer boundary
  const int outer = root[static_cast<std::size_t>(lowest)];
  const bool outer_is_cycle =
      deg[static_cast<std::size_t>(lowest)] > 0 && !not_cycle[static_cast<std::size_t>(outer)];
  auto on_outer = [&](int s) {
    return outer_is_cycle &&
           root[static_cast<std::size_t>(segs[static_cast<std::size_t>(s)].first)] == outer;
  };

  // Geometry: conflicts among all segments, vertices and hole points.
  std::vector<Point2> P = pts;
  P.insert(P.end(), holes.begin(), holes.end());
  std::vector<int> all_order = order;
  if (!holes.empty()) {
    const int h = static_cast<int>(holes.size());
    for (int i = 0; i < h; ++i) {
      const Point2& q = holes[static_cast<std::size_t>(i)];
      if (!std::isfinite(q.x) || !std::isfinite(q.y))
        hole_error(src, i, "hole " + std::to_string(i) + ": coordinate is not finite " + pt(q));
      auto it = std::lower_bound(order.begin(), order.end(), q, [&](int v, const Point2& x) {
        return lex_less(pts[static_cast<std::size_t>(v)], x);
      });
      if (it != order.end() && pts[static_cast<std::size_t>(*it)] == q)
        hole_error(
            src, i,
            "hole " + std::to_string(i) + " " + pt(q) + " lies on vertex " + std::to_string(*it));
    }
    std::vector<int> hole_order(static_cast<std::size_t>(h));
    std::iota(hole_order.begin(), hole_order.end(), n);
    auto less = [&](int a, int b) {
      return lex_less(P[static_cast<std::size_t>(a)], P[static_cast<std::size_t>(b)]);
    };
    std::sort(hole_order.begin(), hole_order.end(), less);
    all_order.resize(static_cast<std::size_t>(n + h));
    std::merge(order.begin(), order.end(), hole_order.begin(), hole_order.end(), all_order.begin(),
               less);
  }
  std::vector<Seg> S(static_cast<std::size_t>(m));
  for (int s = 0; s < m; ++s)
    S[static_cast<std::size_t>(s)] = {segs[static_cast<std::size_t>(s)].first,
                                      segs[static_cast<std::size_t>(s)].second};
  const Hit hit = sweep(P, S, all_order, true, nullptr, nullptr);
  if (hit.kind == Hit::Cross) {
    const int s = std::min(hit.a, hit.b), t = std::max(hit.a, hit.b);
    std::string what = seg_name(s) + " crosses " + seg_name(t);
    if (polygon)
      what = "the polygon intersects itself: " + what;
    else if (on_outer(s) && on_outer(t))
      what = "the boundary intersects itself: " + what;
    else if (on_outer(s) || on_outer(t))
      what = "a segment crosses the boundary: " + what;
    seg_error(t, what);
  }
  if (hit.kind == Hit::OnSegment) {
    if (hit.a >= n) {
      const int h = hit.a - n;
      hole_error(src, h,
                 "hole " + std::to_string(h) + " " + pt(holes[static_cast<std::size_t>(h)]) +
                     " lies on " + seg_name(hit.b));
    }
    std::string what = "vertex " + std::to_string(hit.a) + " " +
                       pt(pts[static_cast<std::size_t>(hit.a)]) + " lies on " + seg_name(hit.b) +
                       " but is not one of its endpoints";
    if (polygon)
      what = "the polygon touches itself: " + what;
    else if (on_outer(hit.b) && deg[static_cast<std::size_t>(hit.a)] > 0 &&
             root[static_cast<std::size_t>(hit.a)] == outer)
      what = "the boundary touches itself: " + what;
    vertex_error(src, hit.a, what);
  }

  // Structure: the component of the lowest point must be a simple cycle.
  if (!outer_is_cycle) {
    int culprit = -1;  // lowest-index vertex of degree != 2 in that component
    if (deg[static_cast<std::size_t>(lowest)] == 0) {
      bool some_cycle = false;
      for (int v = 0; v < n && !some_cycle; ++v)
        if (deg[static_cast<std::size_t>(v)] > 0 && !not_cycle[static_cast<std::size_t>(root[v])])
          some_cycle = true;
      if (some_cycle)
        vertex_error(src, lowest,
                     "vertex " + std::to_string(lowest) + " " +
                         pt(pts[static_cast<std::size_t>(lowest)]) + " lies outside the boundary");
      for (int v = 0; v < n && culprit < 0; ++v)
        if (deg[static_cast<std::size_t>(v)] != 0 && deg[static_cast<std::size_t>(v)] != 2)
          culprit = v;
    } else {
      for (int v = 0; v < n && culprit < 0; ++v)
        if (root[static_cast<std::size_t>(v)] == outer && deg[static_cast<std::size_t>(v)] != 2)
          culprit = v;
    }
    HODT_ASSERT(culprit >= 0);
    const int d = deg[static_cast<std::size_t>(culprit)];
    if (d == 1) {
      // Follow the chain to its other end.
      std::vector<int> nb_begin(static_cast<std::size_t>(n) + 1, 0);
      for (const auto& [a, b] : segs) {
        ++nb_begin[static_cast<std::size_t>(a) + 1];
        ++nb_begin[static_cast<std::size_t>(b) + 1];
      }
      for (int v = 0; v < n; ++v)
        nb_begin[static_cast<std::size_t>(v) + 1] += nb_begin[static_cast<std::size_t>(v)];
      std::vector<int> nb(static_cast<std::size_t>(nb_begin.back()));
      std::vector<int> fill(nb_begin.begin(), nb_begin.end() - 1);
      for (const auto& [a, b] : segs) {
        nb[static_cast<std::size_t>(fill[static_cast<std::size_t>(a)]++)] = b;
        nb[static_cast<std::size_t>(fill[static_cast<std::size_t>(b)]++)] = a;
      }
      int prev = culprit,
          cur = nb[static_cast<std::size_t>(nb_begin[static_cast<std::size_t>(culprit)])];
      while (deg[static_cast<std::size_t>(cur)] == 2) {
        const int* c = &nb[static_cast<std::size_t>(nb_begin[static_cast<std::size_t>(cur)])];
        const int next = c[0] != prev ? c[0] : c[1];
        prev = cur;
        cur = next;
      }
      vertex_error(src, culprit,
                   "the boundary is not closed: the segments from vertex " +
                       std::to_string(culprit) + " to vertex " + std::to_string(cur) +
                       " form an open chain (the segments must form one closed outer cycle "
                       "plus pieces strictly inside it)");
    }
    vertex_error(src, culprit,
                 "vertex " + std::to_string(culprit) + " is on " + std::to_string(d) +
                     " segments: the outer boundary must be a simple cycle (2 segments at each "
                     "vertex) and interior segments must not touch it");
  }

  // Walk the outer cycle.
  std::vector<int> adj_begin(static_cast<std::size_t>(n) + 1, 0);
  for (int v = 0; v < n; ++v)
    adj_begin[static_cast<std::size_t>(v) + 1] =
        adj_begin[static_cast<std::size_t>(v)] + deg[static_cast<std::size_t>(v)];
  std::vector<int> adj(static_cast<std::size_t>(adj_begin.back()));
  {
    std::vector<int> fill(adj_begin.begin(), adj_begin.end() - 1);
    for (const auto& [a, b] : segs) {
      adj[static_cast<std::size_t>(fill[static_cast<std::size_t>(a)]++)] = b;
      adj[static_cast<std::size_t>(fill[static_cast<std::size_t>(b)]++)] = a;
    }
  }
  std::vector<int> cycle;
  {
    int prev = -1, cur = lowest;
    do {
      cycle.push_back(cur);
      const int* nb = &adj[static_cast<std::size_t>(adj_begin[static_cast<std::size_t>(cur)])];
      const int next = nb[0] != prev ? nb[0] : nb[1];
      prev = cur;
      cur = next;
    } while (cur != lowest);
  }
  // At the lowest point (a convex corner) the turn gives the orientation; it is never straight
  // because no vertex lies on another's segment.
  const Sign turn =
      orient(pts[static_cast<std::size_t>(cycle.back())], pts[static_cast<std::size_t>(lowest)],
             pts[static_cast<std::size_t>(cycle[1])]);
  HODT_ASSERT(turn != Sign::Zero);
  if (turn == Sign::Negative) std::reverse(cycle.begin() + 1, cycle.end());
  std::rotate(cycle.begin(), std::min_element(cycle.begin(), cycle.end()), cycle.end());

  Pslg out;
  std::vector<char> on_boundary(static_cast<std::size_t>(n), 0);
  for (int v : cycle) on_boundary[static_cast<std::size_t>(v)] = 1;
  for (int s = 0; s < m; ++s)
    if (!on_boundary[static_cast<std::size_t>(segs[static_cast<std::size_t>(s)].first)])
      out.interior.push_back(segs[static_cast<std::size_t>(s)]);

  // Every other vertex and every hole point must lie inside the boundary.
  const int np = static_cast<int>(P.size());
  std::vector<char> query(static_cast<std::size_t>(np), 0);
  bool any_query = false;
  for (int i = 0; i < np; ++i)
    if (i >= n || !on_boundary[static_cast<std::size_t>(i)])
      query[static_cast<std::size_t>(i)] = 1, any_query = true;
  if (any_query) {
    std::vector<Seg> B;
    std::vector<char> rightward;  // the counter-clockwise direction of B[i] is l -> r
    B.reserve(cycle.size());
    for (std::size_t i = 0; i < cycle.size(); ++i) {
      const int a = cycle[i], b = cycle[(i + 1) % cycle.size()];
      B.push_back(Seg{a, b});
      rightward.push_back(
          lex_less(pts[static_cast<std::size_t>(a)], pts[static_cast<std::size_t>(b)]));
    }
    std::vector<int> below(static_cast<std::size_t>(np), -1);
    sweep(P, B, all_order, false, &query, &below);
    // Interior is to the left of a counter-clockwise edge: above it when it runs rightward.
    auto inside = [&](int i) {
      const int e = below[static_cast<std::size_t>(i)];
      return e >= 0 && rightward[static_cast<std::size_t>(e)];
    };
    std::vector<int> first_seg(static_cast<std::size_t>(n), -1);  // per component root
    for (int s = m - 1; s >= 0; --s)
      first_seg[static_cast<std::size_t>(
          root[static_cast<std::size_t>(segs[static_cast<std::size_t>(s)].first)])] = s;
    for (int v = 0; v < n; ++v) {
      if (on_boundary[static_cast<std::size_t>(v)] || inside(v)) continue;
      const std::string where =
          "vertex " + std::to_string(v) + " " + pt(pts[static_cast<std::size_t>(v)]);
      if (deg[static_cast<std::size_t>(v)] == 0)
        vertex_error(src, v, where + " lies outside the boundary");
      const int s = first_seg[static_cast<std::size_t>(root[static_cast<std::size_t>(v)])];
      if (!not_cycle[static_cast<std::size_t>(root[static_cast<std::size_t>(v)])])
        seg_error(s, "more than one boundary cycle: the cycle of " + seg_name(s) +
                         " lies outside the outer boundary (through vertex " +
                         std::to_string(lowest) + ")");
      seg_error(s, seg_name(s) + " lies outside the boundary (" + where + " is outside it)");
    }
    for (int h = 0; h < static_cast<int>(holes.size()); ++h)
      if (!inside(n + h))
        hole_error(src, h,
                   "hole " + std::to_string(h) + " " + pt(holes[static_cast<std::size_t>(h)]) +
                       " lies outside the boundary");
  }
  out.boundary = std::move(cycle);
  return out;
}

// ---------------------------------------------------------------------------------------------
// Holes

/// Which faces the holes remove (Triangle's semantics): a constrained Delaunay triangulation
/// of the points with the boundary and the segments as constraints, its triangles flooded
/// across unconstrained edges from the infinite face (the outside) and from each hole point;
/// what no flood reaches is kept. Exact: CGAL's exact predicates, no constructions (the
/// segments do not cross, so the constraints are the segments themselves).
/// Fills boundary_hole / segment_hole (see Domain). \throws InputError when the holes remove
/// everything, or a vertex is left with no kept face and no outside around it.
void remove_holes(const std::vector<Point2>& pts, const std::vector<int>& boundary,
                  const std::vector<std::pair<int, int>>& interior,
                  const std::vector<Point2>& holes, const SourceInfo& src,
                  std::vector<int>& boundary_hole, std::vector<std::array<int, 2>>& segment_hole) {
  using K = detail::cdt::K;
  using CDT = detail::cdt::CDT;
  constexpr int kUnset = -3, kOutside = -2, kKept = -1;  // else: removed by that hole
  const std::size_t n = pts.size();
  CDT cdt;
  std::vector<std::pair<K::Point_2, int>> input;
  input.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    input.emplace_back(K::Point_2(pts[i].x, pts[i].y), static_cast<int>(i));
  cdt.insert(input.begin(), input.end());
  std::vector<CDT::Vertex_handle> vh(n);
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v)
    vh[static_cast<std::size_t>(v->info())] = v;
  const auto at_vertex = [&](int v) { return vh[static_cast<std::size_t>(v)]; };
  for (std::size_t i = 0; i < boundary.size(); ++i)
    cdt.insert_constraint(at_vertex(boundary[i]), at_vertex(boundary[(i + 1) % boundary.size()]));
  for (const auto& [a, b] : interior) cdt.insert_constraint(at_vertex(a), at_vertex(b));
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info() = kUnset;
  const auto flood = [&](CDT::Face_handle start, int label) {
    detail::cdt::flood_faces(start, label, kUnset);
  };
  flood(cdt.infinite_face(), kOutside);
  for (std::size_t h = 0; h < holes.size(); ++h) {
    // Strictly inside the boundary and on no segment or vertex (checked before): the located
    // face is finite, and any face holding the point is in the same face of the segments.
    const CDT::Face_handle f = cdt.locate(K::Point_2(holes[h].x, holes[h].y));
    if (f->info() == kUnset) flood(f, static_cast<int>(h));
  }
  bool any_kept = false;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
    if (f->info() == kUnset) f->info() = kKept, any_kept = true;
  if (!any_kept) {
    const std::string which = holes.size() == 1
                                  ? "hole 0 " + pt(holes[0])
                                  : "the " + std::to_string(holes.size()) + " holes (hole 0 " +
                                        pt(holes[0]) + " and the others)";
    hole_error(src, 0,
               which +
                   (holes.size() == 1
                        ? " removes the whole domain: the region around it, bounded by segments, "
                          "is everything inside the boundary"
                        : " remove the whole domain: the regions around them, bounded by "
                          "segments, cover everything inside the boundary") +
                   ", so nothing is left to triangulate");
  }
  // A vertex with no kept face around it would be in no triangle: inside a removed face, or on
  // the boundary or a segment with removed faces (and the outside) all round it, such as the
  // corners of a removed ring between the boundary and an inner cycle.
  for (std::size_t v = 0; v < n; ++v) {
    int hole = -1;
    bool kept = false, outside = false;
    auto c = cdt.incident_faces(vh[v]), done = c;
    do {
      if (c->info() == kKept) kept = true;
      if (c->info() == kOutside) outside = true;
      if (c->info() >= 0 && hole < 0) hole = c->info();
    } while (++c != done);
    if (kept || hole < 0) continue;
    const std::string h =
        "hole " + std::to_string(hole) + " " + pt(holes[static_cast<std::size_t>(hole)]);
    vertex_error(
        src, static_cast<int>(v),
        "vertex " + std::to_string(v) + " " + pt(pts[v]) +
            (outside ? " is on the boundary and " + h + " removes every region next to it inside"
                     : " lies inside " + h + ": the hole removes the region around it") +
            ", but every input point must be a vertex of the triangulation");
  }
  // The label of the face on the left of a -> b, a constrained edge.
  const auto left_of = [&](int a, int b) {
    CDT::Face_handle f;
    int i = 0;
    const bool edge = cdt.is_edge(at_vertex(a), at_vertex(b), f, i);
    HODT_ASSERT(edge);
    (void)edge;
    const int label = f->vertex(CDT::ccw(i)) == at_vertex(a) ? f->info() : f->neighbor(i)->info();
    HODT_ASSERT(label != kUnset);
    return label == kKept ? -1 : label;
  };
  boundary_hole.resize(boundary.size());
  for (std::size_t i = 0; i < boundary.size(); ++i)
    boundary_hole[i] = left_of(boundary[i], boundary[(i + 1) % boundary.size()]);
  segment_hole.resize(interior.size());
  for (std::size_t s = 0; s < interior.size(); ++s) {
    const auto [a, b] = interior[s];
    segment_hole[s] = {left_of(a, b), left_of(b, a)};
  }
}

}  // namespace

Domain Domain::point_set(std::vector<Point2> points, std::vector<double> z, const SourceInfo& src) {
  validate_points(points, z, src);
  Domain d;
  d.points_ = std::move(points);
  d.z_ = std::move(z);
  return d;
}

Domain Domain::from_segments(std::vector<Point2> points, std::vector<double> z,
                             std::vector<std::pair<int, int>> segments, std::vector<Point2> holes,
                             const SourceInfo& src) {
  const std::vector<int> order = validate_points(points, z, src);
  if (segments.empty()) {
    if (!holes.empty())
      hole_error(src, 0,
                 "hole 0 " + pt(holes[0]) +
                     " needs segments around it (without segments the input is a point set, "
                     "whose domain is its convex hull)");
    Domain d;
    d.points_ = std::move(points);
    d.z_ = std::move(z);
    return d;
  }
  Pslg g = validate_pslg(points, order, segments, holes, src, false);
  Domain d;
  d.points_ = std::move(points);
  d.z_ = std::move(z);
  d.boundary_ = std::move(g.boundary);
  d.segments_ = std::move(g.interior);
  d.holes_ = std::move(holes);
  if (!d.holes_.empty())
    remove_holes(d.points_, d.boundary_, d.segments_, d.holes_, src, d.boundary_hole_,
                 d.segment_hole_);
  return d;
}

Domain Domain::polygon(std::vector<Point2> points, std::vector<double> z, const SourceInfo& src) {
  const std::vector<int> order = validate_points(points, z, src);
  const int n = static_cast<int>(points.size());
  std::vector<std::pair<int, int>> edges;
  edges.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) edges.emplace_back(i, (i + 1) % n);
  Pslg g = validate_pslg(points, order, edges, {}, src, true);
  Domain d;
  d.points_ = std::move(points);
  d.z_ = std::move(z);
  d.boundary_ = std::move(g.boundary);
  return d;
}

std::vector<int> Domain::interior_vertices() const {
  std::vector<int> out;
  if (boundary_.empty()) return out;
  std::vector<char> on(points_.size(), 0);
  for (int v : boundary_) on[static_cast<std::size_t>(v)] = 1;
  for (std::size_t v = 0; v < points_.size(); ++v)
    if (!on[v]) out.push_back(static_cast<int>(v));
  return out;
}

}  // namespace hodt
