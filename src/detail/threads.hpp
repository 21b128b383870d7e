// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal: running parallel work on a given number of threads.
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cstddef>

namespace hodt::detail {

/// Runs f() in a oneTBB arena of `threads` threads, clamped to what the process may use (more
/// would only make oneTBB warn); threads == 0: f() in the caller's arena (all cores by
/// default).
template <class F>
void with_threads(unsigned threads, F&& f) {
  if (threads > 0) {
    const std::size_t limit =
        tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
    tbb::task_arena arena(
        static_cast<int>(std::min<std::size_t>(threads, std::max<std::size_t>(limit, 1))));
    arena.execute(f);
  } else {
    f();
  }
}

}  // namespace hodt::detail
