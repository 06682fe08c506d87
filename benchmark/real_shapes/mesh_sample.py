#!/usr/bin/env python3
"""Truth and seeded samples of a surface mesh (OFF), for the real-shapes benchmark.

The truth comes from the mesh itself: components, boundary loops (with their
lengths), Euler characteristic and Z/2 Betti numbers (b2 = closed components,
b1 = b0 + b2 - chi), and whether the mesh is a manifold (every edge in one or
two triangles, every vertex's link one path or one cycle). Polygons are
triangulated as fans. Samples are uniform by area, seeded.
"""
import sys, json, math
from collections import defaultdict
import numpy as np


def read_off(path):
    with open(path) as f:
        tokens = []
        for line in f:
            line = line.split('#', 1)[0].strip()
            if line:
                tokens.extend(line.split())
    if not tokens[0].endswith('OFF'):
        raise ValueError(f'{path}: not an OFF file')
    head = tokens[0]
    i = 1
    if head != 'OFF' and len(head) > 3:  # e.g. COFF, NOFF: colors/normals per vertex
        pass
    nv, nf = int(tokens[i]), int(tokens[i + 1]); i += 3
    per_vertex = 3 + (3 if 'N' in head[:-3] else 0) + (4 if 'C' in head[:-3] else 0)
    v = np.array(tokens[i:i + per_vertex * nv], dtype=float).reshape(nv, per_vertex)[:, :3]; i += per_vertex * nv
    tris = []
    for _ in range(nf):
        n = int(tokens[i]); idx = [int(t) for t in tokens[i + 1:i + 1 + n]]; i += 1 + n
        # skip a face's colors: the next face starts with its vertex count; OFF allows trailing values,
        # which read_off cannot tell from the next face in a token stream, so meshes with face colors are rare here
        for j in range(1, n - 1):
            if len({idx[0], idx[j], idx[j + 1]}) == 3:
                tris.append((idx[0], idx[j], idx[j + 1]))
    return v, np.array(tris, dtype=np.int64)


def union_find(pairs):
    """The root function of the union of `pairs` (any element not in a pair is its own root)."""
    parent = {}
    def find(x):
        x = int(x)
        parent.setdefault(x, x)
        while parent[x] != x:
            parent[x] = parent[parent[x]]; x = parent[x]
        return x
    for a, b in pairs:
        ra, rb = find(a), find(b)
        if ra != rb: parent[ra] = rb
    return find


def truth(v, tris):
    used = np.unique(tris)
    edges = defaultdict(int)
    for a, b, c in tris:
        for e in ((a, b), (b, c), (a, c)):
            edges[tuple(sorted(e))] += 1
    nonmanifold_edges = sum(1 for c in edges.values() if c > 2)
    boundary = [e for e, c in edges.items() if c == 1]
    # components (union-find over triangles' vertices), and boundary loops: components of the boundary graph
    find = union_find((x, y) for a, b, c in tris for x, y in ((a, b), (b, c)))
    comps = {find(int(x)) for x in used}
    bfind = union_find(boundary)
    loops = defaultdict(float)
    for a, b in boundary:
        loops[bfind(a)] += float(np.linalg.norm(v[a] - v[b]))
    comp_has_boundary = {find(int(a)) for a, b in boundary}
    # vertex links: one path or one cycle
    link = defaultdict(list)
    for a, b, c in tris:
        link[a].append((b, c)); link[b].append((a, c)); link[c].append((a, b))
    nonmanifold_vertices = 0
    for x, es in link.items():
        deg = defaultdict(int)
        lp = {}
        def lf(y):
            while lp[y] != y:
                lp[y] = lp[lp[y]]; y = lp[y]
            return y
        for p, q in es:
            deg[p] += 1; deg[q] += 1
            lp.setdefault(p, p); lp.setdefault(q, q)
            rp, rq = lf(p), lf(q)
            if rp != rq: lp[rp] = rq
        if len({lf(y) for y in lp}) != 1 or any(d > 2 for d in deg.values()):
            nonmanifold_vertices += 1
    chi = len(used) - len(edges) + len(tris)
    b0 = len(comps)
    b2 = len(comps - comp_has_boundary)
    area = float(triangle_areas(v, tris).sum())
    return {
        'vertices': int(len(used)), 'triangles': int(len(tris)), 'area': area,
        'manifold': nonmanifold_edges == 0 and nonmanifold_vertices == 0,
        'nonmanifold_edges': nonmanifold_edges, 'nonmanifold_vertices': nonmanifold_vertices,
        'euler_characteristic': chi, 'betti_numbers_z2': [b0, b0 + b2 - chi, b2],
        'boundary_loops': len(loops), 'boundary_loop_lengths': sorted(loops.values()),
        'bbox_diagonal': float(np.linalg.norm(v[used].max(0) - v[used].min(0))),
    }


def triangle_areas(v, tris):
    a, b, c = v[tris[:, 0]], v[tris[:, 1]], v[tris[:, 2]]
    return 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)


