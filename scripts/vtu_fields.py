"""Reads the 2D field output of regolith (solution_NNNN.*.vtu: deal.II's
zlib-compressed binary VTU with linear or Lagrange quadrilaterals) into a
matplotlib triangulation, with the standard library and numpy only.

    from vtu_fields import read_step
    tri, fields, time = read_step("results/case", 3)   # all pieces of step 3
    plt.tripcolor(tri, fields["density"], shading="gouraud")
"""
import base64
import glob
import os
import struct
import xml.etree.ElementTree as ElementTree
import zlib

import numpy as np
from matplotlib.tri import Triangulation

_TYPES = {"Float32": np.float32, "Float64": np.float64, "Int32": np.int32,
          "Int64": np.int64, "UInt8": np.uint8, "UInt32": np.uint32}


def _decode(array):
    """A DataArray's values (format binary, UInt32 header, zlib)."""
    dtype = _TYPES[array.get("type")]
    if array.get("format") == "ascii":
        return np.array(array.text.split(), dtype=dtype)
    text = "".join(array.text.split())
    head = base64.b64decode(text[:24])
    n_blocks = struct.unpack("<I", head[:4])[0]
    header_chars = 4 * ((4 * (3 + n_blocks) + 2) // 3)
    header = struct.unpack("<%dI" % (3 + n_blocks),
                           base64.b64decode(text[:header_chars]))
    data = base64.b64decode(text[header_chars:])
    raw, offset = b"", 0
    for size in header[3:]:
        raw += zlib.decompress(data[offset:offset + size])
        offset += size
    values = np.frombuffer(raw, dtype=dtype)
    components = int(array.get("NumberOfComponents", "1"))
    return values.reshape(-1, components) if components > 1 else values


def _lagrange_grid(degree):
    """(degree+1)^2 grid of VTK Lagrange-quadrilateral point numbers."""
    k = degree
    grid = np.zeros((k + 1, k + 1), dtype=int)  # grid[j, i]
    grid[0, 0], grid[0, k], grid[k, k], grid[k, 0] = 0, 1, 2, 3
    n = 4
    for i in range(1, k):          # edge 0: (0,0) -> (k,0)
        grid[0, i] = n; n += 1
    for j in range(1, k):          # edge 1: (k,0) -> (k,k)
        grid[j, k] = n; n += 1
    for i in range(1, k):          # edge 2: (0,k) -> (k,k)
        grid[k, i] = n; n += 1
    for j in range(1, k):          # edge 3: (0,0) -> (0,k)
        grid[j, 0] = n; n += 1
    for j in range(1, k):          # interior, i fastest
        for i in range(1, k):
            grid[j, i] = n; n += 1
    return grid


def read_piece(file):
    root = ElementTree.parse(file).getroot()
    piece = root.find("UnstructuredGrid/Piece")
    time = None
    for array in root.iter("DataArray"):
        if array.get("Name") == "TIME":
            time = float(array.text)
    points = _decode(piece.find("Points/DataArray"))[:, :2].astype(float)
    cells = {a.get("Name"): _decode(a) for a in piece.find("Cells")}
    fields = {a.get("Name"): _decode(a).astype(float)
              for a in piece.find("PointData")}
    connectivity, offsets = cells["connectivity"], cells["offsets"]
    starts = np.concatenate([[0], offsets[:-1]])
    triangles = []
    for start, end in zip(starts, offsets):
        n = end - start
        degree = int(round(np.sqrt(n))) - 1
        grid = connectivity[start:end][_lagrange_grid(degree)] \
            if n > 4 else connectivity[start:end][[[0, 1], [3, 2]]]
        for j in range(degree):
            for i in range(degree):
                a, b = grid[j, i], grid[j, i + 1]
                c, d = grid[j + 1, i + 1], grid[j + 1, i]
                triangles += [[a, b, c], [a, c, d]]
    return points, np.array(triangles), fields, time


def read_step(directory, step):
    """All pieces (ranks) of output step @p step in @p directory."""
    files = sorted(glob.glob(os.path.join(directory, "solution_%04d.*.vtu" % step)))
    if not files:
        raise FileNotFoundError("no solution_%04d.*.vtu in %s" % (step, directory))
    points, triangles, fields, time, offset = [], [], {}, None, 0
    for file in files:
        p, t, f, time = read_piece(file)
        points.append(p)
        triangles.append(t + offset)
        offset += len(p)
        for name, values in f.items():
            fields.setdefault(name, []).append(values)
    points = np.concatenate(points)
    fields = {name: np.concatenate(v) for name, v in fields.items()}
    return (Triangulation(points[:, 0], points[:, 1], np.concatenate(triangles)),
            fields, time)
