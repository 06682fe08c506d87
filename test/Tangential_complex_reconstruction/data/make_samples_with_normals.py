#!/usr/bin/env python3
"""Writes the seeded samples with normals (CGAL's x y z nx ny nz) of the tool's
tests: a torus of revolution with its exact, smooth normals, and the surface
of a cube with each face's normal, which jumps at the creases, or (with K)
the normals of local PCA on K points, as files made by other software hold.
Usage: make_samples_with_normals.py torus|cube N OUTPUT [K] (seed 7; the
tests use torus 700, cube 2000 and cube 2000 with K = 15, each a separate run).
"""
import numpy as np, sys
rng = np.random.default_rng(7)
def torus(n, R=2.0, r=0.6):
    # uniform by area: accept v with prob (R + r cos v)/(R + r)
    u, v = [], []
    while len(u) < n:
        a, b, c = rng.random(3)
        if c < (R + r*np.cos(2*np.pi*b))/(R + r): u.append(2*np.pi*a); v.append(2*np.pi*b)
    u, v = np.array(u), np.array(v)
    p = np.stack([(R + r*np.cos(v))*np.cos(u), (R + r*np.cos(v))*np.sin(u), r*np.sin(v)], 1)
    nrm = np.stack([np.cos(v)*np.cos(u), np.cos(v)*np.sin(u), np.sin(v)], 1)
    return p, nrm
def cube(n):
    f = rng.integers(0, 6, n); x = rng.random((n, 2))*2 - 1
    p = np.zeros((n, 3)); nrm = np.zeros((n, 3))
    for i in range(n):
        ax, s = f[i] // 2, 1.0 if f[i] % 2 else -1.0
        o = [j for j in range(3) if j != ax]
        p[i, ax] = s; p[i, o[0]], p[i, o[1]] = x[i]; nrm[i, ax] = s
    return p, nrm
n = int(sys.argv[2])
p, nrm = torus(n) if sys.argv[1] == 'torus' else cube(n)
if len(sys.argv) > 4:
    K = int(sys.argv[4])
    nearest = np.argsort(((p[:, None, :] - p[None, :, :]) ** 2).sum(-1), axis=1)[:, :K]
    for i in range(n):
        q = p[nearest[i]] - p[nearest[i]].mean(0)
        nrm[i] = np.linalg.eigh(q.T @ q)[1][:, 0]
np.savetxt(sys.argv[3], np.hstack([p, nrm]), fmt='%.7g')
