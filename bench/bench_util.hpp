#pragma once
// What the benchmark programs share: CPU seconds and the peak resident memory of the process.
#include <sys/resource.h>

#include <ctime>

namespace hodt::bench {

/// Process CPU seconds (all threads) since `t` (a std::clock() value).
inline double seconds_since(std::clock_t t) { return double(std::clock() - t) / CLOCKS_PER_SEC; }

/// Peak resident set of the process so far, in MB.
inline double peak_mb() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_maxrss / 1024.0;
}

}  // namespace hodt::bench
