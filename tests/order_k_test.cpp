// SPDX-License-Identifier: GPL-3.0-or-later
// hodt::OrderK against the brute-force reference (tests/reference/brute_force.hpp), on seeded
// random point sets with many degeneracies (integer grids, points on lines, cocircular
// points), plus structural properties of the library's answers.
//
// On a mismatch the point set is printed as code to paste into a test, with k and the edges /
// triangles that differ ("missing" = the reference has it and the library does not).

#include "hodt/order_k.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <exception>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "hodt/delaunay.hpp"
#include "reference/brute_force.hpp"

namespace {

using hodt::OrderK;
using hodt::OrderKTriangle;
using hodt::Point2;
using hodt::reference::BruteOrderK;
using hodt::reference::exact_in_circle;
using hodt::reference::exact_orientation;
using Edge = std::array<int, 2>;
using Edges = std::vector<Edge>;
using Tris = std::vector<OrderKTriangle>;

constexpr int kMaxK = 5;

// ---------------------------------------------------------------------------------------
// Printing

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string as_code(const std::vector<Point2>& p) {
  std::ostringstream os;
  os << "std::vector<hodt::Point2> pts = {";
  for (std::size_t i = 0; i < p.size(); ++i)
    os << (i ? ", " : "") << "{" << num(p[i].x) << ", " << num(p[i].y) << "}";
  os << "};";
  return os.str();
}

std::string str(const Edge& e) {
  return "[" + std::to_string(e[0]) + "," + std::to_string(e[1]) + "]";
}
std::string str(const OrderKTriangle& t) {
  return "[" + std::to_string(t.a) + "," + std::to_string(t.b) + "," + std::to_string(t.c) +
         " order " + std::to_string(t.order) + "]";
}

template <class T>
std::string list(const std::vector<T>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : " ") + str(x);
  return s.empty() ? "(none)" : s;
}

// Set difference report: "" when equal.
template <class T>
std::string diff(const char* what, const std::vector<T>& expected, std::vector<T> got,
                 bool require_sorted = true) {
  std::vector<T> e = expected;
  std::sort(e.begin(), e.end());
  bool sorted = !require_sorted || std::is_sorted(got.begin(), got.end());
  std::sort(got.begin(), got.end());
  std::vector<T> missing, extra;
  std::set_difference(e.begin(), e.end(), got.begin(), got.end(), std::back_inserter(missing));
  std::set_difference(got.begin(), got.end(), e.begin(), e.end(), std::back_inserter(extra));
  bool dup = std::adjacent_find(got.begin(), got.end()) != got.end();
  if (missing.empty() && extra.empty() && sorted && !dup) return "";
  std::string s = std::string(what) + ":";
  if (!missing.empty()) s += "\n    missing (reference has, library lacks): " + list(missing);
  if (!extra.empty()) s += "\n    extra (library has, reference lacks): " + list(extra);
  if (!sorted) s += "\n    library output not sorted";
  if (dup) s += "\n    library output has duplicates";
  s += "\n    reference: " + list(expected);
  return s + "\n";
}

// ---------------------------------------------------------------------------------------
// Exact helpers (reference predicates)

bool all_collinear(const std::vector<Point2>& p) {
  for (std::size_t i = 2; i < p.size(); ++i)
    if (exact_orientation(p[0], p[1], p[i]) != 0) return false;
  return true;
}

bool has_duplicates(const std::vector<Point2>& p) {
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j)
      if (p[i] == p[j]) return true;
  return false;
}

bool four_cocircular(const std::vector<Point2>& p) {
  int n = static_cast<int>(p.size());
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b)
      for (int c = b + 1; c < n; ++c) {
        if (exact_orientation(p[a], p[b], p[c]) == 0) continue;
        for (int d = c + 1; d < n; ++d)
          if (exact_in_circle(p[a], p[b], p[c], p[d]) == 0) return true;
      }
  return false;
}

