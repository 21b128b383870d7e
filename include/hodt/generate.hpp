// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// \file generate.hpp
/// Seeded random inputs: point sets, simple polygons, terrains and integer-grid polygons (for
/// `hodt generate`, tests and benchmarks).
///
/// Reproducible across runs, compilers and machines: every random number comes from the raw
/// 64-bit output of std::mt19937_64 (whose sequence the standard fixes); no standard
/// distribution is used (their output is implementation-defined). Doubles in [0, 1) are
/// multiples of 2^-53 taken from the top 53 bits of one draw, so coordinates are exact.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "hodt/predicates.hpp"

namespace hodt {

/// n pairwise distinct points, uniform in the unit square [0, 1)^2 (coordinates are multiples
/// of 2^-53). O(n) expected.
std::vector<Point2> random_points(std::size_t n, std::uint64_t seed);

/// n pairwise distinct points, uniform in the open unit disk x^2 + y^2 < 1 (coordinates are
/// multiples of 2^-52). Method: rejection from the square [-1, 1)^2: each point is a pair of
/// draws X, Y uniform in [-2^52, 2^52), kept when X^2 + Y^2 < 2^104 (an exact integer test), so
/// every grid point of the open disk is equally likely and nothing is biased towards the
/// centre or the rim. A random stream of its own (unrelated to random_points'). O(n) expected
/// (about 4 / pi pairs per point).
std::vector<Point2> random_disk_points(std::size_t n, std::uint64_t seed);

/// The vertices, counter-clockwise, of a random simple polygon on n random points of the unit
/// square (random_points(n, seed) in some order).
///
/// Space partitioning (Auer & Held 1996; the method in generate.cpp), exact integer predicates
/// (coordinates are integers scaled by 2^-53). The polygons are in general neither convex nor
/// star-shaped. O(n log n) expected.
/// \pre n >= 3
std::vector<Point2> random_simple_polygon(std::size_t n, std::uint64_t seed);

/// The vertices, counter-clockwise, of a random simple polygon on n random points of the unit
/// square that is a union of Delaunay triangles of a random point set P containing its
/// vertices. Deleting points keeps the edges of a Delaunay triangulation Delaunay, so the
/// polygon is also a union of Delaunay triangles of its own vertices: those are an order-0
/// triangulation of it (no vertex strictly inside any circumcircle), and it has an order-k
/// triangulation for every k >= 0 -- unlike the spiky random_simple_polygon, whose lowest order
/// is typically a large fraction of n.
///
/// Peeling the Delaunay triangulation of random points (the method in generate.cpp); for
/// n <= 200 usually of random_points(n, seed) itself, else of more points, so the vertices are
/// then not random_points(n, seed). Deterministic. The polygons are in general neither convex
/// nor star-shaped. O(n log n) expected, dominated by the Delaunay triangulation.
/// \pre n >= 3
/// \throws InputError when n < 3.
std::vector<Point2> random_delaunay_polygon(std::size_t n, std::uint64_t seed);

/// A random simple polygon, counter-clockwise, whose n vertices are distinct points of the
/// integer grid {0, ..., grid - 1}^2 (coordinates are small integers, so collinear and
/// cocircular vertices are common: degenerate test inputs). Same method as
/// random_simple_polygon; on the rare degenerate dead end (the remaining points of a chain all
/// collinear with its ends) it starts again with the next random numbers.
/// O(n log n) expected (plus O(grid^2) when n > grid^2 / 4: the cells are then shuffled).
/// \pre n >= 3, 2 <= grid <= 2^26, n <= grid^2 (a full grid works too).
/// \throws InputError when the preconditions fail.
std::vector<Point2> random_grid_polygon(std::size_t n, std::size_t grid, std::uint64_t seed);

/// A random terrain: points and one elevation per point.
struct Terrain {
  std::vector<Point2> points;  ///< pairwise distinct, in the unit square
  std::vector<double> z;       ///< elevation of each point, in [0, 1)
};

/// n random points in the unit square (random_points) with elevations from fractal value noise
/// (6 octaves, lacunarity 2, gain 1/2, smooth-step interpolated lattice values hashed from the
/// seed), scaled to [0, 1): hills and valleys a few tenths of the square wide with rougher
/// detail on top. O(n).
Terrain random_terrain(std::size_t n, std::uint64_t seed);

/// The elevations random_terrain(n, seed) gives its points, for any points of the unit square
/// (for example a random polygon's vertices: a terrain polygon). O(n).
std::vector<double> terrain_elevations(const std::vector<Point2>& points, std::uint64_t seed);

}  // namespace hodt
