#!/usr/bin/env python3
"""Writes soccer-ball.obj: a truncated icosahedron, the lightmaterial tutor's
"soccerball" figure, built here from first principles (no downloaded file).

    python3 presets/models/make_soccer_ball.py > presets/models/soccer-ball.obj

The icosahedron's 30 edges are cut at their thirds (60 vertices); each of its
12 vertices becomes a pentagon and each of its 20 faces a hexagon. Every face
gets its own normal (`vn`, one per face), so the ball is faceted in every
shade model as the tutor draws it, and is wound counter-clockwise seen from
outside. The output is deterministic: the same script gives the same bytes,
hence the same model id (sha256 of the file). The script and its output are
glint's own work, under glint's licence.
"""
import itertools
import math
import sys

PHI = (1 + math.sqrt(5)) / 2


def sub(a, b): return tuple(x - y for x, y in zip(a, b))
def add(a, b): return tuple(x + y for x, y in zip(a, b))
def scale(a, s): return tuple(x * s for x in a)
def dot(a, b): return sum(x * y for x, y in zip(a, b))
def cross(a, b): return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
def norm(a): return scale(a, 1 / math.sqrt(dot(a, a)))


def icosahedron():
    vertices = []
    for s1, s2 in itertools.product((-1, 1), repeat=2):
        vertices += [(0, s1, s2 * PHI), (s1, s2 * PHI, 0), (s2 * PHI, 0, s1)]
    edge = 2.0
    edges = [(i, j) for i, j in itertools.combinations(range(12), 2)
             if abs(math.dist(vertices[i], vertices[j]) - edge) < 1e-9]
    faces = [f for f in itertools.combinations(range(12), 3)
             if all((min(a, b), max(a, b)) in edges for a, b in itertools.combinations(f, 2))]
    assert len(edges) == 30 and len(faces) == 20
    return vertices, edges, faces


def ccw(points, outward):
    """The points sorted counter-clockwise seen from outside along `outward`."""
    centre = scale(tuple(map(sum, zip(*points))), 1 / len(points))
    u = norm(sub(points[0], centre))
    v = cross(outward, u)
    return sorted(points, key=lambda p: math.atan2(dot(sub(p, centre), v), dot(sub(p, centre), u)))


def main(out):
    ico, edges, faces = icosahedron()
    # The point of edge (i, j) a third of the way from i.
    third = {}
    for i, j in edges:
        third[(i, j)] = add(ico[i], scale(sub(ico[j], ico[i]), 1 / 3))
        third[(j, i)] = add(ico[j], scale(sub(ico[i], ico[j]), 1 / 3))
    polygons = []
    for i in range(12):  # pentagons: the points nearest each icosahedron vertex
        polygons.append(ccw([p for (a, _), p in third.items() if a == i], norm(ico[i])))
    for face in faces:   # hexagons: both thirds of the face's three edges
        ring = [third[(a, b)] for a, b in itertools.permutations(face, 2)]
        polygons.append(ccw(ring, norm(scale(tuple(map(sum, zip(*(ico[k] for k in face)))), 1 / 3))))
    radius = math.sqrt(dot(polygons[0][0], polygons[0][0]))  # every vertex is on one sphere

    positions, index = [], {}
    key = lambda p: tuple(f"{x / radius:.6f}" for x in p)
    for polygon in polygons:
        for p in polygon:
            if key(p) not in index:
                index[key(p)] = len(positions) + 1
                positions.append(key(p))
    assert len(positions) == 60 and len(polygons) == 32

    out.write("# soccer-ball.obj: a truncated icosahedron (12 pentagons, 20 hexagons) on the unit sphere,\n"
              "# one normal per face. Written by presets/models/make_soccer_ball.py; glint's own work,\n"
              "# under glint's licence.\n")
    out.write("o soccer_ball\n")
    for p in positions:
        out.write("v " + " ".join(p) + "\n")
    for polygon in polygons:
        centre = scale(tuple(map(sum, zip(*polygon))), 1 / len(polygon))
        n = norm(cross(sub(polygon[1], polygon[0]), sub(polygon[2], polygon[0])))
        assert dot(n, centre) > 0  # counter-clockwise from outside
        out.write("vn " + " ".join(f"{x:.6f}" for x in n) + "\n")
    for f, polygon in enumerate(polygons, start=1):
        out.write("f " + " ".join(f"{index[key(p)]}//{f}" for p in polygon) + "\n")


if __name__ == "__main__":
    main(sys.stdout)
