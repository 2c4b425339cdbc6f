#!/usr/bin/python3
# SPDX-License-Identifier: LGPL-2.1-or-later
# SPDX-FileCopyrightText: 2026 the regolith authors
"""The 3D oblique impact (parameter_files/impact_oblique_3d.prm) in its plane
of incidence y = 0 (the symmetry wall): the regolith's porosity change
phi - phi0, the steel's volume fraction 1/2 contour and the velocity, at
the output times nearest the requested ones, one panel per time; read from
the output points on y = 0 (VTU, any degree, any number of ranks).

  /usr/bin/python3 scripts/plot_impact_3d.py RUN_DIR PHI0 OUT.png [TIME_MS ...]
"""
import glob
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import vtu_fields  # noqa: E402
from plot_impact_rz import nearest  # noqa: E402

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import TwoSlopeNorm  # noqa: E402
from matplotlib.tri import Triangulation  # noqa: E402
import xml.etree.ElementTree as ElementTree  # noqa: E402


def plane_points(directory, step, plane=0.0):
    """Points with y = plane of all pieces of @p step, and their fields."""
    files = sorted(glob.glob(os.path.join(directory,
                                          "solution_%04d.*.vtu" % step)))
    xs, zs, fields = [], [], {}
    for file in files:
        piece = ElementTree.parse(file).getroot().find("UnstructuredGrid/Piece")
        points = vtu_fields._decode(piece.find("Points/DataArray"))
        on = np.abs(points[:, 1] - plane) < 1e-9
        xs.append(points[on, 0])
        zs.append(points[on, 2])
        for a in piece.find("PointData"):
            fields.setdefault(a.get("Name"), []).append(
                vtu_fields._decode(a).astype(float)[on])
    x, z = np.concatenate(xs), np.concatenate(zs)
    # Points shared by neighbouring cells repeat: keep one of each.
    _, unique = np.unique(np.round(np.stack([x, z], 1), 9), axis=0,
                          return_index=True)
    return x[unique], z[unique], {n: np.concatenate(v)[unique]
                                  for n, v in fields.items()}


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    directory, phi0, out = sys.argv[1], float(sys.argv[2]), sys.argv[3]
    times = [float(t) for t in sys.argv[4:]] or [1.0, 2.0]
    fig, axes = plt.subplots(1, len(times), figsize=(5.6 * len(times), 4.6),
                             squeeze=False)
    for column, t_ms in enumerate(times):
        ax = axes[0][column]
        ax.set_facecolor("0.8")
        step, time = nearest(directory, t_ms)
        x, z, fields = plane_points(directory, step)
        tri = Triangulation(x, z)
        regolith = fields["volume_fraction_regolith"]
        inside = Triangulation(x, z, tri.triangles,
                               mask=regolith[tri.triangles].mean(axis=1) < 0.5)
        image = ax.tripcolor(inside, fields["porosity_regolith"] - phi0,
                             shading="gouraud", cmap="RdBu_r",
                             norm=TwoSlopeNorm(0.0, -0.4, 0.3))
        ax.tricontour(tri, fields["volume_fraction_steel"], levels=[0.5],
                      colors="k", linewidths=0.8)
        u = fields["velocity"]
        pick = np.arange(0, len(x), max(1, len(x) // 400))
        ax.quiver(x[pick], z[pick], u[pick, 0], u[pick, 2], color="w",
                  width=0.002, scale=4e4)
        ax.set_aspect("equal")
        ax.set_xlim(-8, 8)
        ax.set_ylim(-10, 4)
        ax.set_xlabel("x (m)")
        ax.set_ylabel("z (m)")
        ax.set_title("t = %.2f ms" % (time * 1e3), fontsize=9)
        fig.colorbar(image, ax=ax, label="porosity change phi - phi0",
                     shrink=0.8)
    fig.suptitle("10 t steel sphere at 5 km/s, 45 degrees, into CI/CM "
                 "regolith (phi0 = %.2g, breakage model, 3D), plane y = 0\n"
                 "blue: compacted, red: bulked; grey: steel, gas, voids; black: steel "
                 "fraction 1/2; arrows: "
                 "velocity" % phi0, fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print("wrote", out)


if __name__ == "__main__":
    main()
