// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal: the non-decomposable DPs of Theorems 2 and 3 over the chord graph of a boundary
// walk (a simple polygon's boundary, or a weakly simple region of solve_domain where a vertex
// may occur several times). Positions are walk indices; every quantity is per occurrence: the
// degree of an occurrence counts the edges at that occurrence, and an occurrence is a local
// minimum when every neighbour at it is strictly higher. On a simple polygon these are the
// vertices' degrees and minima, so the DPs are exact there; on a weakly simple walk they are a
// relaxation (a repeated vertex's degree is at least that of each of its occurrences), which
// solve_domain turns into bounds.
#include <functional>
#include <vector>

#include "chord_graph.hpp"
#include "hodt/nondecomposable.hpp"
#include "hodt/triangulation.hpp"

namespace hodt::detail {

struct WalkNdResult {
  bool found = false;
  int value = 0;  ///< the DP's value (per-occurrence, see above)
  Triangulation triangulation;
};

/// Fewest local minima among the counted positions (counted[p] != 0), over the triangulations
/// of `g` (the chord graph of `walk`); z by input index. A position's vertex is a minimum when
/// all its neighbours at that occurrence are strictly higher.
WalkNdResult local_minima_on_walk(const std::vector<double>& z, const std::vector<int>& walk,
                                  const ChordGraph& g, const std::vector<char>& counted);

/// Least D such that some triangulation of `g` has every occurrence of degree <= D (a spike
/// tip, where the walk turns back along the same edge, counts that edge once); `hi` is
/// a feasible bound (any triangulation's largest occurrence degree, or walk.size() - 1).
/// With `cap` (per position), occurrence p must also have degree <= cap[p]; not found when no
/// triangulation fits the caps.
WalkNdResult max_degree_on_walk(const std::vector<int>& walk, const ChordGraph& g, int hi,
                                const std::vector<int>* cap = nullptr);

/// Whether some triangulation of `g` has every occurrence p of degree <= min(D, cap[p]) (a
/// spike tip as above).
bool degree_feasible(const std::vector<int>& walk, const ChordGraph& g, int D,
                     const std::vector<int>* cap = nullptr);

/// For each position p of `positions`: the fewest chords (graph diagonals, not walk edges)
/// at p over the triangulations of `g`. Empty when g is infeasible.
std::vector<int> min_chords_at(const ChordGraph& g, const std::vector<int>& positions);

/// Outcome of pairs_on_walk.
struct WalkPairResult {
  bool found = false;
  double value = 0;  ///< the DP's value: interior terms and side terms combined (identity of
                     ///< m.combine when there is none)
  Triangulation triangulation;
};

/// Term of a walk side: side(p, apex) for the walk edge walk[p] -> walk[p + 1] (p = L - 1:
/// walk[L - 1] -> walk[0]) when the region's triangle on it has the third corner `apex` (an
/// input index, left of the edge); the identity of m.combine for no term.
using WalkSideCost = std::function<double(int p, int apex)>;

/// The DP of Theorem 4 over the chord graph `g` of a boundary walk (a vertex may occur several
/// times): per split (a sub-polygon with its triangle on the chord) the best combine of the
/// pair terms of the chords inside it (both triangles in the sub-polygon) and of `side` on
/// the walk edges it contains; the root adds the side term of walk edge L - 1. Without
/// `side`, walk edges have no term (a simple polygon: exactly its value). Ties: the first
/// best split.
WalkPairResult pairs_on_walk(const std::vector<Point2>& pts, const std::vector<double>& z,
                             const std::vector<int>& walk, const ChordGraph& g,
                             const PairMeasure& m, const WalkSideCost* side = nullptr);

}  // namespace hodt::detail