// Delaunay edges by the empty-circle definition (valid without four cocircular points):
// edges of triangles with no input point strictly inside their circumcircle.
Edges delaunay_edges(const std::vector<Point2>& p) {
  int n = static_cast<int>(p.size());
  Edges out;
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b)
      for (int c = b + 1; c < n; ++c) {
        if (exact_orientation(p[a], p[b], p[c]) == 0) continue;
        bool ok = true;
        for (int d = 0; d < n && ok; ++d)
          if (d != a && d != b && d != c && exact_in_circle(p[a], p[b], p[c], p[d]) > 0) ok = false;
        if (ok) {
          out.push_back({a, b});
          out.push_back({b, c});
          out.push_back({a, c});
        }
      }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// Convex hull edges between consecutive hull points (no input point strictly between).
Edges hull_edges(const std::vector<Point2>& p) {
  int n = static_cast<int>(p.size());
  Edges out;
  for (int u = 0; u < n; ++u)
    for (int v = u + 1; v < n; ++v) {
      int pos = 0, neg = 0;
      bool between = false;
      for (int w = 0; w < n; ++w) {
        if (w == u || w == v) continue;
        int s = exact_orientation(p[u], p[v], p[w]);
        if (s > 0) ++pos;
        if (s < 0) ++neg;
        if (s == 0 && std::min(p[u].x, p[v].x) <= p[w].x && p[w].x <= std::max(p[u].x, p[v].x) &&
            std::min(p[u].y, p[v].y) <= p[w].y && p[w].y <= std::max(p[u].y, p[v].y))
          between = true;
      }
      if ((pos == 0 || neg == 0) && !between) out.push_back({u, v});
    }
  return out;
}

bool properly_cross(const std::vector<Point2>& p, const Edge& e, const Edge& f) {
  return exact_orientation(p[e[0]], p[e[1]], p[f[0]]) *
                 exact_orientation(p[e[0]], p[e[1]], p[f[1]]) <
             0 &&
         exact_orientation(p[f[0]], p[f[1]], p[e[0]]) *
                 exact_orientation(p[f[0]], p[f[1]], p[e[1]]) <
             0;
}

bool contains(const Edges& sorted, const Edge& e) {
  return std::binary_search(sorted.begin(), sorted.end(), e);
}

// ---------------------------------------------------------------------------------------
// Point generators. Each returns a candidate; invalid ones are rejected by the caller.

using Rng = std::mt19937;

std::vector<Point2> uniform_doubles(Rng& rng, int n) {
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  std::vector<Point2> p;
  for (int i = 0; i < n; ++i) p.push_back({d(rng), d(rng)});
  return p;
}

std::vector<Point2> grid_subset(Rng& rng, int n, int side, double step = 1.0) {
  std::vector<Point2> all;
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x) all.push_back({x * step, y * step});
  std::shuffle(all.begin(), all.end(), rng);
  all.resize(std::min<std::size_t>(n, all.size()));
  return all;
}

// Points on two or three lines through integer points with small integer directions (exactly
// collinear), plus maybe one stray point.
std::vector<Point2> on_lines(Rng& rng, int n) {
  std::uniform_int_distribution<int> base(-4, 4), dir(-2, 2), t(-4, 4), nl(2, 3), coin(0, 1);
  int lines = nl(rng);
  std::vector<std::array<int, 4>> L;
  while (static_cast<int>(L.size()) < lines) {
    int dx = dir(rng), dy = dir(rng);
    if (dx == 0 && dy == 0) continue;
    L.push_back({base(rng), base(rng), dx, dy});
  }
  std::vector<Point2> p;
  int stray = coin(rng);
  for (int tries = 0; static_cast<int>(p.size()) < n - stray && tries < 1000; ++tries) {
    const auto& l = L[std::uniform_int_distribution<int>(0, lines - 1)(rng)];
    int s = t(rng);
    Point2 q{double(l[0] + s * l[2]), double(l[1] + s * l[3])};
    if (std::find(p.begin(), p.end(), q) == p.end()) p.push_back(q);
  }
  if (stray) p.push_back({double(base(rng)), double(base(rng))});
  return p;
}

