// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// \file regions.hpp
/// The partition of a point set's convex hull by its fixed order-k edges (Silveira & van
/// Kreveld, Section 6): the regions (faces of the planar graph of fixed edges), their size in
/// Delaunay triangles, and the components strictly inside each (`hodt analyze`, `hodt
/// experiment`, and the point-set solver's decomposition).
///
/// Fixed edges are in every order-k triangulation, so in every Delaunay triangulation: each
/// region is a union of Delaunay triangles, for whichever Delaunay triangulation is taken when
/// points are cocircular. A region's size does not depend on that choice: the angle sum of its
/// triangles gives size = B + 2h - 2, with B the length of its boundary walks (outer walk plus
/// the walk around each component inside) and h the number of components inside (an isolated
/// point has a walk of length 0), and both are properties of the fixed graph alone.

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "hodt/delaunay.hpp"
#include "hodt/order_k.hpp"

namespace hodt {

/// A connected piece of the fixed-edge graph lying strictly inside a region (not touching its
/// outer boundary); an isolated point (no fixed edge at it) is a component of one vertex.
struct RegionComponent {
  std::vector<int> vertices;  ///< input indices, sorted
  std::vector<std::array<int, 2>>
      edges;  ///< its fixed edges [a, b], a < b, sorted (empty for a point)
  friend bool operator==(const RegionComponent&, const RegionComponent&) = default;
};

/// One face of the planar graph of fixed edges inside the convex hull.
struct Region {
  /// The outer boundary as a closed walk, counter-clockwise (the region on its left), input
  /// indices, starting at its lowest-leftmost vertex (least x, then least y), the start not
  /// repeated at the end. A simple polygon's walk visits each corner once; where the boundary
  /// touches itself or a fixed edge dangles into the region, a vertex appears more than once
  /// (a dangling edge is walked along both sides).
  std::vector<int> boundary;
  /// Number of Delaunay triangles in the region (independent of the Delaunay triangulation
  /// chosen for cocircular points).
  std::size_t size = 0;
  /// The components strictly inside, sorted by their lowest-leftmost vertex.
  std::vector<RegionComponent> components;
  friend bool operator==(const Region&, const Region&) = default;
};

/// Summary figures of a partition (the contract's `"regions"` object of `hodt analyze`).
struct RegionFigures {
  std::size_t count = 0;           ///< number of regions
  double avg_size = 0;             ///< mean size (Delaunay triangles) over the regions
  std::size_t max_size = 0;        ///< largest size
  double avg_components = 0;       ///< mean number of components inside, over the regions
  std::size_t max_components = 0;  ///< largest number of components inside one region
};

/// The fixed-edge partitions of a point set for every k <= max_k of an OrderK.
///
/// Construction pairs each Delaunay edge with its OrderK edge (O(n log n); a copy over a full
/// OrderK's own triangulation, whose build pairs them); each query for a k is a union-find
/// over the Delaunay triangles across the non-fixed Delaunay edges and over the vertices along
/// the fixed ones: O(n alpha(n)) for figures, O(n log n) for regions (the sorting of the
/// lists), run in parallel in the caller's oneTBB arena. Thread-safe for concurrent const
/// queries. Keeps a pointer to the OrderK, which must outlive it and stay where it is (not be
/// moved from).
class FixedEdgePartition {
 public:
  /// Partitions for the points of `ok`, over the Delaunay triangulation it was built on
  /// (ok.delaunay(), read in place: not copied, not re-validated).
  explicit FixedEdgePartition(const OrderK& ok);
  /// The same over a given Delaunay triangulation of ok.points() (any of them, when points
  /// are cocircular); its triangles (counter-clockwise) and the size of its hull are read.
  /// \throws InputError if `dt` is not one (a clockwise or repeated triangle, an
  /// edge missing from ok, a hull of another size, a fixed edge of ok missing from dt).
  FixedEdgePartition(const OrderK& ok, DelaunayTriangulation dt);

  int max_k() const noexcept;
  /// The Delaunay triangulation the sizes count (ok.delaunay() itself for the first
  /// constructor).
  const DelaunayTriangulation& delaunay() const noexcept { return own_dt_ ? dt_ : ok_->delaunay(); }

  /// The regions of the fixed order-k edges, sorted by their boundary walks (compared point
  /// by point, lexicographically by coordinates: an order independent of the input order).
  /// \param triangle_region if not null, set to the index in the result of the region of each
  ///        Delaunay triangle (delaunay().triangles)
  /// \pre 0 <= k <= max_k()
  std::vector<Region> regions(int k, std::vector<int>* triangle_region = nullptr) const;
  /// The figures of regions(k) without building the lists. \pre 0 <= k <= max_k()
  RegionFigures figures(int k) const;

 private:
  struct Labels;  // region of each triangle, component of each vertex
  Labels label(int k) const;
  /// Twins and OrderK edges of the half-edges. Without own_dt_ the triangulation is
  /// ok.delaunay() (valid by construction, its adjacency too): only the checks that cost
  /// nothing are made.
  void init();

  const OrderK* ok_;
  bool own_dt_ = false;       // dt_ holds the triangulation, else it is ok_->delaunay()
  DelaunayTriangulation dt_;  // empty unless own_dt_
  // Empty when ok's own build has them (twins() and edges() return its arrays then).
  std::vector<int> twin_;               // half-edge 3t + i (tri[i] -> tri[i+1]); -1 on the hull
  std::vector<std::uint32_t> ok_edge_;  // OrderK edge of each half-edge
  const std::vector<int>& twins() const noexcept;
  const std::vector<std::uint32_t>& edges() const noexcept;
};

/// The figures of a list of regions.
RegionFigures figures_of(const std::vector<Region>& regions);

}  // namespace hodt
