// SPDX-License-Identifier: GPL-3.0-or-later
// The order-k structure's entry points and queries (OrderK); the builds are in src/order_k/.
#include "hodt/order_k.hpp"

#include <algorithm>
#include <string>

#include "order_k/impl.hpp"

namespace hodt {

using detail::kNone;
using detail::OrderKImpl;

namespace detail {

std::optional<std::size_t> OrderKImpl::find_internal(int a, int b) const {
  if (a > b) std::swap(a, b);
  auto first = to.begin() + static_cast<std::ptrdiff_t>(edge_begin[a]);
  auto last = to.begin() + static_cast<std::ptrdiff_t>(edge_begin[a + 1]);
  auto it = std::lower_bound(first, last, b);
  if (it == last || *it != b) return std::nullopt;
  return static_cast<std::size_t>(it - to.begin());
}

// Not part of the build (a restricted structure needs two edge searches per third point for it,
// and no solver reads it): stats() counts them once, when first asked.
std::size_t OrderKImpl::count_triangles() const {
  const auto reported = [&] {
    std::size_t tris = 0;
    for (std::size_t e = 0; e < from.size(); ++e)
      for (std::size_t t = tri_begin[2 * e]; t < tri_begin[2 * e + 2]; ++t)
        if (reports_triangle(e, to_internal[third[t].c])) ++tris;
    return tris;
  };
  // A full build lists every empty order-<=K triangle on each of its three sides: they have no
  // point on them (the triangle is closed-empty) and a circle through their ends holding at
  // most K points, so each is a stored edge whose pencil meets the triangle.
  HODT_ASSERT(restricted || 3 * reported() == third.size());
  return restricted ? reported() : third.size() / 3;
}

}  // namespace detail

// ---------------------------------------------------------------------------------------------

OrderK::OrderK(const std::vector<Point2>& points, int max_k, unsigned threads)
    : impl_(std::make_unique<detail::OrderKImpl>()) {
  impl_->build(points, max_k, threads, false);
}

OrderK::OrderK(std::unique_ptr<detail::OrderKImpl> impl) : impl_(std::move(impl)) {}

OrderK OrderK::for_polygon(const std::vector<Point2>& points, const std::vector<int>& boundary,
                           std::function<bool(int, int)> is_diagonal, int max_k, unsigned threads,
                           std::function<void(const DelaunayTriangulation&)> on_delaunay) {
  const std::size_t n = points.size();
  if (n < 3) throw InputError("OrderK::for_polygon: fewer than 3 points");
  if (boundary.size() < 3)
    throw InputError("OrderK::for_polygon: the boundary has fewer than 3 vertices");
  if (!is_diagonal) throw InputError("OrderK::for_polygon: no diagonal test");
  auto impl = std::make_unique<detail::OrderKImpl>();
  impl->poly = std::make_unique<detail::PolygonRestriction>(*impl);
  impl->poly->cycle_nb.assign(2 * n, -1);
  const std::size_t m = boundary.size();
  for (std::size_t i = 0; i < m; ++i) {
    const int v = boundary[i];
    if (v < 0 || static_cast<std::size_t>(v) >= n)
      throw InputError("OrderK::for_polygon: boundary vertex " + std::to_string(v) +
                       " is not a point index");
    if (impl->poly->cycle_nb[2 * static_cast<std::size_t>(v)] >= 0)
      throw InputError("OrderK::for_polygon: boundary vertex " + std::to_string(v) +
                       " occurs twice");
    impl->poly->cycle_nb[2 * static_cast<std::size_t>(v)] = boundary[(i + m - 1) % m];
    impl->poly->cycle_nb[2 * static_cast<std::size_t>(v) + 1] = boundary[(i + 1) % m];
  }
  impl->restricted = true;
  impl->polygon_boundary = boundary;
  impl->poly->is_diagonal = std::move(is_diagonal);
  impl->poly->on_delaunay = std::move(on_delaunay);
  impl->build(points, max_k, threads, true);
  impl->poly.reset();  // the caller's tests may refer to objects that go away
  return OrderK(std::move(impl));
}

bool OrderK::restricted() const noexcept {
  return impl_->restricted;
}
const std::vector<int>& OrderK::polygon_boundary() const noexcept {
  return impl_->polygon_boundary;
}

namespace {
[[noreturn]] void restricted_error(const char* what) {
  throw InputError(std::string("OrderK::") + what +
                   ": the structure was built for a polygon (OrderK::for_polygon / "
                   "polygon_order_k), which holds only its root edge and diagonals, with the "
                   "triangles on their inner sides; build the full structure");
}
}  // namespace
OrderK::~OrderK() = default;
OrderK::OrderK(OrderK&&) noexcept = default;
OrderK& OrderK::operator=(OrderK&&) noexcept = default;

int OrderK::max_k() const noexcept {
  return impl_->max_k;
}
std::size_t OrderK::size() const noexcept {
  return static_cast<std::size_t>(impl_->n);
}
const std::vector<Point2>& OrderK::points() const noexcept {
  return impl_->input_points;
}
std::size_t OrderK::edge_count() const noexcept {
  return impl_->from.size();
}
const OrderKStats& OrderK::stats() const noexcept {
  OrderKImpl& I = *impl_;
  std::call_once(I.triangles_counted, [&I] { I.stats.triangles = I.count_triangles(); });
  return I.stats;
}
const DelaunayTriangulation& OrderK::delaunay() const noexcept {
  return impl_->delaunay_out;
}
const std::vector<int>& OrderK::delaunay_twins() const noexcept {
  return impl_->dt_twin;
}
const std::vector<std::uint32_t>& OrderK::delaunay_edges() const noexcept {
  return impl_->dt_edge;
}

std::array<int, 2> OrderK::edge(std::size_t e) const {
  const int a = impl_->to_input[impl_->from[e]], b = impl_->to_input[impl_->to[e]];
  return a < b ? std::array<int, 2>{a, b} : std::array<int, 2>{b, a};
}

std::optional<std::size_t> OrderK::find_edge(int a, int b) const {
  const int n = impl_->n;
  if (a < 0 || b < 0 || a >= n || b >= n || a == b) return std::nullopt;
  return impl_->find_internal(impl_->to_internal[a], impl_->to_internal[b]);
}

int OrderK::useful_order(std::size_t e) const {
  if (impl_->restricted) restricted_error("useful_order");
  const auto u = impl_->useful[e];
  return u == kNone ? kNotUseful : u;
}

bool OrderK::is_fixed(std::size_t e, int k) const {
  if (impl_->restricted) return false;  // crossings not computed
  const auto u = impl_->useful[e];
  if (u == kNone || u > k) return false;
  const auto c = impl_->cross[e];
  return c == kNone || c > k;
}

std::span<const ThirdPoint> OrderK::third_points(std::size_t e, int side) const {
  const OrderKImpl& I = *impl_;
  // Stored sides are relative to internal from->to; edge(e) is by input index.
  const bool reversed = I.to_input[I.from[e]] > I.to_input[I.to[e]];
  const int s = reversed ? 1 - side : side;
  const std::size_t lo = I.tri_begin[2 * e + s], hi = I.tri_begin[2 * e + s + 1];
  return {I.third.data() + lo, hi - lo};
}

std::vector<std::array<int, 2>> OrderK::useful_edges(int k) const {
  if (impl_->restricted) restricted_error("useful_edges");
  std::vector<std::array<int, 2>> out;
  for (std::size_t e = 0; e < edge_count(); ++e)
    if (useful_order(e) <= k) out.push_back(edge(e));
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::array<int, 2>> OrderK::fixed_edges(int k) const {
  if (impl_->restricted) restricted_error("fixed_edges");
  std::vector<std::array<int, 2>> out;
  for (std::size_t e = 0; e < edge_count(); ++e)
    if (is_fixed(e, k)) out.push_back(edge(e));
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<OrderKTriangle> OrderK::triangles(int k) const {
  const OrderKImpl& I = *impl_;
  std::vector<OrderKTriangle> out;
  for (std::size_t e = 0; e < edge_count(); ++e)
    for (std::size_t t = I.tri_begin[2 * e]; t < I.tri_begin[2 * e + 2]; ++t) {
      const ThirdPoint& tp = I.third[t];
      if (tp.order > k || !I.reports_triangle(e, I.to_internal[tp.c])) continue;  // once
      std::array<int, 3> v{I.to_input[I.from[e]], I.to_input[I.to[e]], tp.c};
      std::sort(v.begin(), v.end());
      out.push_back({v[0], v[1], v[2], tp.order});
    }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<OrderKTriangle> OrderK::useful_triangles(int k) const {
  if (impl_->restricted) restricted_error("useful_triangles");
  std::vector<OrderKTriangle> out;
  for (const auto& t : triangles(k)) {
    const auto e1 = find_edge(t.a, t.b), e2 = find_edge(t.b, t.c), e3 = find_edge(t.a, t.c);
    if (e1 && e2 && e3 && useful_order(*e1) <= k && useful_order(*e2) <= k &&
        useful_order(*e3) <= k)
      out.push_back(t);
  }
  return out;
}

std::optional<int> OrderK::triangle_order(int a, int b, int c) const {
  // A full build lists every empty order-<=K triangle on each of its sides; a restricted one
  // on the stored sides whose inner side it is on (see for_polygon), so all three are read.
  const std::array<std::array<int, 3>, 3> sides = {{{a, b, c}, {b, c, a}, {a, c, b}}};
  for (int i = 0; i < (impl_->restricted ? 3 : 1); ++i) {
    const auto e = find_edge(sides[i][0], sides[i][1]);
    if (!e) continue;
    for (int side = 0; side < 2; ++side)
      for (const ThirdPoint& tp : third_points(*e, side))
        if (tp.c == sides[i][2]) return tp.order;
    if (!impl_->restricted) return std::nullopt;  // the side is stored with all its triangles
  }
  return std::nullopt;
}

}  // namespace hodt
