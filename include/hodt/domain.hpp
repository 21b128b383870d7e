// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// \file domain.hpp
/// The input as the library sees it: points (x, y, optional z), the outer boundary cycle if
/// any, interior constraint segments and hole points. Validated once, at construction.

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hodt/predicates.hpp"

namespace hodt {

/// Where the parts of a domain came from, so that validation errors can name file and line.
/// Every vector is either empty (unknown) or has one entry per vertex / segment / hole.
struct SourceInfo {
  std::string file;                ///< file name as given by the user ("-" for stdin)
  std::vector<long> vertex_line;   ///< 1-based line of each vertex
  std::vector<long> segment_line;  ///< 1-based line of each segment
  std::vector<long> hole_line;     ///< 1-based line of each hole point
  long end_line = 0;               ///< last line of the file (for errors about the whole file)
  /// File of the vertex lines (and of end_line) when it is not `file`: a .poly whose vertices
  /// are in a .node file. Empty means `file`.
  std::string vertex_file;
};

/// A validated input domain. Vertex indices are 0-based, in input order.
///
/// Invariants after construction (else InputError):
/// - at least 3 points, all finite, pairwise distinct, not all collinear;
/// - z is empty or has one finite value per point;
/// - when `boundary` is non-empty it is one simple closed polygon, stored counter-clockwise,
///   with no vertex on its edges other than its own endpoints; interior segments lie strictly
///   inside it, do not cross each other or the boundary (they may share endpoints with each
///   other); every vertex not on the boundary lies strictly inside it; hole points lie strictly
///   inside the boundary;
/// - the holes leave some face of the segments in the domain, and every vertex touches a face
///   that is kept or the outside (no point is lost inside a removed face).
class Domain {
 public:
  Domain() = default;

  /// A point set: its domain is its convex hull. \throws InputError
  static Domain point_set(std::vector<Point2> points, std::vector<double> z = {},
                          const SourceInfo& src = {});

  /// A planar straight-line domain from a segment list (Triangle's .poly): the segments must
  /// form exactly one closed outer cycle (each of its vertices on exactly 2 segments) plus
  /// interior pieces that do not touch it; an empty segment list makes a point set (then
  /// `holes` must be empty). \param segments pairs of vertex indices, no repeats.
  /// O((n + m) log(n + m)). \throws InputError
  static Domain from_segments(std::vector<Point2> points, std::vector<double> z,
                              std::vector<std::pair<int, int>> segments, std::vector<Point2> holes,
                              const SourceInfo& src = {});

  /// A simple polygon given by its vertices in order (either orientation). \throws InputError
  static Domain polygon(std::vector<Point2> points, std::vector<double> z = {},
                        const SourceInfo& src = {});

  std::size_t size() const noexcept { return points_.size(); }
  const std::vector<Point2>& points() const noexcept { return points_; }
  const Point2& point(int i) const { return points_[static_cast<std::size_t>(i)]; }
  bool has_z() const noexcept { return !z_.empty(); }
  const std::vector<double>& z() const noexcept { return z_; }

  /// True when the domain is a point set (no boundary given: the convex hull is the domain).
  bool is_point_set() const noexcept { return boundary_.empty(); }
  /// The outer boundary cycle, counter-clockwise (empty for a point set).
  const std::vector<int>& boundary() const noexcept { return boundary_; }
  /// Interior constraint segments (a, b), a != b.
  const std::vector<std::pair<int, int>>& segments() const noexcept { return segments_; }
  /// Hole points: each marks the face (bounded by interior segments) left out of the domain.
  const std::vector<Point2>& holes() const noexcept { return holes_; }
  /// Which regions the holes remove, as Triangle does: a hole point removes the face of the
  /// segments around it (the connected part of the inside of the boundary, minus the segments,
  /// that holds it); faces nested in it behind segments (islands) stay, and a hole in the ring
  /// around an inner cycle removes the ring. Per side of a boundary edge or segment: -1 when the
  /// face on that side is kept, else the index of a hole point that removes it.
  /// Boundary edge i runs from boundary()[i] to boundary()[(i + 1) % size]; its inside is its
  /// left.
  int boundary_edge_hole(std::size_t i) const {
    return boundary_hole_.empty() ? -1 : boundary_hole_[i];
  }
  /// Side `left` (else right) of interior segment s, directed from segments()[s].first to
  /// .second: -1 when kept, else a hole point that removes the face there.
  int segment_side_hole(std::size_t s, bool left) const {
    return segment_hole_.empty() ? -1 : segment_hole_[s][left ? 0 : 1];
  }
  /// Vertices not on the boundary (for a point set: none; every point is simply a vertex).
  std::vector<int> interior_vertices() const;
  /// True when the domain is a simple polygon with no vertex, segment or hole inside.
  bool is_simple_polygon() const noexcept {
    return !boundary_.empty() && boundary_.size() == points_.size() && segments_.empty() &&
           holes_.empty();
  }

 private:
  std::vector<Point2> points_;
  std::vector<double> z_;
  std::vector<int> boundary_;
  std::vector<std::pair<int, int>> segments_;
  std::vector<Point2> holes_;
  std::vector<int> boundary_hole_;                // empty without holes (every side kept)
  std::vector<std::array<int, 2>> segment_hole_;  // left, right; empty without holes
};

}  // namespace hodt
