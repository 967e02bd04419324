#!/usr/bin/env python3
"""Writes the non-convex meshes of experiments/3d/objects/ (mm), wound outward:
torus.obj, a ring of major radius 30 and minor radius 12 (48 x 24 quads, split), and
l_block.obj, an L-shaped block: the L (0,0) (60,0) (60,20) (20,20) (20,50) (0,50) extruded
30 along z, each face one or two triangles (use [object] points to subdivide it); and
mug.obj, a cup of outer radius 60, wall and bottom 5 thick, 80 high (its profile revolved in
64 steps), with a handle: a torus of major radius 20 and minor radius 6 in the x-z plane,
centred 83 from the axis, that overlaps the wall (two closed parts; the solid is their
union)."""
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


def revolve(profile, around):
    """The closed surface of revolution about z of a profile [(r, z)] that starts and ends on
    the axis (r = 0): a fan at each pole, quads (split) between the rings."""
    rings = profile[1:-1]
    vertices = [(0.0, 0.0, profile[0][1])]
    for r, z in rings:
        for i in range(around):
            u = 2 * math.pi * i / around
            vertices.append((r * math.cos(u), r * math.sin(u), z))
    vertices.append((0.0, 0.0, profile[-1][1]))
    ring = lambda k, i: 1 + k * around + (i % around)
    last = len(vertices) - 1
    faces = [(0, ring(0, i + 1), ring(0, i)) for i in range(around)]
    for k in range(len(rings) - 1):
        for i in range(around):
            a, b, c, d = ring(k, i), ring(k, i + 1), ring(k + 1, i + 1), ring(k + 1, i)
            faces += [(a, b, c), (a, c, d)]
    faces += [(last, ring(len(rings) - 1, i), ring(len(rings) - 1, i + 1)) for i in range(around)]
    return vertices, faces


def mug(outer=60.0, wall=5.0, height=80.0, step=5.0):
    inner = outer - wall
    profile = [(0.0, 0.0)] + [(r, 0.0) for r in (20.0, 40.0, outer)]
    profile += [(outer, z) for z in frange(step, height, step)] + [(outer, height), (inner, height)]
    profile += [(inner, z) for z in frange(height - step, wall, -step)] + [(inner, wall)]
    profile += [(r, wall) for r in (35.0, 15.0)] + [(0.0, wall)]
    vertices, faces = revolve(profile, 64)
    faces = outward(vertices, faces)
    handle_vertices, handle_faces = torus(20.0, 6.0, 32, 16)
    # The ring in the x-z plane, centred at x = 83, z = 40: it enters the wall (x < 60) by 3.
    moved = [(x + 83.0, z, y + 40.0) for x, y, z in handle_vertices]
    offset = len(vertices)
    return vertices + moved, faces + [(a + offset, b + offset, c + offset) for a, b, c in outward(moved, handle_faces)]


def frange(start, stop, step):
    values, v = [], start
    while (step > 0 and v < stop - 1e-9) or (step < 0 and v > stop + 1e-9):
        values.append(v)
        v += step
    return values


v, f = torus()
write("torus.obj", v, outward(v, f), "a torus, major radius 30 mm, minor radius 12 mm")
v, f = l_block()
write("l_block.obj", v, outward(v, f), "an L-shaped block 60 x 50 x 30 mm, arms 20 mm thick")
v, f = mug()
write("mug.obj", v, f, "a mug: a cup of outer radius 60 mm, wall 5, 80 high, and a ring handle overlapping it")
