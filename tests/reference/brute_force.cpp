// SPDX-License-Identifier: GPL-3.0-or-later
// Brute-force reference for the order-k structure. See brute_force.hpp.
//
// Method:
//  1. Exact predicates on GMP rationals built from the input doubles (exact conversion):
//     the orientation of every ordered triple and, for every non-collinear triple, the
//     position of every input point against its circumcircle.
//  2. Every non-collinear triple is classified: empty (no point in the closed triangle other
//     than the corners) and its order (points strictly inside the circumcircle).
//  3. All order-k triangulations are enumerated by covering the convex hull with triangles.
//     The state is the "front": the set of directed edges u->v such that the region left of
//     u->v next to the edge is not yet covered (initially the convex-hull boundary, split at
//     collinear hull points, counter-clockwise). Each step takes the lowest open front edge
//     u->v and tries every allowed triangle (u, v, c) with c strictly left of u->v (empty,
//     order <= k) that does not overlap a triangle already chosen. Every completion must
//     cover the open side of u->v by exactly one triangle having u->v as an edge (no input
//     point lies inside a candidate edge), so this enumerates each triangulation exactly
//     once. The uncovered region is determined by the front, so the results of a state
//     (number of completions, union and intersection of their edge sets) are memoised on
//     the front.
//  4. Useful edges = union of the edges of all triangulations; fixed edges = useful edges
//     crossed properly by no other useful edge; useful triangles from the definition.

#include "reference/brute_force.hpp"

#include <gmpxx.h>

#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>

namespace hodt::reference {
namespace {

int sign_of(const mpq_class& v) {
  return sgn(v);
}

struct ExactPoint {
  mpq_class x, y;
};

int orient_q(const ExactPoint& a, const ExactPoint& b, const ExactPoint& c) {
  mpq_class d = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  return sign_of(d);
}

// +1 when d strictly inside the circle through a, b, c (any orientation), 0 on, -1 outside.
int in_circle_q(const ExactPoint& a, const ExactPoint& b, const ExactPoint& c,
                const ExactPoint& d) {
  int o = orient_q(a, b, c);
  if (o == 0) throw std::invalid_argument("in_circle of collinear points");
  mpq_class adx = a.x - d.x, ady = a.y - d.y;
  mpq_class bdx = b.x - d.x, bdy = b.y - d.y;
  mpq_class cdx = c.x - d.x, cdy = c.y - d.y;
  mpq_class ad = adx * adx + ady * ady;
  mpq_class bd = bdx * bdx + bdy * bdy;
  mpq_class cd = cdx * cdx + cdy * cdy;
  mpq_class det =
      adx * (bdy * cd - bd * cdy) - ady * (bdx * cd - bd * cdx) + ad * (bdx * cdy - bdy * cdx);
  // det > 0 iff d inside for counter-clockwise a, b, c.
  return sign_of(det) * o;
}

ExactPoint exact(const Point2& p) {
  return {mpq_class(p.x), mpq_class(p.y)};
}

constexpr int kMaxN = 16;
using Bits = std::array<std::uint64_t, 4>;  // kMaxN * kMaxN bits

bool test_bit(const Bits& b, int i) {
  return (b[i >> 6] >> (i & 63)) & 1u;
}
void set_bit(Bits& b, int i) {
  b[i >> 6] |= std::uint64_t{1} << (i & 63);
}
void clear_bit(Bits& b, int i) {
  b[i >> 6] &= ~(std::uint64_t{1} << (i & 63));
}
bool none(const Bits& b) {
  return (b[0] | b[1] | b[2] | b[3]) == 0;
}
int first_bit(const Bits& b) {
  for (int w = 0; w < 4; ++w)
    if (b[w]) return w * 64 + __builtin_ctzll(b[w]);
  return -1;
}
Bits bits_or(const Bits& a, const Bits& b) {
  return {a[0] | b[0], a[1] | b[1], a[2] | b[2], a[3] | b[3]};
}
Bits bits_and(const Bits& a, const Bits& b) {
  return {a[0] & b[0], a[1] & b[1], a[2] & b[2], a[3] & b[3]};
}

// All predicates of one point set, independent of k.
struct Geometry {
  int n = 0;
  std::vector<signed char> orient;       // orient[(a*n+b)*n+c]
  std::vector<int> order;                // order of triple (a,b,c) (any index order), -1 collinear
  std::vector<char> empty;               // closed triangle holds no other input point
  std::vector<std::array<int, 2>> hull;  // directed hull edges u->v, interior on the left

  int o(int a, int b, int c) const { return orient[(a * n + b) * n + c]; }
  int idx(int a, int b, int c) const { return (a * n + b) * n + c; }

