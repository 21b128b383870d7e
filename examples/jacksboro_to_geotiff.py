# SPDX-License-Identifier: GPL-3.0-or-later
"""The Jacksboro fault DEM that Debian's python-matplotlib-data ships (USGS, 344 x 403 cells,
WGS 84 degrees) written as a GeoTIFF, for `make demo`. Run with Debian's /usr/bin/python3
(python3-numpy, python3-gdal): jacksboro_to_geotiff.py IN.npz OUT.tif"""
import sys

import numpy as np
from osgeo import gdal, osr

gdal.UseExceptions()
src, dst = sys.argv[1], sys.argv[2]
d = np.load(src)
z = np.asarray(d["elevation"], dtype=np.float64)
rows, cols = z.shape
dx, dy = float(d["dx"]), float(d["dy"])
west = float(d["xmin"])
north = max(float(d["ymin"]), float(d["ymax"]))  # the file's ymin and ymax are swapped
ds = gdal.GetDriverByName("GTiff").Create(dst, cols, rows, 1, gdal.GDT_Float32)
ds.SetGeoTransform((west, dx, 0.0, north, 0.0, -dy))  # row 0 is the northern edge
srs = osr.SpatialReference()
srs.ImportFromEPSG(4326)
ds.SetProjection(srs.ExportToWkt())
ds.GetRasterBand(1).WriteArray(z)
ds.FlushCache()
ds = None
