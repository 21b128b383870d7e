// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal: the one clamp of a thread count to what the process may use (more would only make
// oneTBB warn), for every arena hodt makes; with_threads (hodt/threads.hpp, src/threads.cpp)
// runs work in such an arena.
#include <tbb/global_control.h>

#include <algorithm>
#include <cstddef>

#include "hodt/threads.hpp"

namespace hodt::detail {

/// The size of an arena for `threads` threads: min(threads, max_allowed_parallelism), at least
/// 1; threads == 0: max_allowed_parallelism (all cores the process may use).
inline int arena_threads(unsigned threads) {
  const std::size_t limit = std::max<std::size_t>(
      tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism), 1);
  return static_cast<int>(threads == 0 ? limit : std::min<std::size_t>(threads, limit));
}

using hodt::with_threads;

}  // namespace hodt::detail
