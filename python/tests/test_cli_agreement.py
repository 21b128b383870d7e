# SPDX-License-Identifier: GPL-3.0-or-later
"""hodt.triangulate and hodt.OrderK give what the command line gives, on tests/data and the
demo inputs, for every measure."""
import pathlib

import numpy as np
import pytest

import hodt
from conftest import SOURCE

INPUT_EXT = {".poly", ".node", ".xyz", ".txt", ".csv"}


def inputs():
    files = sorted(p for p in (SOURCE / "tests" / "data").iterdir()
                   if p.suffix in INPUT_EXT and not p.name.startswith(("bad-", "diag-")))
    files += sorted((SOURCE / "examples" / "data").glob("*.poly"))
    files += sorted((SOURCE / "examples" / "data").glob("*.xyz"))
    return files


def test_inputs_found():
    assert len(inputs()) >= 20


def k_for(domain):
    # Small enough for the slow measures on the 200-point terrain, large enough to leave
    # choices (k = 0 is Delaunay on point sets in general position).
    return 1 if len(domain) > 100 else 2


@pytest.mark.parametrize("path", inputs(), ids=lambda p: p.name)
def test_triangulate_matches_cli(cli, path):
    domain = hodt.read(str(path))
    k = k_for(domain)
    for m in hodt.measures():
        code, out, err = cli("triangulate", path, "--k", k, "--measure", m)
        try:
            tin = hodt.triangulate(domain, k=k, measure=m)
        except hodt.InputError as e:
            assert code == 2, (m, str(e), err)
            continue
        except hodt.NoTriangulationError as e:
            assert code != 0 and "lowest order" in err, (m, err)
            assert str(e.lowest_order) in err
            continue
        if code == 2 and "beyond the range of doubles" in err:
            assert not np.isfinite(tin.value), m  # the CLI cannot write it
            continue
        assert code == 0, (m, err)
        assert tin.k == out["k"] == k
        assert tin.measure == out["measure"] == m
        assert tin.value == out["value"], m
        assert tin.max_order == out["max_order"]
        np.testing.assert_array_equal(tin.triangles, np.array(out["triangles"], dtype=np.int32))
        np.testing.assert_array_equal(tin.orders, np.array(out["orders"], dtype=np.int32))
        np.testing.assert_array_equal(tin.points, np.array(out["vertices"], dtype=np.float64))
        assert tin.triangles.dtype == np.int32 and tin.orders.dtype == np.int32
        if not tin.optimal:
            bound = out.get("upper_bound" if tin.bound_is_upper else "lower_bound")
            assert bound == tin.bound


def test_no_limit_matches_cli(cli):
    path = SOURCE / "examples" / "data" / "polygon-60.poly"
    code, out, err = cli("triangulate", path, "--k", "inf", "--measure", "min-weight")
    assert code == 0, err
    tin = hodt.triangulate(hodt.read(str(path)), k="inf", measure="min-weight")
    assert out["k"] == "inf" and tin.k == "inf"
    assert tin.value == out["value"]
    np.testing.assert_array_equal(tin.triangles, np.array(out["triangles"]))


def point_inputs():
    return [p for p in inputs() if p.suffix in {".xyz", ".txt", ".csv", ".node"}]


@pytest.mark.parametrize("path", point_inputs(), ids=lambda p: p.name)
def test_order_k_matches_cli(cli, path):
    domain = hodt.read(str(path))
    ok = hodt.OrderK(domain.points, max_k=3)
    for k in range(4):
        code, out, err = cli("edges", path, "--k", k, "--fixed")
        assert code == 0, err
        useful, fixed = ok.useful_edges(k), ok.fixed_edges(k)
        assert useful.dtype == np.int32 and useful.shape[1:] == (2,)
        np.testing.assert_array_equal(useful, np.array(out["edges"], dtype=np.int32).reshape(-1, 2))
        np.testing.assert_array_equal(fixed, np.array(out["fixed"], dtype=np.int32).reshape(-1, 2))
        code, out, err = cli("triangles", path, "--k", k)
        assert code == 0, err
        tris, orders = ok.triangles(k)
        want = np.array(out["triangles"], dtype=np.int32).reshape(-1, 4)
        np.testing.assert_array_equal(tris, want[:, :3])
        np.testing.assert_array_equal(orders, want[:, 3])


@pytest.mark.parametrize("name", ["regions-hexagon.xyz", "regions-nested.xyz", "grid5.xyz"])
def test_regions_match_cli(cli, name):
    path = SOURCE / "tests" / "data" / name
    ok = hodt.OrderK(hodt.read(str(path)).points, max_k=2)
    for k in range(3):
        code, out, err = cli("analyze", path, "--k", k, "--regions")
        assert code == 0, err
        regions = ok.regions(k)
        assert len(regions) == out["regions"]["count"]
        listed = out["regions"]["list"] if "list" in out["regions"] else out["region_list"]
        for r, w in zip(regions, listed):
            assert r["boundary"].tolist() == w["boundary"]
            assert r["size"] == w["size"]
            assert [c["vertices"].tolist() for c in r["components"]] == \
                [c["vertices"] for c in w["components"]]
