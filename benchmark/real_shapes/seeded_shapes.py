#!/usr/bin/env python3
"""Seeded surfaces with handles, knots, links and many holes, for the
real-shapes benchmark (a name `seeded:KIND:ARGS` in run_real_shapes.py).

Tube surfaces are the level set dist(p, G) = r of a graph G (dense polylines):
points uniform in a thin shell about it (uniform for the volume, hence nearly
for the area), moved onto it along the distance. Kinds:
  chain:G:R      G rings of radius 1, each touching the next: genus G, tube radius R
  trefoil:R      a tube about a trefoil knot: a torus
  linked:R       two linked rings: two tori
  holes:M:A      the unit sphere without M caps of angular radius A (degrees):
                 a disk with M - 1 holes
Each returns the points and the truth in mesh_sample.truth()'s keys.
"""
import math
import numpy as np
from scipy.spatial import cKDTree


def _ring(center, u, v, radius=1.0, m=4000):
    t = np.linspace(0, 2 * math.pi, m, endpoint=False)[:, None]
    return np.asarray(center) + radius * (np.cos(t) * np.asarray(u) + np.sin(t) * np.asarray(v))


def _trefoil(m=12000):
    t = np.linspace(0, 2 * math.pi, m, endpoint=False)
    return np.stack([np.sin(t) + 2 * np.sin(2 * t), np.cos(t) - 2 * np.cos(2 * t), -np.sin(3 * t)], axis=1) / 1.5


def _tube_surface(curves, r, n, rng):
    g = np.concatenate(curves)
    tree = cKDTree(g)
    lo, hi = g.min(axis=0) - r * 1.1, g.max(axis=0) + r * 1.1
    eps = 0.01 * r
    kept, tried, inside = [], 0, 0
    while sum(len(k) for k in kept) < n:
        c = rng.uniform(lo, hi, size=(200000, 3))
        d, i = tree.query(c)
        near = np.abs(d - r) < eps
        tried += len(c); inside += int(near.sum())
        kept.append(g[i[near]] + r * (c[near] - g[i[near]]) / d[near][:, None])
    pts = np.concatenate(kept)[:n]
    area = inside / tried * float(np.prod(hi - lo)) / (2 * eps)
    return pts, area


def make(spec, n, seed):
    """The points and the truth of `spec` ('chain:3:0.3', 'trefoil:0.3', 'linked:0.25', 'holes:8:12')."""
    kind, *args = spec.split(':')
    rng = np.random.default_rng(seed)
    truth = {'boundary_loops': 0, 'boundary_loop_lengths': [], 'manifold': True}
    if kind == 'chain':
        g, r = int(args[0]), float(args[1])
        rings = [_ring((2.0 * i, 0, 0), (1, 0, 0), (0, 1, 0)) for i in range(g)]
        pts, area = _tube_surface(rings, r, n, rng)
        truth['betti_numbers_z2'] = [1, 2 * g, 1]
    elif kind == 'trefoil':
        pts, area = _tube_surface([_trefoil()], float(args[0]), n, rng)
        truth['betti_numbers_z2'] = [1, 2, 1]
    elif kind == 'linked':
        rings = [_ring((0, 0, 0), (1, 0, 0), (0, 1, 0)), _ring((1, 0, 0), (1, 0, 0), (0, 0, 1))]
        pts, area = _tube_surface(rings, float(args[0]), n, rng)
        truth['betti_numbers_z2'] = [2, 4, 2]
    elif kind == 'holes':
        m, a = int(args[0]), math.radians(float(args[1]))
        i = np.arange(m) + 0.5  # cap centers on a Fibonacci spiral, well spread
        z = 1 - 2 * i / m
        phi = i * math.pi * (3 - math.sqrt(5))
        centers = np.stack([np.sqrt(1 - z * z) * np.cos(phi), np.sqrt(1 - z * z) * np.sin(phi), z], axis=1)
        kept = []
        while sum(len(k) for k in kept) < n:
            p = rng.normal(size=(50000, 3))
            p /= np.linalg.norm(p, axis=1)[:, None]
            kept.append(p[(p @ centers.T).max(axis=1) < math.cos(a)])
        pts = np.concatenate(kept)[:n]
        area = 4 * math.pi - m * 2 * math.pi * (1 - math.cos(a))
        truth.update(betti_numbers_z2=[1, m - 1, 0], boundary_loops=m,
                     boundary_loop_lengths=[2 * math.pi * math.sin(a)] * m)
    else:
        raise ValueError(f'unknown seeded shape {spec!r} (chain, trefoil, linked, holes)')
    truth['area'] = area
    return pts, truth
