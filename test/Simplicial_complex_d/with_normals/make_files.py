#!/usr/bin/env python3
"""Writes the small point files with normals that test_io.cpp reads.

Run from this folder; the files are committed, this script documents how the
binary ones were made: a tetrahedron's corners, each with an outward normal
(not of unit length: the readers keep normals as written).
"""
import struct

points = [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)]
normals = [(-1.0, -1.0, -1.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)]
faces = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]

def write(name, text):
    with open(name, 'w') as f:
        f.write(text)

rows3 = ''.join('%g %g %g\n' % p for p in points)
rows6 = ''.join('%g %g %g %g %g %g\n' % (p + n) for p, n in zip(points, normals))
write('tetrahedron.xyz', '4\n' + rows3)
write('tetrahedron_normals.xyz', '# x y z nx ny nz\n' + rows6)
write('tetrahedron_normals.pwn', rows6)
write('zero_normals.xyz', ''.join('%g %g %g 0 0 0\n' % p for p in points))

header = ['ply', 'format ascii 1.0', 'element vertex 4', 'property float x', 'property float y', 'property float z',
          'property float nx', 'property float ny', 'property float nz', 'element face 4',
          'property list uchar int vertex_indices', 'end_header']
write('tetrahedron_normals_ascii.ply', '\n'.join(header) + '\n' + rows6 +
      ''.join('3 %d %d %d\n' % f for f in faces))
partial = [h for h in header if h not in ('property float nz',)]
write('two_normal_coordinates.ply', '\n'.join(partial[:8] + ['end_header']) + '\n' +
      ''.join('%g %g %g %g %g\n' % (p + n[:2]) for p, n in zip(points, normals)))

binary = ['ply', 'format binary_little_endian 1.0', 'element vertex 4', 'property double x', 'property double y',
          'property double z', 'property double nx', 'property double ny', 'property double nz', 'end_header']
with open('tetrahedron_normals_binary.ply', 'wb') as f:
    f.write(('\n'.join(binary) + '\n').encode())
    for p, n in zip(points, normals):
        f.write(struct.pack('<6d', *(p + n)))
