// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The combinations of connections of Theorem 5 (Silveira & van Kreveld, Section 5), enumerated
// as the paper does: one candidate edge per component, consecutive combinations differing in
// one edge, and a crossing counter per candidate edge updated incrementally.
//
// Component i has r_i candidates. The combinations are visited in reflected mixed-radix Gray
// order (each step moves one component's pick by one, and the lowest component whose pick can
// still move in its direction is the one that moves; the lower ones reverse), so every one of
// the prod r_i combinations is visited once and each step exchanges one candidate for another.
// Before the enumeration every pair of candidates of different components is tested once
// (O((sum r_i)^2) tests, O(h^2 k^2) for O(k) candidates per component); then
//     count[c] = the number of chosen candidates that cross candidate c,
// and `conflicts` = the number of crossing pairs among the chosen ones. Exchanging c for c'
// walks the crossing lists of c and c' only: count[d] -= 1 for every d crossing c (a chosen d
// loses a conflict), count[d] += 1 for every d crossing c' (a chosen d gains one). A
// combination is valid (its connections are pairwise non-crossing) iff conflicts == 0, decided
// in O(1) instead of O(h^2) segment tests.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace hodt::detail {

class ConnectionCombos {
 public:
  /// \param radix r_i >= 1 candidates for each component i
  /// \param cross cross(i, a, j, b), i != j: candidate a of component i and candidate b of
  ///        component j cross (cannot both be chosen); called once per unordered pair
  template <class Cross>
  ConnectionCombos(std::vector<std::size_t> radix, Cross&& cross) : radix_(std::move(radix)) {
    const std::size_t h = radix_.size();
    offset_.assign(h + 1, 0);
    for (std::size_t i = 0; i < h; ++i) offset_[i + 1] = offset_[i] + radix_[i];
    const std::size_t total = offset_[h];
    // Crossing lists in one flat array (counted, then filled).
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
    for (std::size_t i = 0; i < h; ++i)
      for (std::size_t j = 0; j < i; ++j)
        for (std::size_t a = 0; a < radix_[i]; ++a)
          for (std::size_t b = 0; b < radix_[j]; ++b)
            if (cross(i, a, j, b))
              pairs.emplace_back(static_cast<std::uint32_t>(offset_[i] + a),
                                 static_cast<std::uint32_t>(offset_[j] + b));
    list_begin_.assign(total + 1, 0);
    for (const auto& [c, d] : pairs) {
      ++list_begin_[c + 1];
      ++list_begin_[d + 1];
    }
    for (std::size_t c = 0; c < total; ++c) list_begin_[c + 1] += list_begin_[c];
    list_.resize(list_begin_[total]);
    std::vector<std::uint32_t> fill(list_begin_.begin(), list_begin_.end() - 1);
    for (const auto& [c, d] : pairs) {
      list_[fill[c]++] = d;
      list_[fill[d]++] = c;
    }
    // The first combination: candidate 0 of every component.
    count_.assign(total, 0);
    pick_.assign(h, 0);
    dir_.assign(h, 1);
    for (std::size_t i = 0; i < h; ++i) choose(offset_[i]);
  }

  /// The current pick of each component.
  const std::vector<std::size_t>& pick() const { return pick_; }
  /// True when no two chosen candidates cross.
  bool valid() const { return conflicts_ == 0; }
  /// Moves to the next combination (one component's pick changes); false after the last.
  bool next() {
    const std::size_t h = radix_.size();
    std::size_t i = 0;
    while (i < h) {
      const std::size_t p = pick_[i];
      if (dir_[i] > 0 ? p + 1 < radix_[i] : p > 0) break;
      dir_[i] = -dir_[i];
      ++i;
    }
    if (i == h) return false;
    const std::size_t q = dir_[i] > 0 ? pick_[i] + 1 : pick_[i] - 1;
    unchoose(offset_[i] + pick_[i]);
    choose(offset_[i] + q);
    pick_[i] = q;
    ++steps_;
    return true;
  }
  /// Counter updates done so far (for tests: each step costs the two crossing lists only).
  std::size_t updates() const { return updates_; }
  std::size_t steps() const { return steps_; }
  /// Length of the crossing list of candidate a of component i.
  std::size_t crossings(std::size_t i, std::size_t a) const {
    const std::size_t c = offset_[i] + a;
    return list_begin_[c + 1] - list_begin_[c];
  }

 private:
  void choose(std::size_t c) {
    conflicts_ += count_[c];
    for (std::uint32_t x = list_begin_[c]; x < list_begin_[c + 1]; ++x) ++count_[list_[x]];
    updates_ += list_begin_[c + 1] - list_begin_[c];
  }
  void unchoose(std::size_t c) {
    conflicts_ -= count_[c];
    for (std::uint32_t x = list_begin_[c]; x < list_begin_[c + 1]; ++x) --count_[list_[x]];
    updates_ += list_begin_[c + 1] - list_begin_[c];
  }

  std::vector<std::size_t> radix_, offset_;
  std::vector<std::uint32_t> list_begin_, list_;
  std::vector<std::uint32_t> count_;  // chosen candidates crossing each candidate
  std::vector<std::size_t> pick_;
  std::vector<int> dir_;
  std::size_t conflicts_ = 0, updates_ = 0, steps_ = 0;
};

}  // namespace hodt::detail
