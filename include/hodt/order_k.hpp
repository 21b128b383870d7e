// SPDX-License-Identifier: GPL-3.0-or-later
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
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "hodt/delaunay.hpp"
#include "hodt/predicates.hpp"

namespace hodt {

namespace detail {
struct OrderKImpl;  // src/order_k/impl.hpp (keeps CGAL out of this header)
}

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
  std::size_t triangles = 0;        ///< empty triangles of order <= K (each once; counted
                                    ///< when stats() is first called, not by the build)
  std::size_t bytes = 0;            ///< memory held by the structure
  std::size_t rounds = 0;           ///< restricted build (OrderK::for_polygon): worklist rounds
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

  /// The structure restricted to a simple polygon (what the polygon DPs of Sections 3 and 4
  /// read): only its root edge (boundary.front(), boundary.back()) -- the first chord of the
  /// polygon solvers -- and the diagonals reached from it and from the Delaunay edges that are
  /// diagonals, through the empty order-<=max_k triangles on their inner sides, are evaluated;
  /// no other boundary edge (the solvers never read one). A chord's inner side is its side
  /// away from the root edge (the sub-polygon between its ends; the whole polygon for the root
  /// edge), the only side the solvers read: a triangle (u, v, x) there leads on to (u, x) and
  /// (v, x) when x lies strictly between u and v along the cycle. A chord is stored when its
  /// inner side has an empty order-<=max_k triangle, with exactly the third points of that side
  /// the full build gives it (same list, same order, same orders) and none on the other side;
  /// so every diagonal the polygon solvers look up from that root edge is stored iff the full
  /// build has a triangle there, and solve_polygon and the other polygon solvers give the same
  /// answers as on the full build (given the polygon with another root edge, they build its
  /// own structure first, on every call and on one thread: pass the Domain's boundary(), or
  /// its reverse, as polygon_order_k does). Identical for every thread count. Much faster and
  /// smaller than the full build (pairs outside the polygon are never evaluated, and a chord's
  /// other side only as far as the counts of its inner side need).
  /// In the result restricted() is true; useful orders and crossings are not computed:
  /// useful_order(), useful_edges(), fixed_edges(), useful_triangles() throw InputError and
  /// is_fixed() is always false. triangles(k), find_edge, third_points, triangle_order,
  /// edge_count, delaunay() work over the stored edges and sides (a triangle is listed when it
  /// is on the inner side of a stored chord).
  /// \param points as for the full build
  /// \param boundary the polygon's vertices (indices into points) in order, either
  ///        orientation, each at most once; its consecutive pairs are the boundary edges, its
  ///        last and first vertex the root edge (as the Domain's boundary() for the solvers)
  /// \param is_diagonal (input indices u != v, never a boundary edge) true when the segment
  ///        uv is a diagonal of the polygon: inside it, crossing no boundary edge, no point on
  ///        its relative interior. Called concurrently when threads != 1 (must be thread-safe);
  ///        not kept after the build. Asked only about segments that leave both ends into
  ///        the polygon's interior angle (the others are rejected by exact orientation tests).
  /// \param on_delaunay if set, called once with the Delaunay triangulation of the points
  ///        (what delaunay() returns) before the first is_diagonal call: e.g. to build the
  ///        diagonal test from it
  /// \throws InputError for a boundary that is too short, repeats a vertex or names no point
  static OrderK for_polygon(const std::vector<Point2>& points, const std::vector<int>& boundary,
                            std::function<bool(int u, int v)> is_diagonal, int max_k,
                            unsigned threads = 1,
                            std::function<void(const DelaunayTriangulation&)> on_delaunay = {});
  ~OrderK();
  OrderK(OrderK&&) noexcept;
  OrderK& operator=(OrderK&&) noexcept;

  int max_k() const noexcept;
  /// True when built by for_polygon (only a polygon's root edge and diagonals).
  bool restricted() const noexcept;
  /// The boundary cycle a restricted() structure was built for (empty otherwise): the
  /// polygon solvers refuse another polygon (its diagonals were never tested).
  const std::vector<int>& polygon_boundary() const noexcept;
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
  /// Lowest k for which edge e is useful (in some order-k triangulation of the points);
  /// kNotUseful if none up to max_k(). (Also on a restricted() structure.)
  int useful_order(std::size_t e) const;
  /// True when e is a fixed order-k edge: useful, and no useful order-k edge crosses it.
  /// Always false on a restricted() structure (crossings not computed).
  bool is_fixed(std::size_t e, int k) const;
  /// Third points c of the empty order-<=max_k triangles (a, b, c) on one side of edge e =
  /// (a, b), a < b: side 0 = left of a->b (counter-clockwise triangles a, b, c), side 1 =
  /// right. Ordered as a circle through a and b sweeping away from the edge meets them.
  std::span<const ThirdPoint> third_points(std::size_t e, int side) const;

  /// Useful order-k edges [a, b], a < b, sorted. \pre k <= max_k()
  /// \throws InputError on a restricted() structure
  std::vector<std::array<int, 2>> useful_edges(int k) const;
  /// Fixed order-k edges, a < b, sorted. \pre k <= max_k()
  /// \throws InputError on a restricted() structure
  std::vector<std::array<int, 2>> fixed_edges(int k) const;
  /// Every empty triangle of order <= k, sorted. \pre k <= max_k()
  std::vector<OrderKTriangle> triangles(int k) const;
  /// Empty triangles of order <= k whose three edges are useful order-k edges (`hodt
  /// triangles`), sorted. \pre k <= max_k()  \throws InputError on a restricted() structure
  std::vector<OrderKTriangle> useful_triangles(int k) const;
  /// Order of the empty triangle (a, b, c) if it has order <= max_k(), else nullopt.
  std::optional<int> triangle_order(int a, int b, int c) const;

  const OrderKStats& stats() const noexcept;
  /// The Delaunay triangulation the structure was built on (input indices; CGAL's choice when
  /// points are cocircular), as hodt::delaunay gives it.
  const DelaunayTriangulation& delaunay() const noexcept;

 private:
  friend class FixedEdgePartition;
  // Full build (empty otherwise): per half-edge h = 3t + i of delaunay() (triangles[t][i] ->
  // triangles[t][(i + 1) % 3]), the opposite half-edge (-1 on the hull) and the stored edge.
  const std::vector<int>& delaunay_twins() const noexcept;
  const std::vector<std::uint32_t>& delaunay_edges() const noexcept;
  explicit OrderK(std::unique_ptr<detail::OrderKImpl> impl);
  std::unique_ptr<detail::OrderKImpl> impl_;
};

}  // namespace hodt
