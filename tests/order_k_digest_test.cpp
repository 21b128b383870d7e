// SPDX-License-Identifier: GPL-3.0-or-later
// hodt::OrderK's whole structure on larger inputs, held equal to the structure the code gave
// on 2026-12-21 (commit b2e3e80, before the pencil kernel of issue 16's design A): a 64-bit
// digest of every edge in order, its useful order, its fixed flags for every k <= K, its third
// points with their orders in order, and the triangle count. The inputs are made here from
// raw generator bits (no library distribution), so the digests do not depend on the standard
// library. The small-input tests of order_k_test.cpp check the structure against the brute
// force; these check that a faster build gives the same bytes at sizes the brute force cannot
// reach (random 10^4 and 10^5, a 300 x 300 grid, integer points with many cocircular and
// collinear quadruples, extreme scales).
// HODT_DIGEST_PRINT=1 prints the digests instead of checking them (to make new golden values:
// only when the structure is meant to change, never to make a failing build pass).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "hodt/order_k.hpp"

namespace {

using hodt::OrderK;
using hodt::Point2;

struct Fnv {
  std::uint64_t h = 1469598103934665603ULL;
  void add(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) {
      h ^= (v >> (8 * i)) & 0xff;
      h *= 1099511628211ULL;
    }
  }
};

std::uint64_t digest(const OrderK& ok) {
  Fnv f;
  f.add(ok.size());
  f.add(static_cast<std::uint64_t>(ok.max_k()));
  f.add(ok.edge_count());
  f.add(ok.stats().triangles);
  for (std::size_t e = 0; e < ok.edge_count(); ++e) {
    const auto ed = ok.edge(e);
    f.add(static_cast<std::uint64_t>(ed[0]));
    f.add(static_cast<std::uint64_t>(ed[1]));
    f.add(static_cast<std::uint64_t>(ok.useful_order(e)));
    std::uint64_t fixed = 0;
    for (int k = 0; k <= ok.max_k() && k < 64; ++k)
      fixed |= static_cast<std::uint64_t>(ok.is_fixed(e, k)) << k;
    f.add(fixed);
    for (int side = 0; side < 2; ++side) {
      const auto t = ok.third_points(e, side);
      f.add(t.size());
      for (const auto& p : t) {
        f.add(static_cast<std::uint64_t>(p.c));
        f.add(static_cast<std::uint64_t>(p.order));
      }
    }
  }
  return f.h;
}

double unit(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1p-53;
}

std::vector<Point2> uniform(std::uint64_t seed, int n) {
  std::mt19937_64 rng(seed);
  std::vector<Point2> p(static_cast<std::size_t>(n));
  for (auto& q : p) {
    const double x = unit(rng);
    q = {x, unit(rng)};
  }
  return p;
}

// m x m integer grid in a scrambled order.
std::vector<Point2> grid(std::uint64_t seed, int m) {
  std::vector<Point2> p;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) p.push_back({double(i), double(j)});
  std::mt19937_64 rng(seed);
  for (std::size_t i = p.size(); i > 1; --i) std::swap(p[i - 1], p[rng() % i]);
  return p;
}

// n distinct integer points in [0, range)^2.
std::vector<Point2> integers(std::uint64_t seed, int n, int range) {
  std::mt19937_64 rng(seed);
  std::set<std::pair<int, int>> seen;
  std::vector<Point2> p;
  while (static_cast<int>(p.size()) < n) {
    const int x = static_cast<int>(rng() % static_cast<std::uint64_t>(range));
    const int y = static_cast<int>(rng() % static_cast<std::uint64_t>(range));
    if (seen.insert({x, y}).second) p.push_back({double(x), double(y)});
  }
  return p;
}

std::vector<Point2> scaled(std::vector<Point2> p, int e) {
  for (auto& q : p) q = {std::ldexp(q.x, e), std::ldexp(q.y, e)};
  return p;
}

void check(const std::vector<Point2>& pts, int K, std::uint64_t want, const std::string& name,
           unsigned threads = 1) {
  const OrderK ok(pts, K, threads);
  const std::uint64_t got = digest(ok);
  if (std::getenv("HODT_DIGEST_PRINT")) {
    std::printf("digest %s K=%d threads=%u: 0x%016llxULL\n", name.c_str(), K, threads,
                static_cast<unsigned long long>(got));
    return;
  }
  EXPECT_EQ(got, want) << name << " K=" << K << " threads=" << threads << ": got 0x" << std::hex
                       << got;
}

TEST(OrderKDigestTest, Uniform1e4) {
  check(uniform(1, 10000), 5, 0xb19aafa0337e51b7ULL, "uniform 1e4");
  check(uniform(2, 10000), 10, 0x34bb90dfd9c7ec2bULL, "uniform 1e4");
  check(uniform(3, 10000), 1, 0x6d962d05715e1c2bULL, "uniform 1e4");
}
TEST(OrderKDigestTest, Uniform1e5) {
  check(uniform(4, 100000), 5, 0xc9e7f45222139ed1ULL, "uniform 1e5");
  check(uniform(4, 100000), 5, 0xc9e7f45222139ed1ULL, "uniform 1e5", 2);
}
TEST(OrderKDigestTest, Grid300) {
  check(grid(5, 300), 3, 0x6ac3ad1c23bb5fcaULL, "grid 300x300");
}
TEST(OrderKDigestTest, IntegerPoints) {
  check(integers(6, 20000, 300), 5, 0x715b5237b175449bULL, "integers 2e4 in 300^2");
  check(integers(7, 5000, 100), 4, 0xa975bcaaf6d247e5ULL, "integers 5e3 in 100^2");
}
TEST(OrderKDigestTest, ExtremeScales) {
  check(scaled(uniform(8, 10000), -1000), 5, 0x84e69beafcf15a1cULL, "uniform 1e4 * 2^-1000");
  check(scaled(uniform(9, 10000), 1000), 5, 0x7dc88c52165a26e3ULL, "uniform 1e4 * 2^1000");
  check(scaled(integers(10, 5000, 120), -1040), 3, 0xdd3469675e698db6ULL, "integers 5e3 * 2^-1040");
  // (Mixed scales that no power of two brings to unit size send nearly every predicate to
  // multiprecision: minutes at 10^4 points; order_k_test.cpp's RandomMixedScales checks them
  // against the brute force on small sets.)
}

}  // namespace
