#!/usr/bin/python3
"""The porous impact (parameter_files/porous_impact_2d.prm): maps of the
regolith's porosity change (phi - phi0, the quantity of the paper's Figure
3) and breakage B at four output times, with the steel's volume fraction
1/2 contour, and from statistics.csv the compacted and damaged volumes, the
energies and the energy balance.
Usage: scripts/plot_porous_impact_2d.py [results/porous_impact_2d]
                                        [doc/figures/porous_impact_2d.png]
"""
import glob
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from vtu_fields import read_step  # noqa: E402

directory = sys.argv[1] if len(sys.argv) > 1 else "results/porous_impact_2d"
figure = sys.argv[2] if len(sys.argv) > 2 else "doc/figures/porous_impact_2d.png"
phi0 = 0.4  # Table 2 default of the breakage model, as in the prm
steps = sorted(int(os.path.basename(f)[9:13])
               for f in glob.glob(os.path.join(directory, "solution_*.0.vtu")))
if len(steps) < 2:
    sys.exit("run the prm first: " + directory)

import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.tri import Triangulation  # noqa: E402

chosen = [s for s in steps if s > 0]
chosen = (chosen[::max(1, len(chosen) // 3)][:3] + [steps[-1]])[-4:]
fig, axes = plt.subplots(2, len(chosen), figsize=(3.6 * len(chosen), 7.4),
                         squeeze=False)
for column, step in enumerate(chosen):
    tri, fields, time = read_step(directory, step)
    # Only the triangles in the regolith (fraction > 1/2) are coloured: the
    # steel, the gas and the ejecta's voids stay grey.
    regolith = fields["volume_fraction_regolith"]
    inside = Triangulation(tri.x, tri.y, tri.triangles,
                           mask=regolith[tri.triangles].mean(axis=1) < 0.5)
    for row, (values, label, cmap, limits) in enumerate(
            ((fields["porosity_regolith"] - phi0, "porosity change phi - phi0",
              "viridis", (-phi0, 0.)),
             (fields["breakage_regolith"], "breakage B", "magma", (0., 1.)))):
        ax = axes[row][column]
        ax.set_facecolor("0.8")
        image = ax.tripcolor(inside, values, shading="gouraud", cmap=cmap,
                             vmin=limits[0], vmax=limits[1])
        ax.tricontour(tri, fields["volume_fraction_steel"], levels=[0.5],
                      colors="r", linewidths=0.8)
        ax.set_aspect("equal")
        ax.set_xlim(-8, 8)
        ax.set_ylim(-10, 4)
        ax.set_title("t = %.2f ms" % (time * 1e3), fontsize=9)
        if column == len(chosen) - 1:
            fig.colorbar(image, ax=ax, label=label, shrink=0.8)
fig.suptitle("10 t steel (2D planar) at 5 km/s into porous CI/CM regolith "
             "(breakage model, phi0 = 0.4, 1260 kg/m^3): porosity change and "
             "breakage in the regolith (fraction > 1/2; grey: steel, gas, "
             "voids); steel fraction 1/2 in red",
             fontsize=9)
fig.tight_layout()
fig.savefig(figure, dpi=110)
print("wrote", figure)

stats = np.genfromtxt(os.path.join(directory, "statistics.csv"), delimiter=",",
                      names=True)
t = stats["time"] * 1e3
fig, axes = plt.subplots(1, 3, figsize=(13, 3.6))
axes[0].plot(t, stats["compacted_volume_regolith"],
             label="compacted (phi0 - phi > 0.01)")
axes[0].plot(t, stats["damaged_volume_regolith"], label="damaged (B > 0.1)")
axes[0].set_ylabel("regolith area [m^2]")
axes[0].legend(fontsize=8)
for name, label in (("kinetic_energy", "kinetic"),
                    ("internal_energy", "internal"),
                    ("stored_elastic_energy", "stored elastic"),
                    ("energy", "total")):
    axes[1].plot(t, stats[name] / stats["energy"][0], label=label)
axes[1].set_ylabel("energy / initial total")
axes[1].legend(fontsize=8)
axes[2].plot(t, stats["dissipated_energy_regolith"] / stats["energy"][0],
             label="regolith")
axes[2].plot(t, stats["dissipated_energy_steel"] / stats["energy"][0],
             label="steel")
axes[2].set_ylabel("dissipated (plastic, compaction, breakage) / initial")
axes[2].legend(fontsize=8)
for ax in axes:
    ax.set_xlabel("t [ms]")
fig.tight_layout()
budget = figure.replace(".png", "_budget.png")
fig.savefig(budget, dpi=110)
print("wrote", budget)
for row in sorted({0, len(stats) // 4, len(stats) // 2, len(stats) - 1}):
    balance = (stats["kinetic_energy"][row] + stats["internal_energy"][row] +
               stats["stored_elastic_energy"][row]) / stats["energy"][row] - 1.
    print("t = %.3e s: total energy %.6f of the initial (kinetic + internal + "
          "stored - total: %.1e of it), compacted %.2f m^2, damaged %.2f m^2, "
          "dissipated in the regolith %.3e J/m"
          % (stats["time"][row], stats["energy"][row] / stats["energy"][0],
             balance, stats["compacted_volume_regolith"][row],
             stats["damaged_volume_regolith"][row],
             stats["dissipated_energy_regolith"][row]))
