// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// \file order_k_phases.hpp
/// Phase counters of the OrderK build, for the benchmarks' verbose mode
/// (HODT_BENCH_VERBOSE=1). Compiled into the library only when it is configured with
/// -DHODT_PHASE_COUNTERS=ON (a separate build tree: the counters cost a few percent); otherwise
/// order_k_phases() reports enabled = false and nothing else. Not part of the library's API.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace hodt::detail {

struct OrderKPhases {
  bool enabled = false;
  /// Seconds of each phase, summed over threads (exclusive: a nested phase is not counted in
  /// the phase around it), in build order.
  std::vector<std::pair<std::string, double>> seconds;
  /// Event counts (pencils, gathers, ...).
  std::vector<std::pair<std::string, std::uint64_t>> counts;
};

/// Zeroes the counters (call before the build to measure).
void reset_order_k_phases();
/// The counters since the last reset.
OrderKPhases order_k_phases();

}  // namespace hodt::detail
