# SPDX-License-Identifier: GPL-3.0-or-later
"""The Python API: arrays in and out, errors, callbacks, threads, user measures."""
import os
import signal
import subprocess
import sys
import textwrap
import threading
import time

import numpy as np
import pytest

import hodt


def random_points(n, seed):
    return np.random.default_rng(seed).random((n, 2))


# ---- arrays in and out ----

def test_result_arrays():
    pts = random_points(60, 1)
    tin = hodt.triangulate(pts, k=2, measure="min-weight")
    assert tin.points.dtype == np.float64 and tin.points.shape == (60, 2)
    np.testing.assert_array_equal(tin.points, pts)
    assert tin.triangles.dtype == np.int32 and tin.triangles.ndim == 2
    assert tin.triangles.shape[1] == 3
    assert tin.orders.dtype == np.int32 and tin.orders.shape == (len(tin.triangles),)
    assert tin.k == 2 and tin.optimal and tin.bound is None
    assert tin.max_order == tin.orders.max() <= 2
    # counter-clockwise
    a, b, c = (pts[tin.triangles[:, i]] for i in range(3))
    cross = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0])
    assert (cross > 0).all()
    # orders agree with hodt.order
    np.testing.assert_array_equal(hodt.order(pts, tin.triangles), tin.orders)


def test_float32_noncontiguous_lists_and_ints_are_converted():
    pts = random_points(40, 2)
    ref = hodt.triangulate(pts.astype(np.float32).astype(np.float64), k=1)
    f32 = hodt.triangulate(pts.astype(np.float32), k=1)
    np.testing.assert_array_equal(f32.triangles, ref.triangles)
    wide = np.zeros((40, 5))
    wide[:, 0], wide[:, 3] = pts[:, 0], pts[:, 1]
    view = wide[:, ::3]  # non-contiguous (40, 2)
    assert not view.flags.c_contiguous
    np.testing.assert_array_equal(hodt.triangulate(view, k=1).triangles,
                                  hodt.triangulate(pts, k=1).triangles)
    np.testing.assert_array_equal(hodt.triangulate(pts.T.copy().T, k=1).triangles,
                                  hodt.triangulate(pts, k=1).triangles)
    np.testing.assert_array_equal(hodt.triangulate(pts.tolist(), k=1).triangles,
                                  hodt.triangulate(pts, k=1).triangles)
    grid = [(x, y) for x in range(4) for y in range(4)]
    assert len(hodt.triangulate(np.array(grid, dtype=np.int64), k=0).triangles) == 18


def test_z_column_and_z_measures():
    rng = np.random.default_rng(3)
    pts = np.column_stack([rng.random((50, 2)), rng.random(50)])
    tin = hodt.triangulate(pts, k=2, measure="min-local-minima")
    assert tin.points.shape == (50, 3)
    np.testing.assert_array_equal(tin.points, pts)
    with pytest.raises(hodt.InputError, match="z"):
        hodt.triangulate(pts[:, :2], k=2, measure="min-local-minima")


def test_bad_shape_names_the_shape():
    with pytest.raises(ValueError, match=r"\(7, 4\)"):
        hodt.triangulate(np.zeros((7, 4)), k=1)
    with pytest.raises(ValueError, match=r"\(7,\)"):
        hodt.triangulate(np.zeros(7), k=1)
    with pytest.raises(ValueError, match=r"\(7, 4\)"):
        hodt.OrderK(np.zeros((7, 4)), max_k=1)


def test_nan_refused_with_its_index():
    pts = random_points(20, 4)
    pts[13, 1] = np.nan
    with pytest.raises(hodt.InputError, match="13") as e:
        hodt.triangulate(pts, k=1)
    assert isinstance(e.value, ValueError)
    assert e.value.file is None and e.value.line is None


def test_duplicates_refused_with_both_indices():
    pts = random_points(20, 5)
    pts[17] = pts[6]
    with pytest.raises(hodt.InputError) as e:
        hodt.triangulate(pts, k=1)
    assert "6" in str(e.value) and "17" in str(e.value)


def test_read_errors_carry_file_and_line(source_dir):
    path = str(source_dir / "tests" / "data" / "bad-nan.xyz")
    with pytest.raises(hodt.InputError) as e:
        hodt.read(path)
    assert e.value.file == path and isinstance(e.value.line, int) and e.value.line > 0
    assert str(e.value).startswith(f"{path}:{e.value.line}:")


