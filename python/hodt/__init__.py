# SPDX-License-Identifier: GPL-3.0-or-later
"""hodt: optimal higher-order Delaunay triangulations (Silveira & van Kreveld) on numpy arrays.

    import hodt
    tin = hodt.triangulate(points, k=3, measure="min-weight")
    tin.triangles   # (m, 3) int32, counter-clockwise indices into tin.points
    tin.orders      # (m,) int32: points strictly inside each triangle's circumcircle

Every geometric decision is exact (CGAL's filtered predicates). The solvers run without the
GIL (other Python threads keep running); Ctrl-C stops a run between its stages and raises
KeyboardInterrupt. The command line and the formats are described in docs/cli.md.
"""

import math

from ._errors import CancelledError, InputError, NoTriangulationError
from ._hodt import Domain, OrderK, QuadView, TriangleView, measures, order, read
from . import _hodt

__all__ = [
    "triangulate", "Triangulation", "Domain", "read", "OrderK", "order", "measures",
    "measure_info", "Measure", "PairMeasure", "TriangleView", "QuadView", "InputError",
    "NoTriangulationError", "CancelledError", "NO_LIMIT",
]

NO_LIMIT = "inf"
_K_NO_LIMIT = 2**31 - 1  # hodt::kNoLimit


def measure_info(name):
    """measure_info(name) -> dict with name, sense ("min" or "max"), needs_z, integral and
    description of a built-in measure. Raises InputError for an unknown name."""
    return _hodt._measure_info(name)


class Measure:
    """A decomposable measure of your own: value = combine over the triangles of cost(t).

    cost(t) takes a hodt.TriangleView (t.a, t.b, t.c counter-clockwise input indices, t.p(i),
    t.z(i), t.order when needs_order, t.boundary_edge) and returns a float.
    combine: "sum", "max" or "min"; sense: "min" or "max" (which value is better).

    Slower than the built-in measures: the cost is called once per candidate triangle with the
    GIL taken for each call (the solvers' threads then wait on each other). An exception in
    cost stops the run and is raised by triangulate(). The view is valid during the call only
    (do not keep it)."""

    def __init__(self, cost, combine="sum", sense="min", name="python", needs_z=False,
                 needs_order=False):
        if not callable(cost):
            raise TypeError("Measure: cost must be callable")
        self.cost, self.combine, self.sense, self.name = cost, combine, sense, name
        self.needs_z, self.needs_order = bool(needs_z), bool(needs_order)

    def _spec(self):
        return ("triangle", self.name, self.combine, self.sense, self.needs_z, self.needs_order,
                0.0, self.cost)


class PairMeasure:
    """A measure of edge-adjacent triangles of your own (Theorem 4): value = combine over the
    interior edges of cost(q), no_edge_value when there is none.

    cost(q) takes a hodt.QuadView: the triangles (q.a, q.b, q.c) and (q.b, q.a, q.d), both
    counter-clockwise, q.p(v), q.z(v); it must not depend on which triangle is which.
    combine: "sum", "max" or "min"; sense: "min" or "max".

    Slower than the built-in measures: the GIL is taken for each call of cost. The view is
    valid during the call only."""

    def __init__(self, cost, combine="max", sense="min", name="python-pair", needs_z=False,
                 no_edge_value=0.0):
        if not callable(cost):
            raise TypeError("PairMeasure: cost must be callable")
        self.cost, self.combine, self.sense, self.name = cost, combine, sense, name
        self.needs_z, self.no_edge_value = bool(needs_z), float(no_edge_value)

    def _spec(self):
        return ("pair", self.name, self.combine, self.sense, self.needs_z, False,
                self.no_edge_value, self.cost)


class Triangulation:
    """The result of hodt.triangulate.

    points     (n, 2) float64, or (n, 3) with z: the input points, in input order
    triangles  (m, 3) int32: counter-clockwise, indices into points
    orders     (m,) int32: orders[i] = points strictly inside the circumcircle of triangle i
    value      float: the measure's value, recomputed from the triangles
    k          int, or "inf" (no order limit); measure: str; max_order: int
    optimal    bool: the value is optimal over every order-k triangulation; when False,
    bound      float: bounds the optimum (from below for a minimised measure, from above for a
               maximised one: bound_is_upper)
    domain     the hodt.Domain triangulated"""

    __slots__ = ("domain", "points", "triangles", "orders", "value", "k", "measure",
                 "max_order", "optimal", "bound", "bound_is_upper")

    def __init__(self, domain, r, k):
        self.domain = domain
        self.points = domain.points
        self.triangles = r["triangles"]
        self.orders = r["orders"]
        self.value = r["value"]
        self.k = k
        self.measure = r["measure"]
        self.max_order = r["max_order"]
        self.optimal = r["optimal"]
        self.bound = r["bound"]
        self.bound_is_upper = r["bound_is_upper"]

    def __repr__(self):
        return (f"hodt.Triangulation({len(self.triangles)} triangles, k={self.k}, "
                f"measure={self.measure!r}, value={self.value!r}, max_order={self.max_order})")

    def to_meshio(self):
        """A meshio.Mesh of the triangles (points with z = 0 when there is none; cell data
        "order"). Needs meshio (Debian: python3-meshio)."""
        import meshio
        import numpy as np
        pts = self.points
        if pts.shape[1] == 2:
            pts = np.column_stack([pts, np.zeros(len(pts))])
        return meshio.Mesh(pts, [("triangle", self.triangles)],
                           cell_data={"order": [self.orders]})


