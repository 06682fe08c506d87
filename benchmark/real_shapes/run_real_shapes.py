#!/usr/bin/env python3
"""Real shapes: CGAL's test meshes, sampled by area (seeded), reconstructed
with the tangential tool's defaults, judged against each mesh's own truth.

A mesh's boundary loop counts as a hole only when the sample resolves it:
its perimeter at least `--resolved` spacings (spacing = sqrt(area / n)); a
loop under `--unresolved` spacings is expected filled; in between either
answer is right. A run is
  right    : a manifold, complete (no inconsistent simplex left, nothing cut
             out), with the mesh's Betti numbers and boundary loops;
  partial  : said so (not a manifold, inconsistencies left or regions cut out);
  partial, unresolved there: partial, and every region cut out holds
             points where the sample does not resolve the mesh
             (mesh_sample.sharp_points(): the surface bends back within 1.5
             spacings; mesh_sample.unresolved_points(): two sheets within 2
             spacings that the mesh joins only farther than 2.5): the
             honest answer where no local method can be right;
  unresolved: the mesh's components touch or cross (closer than half a
             spacing), so the sample is of no manifold; `said` when the
             answer is partial or not a manifold;
  right as resolved: a manifold, said complete, with other Betti numbers,
             but within what the sample resolves (resolved_betti(), as for
             the witness tool: polygon_mesh's 24 handles and loops die
             within 2.5 spacings at 10^4 points);
  wrong    : a manifold, said complete, with other Betti numbers or loops
             (`wrong, warned` when a warning comes with it).
With --peers build/bin/benchmark_real_shape_peers the same sample goes to
GUDHI's tangential complex and CGAL's Advancing Front, judged alike (they
say nothing of being partial: not a manifold is their partial).
With the witness tool (--tool build/bin/reconstruct_with_witness_complex) the
answer is the reconstruction's Betti numbers, right when they are the mesh's
or within what the sample resolves (resolved_betti(): the persistence of
the sample's alpha filtration, with GUDHI's Python module), and the default
shapes are the witness development meshes and seeded surfaces (a name
`seeded:KIND:ARGS`, seeded_shapes.py).
Usage: run_real_shapes.py --tool build/bin/reconstruct_with_tangential_complex
       --meshes DIR [--peers BIN] [--points 10000] [--seed 1] [--work DIR] [names...]
       (scripts/real_shapes.sh does it all: the data, the builds, the runs)
"""
import argparse, json, os, subprocess, sys, time, math
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import numpy as np
import mesh_sample
import seeded_shapes

DEVELOPMENT = ['elephant', 'camel', 'man', 'femur', 'elk', 'hand', 'handle', 'cactus', 'retinal', 'diplodocus',
               'bear', 'cube-meshed', 'blobby', 'helmet', 'pipe', 'lion', 'ChineseDragon-10kv', 'mask_cone',
               'horizons', 'polygon_mesh', 'blobby_3cc']
# the witness complex's development set (handles and holes), when --tool is the witness tool
WITNESS_DEVELOPMENT = ['elephant', 'femur', 'elk', 'helmet', 'pipe', 'cheese', 'lion', 'polygon_mesh', 'blobby_3cc']
# and its seeded surfaces (seeded_shapes.py): handles of genus 1 to 10 and three thicknesses, a knot, a link, holes
WITNESS_SEEDED = ['seeded:' + s for s in ('chain:1:0.3', 'chain:2:0.3', 'chain:3:0.3', 'chain:5:0.3', 'chain:10:0.3',
                                          'chain:3:0.15', 'chain:3:0.5', 'chain:5:0.5', 'trefoil:0.2', 'linked:0.25',
                                          'holes:4:20', 'holes:8:12', 'holes:20:8')]


def expected(t, n, resolved, unresolved):
    """The Betti numbers and hole counts a sample of n points may rightly give."""
    spacing = math.sqrt(t['area'] / n)
    loops = [l / spacing for l in t['boundary_loop_lengths']]
    sure = sum(1 for l in loops if l >= resolved)
    maybe = sum(1 for l in loops if unresolved <= l < resolved)
    b0, b1, b2 = t['betti_numbers_z2']
    answers = []
    # each unresolved loop filled: b1 drops by one, unless it is the component's last loop (b2 then rises)
    # (exact for one component; several components: the count of holes is what is compared)
    for open_maybe in range(maybe + 1):
        filled = len(loops) - sure - open_maybe
        holes = sure + open_maybe
        if b0 == 1 and holes == 0 and len(loops) > 0:
            answers.append(([b0, b1 - (filled - 1), 1], 0))
        else:
            answers.append(([b0, b1 - filled, b2], holes))
    return answers, loops