// Cocircular points: integer points of x^2 + y^2 = 25 (12 points) or 65 (16 points), maybe the
// centre and an extra integer point; or points on the unit circle from cos/sin (nearly, but
// generally not exactly, cocircular).
std::vector<Point2> on_circle(Rng& rng, int n) {
  std::uniform_int_distribution<int> kind(0, 2), coin(0, 1), extra(-6, 6);
  std::vector<Point2> p;
  int which = kind(rng);
  if (which < 2) {
    int r2 = which == 0 ? 25 : 65;
    std::vector<Point2> circle;
    for (int x = -8; x <= 8; ++x)
      for (int y = -8; y <= 8; ++y)
        if (x * x + y * y == r2) circle.push_back({double(x), double(y)});
    std::shuffle(circle.begin(), circle.end(), rng);
    int inner = coin(rng) + coin(rng);
    circle.resize(std::min<std::size_t>(std::max(3, n - inner), circle.size()));
    p = circle;
    if (inner >= 1) p.push_back({0, 0});
    if (inner >= 2) p.push_back({double(extra(rng)), double(extra(rng))});
  } else {
    std::uniform_real_distribution<double> ang(0, 2 * std::numbers::pi);
    for (int i = 0; i < n; ++i) {
      double a = ang(rng);
      p.push_back({std::cos(a), std::sin(a)});
    }
    if (coin(rng)) p.back() = {0.1, -0.05};
  }
  return p;
}

// ---------------------------------------------------------------------------------------
// The comparison

struct Checker {
  int failing_sets = 0;
  int order_failing_sets = 0;  // sets where only the order of third_points is wrong
  int checked_sets = 0;
  int checked_queries = 0;

  void report(const std::vector<Point2>& p, const std::string& what) {
    ++failing_sets;
    if (failing_sets <= 6)
      ADD_FAILURE() << "OrderK disagrees with the brute force (n = " << p.size() << ")\n  "
                    << as_code(p) << "\n"
                    << what;
    else if (failing_sets == 7)
      ADD_FAILURE() << "(further failing point sets not printed)";
  }

  void check(const std::vector<Point2>& p) {
    ++checked_sets;
    const int n = static_cast<int>(p.size());
    const auto ref = hodt::reference::brute_order_k_all(p, kMaxK);
    const int top = std::min(kMaxK, n - 3);  // OrderK clamps max_k to n - 3
    std::string out, order_out;

    // The reference above n - 3 is the same as at n - 3 (no triangle holds more points).
    for (int k = top + 1; k <= kMaxK; ++k)
      if (ref[k].useful_edges != ref[top].useful_edges || ref[k].triangles != ref[top].triangles)
        out += "reference differs above n - 3 (reference bug)\n";

    std::optional<OrderK> lib;
    try {
      lib.emplace(p, kMaxK);
    } catch (const std::exception& e) {
      report(p, std::string("OrderK(points, 5) threw: ") + e.what() + "\n");
      return;
    }
    if (lib->max_k() != top)
      out +=
          "max_k() = " + std::to_string(lib->max_k()) + ", expected " + std::to_string(top) + "\n";
    if (lib->size() != p.size()) out += "size() wrong\n";
    const int qk = std::min(top, lib->max_k());

    // 1. Exact agreement at every k.
    for (int k = 0; k <= qk; ++k) {
      std::string d = diff("useful_edges", ref[k].useful_edges, lib->useful_edges(k)) +
                      diff("fixed_edges", ref[k].fixed_edges, lib->fixed_edges(k)) +
                      diff("triangles", ref[k].triangles, lib->triangles(k)) +
                      diff("useful_triangles", ref[k].useful_triangles, lib->useful_triangles(k));
      if (!d.empty()) out += "k = " + std::to_string(k) + ":\n  " + d;
      ++checked_queries;
    }

    // 2. Properties of the library's answers.
    if (!four_cocircular(p)) {
      std::string d = diff("useful_edges(0) vs Delaunay edges (no 4 cocircular)", delaunay_edges(p),
                           lib->useful_edges(0));
      if (!d.empty()) out += d;
    }
    const Edges hull = hull_edges(p);
    for (int k = 0; k <= qk; ++k) {
      const Edges useful = lib->useful_edges(k);
      const Edges fixed = lib->fixed_edges(k);
      if (k < qk) {
        Edges next = lib->useful_edges(k + 1);
        if (!std::includes(next.begin(), next.end(), useful.begin(), useful.end()))
          out += "useful_edges(" + std::to_string(k) + ") not a subset of useful_edges(" +
                 std::to_string(k + 1) + ")\n";
      }
      for (const auto& e : fixed) {
        if (!contains(useful, e))
          out += "k = " + std::to_string(k) + ": fixed edge " + str(e) + " not useful\n";
        for (const auto& f : fixed)
          if (e < f && properly_cross(p, e, f))
            out += "k = " + std::to_string(k) + ": fixed edges " + str(e) + " and " + str(f) +
                   " cross\n";
      }
      for (const auto& e : hull)
        if (!contains(fixed, e))
          out += "k = " + std::to_string(k) + ": hull edge " + str(e) + " not fixed\n";
    }

    // 3. triangle_order against triangles(max_k), every triple, every argument order.
    const Tris all_tris = lib->triangles(qk);
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b)
        for (int c = b + 1; c < n; ++c) {
          std::optional<int> expect;
          auto it = std::lower_bound(all_tris.begin(), all_tris.end(), OrderKTriangle{a, b, c, -1});
          if (it != all_tris.end() && it->a == a && it->b == b && it->c == c) expect = it->order;
          const int perm[6][3] = {{a, b, c}, {a, c, b}, {b, a, c}, {b, c, a}, {c, a, b}, {c, b, a}};
          for (const auto& q : perm) {
            std::optional<int> got = lib->triangle_order(q[0], q[1], q[2]);
            if (got != expect)
              out += "triangle_order(" + std::to_string(q[0]) + "," + std::to_string(q[1]) + "," +
                     std::to_string(q[2]) +
                     ") = " + (got ? std::to_string(*got) : std::string("nullopt")) +
                     ", expected " + (expect ? std::to_string(*expect) : std::string("nullopt")) +
                     "\n";
          }
        }

