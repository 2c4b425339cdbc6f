#!/usr/bin/python3
"""Writes the shape models of meshes/ (Wavefront OBJ, metres):

- sphere.obj: unit sphere, an icosahedron subdivided 4 times and pushed
  to the sphere (2562 vertices, 5120 triangles; enclosed volume 0.3 %
  below 4 pi / 3).
- bennu_like.obj: a top-shaped body with the size of (101955) Bennu
  (equatorial radius 282.5 m, polar radius 254 m; Lauretta et al. 2019,
  Nature 568:55) and an equatorial ridge, r(lat) = 1 / (|cos lat / a|^n +
  |sin lat / c|^n)^(1/n) with n = 1.5, plus a deterministic 2 % relief.
  It is NOT Bennu's shape model: that one (OSIRIS-REx, Barnouin et al.
  2019) can be read the same way once downloaded.
Usage: scripts/make_shape_models.py [directory]   (default meshes/)
"""
import math
import os
import sys


def icosphere(levels):
    t = (1.0 + math.sqrt(5.0)) / 2.0
    vertices = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0),
                (0, -1, t), (0, 1, t), (0, -1, -t), (0, 1, -t),
                (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    vertices = [normalized(v) for v in vertices]
    faces = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11),
             (1, 5, 9), (5, 11, 4), (11, 10, 2), (10, 7, 6), (7, 1, 8),
             (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9),
             (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    for _ in range(levels):
        middle = {}

        def midpoint(a, b):
            key = (min(a, b), max(a, b))
            if key not in middle:
                va, vb = vertices[a], vertices[b]
                vertices.append(normalized(tuple((x + y) / 2
                                                 for x, y in zip(va, vb))))
                middle[key] = len(vertices) - 1
            return middle[key]

        refined = []
        for a, b, c in faces:
            ab, bc, ca = midpoint(a, b), midpoint(b, c), midpoint(c, a)
            refined += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        faces = refined
    return vertices, faces


def normalized(v):
    n = math.sqrt(sum(x * x for x in v))
    return tuple(x / n for x in v)


def write(path, vertices, faces, comment):
    with open(path, "w") as out:
        out.write("# " + comment + "\n")
        for v in vertices:
            out.write("v %.9g %.9g %.9g\n" % v)
        for a, b, c in faces:
            out.write("f %d %d %d\n" % (a + 1, b + 1, c + 1))


def top_radius(v):
    x, y, z = v
    lat = math.asin(max(-1.0, min(1.0, z)))
    lon = math.atan2(y, x)
    a, c, n = 282.5, 254.0, 1.5
    r = 1.0 / ((abs(math.cos(lat)) / a) ** n + (abs(math.sin(lat)) / c) ** n) ** (1.0 / n)
    relief = 0.02 * (0.5 * math.sin(3 * lon + 1.0) * math.cos(lat)
                     + 0.3 * math.sin(5 * lon - 2 * lat + 0.5)
                     + 0.2 * math.cos(7 * lon + 3 * lat))
    return r * (1.0 + relief)


directory = sys.argv[1] if len(sys.argv) > 1 else "meshes"
os.makedirs(directory, exist_ok=True)
vertices, faces = icosphere(4)
write(os.path.join(directory, "sphere.obj"), vertices, faces,
      "unit sphere: icosahedron subdivided 4 times (scripts/make_shape_models.py)")
write(os.path.join(directory, "bennu_like.obj"),
      [tuple(top_radius(v) * x for x in v) for v in vertices], faces,
      "Bennu-sized top shape, metres; not the OSIRIS-REx model "
      "(scripts/make_shape_models.py)")
print("wrote", os.path.join(directory, "sphere.obj"), "and bennu_like.obj,",
      len(vertices), "vertices,", len(faces), "triangles each")
