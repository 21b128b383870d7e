// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal: the candidate sub-polygons of a simple polygon for the order-k dynamic programs
// (Silveira & van Kreveld, Sections 3 and 4), shared by every measure.
//
// A chord (s, t), s < t positions along the counter-clockwise boundary, stands for the
// sub-polygon p_s, ..., p_t, which lies to the right of p_s -> p_t (the chord itself is not
// part of it). A split of a chord is a third point p_q, s < q < t: the triangle (p_s, p_q,
// p_t) (counter-clockwise), empty, of order <= k, whose two other sides are polygon edges or
// chords that have a split themselves. The graph keeps exactly the chords reachable from the
// root chord (p_0, p_{n-1}) (a polygon edge whose sub-polygon is the whole polygon) that have
// at least one split, in topological order: every split's children come before the chord.
// So every DP over the graph is a single forward pass, and every combination of splits
// chosen top-down from the root is an order-k triangulation of the polygon (and conversely).
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "diagonal_oracle.hpp"
#include "hodt/delaunay.hpp"
#include "hodt/domain.hpp"
#include "hodt/measure.hpp"
#include "hodt/order_k.hpp"
#include "hodt/solve_polygon.hpp"
#include "hodt/triangulation.hpp"

namespace hodt::detail {

struct Split {
  int q;            ///< position of the third point
  int order;        ///< order of the triangle (p_s, p_q, p_t)
  int left, right;  ///< chord index of (s, q) and (q, t); -1 for a polygon edge
};

struct Chord {
  int s, t;                              ///< positions, s < t
  std::uint32_t split_begin, split_end;  ///< into ChordGraph::splits
};

struct ChordGraph {
  std::vector<Chord> chords;  ///< topological order: children first; the root is last
  std::vector<Split> splits;  ///< each chord's splits in OrderK's sweep order
  int n = 0;                  ///< polygon vertices
  /// True when the polygon has an order-k triangulation (the root has a split).
  bool feasible() const {
    return !chords.empty() && chords.back().s == 0 && chords.back().t == n - 1;
  }
  int root() const { return static_cast<int>(chords.size()) - 1; }
};

/// Which diagonals (positions s < t, t > s + 1, not the root) may be used; nullptr: all.
using ChordFilter = std::function<bool(int s, int t)>;

/// The chord graph of `polygon` for order k over `ok` (ok.max_k() >= k). O(k n) chords, O(k)
/// splits each, O(k) diagonal tests per chord.
ChordGraph build_chord_graph(const Domain& polygon, const OrderK& ok, int k,
                             const DiagonalOracle& oracle, const ChordFilter& allowed = nullptr);
/// The same; `oracle` may be null when stores_only_diagonals(ok). On such an OrderK the oracle
/// is never asked (either overload): its edges are the polygon's root edge and diagonals; when
/// it was built for another root edge (the cycle from another vertex), the polygon's own
/// (polygon_order_k) is built and used instead.
ChordGraph build_chord_graph(const Domain& polygon, const OrderK& ok, int k,
                             const DiagonalOracle* oracle, const ChordFilter& allowed = nullptr);
/// The chord graph of `polygon` for order k over `ok` with the cheapest diagonal test: none on
/// an OrderK of the polygon's own pairs (stores_only_diagonals), ok.delaunay() when ok is built
/// on the polygon's points, else a constrained Delaunay triangulation.
ChordGraph polygon_chord_graph(const Domain& polygon, const OrderK& ok, int k);
/// True when `ok` was built for a polygon's own pairs only (OrderK::for_polygon, where that
/// exists): every stored edge is the root edge or a diagonal of that polygon, and the polygon
/// solvers must be given that same polygon.
bool stores_only_diagonals(const OrderK& ok);

/// The triangles (input indices, counter-clockwise) and orders of a top-down choice: `pick`
/// maps (chord index, state) to (split index, left child state, right child state); the root
/// starts with `root_state`. For DPs without states, use state 0 everywhere.
struct Pick {
  std::uint32_t split;
  int left_state, right_state;
};
Triangulation reconstruct(const Domain& polygon, const ChordGraph& g, int root_state,
                          const std::function<Pick(int chord, int state)>& pick);
/// The same for the boundary walk `walk` (positions index it).
Triangulation reconstruct(const std::vector<int>& walk, const ChordGraph& g, int root_state,
                          const std::function<Pick(int chord, int state)>& pick);

/// Equation (1) over a built graph: the best value and, per chord, the split that gives it
/// (ties: the first). `boundary(s, t)` tells whether the triangle side between positions s and
/// t lies on the domain's boundary (TriangleView::boundary_edge).
struct GraphOptimum {
  double value = 0;
  std::vector<std::uint32_t> choice;  ///< per chord
};
GraphOptimum optimum_on_graph(const std::vector<Point2>& pts, const std::vector<double>& z,
                              const std::vector<int>& walk, const ChordGraph& g, const Measure& m,
                              const std::function<bool(int s, int t)>& boundary);
/// The same for a polygon's graph (built by build_chord_graph): a side is on the boundary when
/// its positions are consecutive or those of the root.
GraphOptimum optimum_on_polygon(const std::vector<Point2>& pts, const std::vector<double>& z,
                                const std::vector<int>& walk, const ChordGraph& g,
                                const Measure& m);

/// The chord graph of a weakly simple polygon given by its boundary walk (counter-clockwise,
/// input indices; a vertex may occur several times). Chords are position pairs; `is_chord(s,
/// t)` decides whether positions s < t, t > s + 1, may be joined (the segment is a diagonal of
/// the walk at those two occurrences). Splits use OrderK's third points (order <= k) at every
/// occurrence strictly between s and t.
ChordGraph build_walk_graph(const OrderK& ok, int k, const std::vector<int>& walk,
                            const std::function<bool(int s, int t)>& is_chord);

}  // namespace hodt::detail