    // 4. Per-edge queries: find_edge / edge / useful_order / is_fixed / third_points.
    //    Stored edges = edges of the empty triangles of order <= max_k (useful edges are
    //    among them).
    {
      const Tris& rt = ref[qk].triangles;
      Edges stored_expected;
      for (const auto& t : rt) {
        stored_expected.push_back({t.a, t.b});
        stored_expected.push_back({t.b, t.c});
        stored_expected.push_back({t.a, t.c});
      }
      std::sort(stored_expected.begin(), stored_expected.end());
      stored_expected.erase(std::unique(stored_expected.begin(), stored_expected.end()),
                            stored_expected.end());
      Edges stored;
      for (std::size_t e = 0; e < lib->edge_count(); ++e) {
        Edge ab = lib->edge(e);
        stored.push_back(ab);
        if (!(ab[0] < ab[1])) out += "edge(" + std::to_string(e) + ") not ordered\n";
        auto back = lib->find_edge(ab[0], ab[1]);
        auto back2 = lib->find_edge(ab[1], ab[0]);
        if (!back || *back != e || !back2 || *back2 != e)
          out += "find_edge(edge(" + std::to_string(e) + ")) != " + std::to_string(e) + "\n";
      }
      std::string d = diff("stored edges (edge_count/edge) vs edges of triangles(max_k)",
                           stored_expected, stored, /*require_sorted=*/false);
      if (!d.empty()) out += d;

      for (int a = 0; a < n; ++a)
        for (int b = a + 1; b < n; ++b) {
          int expect_order = OrderK::kNotUseful;
          for (int k = qk; k >= 0; --k)
            if (contains(ref[k].useful_edges, {a, b})) expect_order = k;
          auto e = lib->find_edge(a, b);
          if (!e) {
            if (contains(stored_expected, {a, b}))
              out += "find_edge(" + std::to_string(a) + "," + std::to_string(b) +
                     ") not found but the edge bounds an order-<=max_k triangle\n";
            continue;
          }
          int got = lib->useful_order(*e);
          if (got != expect_order)
            out += "useful_order(" + str(Edge{a, b}) + ") = " + std::to_string(got) +
                   ", expected " + std::to_string(expect_order) + "\n";
          for (int k = 0; k <= qk; ++k)
            if (lib->is_fixed(*e, k) != contains(ref[k].fixed_edges, {a, b}))
              out += "is_fixed(" + str(Edge{a, b}) + ", " + std::to_string(k) +
                     ") = " + (lib->is_fixed(*e, k) ? "true" : "false") + "\n";
          for (int side = 0; side < 2; ++side) {
            std::vector<std::array<int, 2>> expect_third, got_third;
            for (const auto& t : rt) {
              int c = -1;
              if (t.a == a && t.b == b) c = t.c;
              if (t.a == a && t.c == b) c = t.b;
              if (t.b == a && t.c == b) c = t.a;
              if (c < 0) continue;
              int o = exact_orientation(p[a], p[b], p[c]);
              if ((side == 0) == (o > 0)) expect_third.push_back({c, t.order});
            }
            auto span = lib->third_points(*e, side);
            for (const auto& tp : span) got_third.push_back({tp.c, tp.order});
            // Sweep order: each third point is inside or on the circle through a, b and the
            // next one.
            for (std::size_t i = 0; i + 1 < got_third.size(); ++i) {
              int c0 = got_third[i][0], c1 = got_third[i + 1][0];
              if (c0 < 0 || c0 >= n || c1 < 0 || c1 >= n || c0 == c1 ||
                  exact_orientation(p[a], p[b], p[c1]) == 0)
                continue;
              if (exact_in_circle(p[a], p[b], p[c1], p[c0]) < 0)
                order_out += "third_points(" + str(Edge{a, b}) + ", side " + std::to_string(side) +
                             ") not in sweep order at " + std::to_string(c0) + ", " +
                             std::to_string(c1) + "\n";
            }
            std::sort(expect_third.begin(), expect_third.end());
            std::sort(got_third.begin(), got_third.end());
            if (expect_third != got_third) {
              std::string s;
              for (auto& x : got_third)
                s += " (" + std::to_string(x[0]) + ":" + std::to_string(x[1]) + ")";
              std::string r;
              for (auto& x : expect_third)
                r += " (" + std::to_string(x[0]) + ":" + std::to_string(x[1]) + ")";
              out += "third_points(" + str(Edge{a, b}) + ", side " + std::to_string(side) +
                     ") = {" + s + " }, expected {" + r + " } (c:order)\n";
            }
          }
        }
    }

