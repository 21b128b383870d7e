// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Phase counters of the OrderK build (include/hodt/detail/order_k_phases.hpp): with
// HODT_PHASE_COUNTERS defined, HODT_PHASE(p) charges the time until the end of its scope to
// phase p (exclusively: an inner HODT_PHASE takes over until its own scope ends) and
// HODT_EVENT(e, n) adds n to a count; without it both compile to nothing.
#include <cstdint>

#include "hodt/detail/order_k_phases.hpp"

namespace hodt::detail {

enum Phase : int {
  kPhaseHilbert,         // Hilbert sort, scaling, internal arrays
  kPhaseInsertion,       // CGAL's Delaunay insertion
  kPhaseDelaunayArrays,  // adjacency, faces, the Delaunay triangulation in input indices
  kPhaseGather,          // neighbourhood of a point (Local::start, Local::grow)
  kPhaseKeyScan,         // keys and selection of one hop layer (scan_layer)
  kPhaseCertificate,     // the rest of evaluate_local: unsure points, certificate, near lists
  kPhaseSearch,          // graph search of a pencil (search_pencil)
  kPhasePost,            // counts, emptiness, sweep order, third points (Evaluator::run)
  kPhaseClosure,         // partners and pending pairs
  kPhaseStore,           // a point's results into the global arrays (or a chunk's blocks)
  kPhaseRepair,          // parallel build: the repair pass
  kPhaseMerge,           // parallel build: the chunks' results into the global arrays
  kPhaseDelaunayMarks,   // Delaunay edge flags and half-edge arrays
  kPhaseCrossings,       // crossing walks
  kPhaseRestricted,      // restricted build outside the Evaluator (rounds, merge)
  kPhaseFree,            // build-only arrays and CGAL's triangulation freed
  kPhaseOther,           // the rest of the build
  kPhaseCount
};
enum Event : int {
  kEventPoints,     // points whose pencils were evaluated (Evaluator::run calls)
  kEventPencils,    // pencils evaluated
  kEventLocal,      // ... on the neighbourhood
  kEventLocalFail,  // local certificate failed: graph search
  kEventTie,        // tied third points: evaluated again by the graph search
  kEventGrow,       // hop layers gathered
  kEventGathered,   // points gathered
  kEventLayers,     // hop layers scanned by pencils
  kEventKeys,       // keys computed by scan_layer
  kEventThird,      // third points output
  kEventPending,    // pending pairs reported
  kEventCount
};

#ifdef HODT_PHASE_COUNTERS
void phase_switch(int p, int& prev);  // charges the time so far to the current phase
void phase_restore(int prev);
void phase_event(int e, std::uint64_t n);
struct PhaseScope {
  int prev;
  explicit PhaseScope(int p) { phase_switch(p, prev); }
  ~PhaseScope() { phase_restore(prev); }
  PhaseScope(const PhaseScope&) = delete;
  PhaseScope& operator=(const PhaseScope&) = delete;
};
#define HODT_PHASE_CAT2(a, b) a##b
#define HODT_PHASE_CAT(a, b) HODT_PHASE_CAT2(a, b)
#define HODT_PHASE(p) ::hodt::detail::PhaseScope HODT_PHASE_CAT(hodt_phase_, __LINE__)(p)
#define HODT_EVENT(e, n) ::hodt::detail::phase_event(e, static_cast<std::uint64_t>(n))
#else
#define HODT_PHASE(p) ((void)0)
#define HODT_EVENT(e, n) ((void)0)
#endif

}  // namespace hodt::detail
