// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal: the fixed order-k edges of a polygon domain with points, segments and holes, and
// the regions they cut its faces into (issue 15, item 1; the point-set counterpart is
// FixedEdgePartition, regions.hpp).
//
// Candidates are the edges of the domain's constrained Delaunay triangulation (CDT) that have
// the domain on at least one side: its segments and boundary edges, and edges between two input
// points lying in the domain with no input point on their relative interior. A candidate is
// fixed for k when no edge of an empty order-<=k triangle lying in the domain properly crosses
// it (orders count every input point: the OrderK's). Every triangulation of the domain is
// maximal, so it contains every fixed edge: an order-k triangulation of the domain is the union
// of order-k triangulations of the regions. Segments and boundary edges are always fixed.
#include <vector>

#include "hodt/domain.hpp"
#include "hodt/order_k.hpp"
#include "hodt/regions.hpp"
#include "region_walk.hpp"

namespace hodt::detail {

struct DomainPartition {
  /// The fixed edges [a, b], a < b, sorted (boundary edges and segments included).
  std::vector<Edge> fixed;
  /// The regions: each face of the segments cut by the fixed edges, in the shape the solvers
  /// take (outer walk counter-clockwise from its lowest-leftmost vertex, components inside);
  /// size = number of CDT triangles.
  std::vector<Region> regions;
  /// The edges with the domain on exactly one side, sorted.
  std::vector<Edge> domain_boundary;
};

/// The fixed order-k edges and regions of `d` (not a point set) over the full OrderK `ok` of
/// its points. O(n log n + T w) for T candidate triangles whose edges cross w CDT edges on
/// average; runs in parallel in the caller's oneTBB arena. \pre 0 <= k <= ok.max_k(),
/// !ok.restricted()
DomainPartition domain_partition(const Domain& d, const OrderK& ok, int k);

}  // namespace hodt::detail
