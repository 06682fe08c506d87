#!/usr/bin/env python3
"""Renders a triangulated surface read from an OFF file as a flat-shaded SVG.

Usage: render_surface_svg.py INPUT.off OUTPUT.svg [--azimuth DEG] [--elevation DEG]
                             [--width PIXELS] [--color RRGGBB] [--up x|y|z]
                             [--boundary RRGGBB]

The OFF file is the one the project's tools write (for instance
`reconstruct_with_tangential_complex --output FILE.off`): the header `OFF`,
optional comment lines starting with '#', the counts `V F E`, V rows of three
coordinates, then F faces `n i_1 ... i_n`. Triangles are drawn; polygons of
more than three vertices are cut into a fan of triangles, and faces of one or
two vertices (isolated points, maximal edges) are skipped.

The mesh is centered, turned by the azimuth about the up axis, then tilted by
the elevation (the angle of the view direction above the horizontal plane),
and projected orthographically. Each triangle gets a flat Lambert shade from
one light above, to the left of and in front of the viewer (two-sided, since
the faces need not be consistently oriented), and the triangles are painted
from the farthest to the nearest (painter's algorithm). Each triangle is
stroked thinly with its own fill color, which hides the seams that
anti-aliasing leaves between adjacent triangles. Coordinates are rounded to
one decimal to keep the file small. With --boundary, the edges of exactly
one triangle (the boundary of a surface with boundary) are drawn as thick
lines of that color, in depth order with the triangles.

Python 3 standard library only.
"""

import argparse
import math
import sys


def read_off(path):
    """Returns (vertices, triangles) of the OFF file at `path`."""
    tokens = []
    with open(path, encoding="ascii", errors="replace") as f:
        for line in f:
            line = line.split("#", 1)[0]
            tokens.extend(line.split())
    if not tokens or not tokens[0].endswith("OFF"):
        raise ValueError(f"{path}: not an OFF file (no OFF header)")
    if tokens[0] != "OFF":
        raise ValueError(f"{path}: only plain 3D OFF files are read, not {tokens[0]}")
    pos = 1
    try:
        nv, nf = int(tokens[pos]), int(tokens[pos + 1])
    except (IndexError, ValueError):
        raise ValueError(f"{path}: expected the vertex and face counts after OFF") from None
    pos += 3  # the edge count, ignored
    vertices = []
    for i in range(nv):
        try:
            vertices.append(tuple(float(t) for t in tokens[pos:pos + 3]))
        except ValueError:
            raise ValueError(f"{path}: vertex {i} is not three numbers") from None
        if len(vertices[-1]) != 3:
            raise ValueError(f"{path}: the file ends in vertex {i}")
        pos += 3
    triangles = []
    for i in range(nf):
        try:
            size = int(tokens[pos])
            ids = [int(t) for t in tokens[pos + 1:pos + 1 + size]]
        except (IndexError, ValueError):
            raise ValueError(f"{path}: face {i} is malformed") from None
        if len(ids) != size or any(v < 0 or v >= nv for v in ids):
            raise ValueError(f"{path}: face {i} has a vertex index out of range")
        pos += 1 + size
        for j in range(1, size - 1):
            triangles.append((ids[0], ids[j], ids[j + 1]))
    return vertices, triangles


def view_transform(vertices, azimuth, elevation, up):
    """Vertices in view coordinates (x right, y up, z towards the viewer)."""
    # Put the up axis last: (a, b, up).
    order = {"x": (1, 2, 0), "y": (2, 0, 1), "z": (0, 1, 2)}[up]
    center = [(min(v[c] for v in vertices) + max(v[c] for v in vertices)) / 2 for c in range(3)]
    ca, sa = math.cos(math.radians(azimuth)), math.sin(math.radians(azimuth))
    ce, se = math.cos(math.radians(elevation)), math.sin(math.radians(elevation))
    out = []
    for v in vertices:
        a, b, h = (v[order[0]] - center[order[0]], v[order[1]] - center[order[1]], v[order[2]] - center[order[2]])
        # Turn about the up axis; the viewer stands on the -b side.
        x, y = ca * a - sa * b, sa * a + ca * b
        # Raise the viewer by the elevation: what is far (+y) moves up the screen.
        screen_y = se * y + ce * h
        depth = se * h - ce * y
        out.append((x, screen_y, depth))
    return out


def boundary_edges(triangles):
    """The edges that belong to exactly one triangle."""
    count = {}
    for t in triangles:
        for a, b in ((t[0], t[1]), (t[1], t[2]), (t[0], t[2])):
            e = (min(a, b), max(a, b))
            count[e] = count.get(e, 0) + 1
    return sorted(e for e, c in count.items() if c == 1)