def test_unknown_measure_lists_the_valid_ones():
    with pytest.raises(hodt.InputError, match="min-weight"):
        hodt.triangulate(random_points(10, 6), k=1, measure="nope")


def test_bad_k():
    with pytest.raises(ValueError):
        hodt.triangulate(random_points(10, 6), k=-1)
    with pytest.raises(ValueError):
        hodt.triangulate(random_points(10, 6), k="infinite")


def test_measures_list():
    names = hodt.measures()
    assert names[0] == "min-weight" and "max-convex-edges" in names and len(names) == 15
    assert hodt.measure_info("max-min-angle")["sense"] == "max"


def test_no_triangulation_error(source_dir):
    d = hodt.read(str(source_dir / "tests" / "data" / "cli-no-order0.poly"))
    with pytest.raises(hodt.NoTriangulationError) as e:
        hodt.triangulate(d, k=0)
    assert isinstance(e.value, RuntimeError)
    assert isinstance(e.value.lowest_order, int) and e.value.lowest_order > 0
    tin = hodt.triangulate(d, k=e.value.lowest_order)
    assert tin.max_order == e.value.lowest_order


def test_domain_constructor_matches_read(source_dir):
    path = source_dir / "tests" / "data" / "polygon-with-hole.poly"
    d = hodt.read(str(path))
    # Rebuild it from arrays: the boundary cycle and the segments as segment pairs.
    b = d.boundary
    segs = np.vstack([np.column_stack([b, np.roll(b, -1)]), d.segments.reshape(-1, 2)])
    d2 = hodt.Domain(d.points, segments=segs, holes=d.holes)
    t1, t2 = hodt.triangulate(d, k=1), hodt.triangulate(d2, k=1)
    assert t1.value == t2.value
    poly = hodt.Domain.polygon([(0, 0), (4, 0), (4, 3), (2, 1), (0, 3)])
    assert poly.is_simple_polygon and len(hodt.triangulate(poly, k=0).triangles) == 3


def test_scipy_delaunay_in_general_position():
    spatial = pytest.importorskip("scipy.spatial")
    for seed in range(20):
        pts = random_points(5 + 7 * seed, 100 + seed)
        tin = hodt.triangulate(pts, k=0, measure="min-weight")
        ours = {tuple(sorted(t)) for t in tin.triangles.tolist()}
        theirs = {tuple(sorted(t)) for t in spatial.Delaunay(pts).simplices.tolist()}
        assert ours == theirs, seed
        assert tin.max_order == 0


def test_to_meshio():
    meshio = pytest.importorskip("meshio")
    tin = hodt.triangulate(random_points(30, 7), k=1)
    mesh = tin.to_meshio()
    assert isinstance(mesh, meshio.Mesh)
    np.testing.assert_array_equal(mesh.cells[0].data, tin.triangles)
    assert mesh.points.shape == (30, 3)
    np.testing.assert_array_equal(mesh.cell_data["order"][0], tin.orders)


def test_order_refuses_bad_indices():
    with pytest.raises(ValueError, match="out of range"):
        hodt.order(random_points(5, 8), [[0, 1, 5]])


def test_order_k_checks():
    ok = hodt.OrderK(random_points(30, 9), max_k=2)
    assert ok.max_k == 2 and len(ok) == 30
    with pytest.raises(ValueError):
        ok.useful_edges(3)
    assert len(ok.regions(0)) == 1 or len(ok.regions(0)) > 1
    # k = 0 in general position: every Delaunay edge is fixed, each region a triangle
    assert all(r["size"] == 1 for r in ok.regions(0))
    e = ok.useful_edges(2)
    assert (e[:, 0] < e[:, 1]).all() and (np.lexsort((e[:, 1], e[:, 0])) == np.arange(len(e))).all()


# ---- callbacks ----

def test_progress_called():
    calls = []
    hodt.triangulate(random_points(400, 10), k=2,
                     progress=lambda stage, done, total: calls.append((stage, done, total)))
    stages = [s for s, _, _ in calls]
    assert any(s.startswith("OrderK") for s in stages)
    assert all(isinstance(d, int) and isinstance(t, int) for _, d, t in calls)


