// SPDX-License-Identifier: GPL-3.0-or-later
// with_threads: an arena of detail::arena_threads(threads) threads.
#include "hodt/threads.hpp"

#include <tbb/task_arena.h>

#include "detail/threads.hpp"

namespace hodt {

void with_threads(unsigned threads, const std::function<void()>& f) {
  if (threads == 0) return f();
  tbb::task_arena arena(detail::arena_threads(threads));
  arena.execute(f);
}

}  // namespace hodt