  explicit Geometry(const std::vector<Point2>& pts) : n(static_cast<int>(pts.size())) {
    if (n < 3) throw std::invalid_argument("brute_order_k: fewer than 3 points");
    if (n > kMaxN) throw std::invalid_argument("brute_order_k: more than 16 points");
    std::vector<ExactPoint> q;
    for (const auto& p : pts) q.push_back(exact(p));
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j)
        if (q[i].x == q[j].x && q[i].y == q[j].y)
          throw std::invalid_argument("brute_order_k: duplicate points");
    orient.assign(n * n * n, 0);
    bool any = false;
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b)
        for (int c = 0; c < n; ++c) {
          int s = (a == b || b == c || a == c) ? 0 : orient_q(q[a], q[b], q[c]);
          orient[idx(a, b, c)] = static_cast<signed char>(s);
          any = any || s != 0;
        }
    if (!any) throw std::invalid_argument("brute_order_k: all points collinear");

    order.assign(n * n * n, -1);
    empty.assign(n * n * n, 0);
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b)
        for (int c = b + 1; c < n; ++c) {
          int s = o(a, b, c);
          if (s == 0) continue;
          int inside = 0;
          bool is_empty = true;
          for (int p = 0; p < n; ++p) {
            if (p == a || p == b || p == c) continue;
            if (in_circle_q(q[a], q[b], q[c], q[p]) > 0) ++inside;
            // p in the closed triangle: on the inner closed side of all three edges.
            if (o(a, b, p) * s >= 0 && o(b, c, p) * s >= 0 && o(c, a, p) * s >= 0) is_empty = false;
          }
          const int perm[6][3] = {{a, b, c}, {a, c, b}, {b, a, c}, {b, c, a}, {c, a, b}, {c, b, a}};
          for (const auto& t : perm) {
            order[idx(t[0], t[1], t[2])] = inside;
            empty[idx(t[0], t[1], t[2])] = is_empty ? 1 : 0;
          }
        }

    // Convex-hull boundary edges u->v: every point on the closed left side, and no point
    // strictly between u and v.
    for (int u = 0; u < n; ++u)
      for (int v = 0; v < n; ++v) {
        if (u == v) continue;
        bool ok = true;
        for (int p = 0; p < n && ok; ++p) {
          if (p == u || p == v) continue;
          int s = o(u, v, p);
          if (s < 0) ok = false;
          if (s == 0) {
            mpq_class d1 =
                (q[p].x - q[u].x) * (q[v].x - q[u].x) + (q[p].y - q[u].y) * (q[v].y - q[u].y);
            mpq_class d2 =
                (q[p].x - q[v].x) * (q[u].x - q[v].x) + (q[p].y - q[v].y) * (q[u].y - q[v].y);
            if (sgn(d1) > 0 && sgn(d2) > 0) ok = false;
          }
        }
        if (ok) hull.push_back({u, v});
      }
  }
};

struct Tri {
  int a, b, c;  // counter-clockwise
};

struct Result {
  std::uint64_t count = 0;
  Bits uni{};    // union of the undirected edges placed in the completions
  Bits inter{};  // their intersection (valid when count > 0)
};

class Enumerator {
 public:
  Enumerator(const Geometry& g, int k) : g_(g), n_(g.n) {
    cand_.assign(n_ * n_, {});
    for (int u = 0; u < n_; ++u)
      for (int v = 0; v < n_; ++v) {
        if (u == v) continue;
        for (int c = 0; c < n_; ++c) {
          if (c == u || c == v || g.o(u, v, c) <= 0) continue;
          int i = g.idx(u, v, c);
          if (g.empty[i] && g.order[i] <= k) cand_[u * n_ + v].push_back(c);
        }
      }
  }

  Result run() {
    Bits front{};
    for (const auto& e : g_.hull) set_bit(front, e[0] * n_ + e[1]);
    return solve(front);
  }

  int undirected(int u, int v) const { return std::min(u, v) * n_ + std::max(u, v); }

 private:
  // Interiors of the counter-clockwise triangles s and t overlap. Two convex polygons have
  // disjoint interiors iff the line of some edge of one has the other on its closed outer
  // side (separating axes of the Minkowski difference).
  bool overlap(const Tri& s, const Tri& t) const {
    const int sv[3] = {s.a, s.b, s.c}, tv[3] = {t.a, t.b, t.c};
    for (int pass = 0; pass < 2; ++pass) {
      const int* A = pass == 0 ? sv : tv;
      const int* B = pass == 0 ? tv : sv;
      for (int e = 0; e < 3; ++e) {
        int p = A[e], q = A[(e + 1) % 3];
        bool separated = true;
        for (int j = 0; j < 3 && separated; ++j) {
          int b = B[j];
          if (b == p || b == q) continue;  // on the line
          if (g_.o(p, q, b) > 0) separated = false;
        }
        if (separated) return false;
      }
    }
    return true;
  }

