// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal: the input checks every solver makes (the measure against the domain, the OrderK
// against the domain and k).
#include <algorithm>
#include <string>

#include "hodt/domain.hpp"
#include "hodt/error.hpp"
#include "hodt/order_k.hpp"

namespace hodt::detail {

/// The measure `name` against `domain`: a caller's measure without a cost function (`has_cost`
/// false), and one that needs elevations on a domain without them, are refused.
/// \throws InputError "measure 'NAME' has no cost function" or "measure 'NAME' needs elevations
/// (z) and the input has none"
inline void check_measure_input(const Domain& domain, const std::string& name, bool needs_z,
                                bool has_cost = true) {
  if (!has_cost) throw InputError("measure '" + name + "' has no cost function");
  if (needs_z && !domain.has_z())
    throw InputError("measure '" + name + "' needs elevations (z) and the input has none");
}

/// The same for a Measure or a PairMeasure.
template <typename M>
void check_measure_input(const Domain& domain, const M& m) {
  check_measure_input(domain, m.name, m.needs_z, static_cast<bool>(m.cost));
}

/// Checks that `ok` can answer an order-k solve of `domain`: k >= 0, built on the domain's
/// points, max_k >= min(k, n - 3). `what` names the solver and `noun` the domain in the
/// messages. Returns k clamped to n - 3 (every triangle has order <= n - 3).
/// \throws InputError
inline int check_order_k_fits(const Domain& domain, const OrderK& ok, int k, const char* what,
                              const char* noun) {
  const std::string w = what;
  if (k < 0) throw InputError(w + ": k must be non-negative, got " + std::to_string(k));
  if (ok.size() != domain.size())
    throw InputError(w + ": the OrderK was built on " + std::to_string(ok.size()) +
                     " points, the " + noun + " has " + std::to_string(domain.size()));
  const int clamped = std::min(k, std::max(0, static_cast<int>(domain.size()) - 3));
  if (ok.max_k() < clamped)
    throw InputError(w + ": k = " + std::to_string(k) + " exceeds the OrderK's max_k " +
                     std::to_string(ok.max_k()));
  return clamped;
}

}  // namespace hodt::detail
