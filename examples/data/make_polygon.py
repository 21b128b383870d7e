#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Writes polygon-60.poly: a simple polygon of 60 vertices shaped like a lake outline (a fixed
seed, so the file is reproducible): vertices at increasing angles around a centre, radius a few
slow waves plus noise, in metres rounded to 0.1 m. Unlike the polygons of `hodt generate polygon`
(random spiky polygons: their every triangulation has triangles of high order), its outline is
smooth enough for triangulations of low order to exist, and k = 0, 2, inf all differ.
Run: python3 make_polygon.py > polygon-60.poly"""
import math
import random

rng = random.Random(20240607)
n = 60
print("# polygon-60.poly: a lake-like simple polygon of 60 vertices (metres), made by")
print("# make_polygon.py (seed 20240607). Vertices counter-clockwise, numbered from 0.")
print(f"{n} 2 0 0")
for i in range(n):
    a = 2 * math.pi * (i + rng.uniform(-0.3, 0.3)) / n
    r = 400 + 90 * math.sin(3 * a + 0.5) + 50 * math.cos(5 * a) + rng.uniform(-25, 25)
    print(f"{i} {500 + r * math.cos(a):.1f} {500 + r * math.sin(a):.1f}")
print("# the boundary")
print(f"{n} 0")
for i in range(n):
    print(f"{i} {i} {(i + 1) % n}")
print("# no holes")
print("0")
