#!/usr/bin/python3
# SPDX-License-Identifier: LGPL-2.1-or-later
# SPDX-FileCopyrightText: 2026 the regolith authors
"""Figures 4-5 analogues of an r-z standoff run (parameter_files/
standoff_rz.prm, doc/standoff.md) from its output directory:

  OUT_fields.png   the regolith's porosity change phi - phi0 (left, r -> -r)
                   and temperature (right) at the last field output, where
                   the regolith's volume fraction is above 1/2 (Figure 4);
  OUT_history.png  the deflection against time: the body's velocity
                   body_momentum / (regolith mass - ablated_mass), the bound
                   material's mass-weighted velocity and the velocity at
                   the first report point (the centre) along the burst
                   axis, positive away from the burst (Figure 5); and the
                   crushed and heated depths.

  /usr/bin/python3 scripts/plot_standoff.py RUN OUT [PHI0]   (PHI0: 0.4)
"""
import csv
import glob
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from vtu_fields import read_step  # noqa: E402

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import Normalize, SymLogNorm  # noqa: E402
from matplotlib.tri import Triangulation  # noqa: E402


def statistics(directory):
    with open(os.path.join(directory, "statistics.csv")) as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def fields_figure(directory, phi0, out):
    steps = sorted(int(os.path.basename(f)[9:13]) for f in
                   glob.glob(os.path.join(directory, "solution_*.0.vtu")))
    if not steps:
        sys.exit("no field output in " + directory)
    tri, fields, time = read_step(directory, steps[-1])
    # The body: regolith above half of the volume and above a quarter of
    # its initial bulk density (the vapour plume, also above half of the
    # volume, is left grey).
    regolith = fields["volume_fraction_regolith"] * (
        fields["density_regolith"] > 0.25 * fields["density_regolith"][
            np.argmax(fields["volume_fraction_regolith"])])
    initial, first, _ = read_step(directory, steps[0])
    fig, ax = plt.subplots(figsize=(9.5, 8.0))
    ax.set_facecolor("0.85")
    images = []
    # The porosity change on a symmetric log scale: the crush threshold
    # (0.01) and a full crush (0.4) both visible.
    for sign, name, cmap, norm in (
            (-1.0, "porosity_regolith", "RdBu_r",
             SymLogNorm(linthresh=1e-3, linscale=0.5, vmin=-0.4, vmax=0.4,
                        base=10)),
            (1.0, "temperature_regolith", "inferno",
             Normalize(vmin=250.0, vmax=2500.0))):
        inside = Triangulation(sign * tri.x, tri.y, tri.triangles,
                               mask=regolith[tri.triangles].mean(axis=1) < 0.5)
        values = fields[name] - (phi0 if name.startswith("porosity") else 0.)
        images.append(ax.tripcolor(inside, values, shading="gouraud",
                                   cmap=cmap, norm=norm))
    for sign in (-1.0, 1.0):
        ax.tricontour(Triangulation(sign * initial.x, initial.y,
                                    initial.triangles),
                      first["volume_fraction_regolith"], levels=[0.5],
                      colors="c", linewidths=1.2, linestyles="dashed")
    ax.axvline(0.0, color="k", lw=0.5)
    ax.set_aspect("equal")
    ax.set_xlabel("r (m): porosity change left, temperature right")
    ax.set_ylabel("z (m), the burst above on the axis")
    fig.colorbar(images[0], ax=ax, shrink=0.6, pad=0.02,
                 label="porosity change phi - phi0 (blue: crushed)")
    fig.colorbar(images[1], ax=ax, shrink=0.6, pad=0.06,
                 label="temperature (K)")
    ax.set_title("standoff burst, r-z, t = %.3g s\ngrey: gas and vapour "
                 "(regolith below 1/2 of the volume or 1/4 of its bulk "
                 "density); cyan: the initial surface" % time, fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print("wrote", out)


def history_figure(directory, out):
    s = statistics(directory)
    t = s["time"]
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(8.0, 7.5), sharex=True)
    # Negative = away from the burst in bound_velocity_z and velocity_0_z
    # (the burst is on +z); body_momentum is positive away from it.
    body = s["mass_regolith"] - s["ablated_mass"]
    top.plot(t, 1e3 * s["body_momentum"] / body, label="body: momentum / mass")
    if "bound_velocity_z" in s:
        top.plot(t, -1e3 * s["bound_velocity_z"], label="bound material")
    if "velocity_0_z" in s:
        top.plot(t, -1e3 * s["velocity_0_z"], label="report point 0 (centre)")
    # The body's mean velocity (m/s early on: the shocked layer) and the
    # bound material's and the centre's (mm/s) on one axis.
    top.set_yscale("symlog", linthresh=1.0)
    top.set_ylabel("velocity away from the burst (mm/s)")
    top.legend(fontsize=8)
    top.grid(alpha=0.3)
    bottom.plot(t, s["crushed_depth"], label="crushed (phi0 - phi > threshold)")
    bottom.plot(t, s["heated_depth"], label="heated above the solidus")
    bottom.set_ylabel("depth along the burst axis (m)")
    bottom.set_xlabel("t (s)")
    bottom.legend(fontsize=8)
    bottom.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print("wrote", out)


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    directory, out = sys.argv[1], sys.argv[2]
    phi0 = float(sys.argv[3]) if len(sys.argv) > 3 else 0.4
    fields_figure(directory, phi0, out + "_fields.png")
    history_figure(directory, out + "_history.png")


if __name__ == "__main__":
    main()