def sample(v, tris, n, seed, with_triangles=False):
    rng = np.random.default_rng(seed)
    w = triangle_areas(v, tris)
    t = rng.choice(len(tris), size=n, p=w / w.sum())
    r1, r2 = rng.random(n), rng.random(n)
    s = np.sqrt(r1)
    a, b, c = v[tris[t, 0]], v[tris[t, 1]], v[tris[t, 2]]
    points = (1 - s)[:, None] * a + (s * (1 - r2))[:, None] * b + (s * r2)[:, None] * c
    return (points, t) if with_triangles else points


def triangle_components(tris):
    """The connected component of each triangle (through shared vertices)."""
    find = union_find((x, y) for a, b, c in tris for x, y in ((a, b), (b, c)))
    return np.array([find(int(a)) for a in tris[:, 0]])


def components_touch(points, component, spacing):
    """Whether points of two mesh components come closer than half a spacing:
    components that touch or cross are one non-manifold shape to a sample."""
    labels = np.unique(component)
    if len(labels) < 2:
        return False
    for start in range(0, len(points), 2000):
        block = points[start:start + 2000]
        d2 = ((block[:, None, :] - points[None, :, :]) ** 2).sum(-1)
        other = component[start:start + 2000, None] != component[None, :]
        if (d2[other] < (0.5 * spacing) ** 2).any():
            return True
    return False


def unresolved_points(v, tris, points, of_triangle, spacing, close=2.0, ball=2.5):
    """The sample points that have another within `close` spacings which the
    mesh does not join to them within `ball` spacings (plus the longest edge
    of the point's triangle, so that coarse triangles still join): two sheets (a thin
    part, a fold, a gap between components, a bend sharper than the
    spacing) that the sample cannot tell apart, since a local method sees
    both as neighbors. Returns a boolean mask."""
    from scipy.spatial import cKDTree
    edges = defaultdict(set)
    for a, b, c in tris:
        for x, y in ((a, b), (b, c), (c, a)):
            edges[int(x)].add(int(y)); edges[int(y)].add(int(x))
    vtree, ptree = cKDTree(v), cKDTree(points)
    near = ptree.query_ball_point(points, close * spacing)
    bad = np.zeros(len(points), dtype=bool)
    for i, others in enumerate(near):
        mine = {int(x) for x in tris[of_triangle[i]]}
        pending = [j for j in others if j != i and not (mine & {int(x) for x in tris[of_triangle[j]]})]
        if not pending:
            continue
        corners = v[tris[of_triangle[i]]]
        longest = max(np.linalg.norm(corners[a] - corners[b]) for a, b in ((0, 1), (1, 2), (2, 0)))
        allowed = set(int(x) for x in vtree.query_ball_point(points[i], ball * spacing + longest))
        for j in pending: allowed.update(int(x) for x in tris[of_triangle[j]])
        allowed.update(mine)
        seen, stack = set(mine), list(mine)  # the mesh's part within the ball that holds point i
        while stack:
            x = stack.pop()
            for y in edges[x]:
                if y in allowed and y not in seen:
                    seen.add(y); stack.append(y)
        if any(not (seen & {int(x) for x in tris[of_triangle[j]]}) for j in pending):
            bad[i] = True
    return bad


def sharp_points(v, tris, points, of_triangle, spacing, close=1.5):
    """The sample points that have another within `close` spacings whose
    triangle's normal is more than 90 degrees from theirs: the surface bends
    back (an ear's rim, a fin, a crease sharper than a right angle, folded
    triangles) within about a spacing, where its reach is below the
    spacing and no sample of that density resolves it. Returns a boolean mask."""
    from scipy.spatial import cKDTree
    a, b, c = v[tris[:, 0]], v[tris[:, 1]], v[tris[:, 2]]
    face = np.cross(b - a, c - a)
    face /= np.maximum(np.linalg.norm(face, axis=1), 1e-300)[:, None]
    normal = face[of_triangle]
    pairs = cKDTree(points).query_pairs(close * spacing, output_type='ndarray')
    sharp = np.zeros(len(points), dtype=bool)
    if len(pairs):
        back = np.einsum('ij,ij->i', normal[pairs[:, 0]], normal[pairs[:, 1]]) < 0
        sharp[pairs[back].ravel()] = True
    return sharp


def main():
    import argparse
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument('mesh')
    p.add_argument('--points', type=int, default=10000, help='sample size (0: the mesh vertices)')
    p.add_argument('--seed', type=int, default=1)
    p.add_argument('--output', help='write the sample as .xyz')
    p.add_argument('--truth', help='write the truth as JSON')
    a = p.parse_args()
    v, tris = read_off(a.mesh)
    t = truth(v, tris)
    if a.truth:
        with open(a.truth, 'w') as f: json.dump(t, f, indent=1)
    if a.output:
        pts = v[np.unique(tris)] if a.points == 0 else sample(v, tris, a.points, a.seed)
        np.savetxt(a.output, pts, fmt='%.9g')
    if not a.truth and not a.output:
        json.dump(t, sys.stdout, indent=1)


if __name__ == '__main__':
    main()