def test_progress_false_cancels():
    with pytest.raises(hodt.CancelledError, match="cancel"):
        hodt.triangulate(random_points(200, 11), k=2, progress=lambda *a: False)


def test_progress_exception_is_raised():
    def boom(stage, done, total):
        raise ZeroDivisionError("from progress")
    with pytest.raises(ZeroDivisionError, match="from progress"):
        hodt.triangulate(random_points(200, 11), k=2, progress=boom)


def test_run_in_a_thread_keeps_the_interpreter_responsive():
    pts = random_points(30000, 12)
    box = {}
    t = threading.Thread(target=lambda: box.setdefault("tin", hodt.triangulate(pts, k=3)))
    t0 = time.perf_counter()
    t.start()
    ticks = 0
    while t.is_alive():
        ticks += 1
        time.sleep(0.001)
    t.join()
    elapsed = time.perf_counter() - t0
    assert "tin" in box
    # The main thread ran all along: without the GIL released it would get no tick at all
    # until the end (a sleep of 1 ms wakes up at most every few ms on a loaded machine).
    assert ticks >= max(5, elapsed / 0.05), (ticks, elapsed)


def test_ctrl_c_raises_keyboard_interrupt(tmp_path):
    script = textwrap.dedent("""
        import os, signal, threading, time, sys
        import numpy as np
        import hodt
        pts = np.random.default_rng(13).random((100000, 2))
        threading.Timer(1.0, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
        t0 = time.perf_counter()
        try:
            hodt.triangulate(pts, k=3)
        except KeyboardInterrupt:
            print("interrupted", time.perf_counter() - t0)
            sys.exit(0)
        print("finished", time.perf_counter() - t0)
        sys.exit(1)
    """)
    p = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                       env=dict(os.environ), timeout=600)
    assert p.returncode == 0, (p.stdout, p.stderr)
    assert p.stdout.startswith("interrupted")


# ---- user measures ----

def edge_length_sum(t):
    # Min-weight counts every edge once: half of each interior edge, all of a boundary edge.
    s = 0.0
    for i in range(3):
        (x0, y0), (x1, y1) = t.p(i), t.p((i + 1) % 3)
        d = ((x1 - x0) ** 2 + (y1 - y0) ** 2) ** 0.5
        s += d if t.boundary_edge[i] else d / 2
    return s


def test_user_measure_equals_the_built_in():
    pts = random_points(40, 14)
    ref = hodt.triangulate(pts, k=2, measure="min-weight")
    mine = hodt.triangulate(pts, k=2, measure=hodt.Measure(edge_length_sum, combine="sum"))
    np.testing.assert_allclose(mine.value, ref.value, rtol=1e-12)
    assert {tuple(sorted(t)) for t in mine.triangles.tolist()} == \
        {tuple(sorted(t)) for t in ref.triangles.tolist()}


def test_user_measure_max_order():
    pts = random_points(40, 15)
    ref = hodt.triangulate(pts, k=3, measure="min-max-order")
    mine = hodt.triangulate(pts, k=3, measure=hodt.Measure(lambda t: t.order, combine="max",
                                                           needs_order=True))
    assert mine.value == ref.value


def test_user_pair_measure_equals_the_built_in(source_dir):
    d = hodt.read(str(source_dir / "examples" / "data" / "polygon-60.poly"))

    def area(q, a, b, c):
        (ax, ay), (bx, by), (cx, cy) = q.p(a), q.p(b), q.p(c)
        return abs((bx - ax) * (cy - ay) - (by - ay) * (cx - ax)) / 2

    def ratio(q):
        s, t = area(q, q.a, q.b, q.c), area(q, q.b, q.a, q.d)
        return max(s, t) / min(s, t)
    ref = hodt.triangulate(d, k=2, measure="min-max-area-ratio")
    mine = hodt.triangulate(d, k=2, measure=hodt.PairMeasure(ratio, combine="max",
                                                             no_edge_value=1.0))
    np.testing.assert_allclose(mine.value, ref.value, rtol=1e-12)


def test_user_measure_exception_is_raised():
    def bad(t):
        raise LookupError("in the measure")
    with pytest.raises(LookupError, match="in the measure"):
        hodt.triangulate(random_points(30, 16), k=1, measure=bad)
