#!/usr/bin/python3
# SPDX-License-Identifier: LGPL-2.1-or-later
# SPDX-FileCopyrightText: 2026 the regolith authors
"""The paper's Figure 3 from two r-z impact runs (parameter_files/
impact_phi010.prm and impact_phi040.prm): the regolith's porosity change
phi - phi0 with phi0 = 0.1 left of the axis (mirrored, r -> -r) and
phi0 = 0.4 on the right, at the output times nearest the requested ones,
with the steel's volume fraction 1/2 contour; one panel per time.

  /usr/bin/python3 scripts/plot_impact_rz.py RUN_010 RUN_040 OUT.png \
      [TIME_MS ...]          (default: 5 10)
  /usr/bin/python3 scripts/plot_impact_rz.py --single RUN PHI0 OUT.png \
      [TIME_MS ...]          (one run, mirrored; default: its last output)
"""
import glob
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from vtu_fields import read_step  # noqa: E402

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import SymLogNorm  # noqa: E402
from matplotlib.tri import Triangulation  # noqa: E402


def output_times(directory):
    """(step, time) of the field outputs, from solution.pvd."""
    steps = sorted(int(os.path.basename(f)[9:13]) for f in
                   glob.glob(os.path.join(directory, "solution_*.0.vtu")))
    times = {}
    pvd = os.path.join(directory, "solution.pvd")
    if os.path.exists(pvd):
        for line in open(pvd):
            if "timestep=" in line and "file=" in line:
                t = float(line.split('timestep="')[1].split('"')[0])
                name = line.split('file="')[1].split('"')[0]
                times[int(name[9:13])] = t
    return [(s, times.get(s)) for s in steps]


def nearest(directory, t_ms):
    pairs = [(s, t) for s, t in output_times(directory) if t is not None]
    if not pairs:
        sys.exit("no field output in " + directory)
    return min(pairs, key=lambda p: abs(p[1] * 1e3 - t_ms))


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    if sys.argv[1] == "--single":
        if len(sys.argv) < 5:
            sys.exit(__doc__)
        phi0 = float(sys.argv[3])
        halves = ((sys.argv[2], phi0, -1.0), (sys.argv[2], phi0, 1.0))
        out = sys.argv[4]
        times = [float(x) for x in sys.argv[5:]] or [
            output_times(sys.argv[2])[-1][1] * 1e3]
        side = "phi0 = %.2g, mirrored" % phi0
    else:
        halves = ((sys.argv[1], 0.1, -1.0), (sys.argv[2], 0.4, 1.0))
        out = sys.argv[3]
        times = [float(x) for x in sys.argv[4:]] or [5.0, 10.0]
        side = "phi0 = 0.1 left, 0.4 right"
    # Row 1: the porosity change on a symmetric log scale (the 0.1-porous
    # target changes by 1e-2, the 0.4-porous one by up to 0.4); row 2: the
    # breakage B (damage).
    # The window: the narrower run's radius, at most 18 m (the 40 %
    # target's compaction front is 16 m out at 10 ms).
    window = 18.0
    for run, _, _ in halves:
        tri, _, _ = read_step(run, output_times(run)[0][0])
        window = min(window, float(tri.x.max()))
    fig, axes = plt.subplots(2, len(times),
                             figsize=(max(5.2 * len(times), 9.0), 9.6),
                             squeeze=False)
    change = SymLogNorm(linthresh=1e-3, linscale=0.5, vmin=-0.4, vmax=0.4,
                        base=10)
    for column, t_ms in enumerate(times):
        labels = []
        for row in (0, 1):
            axes[row][column].set_facecolor("0.8")
        for run, phi0, sign in halves:
            step, time = nearest(run, t_ms)
            tri, fields, _ = read_step(run, step)
            x = sign * tri.x
            regolith = fields["volume_fraction_regolith"]
            inside = Triangulation(
                x, tri.y, tri.triangles,
                mask=regolith[tri.triangles].mean(axis=1) < 0.5)
            # Compaction blue, bulking (dense packings dilate under shear
            # towards the critical-state porosity, doc/impact.md) red.
            images = [
                axes[0][column].tripcolor(
                    inside, fields["porosity_regolith"] - phi0,
                    shading="gouraud", cmap="RdBu_r", norm=change),
                axes[1][column].tripcolor(
                    inside, fields["breakage_regolith"], shading="gouraud",
                    cmap="magma_r", vmin=0.0, vmax=1.0)]
            for row in (0, 1):
                axes[row][column].tricontour(
                    Triangulation(x, tri.y, tri.triangles),
                    fields["volume_fraction_steel"], levels=[0.5],
                    colors="k", linewidths=0.8)
            label = "phi0 = %.2g: t = %.2f ms" % (phi0, time * 1e3)
            if label not in labels:
                labels.append(label)
        for row, name in ((0, "porosity change phi - phi0"),
                          (1, "breakage B")):
            ax = axes[row][column]
            ax.axvline(0.0, color="k", lw=0.5)
            ax.set_aspect("equal")
            ax.set_xlim(-window, window)
            ax.set_ylim(-window - 2.0, 4)
            ax.set_xlabel("r (m): " + side)
            ax.set_ylabel("z (m)")
            ax.set_title("; ".join(labels), fontsize=9)
            fig.colorbar(images[row], ax=ax, label=name, shrink=0.8)
    fig.suptitle("10 t steel sphere at 5 km/s into CI/CM regolith, bulk "
                 "density 1.26 g/cm^3 (breakage model, r-z)\nporosity "
                 "change (blue: compacted, red: bulked) and breakage; grey: "
                 "steel, gas, voids; black: steel fraction 1/2",
                 fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print("wrote", out)


if __name__ == "__main__":
    main()
