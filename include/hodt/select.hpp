// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// \file select.hpp
/// Choosing the vertices of a terrain by error (`--max-error`, `--max-points`): greedy
/// insertion (Garland & Heckbert) into a Delaunay TIN, and the vertical error of a TIN over
/// all input points.

#include <cstddef>
#include <vector>

#include "hodt/domain.hpp"
#include "hodt/triangulation.hpp"

namespace hodt {

struct SelectionOptions {
  double max_error = -1;       ///< stop when every point is within it (negative: no limit)
  std::size_t max_points = 0;  ///< stop at this many chosen points (0: no limit)
};

struct Selection {
  std::vector<int> chosen;  ///< input indices, ascending (the convex hull's corners first chosen)
  double max_error_delaunay = 0;  ///< largest vertical distance of an input point to the
                                  ///< Delaunay TIN of the chosen points
};

/// Starts from the corners of the convex hull of `d` (which needs z) and repeatedly inserts the
/// input point farthest in z from the Delaunay TIN of the chosen points (ties: the smallest
/// index), each triangle keeping its points and its worst one in a priority queue; stops when
/// that distance is at most max_error or max_points are chosen. Deterministic.
/// \throws InputError when max_points is below the number of hull corners.
Selection select_points(const Domain& d, const SelectionOptions& options);

/// The largest vertical distance between an input point of `all` and the TIN `t` over the
/// points `chosen` of it (t's indices are positions in `chosen`; t covers the convex hull of
/// `all`). Exact point location; the distance in doubles.
double max_vertical_error(const Domain& all, const std::vector<int>& chosen,
                          const Triangulation& t);

/// The domain that `hodt triangulate --max-error/--max-points` triangulates.
struct SelectedDomain {
  Domain domain;        ///< the chosen points, in the order of selection.chosen, with their z
  Selection selection;  ///< which input points, and the error of their Delaunay TIN
};

/// select_points(input, options), and the point set of the chosen points with their z (its
/// indices are positions in selection.chosen: pass them to max_vertical_error).
/// \pre input is a point set with elevations
/// \throws InputError when it is not, and as select_points
SelectedDomain select_domain(const Domain& input, const SelectionOptions& options);

}  // namespace hodt
