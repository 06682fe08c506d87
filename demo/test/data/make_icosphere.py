#!/usr/bin/env python3
"""Writes icosphere_320.off: the icosahedron subdivided twice and projected
onto the unit sphere (162 vertices, 320 triangles), a mesh the lab samples by
area in its tests."""
import math
t = (1 + math.sqrt(5)) / 2
v = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t), (0, 1, -t),
     (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
f = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2), (10, 7, 6),
     (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7),
     (9, 8, 1)]
v = [tuple(c / math.sqrt(sum(x * x for x in p)) for c in p) for p in v]
for _ in range(2):
    mid, g = {}, []
    def m(a, b):
        key = (min(a, b), max(a, b))
        if key not in mid:
            p = [(x + y) / 2 for x, y in zip(v[a], v[b])]
            n = math.sqrt(sum(x * x for x in p))
            v.append(tuple(x / n for x in p))
            mid[key] = len(v) - 1
        return mid[key]
    for a, b, c in f:
        ab, bc, ca = m(a, b), m(b, c), m(c, a)
        g += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
    f = g
with open('icosphere_320.off', 'w') as out:
    out.write('OFF\n%d %d 0\n' % (len(v), len(f)))
    out.writelines('%.9g %.9g %.9g\n' % p for p in v)
    out.writelines('3 %d %d %d\n' % t for t in f)
