#!/usr/bin/env python3
"""Writes punctured_torus_3000.txt: 3000 points (seed 11) uniform by area on
the torus of revolution R = 2, r = 0.6, less the points within 0.85 of
(2, 0, 0.6) on top of its tube: a torus with one hole, Z/2 Betti numbers
1 2 0, its boundary one circle about 13 spacings across.
"""
import numpy as np
rng = np.random.default_rng(11)
R, r, points = 2.0, 0.6, []
while len(points) < 3000:
    u, v, c = 2 * np.pi * rng.random(), 2 * np.pi * rng.random(), rng.random()
    if c >= (R + r * np.cos(v)) / (R + r):
        continue
    p = ((R + r * np.cos(v)) * np.cos(u), (R + r * np.cos(v)) * np.sin(u), r * np.sin(v))
    if np.linalg.norm(np.array(p) - (R, 0, r)) < 0.85:
        continue
    points.append(p)
np.savetxt('punctured_torus_3000.txt', np.array(points), fmt='%.7g')
