// SPDX-License-Identifier: GPL-3.0-or-later
// The order-k structure of a simple polygon's own pairs (OrderK::for_polygon, see "Restricted
// build" in order_k.cpp for why it is all the polygon solvers read), with the exact diagonal
// test of the polygon DPs (DiagonalOracle: a walk in a triangulation of the polygon).
#include <memory>
#include <string>

#include "chord_graph.hpp"
#include "hodt/error.hpp"
#include "hodt/solve_polygon.hpp"

namespace hodt {

OrderK polygon_order_k(const Domain& polygon, int max_k, unsigned threads) {
  if (!polygon.is_simple_polygon())
    throw InputError("polygon_order_k: the domain is not a simple polygon without inner points");
  if (max_k < 0)
    throw InputError("polygon_order_k: max_k must be non-negative, got " + std::to_string(max_k));
  // The diagonal test of the DPs, built from the Delaunay triangulation the OrderK computes
  // (no constrained triangulation when every boundary edge is a Delaunay edge). One oracle for
  // every thread: its const queries are safe from several threads at once (chord_graph.hpp).
  std::unique_ptr<detail::DiagonalOracle> oracle;
  return OrderK::for_polygon(
      polygon.points(), polygon.boundary(),
      [&oracle](int u, int v) { return oracle->is_diagonal(u, v); }, max_k, threads,
      [&](const DelaunayTriangulation& dt) {
        oracle = std::make_unique<detail::DiagonalOracle>(polygon.points(), polygon.boundary(), dt);
      });
}

}  // namespace hodt
