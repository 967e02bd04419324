#!/usr/bin/env python3
"""Writes the non-convex meshes of experiments/3d/objects/ (mm), wound outward:
torus.obj, a ring of major radius 30 and minor radius 12 (48 x 24 quads, split), and
l_block.obj, an L-shaped block: the L (0,0) (60,0) (60,20) (20,20) (20,50) (0,50) extruded
30 along z, each face one or two triangles (use [object] points to subdivide it)."""
import math
import os

here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "experiments", "3d", "objects")


def write(name, vertices, faces, comment):
    with open(os.path.join(here, name), "w") as out:
        out.write("# " + comment + " (scripts/make-3d-objects.py)\n")
        for v in vertices:
            out.write("v %.6f %.6f %.6f\n" % v)
        for f in faces:
            out.write("f %d %d %d\n" % tuple(k + 1 for k in f))


def torus(major=30.0, minor=12.0, around=48, tube=24):
    index = lambda i, j: (i % around) * tube + (j % tube)
    vertices = []
    for i in range(around):
        u = 2 * math.pi * i / around
        for j in range(tube):
            v = 2 * math.pi * j / tube
            vertices.append(((major + minor * math.cos(v)) * math.cos(u), (major + minor * math.cos(v)) * math.sin(u),
                             minor * math.sin(v)))
    faces = []
    for i in range(around):
        for j in range(tube):
            a, b, c, d = index(i, j), index(i + 1, j), index(i + 1, j + 1), index(i, j + 1)
            faces += [(a, b, c), (a, c, d)]
    return vertices, faces


def l_block(depth=30.0):
    ring = [(0, 0), (60, 0), (60, 20), (20, 20), (20, 50), (0, 50), (0, 20)]  # counter-clockwise
    n = len(ring)
    vertices = [(x, y, 0.0) for x, y in ring] + [(x, y, depth) for x, y in ring]
    cap = [(0, 1, 2), (0, 2, 3), (0, 3, 6), (6, 3, 4), (6, 4, 5)]  # counter-clockwise seen from +z
    faces = [(a, c, b) for a, b, c in cap] + [(a + n, b + n, c + n) for a, b, c in cap]
    for i in range(n):
        j = (i + 1) % n
        faces += [(i, j, j + n), (i, j + n, i + n)]  # the side of edge i -> j faces right of it: out
    return vertices, faces


def outward(vertices, faces):
    volume = sum(
        vertices[a][0] * (vertices[b][1] * vertices[c][2] - vertices[b][2] * vertices[c][1])
        - vertices[a][1] * (vertices[b][0] * vertices[c][2] - vertices[b][2] * vertices[c][0])
        + vertices[a][2] * (vertices[b][0] * vertices[c][1] - vertices[b][1] * vertices[c][0])
        for a, b, c in faces)
    return faces if volume > 0 else [(a, c, b) for a, b, c in faces]


v, f = torus()
write("torus.obj", v, outward(v, f), "a torus, major radius 30 mm, minor radius 12 mm")
v, f = l_block()
write("l_block.obj", v, outward(v, f), "an L-shaped block 60 x 50 x 30 mm, arms 20 mm thick")