  Result solve(const Bits& front) {
    if (none(front)) {
      Result r;
      r.count = 1;
      return r;
    }
    if (auto it = memo_.find(front); it != memo_.end()) return it->second;
    int e = first_bit(front);
    int u = e / n_, v = e % n_;
    Result res;
    bool first = true;
    res.inter.fill(~std::uint64_t{0});
    for (int c : cand_[u * n_ + v]) {
      Tri t{u, v, c};
      bool bad = false;
      for (const auto& s : path_)
        if (overlap(s, t)) {
          bad = true;
          break;
        }
      if (bad) continue;
      Bits nf = front;
      clear_bit(nf, u * n_ + v);
      for (auto [p, q] : {std::array<int, 2>{v, c}, std::array<int, 2>{c, u}}) {
        if (test_bit(nf, p * n_ + q)) {
          clear_bit(nf, p * n_ + q);
        } else {
          if (test_bit(nf, q * n_ + p))
            throw std::logic_error("brute_order_k: inconsistent front (overlap test bug)");
          set_bit(nf, q * n_ + p);
        }
      }
      path_.push_back(t);
      Result sub = solve(nf);
      path_.pop_back();
      if (sub.count == 0) continue;
      Bits tb{};
      set_bit(tb, undirected(u, v));
      set_bit(tb, undirected(v, c));
      set_bit(tb, undirected(c, u));
      res.count += sub.count;
      res.uni = bits_or(res.uni, bits_or(sub.uni, tb));
      Bits with = bits_or(sub.inter, tb);
      res.inter = first ? with : bits_and(res.inter, with);
      first = false;
    }
    if (first) res.inter = Bits{};
    memo_.emplace(front, res);
    return res;
  }

  const Geometry& g_;
  int n_;
  std::vector<std::vector<int>> cand_;
  std::vector<Tri> path_;
  std::map<Bits, Result> memo_;
};

BruteOrderK compute(const Geometry& g, int k) {
  const int n = g.n;
  BruteOrderK out;
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b)
      for (int c = b + 1; c < n; ++c) {
        int i = g.idx(a, b, c);
        if (g.order[i] >= 0 && g.empty[i] && g.order[i] <= k)
          out.triangles.push_back({a, b, c, g.order[i]});
      }

  Enumerator en(g, k);
  Result r = en.run();
  out.triangulation_count = r.count;
  std::vector<char> useful(n * n, 0);
  if (r.count > 0) {
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b) {
        if (test_bit(r.uni, a * n + b)) {
          out.useful_edges.push_back({a, b});
          useful[a * n + b] = useful[b * n + a] = 1;
        }
        if (test_bit(r.inter, a * n + b)) out.edges_in_every_triangulation.push_back({a, b});
      }
  }

  // Proper crossing: each segment has the ends of the other strictly on opposite sides.
  auto crosses = [&](const std::array<int, 2>& e, const std::array<int, 2>& f) {
    return g.o(e[0], e[1], f[0]) * g.o(e[0], e[1], f[1]) < 0 &&
           g.o(f[0], f[1], e[0]) * g.o(f[0], f[1], e[1]) < 0;
  };
  for (const auto& e : out.useful_edges) {
    bool crossed = false;
    for (const auto& f : out.useful_edges)
      if (f != e && crosses(e, f)) {
        crossed = true;
        break;
      }
    if (!crossed) out.fixed_edges.push_back(e);
  }

  for (const auto& t : out.triangles)
    if (useful[t.a * n + t.b] && useful[t.b * n + t.c] && useful[t.a * n + t.c])
      out.useful_triangles.push_back(t);
  return out;
}

}  // namespace

int exact_orientation(const Point2& a, const Point2& b, const Point2& c) {
  return orient_q(exact(a), exact(b), exact(c));
}

int exact_in_circle(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  return in_circle_q(exact(a), exact(b), exact(c), exact(d));
}

BruteOrderK brute_order_k(const std::vector<Point2>& pts, int k) {
  Geometry g(pts);
  return compute(g, k);
}

std::vector<BruteOrderK> brute_order_k_all(const std::vector<Point2>& pts, int max_k) {
  Geometry g(pts);
  std::vector<BruteOrderK> out;
  for (int k = 0; k <= max_k; ++k) out.push_back(compute(g, k));
  return out;
}

}  // namespace hodt::reference
