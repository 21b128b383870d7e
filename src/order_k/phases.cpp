// SPDX-License-Identifier: GPL-3.0-or-later
// Phase counters of the OrderK build (see phases.hpp): time stamp counter readings charged to
// the phase running on each thread, summed over threads in global atomics.
#include "phases.hpp"

#include <array>
#include <atomic>
#include <chrono>

#ifdef HODT_PHASE_COUNTERS
#include <x86intrin.h>
#endif

namespace hodt::detail {

namespace {
constexpr const char* kPhaseNames[kPhaseCount] = {
    "hilbert sort",   "CGAL insertion",  "Delaunay arrays",   "gather", "key scan", "certificate",
    "graph search",   "post-processing", "closure",           "stores", "repair",   "merge",
    "Delaunay marks", "crossings",       "restricted rounds", "free",   "other"};
constexpr const char* kEventNames[kEventCount] = {"points evaluated",
                                                  "pencils",
                                                  "pencils on the neighbourhood",
                                                  "local certificate failed",
                                                  "tie re-evaluations",
                                                  "hop layers gathered",
                                                  "points gathered",
                                                  "layers scanned",
                                                  "keys computed",
                                                  "third points output",
                                                  "pending pairs reported"};

#ifdef HODT_PHASE_COUNTERS
std::array<std::atomic<std::uint64_t>, kPhaseCount> g_cycles{};
std::array<std::atomic<std::uint64_t>, kEventCount> g_events{};
std::atomic<std::uint64_t> g_tsc0{0};
std::chrono::steady_clock::time_point g_t0;
struct ThreadState {
  int cur = -1;  // -1: outside every phase (time not charged)
  std::uint64_t last = 0;
};
thread_local ThreadState t_state;
#endif
}  // namespace

#ifdef HODT_PHASE_COUNTERS
void phase_switch(int p, int& prev) {
  const std::uint64_t now = __rdtsc();
  ThreadState& s = t_state;
  if (s.cur >= 0) g_cycles[s.cur].fetch_add(now - s.last, std::memory_order_relaxed);
  prev = s.cur;
  s.cur = p;
  s.last = now;
}
void phase_restore(int prev) {
  const std::uint64_t now = __rdtsc();
  ThreadState& s = t_state;
  g_cycles[s.cur].fetch_add(now - s.last, std::memory_order_relaxed);
  s.cur = prev;
  s.last = now;
}
void phase_event(int e, std::uint64_t n) {
  g_events[e].fetch_add(n, std::memory_order_relaxed);
}
#endif

void reset_order_k_phases() {
#ifdef HODT_PHASE_COUNTERS
  for (auto& c : g_cycles) c.store(0);
  for (auto& c : g_events) c.store(0);
  g_t0 = std::chrono::steady_clock::now();
  g_tsc0.store(__rdtsc());
#endif
}

OrderKPhases order_k_phases() {
  OrderKPhases r;
#ifdef HODT_PHASE_COUNTERS
  r.enabled = true;
  // Cycles to seconds: the time stamp counter's rate over the time since the reset.
  const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - g_t0).count();
  const double dc = static_cast<double>(__rdtsc() - g_tsc0.load());
  const double per_cycle = dc > 0 ? dt / dc : 0;
  for (int p = 0; p < kPhaseCount; ++p)
    r.seconds.emplace_back(kPhaseNames[p], static_cast<double>(g_cycles[p].load()) * per_cycle);
  for (int e = 0; e < kEventCount; ++e) r.counts.emplace_back(kEventNames[e], g_events[e].load());
#else
  (void)kPhaseNames;
  (void)kEventNames;
#endif
  return r;
}

}  // namespace hodt::detail