def resolved_betti(pts, spacing, unresolved=2.5, sure=6.0):
    """What of the shape's homology the sample resolves, from the persistence of its alpha filtration (the union
    of balls about the points; GUDHI's Python module, None without it): per dimension the range [lo, hi] of
    Betti numbers, lo counting the classes born under 2.5 spacings (features of the surface, not voids made
    where parts of it meet) that die after `sure` spacings (radii), hi those that die after `unresolved`
    (sampling noise dies by 2.4). A witness complex's landmarks are a few spacings apart at best: a handle
    thinner than that is no handle to it."""
    try:
        import gudhi
    except ImportError:
        return None
    st = gudhi.AlphaComplex(points=pts).create_simplex_tree()
    st.compute_persistence()
    ranges = []
    for d in range(pts.shape[1]):
        iv = np.sqrt(np.maximum(st.persistence_intervals_in_dimension(d), 0)) / spacing if d < 3 else np.zeros((0, 2))
        born = [b for a, b in iv.reshape(-1, 2) if a < 2.5]
        ranges.append([sum(1 for b in born if b > sure), sum(1 for b in born if b > unresolved)])
    return ranges


def witness_verdict(row, r, answers, touch, resolved):
    """The witness tool's run: right when the reconstruction's Betti numbers are the mesh's (the loops the
    sample does not resolve maybe filled), `right as resolved` when they are within what the sample resolves
    (resolved_betti) only; a wrong answer is `wrong, warned` when a warning comes with it."""
    got = r['reconstruction']['betti_numbers_z2']
    warned = len(r['warnings']) > 0
    row.update(betti=got, plateau=r['plateau']['betti_numbers_z2'], holes=None,
               manifold=r['reconstruction']['is_manifold'], complete=None, inconsistent=None,
               k=r['intrinsic_dimension']['value'], warnings=len(r['warnings']), warning_text=r['warnings'],
               plateau_landmarks=[r['plateau']['landmarks_from'], r['plateau']['landmarks_to']],
               output=r['reconstruction']['complex'], expected=answers)
    row['resolved'] = resolved
    as_resolved = resolved is not None and all(lo <= g <= hi for g, (lo, hi) in zip(got, resolved))
    if touch:
        row['verdict'] = 'unresolved, said' if warned else 'unresolved, not said'
    elif any(got == b for b, _ in answers):
        row['verdict'] = 'right'
    elif as_resolved:
        row['verdict'] = 'right as resolved'
    else:
        row['verdict'] = 'wrong, warned' if warned else 'wrong'
    return row


