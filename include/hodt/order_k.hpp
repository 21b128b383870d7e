#pragma once
/// \file order_k.hpp
/// The order-k Delaunay structure of a point set (Silveira & van Kreveld, Section 2, Lemmas
/// 1-3): for every order k up to a maximum K, the useful order-k edges, the order-k
/// triangles on each side of every edge with their orders, and the fixed edges.
///
/// Built once for K; every query takes a k <= K and needs no rebuild: each edge stores its
/// useful order and each triangle its order.
///
/// No general-position assumption: a point on a circle is not inside it; cocircular and
/// collinear points (integer grids) are handled exactly.

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "hodt/delaunay.hpp"
#include "hodt/predicates.hpp"

namespace hodt {

/// A triangle as three input indices a < b < c and its order (points strictly inside its
/// circumcircle).
struct OrderKTriangle {
  int a, b, c;
  int order;
  friend bool operator==(const OrderKTriangle&, const OrderKTriangle&) = default;
  friend auto operator<=>(const OrderKTriangle&, const OrderKTriangle&) = default;
};

/// A third point of a triangle on one side of an edge, and the triangle's order.
struct ThirdPoint {
  int c;      ///< input index
  int order;  ///< order of the triangle
};

/// Figures of a build, for benchmarks and `hodt analyze`.
struct OrderKStats {
  std::size_t points = 0;
  std::size_t candidate_edges = 0;  ///< order-<=K edges stored (edges of empty triangles)
  std::size_t triangles = 0;        ///< empty triangles of order <= K (each once)
  std::size_t bytes = 0;            ///< memory held by the structure
  double delaunay_seconds = 0;
  double build_seconds = 0;  ///< whole build, Delaunay included
};

/// The order-k Delaunay structure. Thread-safe for concurrent const queries.
class OrderK {
 public:
  /// Useful order of an edge that is not useful for any k <= max_k().
  static constexpr int kNotUseful = 1 << 30;

  /// Builds the structure for all k <= max_k. Near-linear for fixed max_k.
  /// \param points pairwise distinct, at least 3, not all collinear (a validated Domain's)
  /// \param max_k the largest order queried; clamped to n - 3 (no triangle has more inside)
  /// \param threads threads for the pair evaluations (0: oneTBB's default concurrency, all
  ///        cores); the structure is identical for every thread count
  OrderK(const std::vector<Point2>& points, int max_k, unsigned threads = 1);
  ~OrderK();
  OrderK(OrderK&&) noexcept;
  OrderK& operator=(OrderK&&) noexcept;

  int max_k() const noexcept;
  std::size_t size() const noexcept;  ///< number of points
  const std::vector<Point2>& points() const noexcept;

  /// Number of stored edges: every edge with no point on its relative interior that has a
  /// circle through its ends holding at most max_k() points and bounds at least one empty
  /// triangle of order <= max_k(), or is useful.
  std::size_t edge_count() const noexcept;
  /// Endpoints (input indices, first < second) of stored edge e.
  std::array<int, 2> edge(std::size_t e) const;
  /// Stored edge with endpoints a, b (any order), if any. O(log degree).
  std::optional<std::size_t> find_edge(int a, int b) const;
  /// Lowest k for which edge e is useful (in some order-k triangulation); kNotUseful if none
  /// up to max_k().
  int useful_order(std::size_t e) const;
  /// True when e is a fixed order-k edge: useful, and no useful order-k edge crosses it.
  bool is_fixed(std::size_t e, int k) const;
  /// Third points c of the empty order-<=max_k triangles (a, b, c) on one side of edge e =
  /// (a, b), a < b: side 0 = left of a->b (counter-clockwise triangles a, b, c), side 1 =
  /// right. Ordered as a circle through a and b sweeping away from the edge meets them.
  std::span<const ThirdPoint> third_points(std::size_t e, int side) const;

  /// Useful order-k edges [a, b], a < b, sorted. \pre k <= max_k()
  std::vector<std::array<int, 2>> useful_edges(int k) const;
  /// Fixed order-k edges, a < b, sorted. \pre k <= max_k()
  std::vector<std::array<int, 2>> fixed_edges(int k) const;
  /// Every empty triangle of order <= k, sorted. \pre k <= max_k()
  std::vector<OrderKTriangle> triangles(int k) const;
  /// Empty triangles of order <= k whose three edges are useful order-k edges (`hodt
  /// triangles`), sorted. \pre k <= max_k()
  std::vector<OrderKTriangle> useful_triangles(int k) const;
  /// Order of the empty triangle (a, b, c) if it has order <= max_k(), else nullopt.
  std::optional<int> triangle_order(int a, int b, int c) const;

  const OrderKStats& stats() const noexcept;
  /// The Delaunay triangulation the structure was built on (input indices; CGAL's choice when
  /// points are cocircular), as hodt::delaunay gives it.
  const DelaunayTriangulation& delaunay() const noexcept;

  struct Impl;  ///< opaque (keeps CGAL out of this header)

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace hodt