def render(vertices, triangles, width, color, boundary=None, margin=0.03):
    xs = [v[0] for v in vertices]
    ys = [v[1] for v in vertices]
    span_x, span_y = max(xs) - min(xs), max(ys) - min(ys)
    inner = width * (1 - 2 * margin)
    scale = inner / max(span_x, 1e-300)
    if span_y * scale > 2 * width:  # a tall view: fit the height to twice the width
        scale = 2 * width * (1 - 2 * margin) / span_y
    pad = width * margin
    height = int(math.ceil(span_y * scale + 2 * pad))
    x0, y1 = min(xs), max(ys)

    def screen(v):
        return ((v[0] - x0) * scale + pad + (inner - span_x * scale) / 2, (y1 - v[1]) * scale + pad)

    light = (-0.35, 0.5, 0.8)  # from the upper left, in front
    norm = math.sqrt(sum(c * c for c in light))
    light = tuple(c / norm for c in light)
    base = tuple(int(color[i:i + 2], 16) for i in (0, 2, 4))
    shaded = []
    for t in triangles:
        p, q, r = (vertices[i] for i in t)
        u = (q[0] - p[0], q[1] - p[1], q[2] - p[2])
        w = (r[0] - p[0], r[1] - p[1], r[2] - p[2])
        nx, ny, nz = u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]
        length = math.sqrt(nx * nx + ny * ny + nz * nz)
        if length == 0:
            continue  # degenerate triangle
        if nz < 0:  # two-sided: the side facing the viewer
            nx, ny, nz = -nx, -ny, -nz
        lambert = max(0.0, (nx * light[0] + ny * light[1] + nz * light[2]) / length)
        shade = 0.3 + 0.7 * lambert
        fill = "#%02x%02x%02x" % tuple(min(255, int(round(c * shade))) for c in base)
        depth = (p[2] + q[2] + r[2]) / 3
        shaded.append((depth, t, fill))
    if boundary:
        # Slightly in front of the triangles they bound, so that these do not hide them.
        diameter = max(span_x, span_y)
        for e in boundary_edges(triangles):
            shaded.append(((vertices[e[0]][2] + vertices[e[1]][2]) / 2 + 0.002 * diameter, e, "#" + boundary))
    shaded.sort(key=lambda s: s[0])  # farthest first

    def fmt(c):
        s = "%.1f" % c
        return s[:-2] if s.endswith(".0") else s

    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
        f'viewBox="0 0 {width} {height}">',
        '<g stroke-width="0.5" stroke-linejoin="round">',
    ]
    for _, t, fill in shaded:
        pts = [screen(vertices[i]) for i in t]
        d = "M" + "L".join(fmt(x) + " " + fmt(y) for x, y in pts)
        if len(t) == 2:
            lines.append(f'<path fill="none" stroke="{fill}" stroke-width="2.5" stroke-linecap="round" d="{d}"/>')
        else:
            lines.append(f'<path fill="{fill}" stroke="{fill}" d="{d}z"/>')
    lines.append("</g>")
    lines.append("</svg>")
    return "\n".join(lines) + "\n"


def main(argv):
    parser = argparse.ArgumentParser(description="Renders a triangulated OFF surface as a flat-shaded SVG.")
    parser.add_argument("input", help="OFF file with triangles")
    parser.add_argument("output", help="SVG file to write")
    parser.add_argument("--azimuth", type=float, default=30.0, help="turn about the up axis, in degrees (default 30)")
    parser.add_argument("--elevation", type=float, default=35.0,
                        help="angle of the view above the horizontal plane, in degrees (default 35)")
    parser.add_argument("--width", type=int, default=480, help="width of the picture in pixels (default 480)")
    parser.add_argument("--color", default="4f8fd0", help="base color as RRGGBB (default 4f8fd0)")
    parser.add_argument("--up", choices=("x", "y", "z"), default="z", help="the vertical axis of the model (default z)")
    parser.add_argument("--boundary", help="draw the boundary edges (in one triangle) in this color, RRGGBB")
    args = parser.parse_args(argv)

    def hex_color(option, value):
        c = value.lstrip("#")
        if len(c) != 6 or any(x not in "0123456789abcdefABCDEF" for x in c):
            parser.error(f"--{option} must be RRGGBB, got '{value}'")
        return c

    color = hex_color("color", args.color)
    boundary = hex_color("boundary", args.boundary) if args.boundary is not None else None
    if args.width < 16:
        parser.error("--width must be at least 16")
    try:
        vertices, triangles = read_off(args.input)
    except (OSError, ValueError) as e:
        print(f"render_surface_svg.py: error: {e}", file=sys.stderr)
        return 1
    if not triangles:
        print(f"render_surface_svg.py: error: {args.input} has no triangles", file=sys.stderr)
        return 1
    svg = render(view_transform(vertices, args.azimuth, args.elevation, args.up), triangles, args.width, color, boundary)
    try:
        with open(args.output, "w", encoding="utf-8") as f:
            f.write(svg)
    except OSError as e:
        print(f"render_surface_svg.py: error: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
