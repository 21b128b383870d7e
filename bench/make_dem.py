# SPDX-License-Identifier: GPL-3.0-or-later
"""A synthetic DEM for bench/run_terrain.sh: N x N cells of fractal value noise (octaves of
bilinearly interpolated random grids, seed 1), in metres on a 1 m grid in UTM 17N, as a GeoTIFF.
Run with Debian's /usr/bin/python3 (python3-numpy, python3-gdal): make_dem.py N OUT.tif"""
import sys

import numpy as np
from osgeo import gdal, osr

gdal.UseExceptions()
n, dst = int(sys.argv[1]), sys.argv[2]
rng = np.random.default_rng(1)
z = np.zeros((n, n), dtype=np.float64)
amp, cells = 200.0, 4
while cells < n:
    g = rng.random((cells + 1, cells + 1))
    t = np.linspace(0, cells, n, endpoint=False)
    i = t.astype(int)
    f = t - i
    a = g[np.ix_(i, i)] * (1 - f)[:, None] + g[np.ix_(i + 1, i)] * f[:, None]
    b = g[np.ix_(i, i + 1)] * (1 - f)[:, None] + g[np.ix_(i + 1, i + 1)] * f[:, None]
    z += amp * (a * (1 - f)[None, :] + b * f[None, :])
    amp *= 0.5
    cells *= 2
ds = gdal.GetDriverByName("GTiff").Create(dst, n, n, 1, gdal.GDT_Float32)
ds.SetGeoTransform((500000.0, 1.0, 0.0, 4100000.0 + n, 0.0, -1.0))
srs = osr.SpatialReference()
srs.ImportFromEPSG(32617)
ds.SetProjection(srs.ExportToWkt())
ds.GetRasterBand(1).WriteArray(z)
ds = None