def _as_domain(points):
    if isinstance(points, Domain):
        return points
    return _hodt._point_set(points)


def _k_value(k):
    if isinstance(k, str):
        if k != "inf":
            raise ValueError(f"k: expected a non-negative integer or 'inf', got {k!r}")
        return _K_NO_LIMIT
    if isinstance(k, float) and math.isinf(k) and k > 0:
        return _K_NO_LIMIT
    if isinstance(k, bool) or not isinstance(k, int) and not hasattr(k, "__index__"):
        raise TypeError(f"k: expected a non-negative integer or 'inf', got {k!r}")
    k = int(k.__index__()) if not isinstance(k, int) else k
    if k < 0:
        raise ValueError(f"k: expected a non-negative integer or 'inf', got {k}")
    return min(k, _K_NO_LIMIT - 1)


def triangulate(points, k=3, measure="min-weight", threads=0, progress=None,
                max_components=6, find_lowest_order=True):
    """An optimal order-k triangulation, as `hodt triangulate`.

    points: (n, 2) or (n, 3) array-like of numbers (float64; other dtypes, float32 and
        non-contiguous arrays are converted; the third column is z), or a hodt.Domain
        (a polygon, segments, holes: hodt.read or hodt.Domain).
    k: the order limit, an int >= 0, or "inf" (no limit).
    measure: a name of hodt.measures(), a hodt.Measure or hodt.PairMeasure, or a callable
        (a hodt.Measure summed and minimised). User measures are slower (see Measure).
    threads: worker threads (0: every core).
    progress: None, or progress(stage, done, total) called at the start of each stage
        ("OrderK (k = K)", "DP", "regions", ...) with (stage, 0, 0) and during the regions
        with counts; called with the GIL held; returning False stops the run (CancelledError).
    max_components: a region of a point set with more components inside is refused
        (InputError): the work grows like O(k)^components.
    find_lowest_order: when no order-k triangulation exists, find the lowest order with one.

    Returns a hodt.Triangulation (triangles (m, 3) int32 counter-clockwise, orders (m,) int32,
    value, ...). Raises InputError (a ValueError; shapes, NaN with its index, duplicate points
    with both indices, an unknown measure, a measure needing z without z),
    NoTriangulationError (a RuntimeError; .lowest_order), CancelledError, KeyboardInterrupt.
    """
    domain = _as_domain(points)
    kk = _k_value(k)
    if isinstance(measure, str):
        spec = measure
        _hodt._measure_info(measure)  # unknown names: InputError listing the valid ones
    elif isinstance(measure, (Measure, PairMeasure)):
        spec = measure._spec()
    elif callable(measure):
        spec = Measure(measure)._spec()
    else:
        raise TypeError("measure: expected a name, a hodt.Measure, a hodt.PairMeasure or a "
                        "callable")
    if progress is not None and not callable(progress):
        raise TypeError("progress: expected a callable or None")
    threads = int(threads)
    if threads < 0:
        raise ValueError("threads must be >= 0")
    r = _hodt._triangulate(domain, kk, spec, threads, progress, int(max_components),
                           bool(find_lowest_order))
    ktext = "inf" if kk == _K_NO_LIMIT else str(kk)
    status = r["status"]
    if status == 1:
        lo = r["lowest_order"]
        raise NoTriangulationError(
            f"no order-{ktext} triangulation exists; the lowest order with one is "
            f"{lo if lo is not None else 'unknown'}", lo)
    if status == 2:
        walk = " ".join(str(v) for v in r["culprit_boundary"][:8])
        if len(r["culprit_boundary"]) > 8:
            walk += " ..."
        raise InputError(
            f"a region (boundary {walk}) has {r['culprit_components']} components inside, "
            f"more than max_components {max_components} (the work grows like "
            f"O(k)^components); raise max_components or lower k")
    if status == 3:
        raise CancelledError("hodt.triangulate: cancelled by the progress callback")
    return Triangulation(domain, r, "inf" if kk == _K_NO_LIMIT else kk)
