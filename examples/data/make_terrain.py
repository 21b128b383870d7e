#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Writes terrain-200.xyz: 200 points of a terrain-like surface (a fixed seed, so the file is
reproducible): x, y uniform in [0, 1000] m rounded to 0.1 m, z = two hills, a valley and a
gentle slope, in metres (0.1 m). Run: python3 make_terrain.py > terrain-200.xyz"""
import math
import random

rng = random.Random(20240601)
hills = [(300.0, 650.0, 180.0, 220.0), (720.0, 300.0, 140.0, 160.0)]  # x, y, height, width
seen = set()
print("# terrain-200.xyz: 200 points x y z (metres) of a synthetic terrain, made by")
print("# make_terrain.py (seed 20240601): two hills, a valley and a slope.")
while len(seen) < 200:
    x = round(rng.uniform(0, 1000), 1)
    y = round(rng.uniform(0, 1000), 1)
    if (x, y) in seen:
        continue
    seen.add((x, y))
    z = 100.0 + 0.05 * x + 0.02 * y
    for hx, hy, h, w in hills:
        z += h * math.exp(-((x - hx) ** 2 + (y - hy) ** 2) / (2 * w * w))
    z -= 40.0 * math.exp(-((x + y - 1000.0) ** 2) / (2 * 60.0 ** 2))  # valley along x + y = 1000
    z += 3.0 * math.sin(x / 37.0) * math.cos(y / 53.0)  # roughness
    print(f"{x:.1f} {y:.1f} {z:.1f}")