def run_one(tool, name, mesh, args):
    if name.startswith('seeded:'):  # a surface of our own (seeded_shapes.py), its truth known
        pts, t = seeded_shapes.make(name[len('seeded:'):], args.points or 10000, args.seed)
        touch, v, unresolved = False, None, None
        name = name.replace(':', '_')
    else:
        v, tris = mesh_sample.read_off(mesh)
        t = mesh_sample.truth(v, tris)
    if v is None:
        pass
    elif args.points == 0:
        pts = v[np.unique(tris)]
        touch, unresolved = False, None
    else:
        pts, t_of = mesh_sample.sample(v, tris, args.points, args.seed, with_triangles=True)
        spacing = math.sqrt(t['area'] / len(pts))
        touch = mesh_sample.components_touch(pts, mesh_sample.triangle_components(tris)[t_of], spacing)
        unresolved = (mesh_sample.sharp_points(v, tris, pts, t_of, spacing)
                      | mesh_sample.unresolved_points(v, tris, pts, t_of, spacing))
    n = len(pts)
    os.makedirs(args.work, exist_ok=True)
    xyz = os.path.join(args.work, f'{name}_{args.points}_{args.seed}.xyz')
    if args.normals == 'none' or v is None:
        np.savetxt(xyz, pts, fmt='%.9g')
    else:  # CGAL's x y z nx ny nz, each normal its triangle's (the mesh vertices': area-weighted), maybe tilted
        a, b, c = v[tris[:, 0]], v[tris[:, 1]], v[tris[:, 2]]
        face = np.cross(b - a, c - a)
        if args.points == 0:
            vertex = np.zeros_like(v)
            for j in range(3): np.add.at(vertex, tris[:, j], face)
            nrm = vertex[np.unique(tris)]
        elif args.normals == 'smooth':  # area-weighted vertex normals, interpolated barycentrically
            vertex = np.zeros_like(v)
            for j in range(3): np.add.at(vertex, tris[:, j], face)
            vertex /= np.maximum(np.linalg.norm(vertex, axis=1), 1e-300)[:, None]
            T = tris[t_of]
            e1, e2, d = v[T[:, 1]] - v[T[:, 0]], v[T[:, 2]] - v[T[:, 0]], pts - v[T[:, 0]]
            g = np.einsum('ij,ij->i', e1, e1), np.einsum('ij,ij->i', e1, e2), np.einsum('ij,ij->i', e2, e2)
            r = np.einsum('ij,ij->i', d, e1), np.einsum('ij,ij->i', d, e2)
            det = np.maximum(g[0] * g[2] - g[1] ** 2, 1e-300)
            u, w = (g[2] * r[0] - g[1] * r[1]) / det, (g[0] * r[1] - g[1] * r[0]) / det
            nrm = (1 - u - w)[:, None] * vertex[T[:, 0]] + u[:, None] * vertex[T[:, 1]] + w[:, None] * vertex[T[:, 2]]
        else:
            nrm = face[t_of]
        nrm = nrm / np.maximum(np.linalg.norm(nrm, axis=1), 1e-300)[:, None]
        tilt = float(args.normals.split('=')[1]) if args.normals.startswith('tilted=') else 0.0
        if tilt > 0:  # each normal turned by a Gaussian angle (degrees) about a random axis orthogonal to it
            rng = np.random.default_rng(args.seed + 1000)
            axis = np.cross(nrm, rng.normal(size=nrm.shape))
            axis /= np.linalg.norm(axis, axis=1)[:, None]
            angle = np.radians(rng.normal(scale=tilt, size=len(nrm)))[:, None]
            nrm = np.cos(angle) * nrm + np.sin(angle) * np.cross(axis, nrm)
        np.savetxt(xyz, np.hstack([pts, nrm]), fmt='%.9g')
    rep = os.path.join(args.work, f'{name}_{args.points}_{args.seed}.json')
    out = os.path.join(args.work, f'{name}_{args.points}_{args.seed}.off')
    if os.path.exists(rep): os.remove(rep)
    start = time.time()
    cmd = [tool, '-i', xyz, '-r', rep, '-o', out, '-q'] + args.extra
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=args.timeout)
    seconds = time.time() - start
    loops = [l / math.sqrt(t['area'] / n) for l in t['boundary_loop_lengths']]
    row = {'shape': name, 'points': n,
           'unresolved_points': int(unresolved.sum()) if unresolved is not None else None, 'truth': t['betti_numbers_z2'], 'truth_loops': t['boundary_loops'],
           'loops_in_spacings': [round(l, 1) for l in loops], 'mesh_manifold': t['manifold'],
           'seconds': round(seconds, 2), 'components_touch': touch}
    if p.returncode != 0 or not os.path.exists(rep):
        row.update(verdict='error', message=p.stderr.strip().splitlines()[-1:] )
        return row
    r = json.load(open(rep))
    answers, loops = expected(t, n, args.resolved, args.unresolved)
    if 'plateau' in r:  # the witness tool: its answer is the plateau's Betti numbers
        return witness_verdict(row, r, answers, touch, resolved_betti(pts, math.sqrt(t['area'] / n)))
    holes = r['boundary']['components'] if r.get('has_boundary') else 0
    complete = r.get('complete', r['inconsistent_simplices'] == 0)
    row.update(betti=r['betti_numbers_z2'], holes=holes, manifold=r['is_manifold'], complete=complete,
               inconsistent=r['inconsistent_simplices'], k=r['intrinsic_dimension']['value'],
               warnings=len(r['warnings']), warning_text=r['warnings'])
    ok_topology = any(r['betti_numbers_z2'] == b and holes == h for b, h in answers)
    if touch:  # not a manifold to the sample: no answer is right, a confident one is wrong
        row['verdict'] = 'unresolved, said' if not (r['is_manifold'] and complete) else 'unresolved, not said'
    elif r['is_manifold'] and complete and ok_topology:
        row['verdict'] = 'right'
    elif not r['is_manifold'] or not complete:
        row['verdict'] = 'partial'
        cut = r.get('cut_out', {})
        regions = cut.get('largest_regions', [])
        if unresolved is not None and unresolved.any() and regions and len(regions) == cut.get('regions'):
            from scipy.spatial import cKDTree
            spots, spacing = cKDTree(pts[unresolved]), math.sqrt(t['area'] / n)
            if r['is_manifold'] and all(spots.query_ball_point(g['center'], g['radius'] + spacing) for g in regions):
                row['verdict'] = 'partial, unresolved there'
    else:  # a complete manifold with other Betti numbers: maybe all the sample resolves (as for the witness tool)
        resolved = resolved_betti(pts, math.sqrt(t['area'] / n))
        row['resolved'] = resolved
        if resolved is not None and all(lo <= g <= hi for g, (lo, hi) in zip(r['betti_numbers_z2'], resolved)):
            row['verdict'] = 'right as resolved'
        else:
            row['verdict'] = 'wrong, warned' if r['warnings'] else 'wrong'
    row['expected'] = answers
    if args.peers:
        q = subprocess.run([args.peers, xyz, '--gudhi-time-limit', str(args.gudhi_time_limit)], capture_output=True,
                           text=True, timeout=args.timeout)
        for line in q.stdout.splitlines():
            peer = json.loads(line)
            right = peer['is_manifold'] and any(peer['betti_numbers_z2'] == b and peer['boundary_components'] == h
                                                for b, h in answers)
            verdict = 'right' if right else ('partial' if not peer['is_manifold'] else 'wrong')
            if touch: verdict = 'unresolved, said' if not peer['is_manifold'] else 'unresolved, not said'
            row[peer['peer']] = {'verdict': verdict,
                                 'seconds': peer['seconds'], 'betti': peer['betti_numbers_z2'],
                                 'holes': peer['boundary_components'], 'manifold': peer['is_manifold']}
    return row


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument('--tool', required=True)
    p.add_argument('--meshes', required=True, help='the data/meshes folder of CGAL\'s data.tar.gz')
    p.add_argument('--points', type=int, default=10000, help='0: the mesh vertices')
    p.add_argument('--seed', type=int, default=1)
    p.add_argument('--work', default='build/real_shapes')
    p.add_argument('--timeout', type=float, default=300)
    p.add_argument('--resolved', type=float, default=20.0, help='a loop this many spacings long or more is a hole')
    p.add_argument('--unresolved', type=float, default=10.0, help='a loop shorter than this may be filled')
    p.add_argument('--json', help='write all rows as JSON')
    p.add_argument('--peers', help='benchmark_real_shape_peers, to run GUDHI and Advancing Front on each sample')
    p.add_argument('--gudhi-time-limit', type=float, default=30)
    p.add_argument('--normals', default='none',
                   help="none (3 columns), faces (x y z nx ny nz, each point its triangle's normal; the mesh vertices: "
                        "area-weighted), tilted=DEG (those turned by Gaussian angles of DEG degrees), "
                        "smooth (area-weighted vertex normals interpolated over the triangle)")
    p.add_argument('shapes', nargs='*')
    args, extra = p.parse_known_args()
    args.extra = extra
    rows = []
    default = WITNESS_DEVELOPMENT + WITNESS_SEEDED if 'witness' in os.path.basename(args.tool) else DEVELOPMENT
    for name in args.shapes or default:
        row = run_one(args.tool, name, os.path.join(args.meshes, name + '.off'), args)
        rows.append(row)
        print(f"{name:20s} {row['verdict']:14s} {row['seconds']:6.1f} s  truth {row['truth']} loops {row['truth_loops']}"
              f"  got {row.get('betti')} holes {row.get('holes')} manifold {row.get('manifold')}"
              f" complete {row.get('complete')} inconsistent {row.get('inconsistent')} k {row.get('k')}"
              f" warnings {row.get('warnings')}" + (f" resolved {row['resolved']}" if 'resolved' in row else ''),
              flush=True)
        for peer in ('GUDHI tangential complex', 'CGAL Advancing Front'):
            if peer in row:
                q = row[peer]
                print(f"  {peer:26s} {q['verdict']:8s} {q['seconds']:6.1f} s  got {q['betti']} holes {q['holes']}"
                      f" manifold {q['manifold']}", flush=True)
    count = {}
    for r in rows: count[r['verdict']] = count.get(r['verdict'], 0) + 1
    print('summary, ours:', ', '.join(f'{v} {c}' for v, c in sorted(count.items())), f'of {len(rows)}',
          f"; total {sum(r['seconds'] for r in rows):.1f} s")
    for peer in ('GUDHI tangential complex', 'CGAL Advancing Front'):
        got = [r[peer] for r in rows if peer in r]
        if got:
            c = {}
            for q in got: c[q['verdict']] = c.get(q['verdict'], 0) + 1
            print(f'summary, {peer}:', ', '.join(f'{v} {n}' for v, n in sorted(c.items())), f'of {len(got)}',
                  f"; total {sum(q['seconds'] for q in got):.1f} s")
    if args.json:
        json.dump(rows, open(args.json, 'w'), indent=1)


if __name__ == '__main__':
    main()