    // 5. Building with max_k = k gives the same answers as max_k = 5 queried at k.
    for (int k = 0; k <= qk; ++k) {
      try {
        OrderK small(p, k);
        if (small.max_k() != k) out += "OrderK(p, " + std::to_string(k) + ").max_k() wrong\n";
        std::string d =
            diff("useful_edges", lib->useful_edges(k), small.useful_edges(k)) +
            diff("fixed_edges", lib->fixed_edges(k), small.fixed_edges(k)) +
            diff("triangles", lib->triangles(k), small.triangles(k)) +
            diff("useful_triangles", lib->useful_triangles(k), small.useful_triangles(k));
        if (!d.empty())
          out += "OrderK(p, " + std::to_string(k) +
                 ") vs OrderK(p, 5) at k = " + std::to_string(k) +
                 " (reference: max_k = 5 answer):\n  " + d;
      } catch (const std::exception& e) {
        out += "OrderK(p, " + std::to_string(k) + ") threw: " + e.what() + "\n";
      }
    }

    if (!out.empty()) report(p, out + order_out);
    if (out.empty() && !order_out.empty()) {
      ++order_failing_sets;
      if (order_failing_sets <= 3)
        ADD_FAILURE() << "OrderK::third_points not in exact sweep order (everything else "
                         "agrees with the brute force; n = "
                      << p.size() << ")\n  " << as_code(p) << "\n"
                      << order_out;
    }
  }
};

