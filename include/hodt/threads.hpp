// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// \file threads.hpp
/// Running hodt's parallel steps on a chosen number of threads. Results never depend on it.

#include <functional>

namespace hodt {

/// Runs f() with every parallel step inside it (oneTBB) on at most `threads` threads, clamped to
/// what the process may use (tbb::global_control's max_allowed_parallelism); threads == 0: f()
/// as called (all cores by default). Exceptions thrown by f come out unchanged.
void with_threads(unsigned threads, const std::function<void()>& f);

}  // namespace hodt
