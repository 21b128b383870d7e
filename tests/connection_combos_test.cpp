// SPDX-License-Identifier: GPL-3.0-or-later
// The enumeration of Theorem 5's combinations of connections (src/solve/connections.hpp):
// every combination once, one component's pick changing by one per step, validity from the
// incremental crossing counters equal to a direct pairwise check, and each step's work
// bounded by the crossing lists of the two candidates exchanged.
#include <gtest/gtest.h>

#include <cstdint>
#include <map>
#include <random>
#include <set>
#include <vector>

#include "../src/solve/connections.hpp"

namespace {

using hodt::detail::ConnectionCombos;

struct Relation {
  std::vector<std::size_t> radix;
  // crosses[{i, a, j, b}] with i > j
  std::set<std::array<std::size_t, 4>> crosses;
  bool cross(std::size_t i, std::size_t a, std::size_t j, std::size_t b) const {
    if (i < j) {
      std::swap(i, j);
      std::swap(a, b);
    }
    return crosses.count({i, a, j, b}) > 0;
  }
};

Relation random_relation(std::mt19937_64& rng, std::size_t h, std::size_t max_r, double p) {
  Relation rel;
  std::uniform_int_distribution<std::size_t> rd(1, max_r);
  for (std::size_t i = 0; i < h; ++i) rel.radix.push_back(rd(rng));
  std::bernoulli_distribution coin(p);
  for (std::size_t i = 0; i < h; ++i)
    for (std::size_t j = 0; j < i; ++j)
      for (std::size_t a = 0; a < rel.radix[i]; ++a)
        for (std::size_t b = 0; b < rel.radix[j]; ++b)
          if (coin(rng)) rel.crosses.insert({i, a, j, b});
  return rel;
}

bool valid_direct(const Relation& rel, const std::vector<std::size_t>& pick) {
  for (std::size_t i = 0; i < pick.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (rel.cross(i, pick[i], j, pick[j])) return false;
  return true;
}

TEST(ConnectionCombosTest, GrayOrderVisitsEveryCombinationOnceWithExactValidity) {
  std::mt19937_64 rng(20261217);
  int cases = 0, valid_seen = 0, invalid_seen = 0;
  for (int t = 0; t < 400; ++t) {
    const std::size_t h = 1 + static_cast<std::size_t>(t % 5);
    const double p = (t % 4) * 0.15;
    const Relation rel = random_relation(rng, h, 4, p);
    std::size_t calls = 0;
    ConnectionCombos combos(rel.radix,
                            [&](std::size_t i, std::size_t a, std::size_t j, std::size_t b) {
                              EXPECT_NE(i, j);
                              ++calls;
                              return rel.cross(i, a, j, b);
                            });
    std::size_t total = 1, sum = 0;
    for (std::size_t r : rel.radix) {
      total *= r;
      sum += r;
    }
    // Every unordered pair of candidates of different components is asked once.
    std::size_t pairs = 0;
    for (std::size_t i = 0; i < h; ++i)
      for (std::size_t j = 0; j < i; ++j) pairs += rel.radix[i] * rel.radix[j];
    EXPECT_EQ(calls, pairs);
    std::set<std::vector<std::size_t>> seen;
    std::vector<std::size_t> prev;
    std::size_t max_step_work = 0, last_updates = combos.updates();
    for (;;) {
      const std::vector<std::size_t>& pick = combos.pick();
      ASSERT_EQ(pick.size(), h);
      for (std::size_t i = 0; i < h; ++i) ASSERT_LT(pick[i], rel.radix[i]);
      EXPECT_TRUE(seen.insert(pick).second) << "combination visited twice";
      EXPECT_EQ(combos.valid(), valid_direct(rel, pick));
      (combos.valid() ? valid_seen : invalid_seen)++;
      if (!prev.empty()) {
        // One component moved by one; the work was its two crossing lists.
        std::size_t moved = 0, which = 0;
        for (std::size_t i = 0; i < h; ++i)
          if (pick[i] != prev[i]) {
            ++moved;
            which = i;
            EXPECT_EQ(pick[i] > prev[i] ? pick[i] - prev[i] : prev[i] - pick[i], 1u);
          }
        EXPECT_EQ(moved, 1u);
        const std::size_t work = combos.updates() - last_updates;
        EXPECT_EQ(work,
                  combos.crossings(which, prev[which]) + combos.crossings(which, pick[which]));
        max_step_work = std::max(max_step_work, work);
      }
      prev = pick;
      last_updates = combos.updates();
      if (!combos.next()) break;
    }
    EXPECT_EQ(seen.size(), total);
    EXPECT_EQ(combos.steps() + 1, total);
    EXPECT_LE(max_step_work, 2 * sum);
    ++cases;
  }
  EXPECT_EQ(cases, 400);
  // The random relations produce both outcomes often.
  EXPECT_GT(valid_seen, 1000);
  EXPECT_GT(invalid_seen, 1000);
}

TEST(ConnectionCombosTest, SingleCandidatesAndNoComponents) {
  ConnectionCombos none({},
                        [](std::size_t, std::size_t, std::size_t, std::size_t) { return true; });
  EXPECT_TRUE(none.valid());
  EXPECT_FALSE(none.next());
  // Two single candidates that cross: one combination, invalid.
  ConnectionCombos two({1, 1},
                       [](std::size_t, std::size_t, std::size_t, std::size_t) { return true; });
  EXPECT_FALSE(two.valid());
  EXPECT_FALSE(two.next());
  // Three components of two candidates; candidate 0 of each crosses everything of the others:
  // only the combination of all candidates 1 is valid.
  ConnectionCombos c({2, 2, 2}, [](std::size_t, std::size_t a, std::size_t, std::size_t b) {
    return a == 0 || b == 0;
  });
  int valid = 0, count = 0;
  do {
    ++count;
    if (c.valid()) {
      ++valid;
      EXPECT_EQ(c.pick(), (std::vector<std::size_t>{1, 1, 1}));
    }
  } while (c.next());
  EXPECT_EQ(count, 8);
  EXPECT_EQ(valid, 1);
}

}  // namespace