// Draws valid point sets (distinct, not all collinear, n >= 3) from gen and checks them.
template <class Gen>
void run(unsigned seed, int sets, Gen gen) {
  Rng rng(seed);
  Checker ch;
  int done = 0;
  for (int tries = 0; done < sets && tries < 50 * sets; ++tries) {
    int n = 3 + done % 10;  // 3..12
    std::vector<Point2> p = gen(rng, n);
    if (p.size() < 3 || p.size() > 12 || has_duplicates(p) || all_collinear(p)) continue;
    ch.check(p);
    ++done;
  }
  EXPECT_EQ(done, sets);
  EXPECT_EQ(ch.failing_sets, 0) << ch.failing_sets << " of " << ch.checked_sets
                                << " point sets disagree";
  EXPECT_EQ(ch.order_failing_sets, 0)
      << ch.order_failing_sets << " of " << ch.checked_sets
      << " point sets have third_points out of sweep order (and no other disagreement)";
}

// ---------------------------------------------------------------------------------------

TEST(OrderKTest, HandMadeCases) {
  Checker ch;
  ch.check({{-2, 0}, {0, -1}, {2, 0}, {0, 1}});
  ch.check({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  ch.check({{0, 0}, {4, 0}, {0, 4}, {1, 1}});
  ch.check({{-2, 0}, {0, 0}, {2, 0}, {1, 2}, {-1, 2}});
  ch.check({{0, 0}, {2, 0}, {1, 1}});
  EXPECT_EQ(ch.failing_sets, 0);
  EXPECT_EQ(ch.order_failing_sets, 0);
}

TEST(OrderKTest, Grid3x3And3x4) {
  Checker ch;
  std::vector<Point2> g3, g34;
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 3; ++x) g3.push_back({double(x), double(y)});
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 3; ++x) g34.push_back({double(x), double(y)});
  ch.check(g3);
  ch.check(g34);  // 3 x 4 = 12 points
  EXPECT_EQ(ch.failing_sets, 0);
  EXPECT_EQ(ch.order_failing_sets, 0);
}

TEST(OrderKTest, RandomUniformDoubles) {
  run(1001, 120, [](Rng& r, int n) { return uniform_doubles(r, n); });
}

TEST(OrderKTest, RandomGrid4x4) {
  run(2002, 120, [](Rng& r, int n) { return grid_subset(r, n, 4); });
}

TEST(OrderKTest, RandomGrid5x5) {
  run(3003, 120, [](Rng& r, int n) { return grid_subset(r, n, 5); });
}

TEST(OrderKTest, RandomOnLines) {
  run(4004, 120, [](Rng& r, int n) { return on_lines(r, n); });
}

TEST(OrderKTest, RandomOnCircle) {
  run(5005, 120, [](Rng& r, int n) { return on_circle(r, n); });
}

// Extra: a grid with step 0.1 (not representable): nearly, but not exactly, cocircular and
// collinear points, decided by the last bits of the doubles.
TEST(OrderKTest, RandomNearlyDegenerateGrid) {
  run(6006, 80, [](Rng& r, int n) { return grid_subset(r, n, 4, 0.1); });
}

// Minimal nearly-cocircular case: (0,0), (1,0), (2,1), (0,3) are cocircular, scaled by 0.1 they
// are not exactly. On edge [1,2], left side, triangle (1,2,0) has order 0 and (1,2,3) order
// 1 (it holds point 0), so the sweep meets 0 before 3.
TEST(OrderKTest, ThirdPointsSweepOrderNearlyCocircular) {
  Checker ch;
  ch.check({{0, 0}, {0.1, 0}, {0.2, 0.1}, {0, 0.30000000000000004}});
  EXPECT_EQ(ch.failing_sets, 0);
  EXPECT_EQ(ch.order_failing_sets, 0);
}

}  // namespace

// Points one or a few ulps off a line through other points: the floating-point circle
// parameter of such a point is unknown (its error bound is huge or infinite), so the exact
// predicates decide every comparison with it, and its large error must not stop the search
// from terminating early for the other points. Regression for a 10^6-point run in which one
// such point made a single pair expand the whole set.
TEST(OrderKTest, RandomNearlyCollinear) {
  run(7007, 120, [](Rng& r, int n) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<Point2> p;
    const Point2 a{u(r), u(r)}, b{u(r), u(r)};
    p.push_back(a);
    p.push_back(b);
    for (int i = 2; i < n; ++i) {
      if (i % 2 == 0) {
        // on the line ab up to rounding, then nudged by a few ulps
        const double t = 3.0 * u(r) - 1.0;
        double x = a.x + t * (b.x - a.x), y = a.y + t * (b.y - a.y);
        for (int k = static_cast<int>(u(r) * 4); k > 0; --k) y = std::nextafter(y, 2.0);
        p.push_back({x, y});
      } else {
        p.push_back({u(r), u(r)});
      }
    }
    return p;
  });
}

// Coordinates of extreme scale: products of coordinate differences of 1e-160 points are
// subnormal (their rounding error is absolute, not relative) and those of 1e200 points overflow.
// The answers must still be the brute force's (exact rationals): regression for point sets
// scaled by 1e-160, which lost every triangle.
static std::vector<Point2> scaled(std::vector<Point2> p, int e) {
  for (auto& q : p) q = {std::ldexp(q.x, e), std::ldexp(q.y, e)};
  return p;
}
TEST(OrderKTest, RandomTinyAndHugeScales) {
  run(9009, 40, [](Rng& r, int n) { return scaled(uniform_doubles(r, n), -530); });
  run(9010, 40, [](Rng& r, int n) { return scaled(grid_subset(r, n, 4), -1040); });
  run(9011, 40, [](Rng& r, int n) { return scaled(uniform_doubles(r, n), 660); });
  run(9012, 40, [](Rng& r, int n) { return scaled(grid_subset(r, n, 5), 1000); });
}
// Mixed scales that no power of two brings to unit size: a cluster of 1e-300 points beside
// points of size 1 (products of the cluster's differences underflow) and beside points of
// size 1e300 (their products overflow).
TEST(OrderKTest, RandomMixedScales) {
  run(9013, 40, [](Rng& r, int n) {
    std::vector<Point2> p = scaled(uniform_doubles(r, n - 2), -1000);
    p.push_back({1.0, 0.5});
    p.push_back({0.25, 1.0});
    return p;
  });
  run(9014, 40, [](Rng& r, int n) {
    std::vector<Point2> p = scaled(grid_subset(r, n - 1, 4), -990);
    p.push_back({std::ldexp(1.0, 995), std::ldexp(3.0, 993)});
    return p;
  });
}

// Orders above 254 (`--k inf` on a few hundred points means K = n - 3): regression for the
// one-byte order storage that made such builds trip an internal assertion.
TEST(OrderKTest, LargeMaxK) {
  Rng rng(8008);
  std::vector<Point2> p = uniform_doubles(rng, 270);
  ASSERT_FALSE(has_duplicates(p));
  const hodt::OrderK ok(p, 1 << 20);
  EXPECT_EQ(ok.max_k(), 267);
  // With no limit on the order every segment that contains no other point is useful (random
  // doubles: no three collinear); the fixed edges are then the segments that no other segment
  // crosses: the convex hull edges and a few more.
  EXPECT_EQ(ok.useful_edges(267).size(), std::size_t{270} * 269 / 2);
  const Edges fixed = ok.fixed_edges(267);
  const std::vector<int> hull = hodt::delaunay(p).hull;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const int a = hull[i], b = hull[(i + 1) % hull.size()];
    EXPECT_TRUE(contains(fixed, {std::min(a, b), std::max(a, b)})) << a << "-" << b;
  }
  const int n = static_cast<int>(p.size());
  for (const Edge& e : fixed)
    for (int c = 0; c < n; ++c)
      for (int d = c + 1; d < n; ++d)
        ASSERT_FALSE(properly_cross(p, e, {c, d})) << str(e) << " crossed by " << c << "-" << d;
  // and every segment that is not fixed is crossed (checked on a sample)
  std::size_t sampled = 0;
  for (int a = 0; a < n && sampled < 300; a += 7)
    for (int b = a + 1; b < n && sampled < 300; b += 11) {
      if (contains(fixed, {a, b})) continue;
      ++sampled;
      bool crossed = false;
      for (int c = 0; c < n && !crossed; ++c)
        for (int d = c + 1; d < n && !crossed; ++d) crossed = properly_cross(p, {a, b}, {c, d});
      EXPECT_TRUE(crossed) << a << "-" << b << " is crossed by no segment but not fixed";
    }
}
