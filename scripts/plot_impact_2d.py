#!/usr/bin/python3
"""Steel impactor into a CI/CM half-space (parameter_files/
steel_sphere_impact_2d.prm): snapshots of the density (log scale) with the
steel and regolith volume fraction 1/2 contours, and from the axis line
probes (x = 0) the depth of the steel's leading edge and of the shock in
the regolith against time, and the largest pressure on the axis.
Usage: scripts/plot_impact_2d.py [results/steel_sphere_impact_2d] [out.png]
"""
import glob
import re
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from vtu_fields import read_step  # noqa: E402

directory = sys.argv[1] if len(sys.argv) > 1 else "results/steel_sphere_impact_2d"
figure = sys.argv[2] if len(sys.argv) > 2 else "doc/figures/steel_sphere_impact_2d.png"
probes = [np.genfromtxt(f, delimiter=",", names=True)
          for f in sorted(glob.glob(os.path.join(directory, "line_probe_*.csv")))]
if len(probes) < 2:
    sys.exit("run the prm first: " + directory)
# The output times, one per line probe: solution.pvd's time steps.
pvd = open(os.path.join(directory, "solution.pvd")).read()
times = np.array([float(t) for t in re.findall(r'timestep="([^"]+)"', pvd)])
times = np.unique(times)[:len(probes)]
probes = probes[:len(times)]
y = probes[0]["y"]
steel_tip, shock, p_max = [], [], []
for p in probes:
    steel = np.where(p["volume_fraction_steel"] > 0.5)[0]
    steel_tip.append(y[steel].min() if len(steel) else np.nan)
    # The shock in the regolith: the deepest point whose pressure is above
    # 1e7 Pa (the ambient 1e5 Pa elsewhere).
    loaded = np.where((p["pressure"] > 1e7) & (y < 0))[0]
    shock.append(y[loaded].min() if len(loaded) else np.nan)
    p_max.append(p["pressure"].max())
for t, tip, s, pm in zip(times, steel_tip, shock, p_max):
    print("t = %6.0f us: steel tip y = %7.3f m, regolith shock y = %7.3f m, "
          "max axis pressure %.3e Pa" % (t * 1e6, tip, s, pm))

import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

steps = sorted(int(os.path.basename(f)[9:13])
               for f in glob.glob(os.path.join(directory, "solution_*.0.vtu")))
chosen = [s for s in steps if s > 0]
chosen = chosen[::max(1, len(chosen) // 3)][:3] + [steps[-1]]
fig, axes = plt.subplots(1, len(chosen) + 1, figsize=(4 * (len(chosen) + 1), 4.2))
for ax, step in zip(axes, chosen):
    tri, fields, time = read_step(directory, step)
    image = ax.tripcolor(tri, np.log10(np.maximum(fields["density"], 1e-3)),
                         shading="gouraud", cmap="viridis", vmin=-3, vmax=4.3)
    for name, colour in (("steel", "w"), ("regolith", "tab:orange")):
        ax.tricontour(tri, fields["volume_fraction_" + name], levels=[0.5],
                      colors=colour, linewidths=0.8)
    ax.set_aspect("equal")
    ax.set_xlim(-6, 6)
    ax.set_ylim(-8, 3)
    ax.set_title("t = %.2f ms" % (time * 1e3), fontsize=9)
fig.colorbar(image, ax=axes[len(chosen) - 1], label="log10 density [kg/m^3]",
             shrink=0.8)
ax = axes[-1]
ax.plot(times * 1e3, steel_tip, "o-", label="steel leading edge")
ax.plot(times * 1e3, shock, "s-", label="regolith shock (p > 1e7 Pa)")
ax.set_xlabel("t [ms]")
ax.set_ylabel("y on the axis [m]")
ax.legend(fontsize=8)
fig.suptitle("10 t steel impactor (2D planar), 5 km/s into CI/CM Tillotson: "
             "log density, steel (white) and regolith (orange) fraction 1/2",
             fontsize=9)
fig.tight_layout()
fig.savefig(figure, dpi=110)
print("wrote", figure)

# The budget from statistics.csv: total energy (it falls by what leaves
# through the outflow boundaries and at the energy ceilings), the steel's
# mass and volume (no steel leaves the box), the regolith's volume.
stats = np.genfromtxt(os.path.join(directory, "statistics.csv"), delimiter=",",
                      names=True)
fig, axes = plt.subplots(1, 3, figsize=(12, 3.4))
axes[0].plot(stats["time"] * 1e3, stats["energy"] / stats["energy"][0])
axes[0].set_ylabel("total energy / initial")
axes[1].plot(stats["time"] * 1e3, stats["mass_steel"] / stats["mass_steel"][0],
             label="steel mass")
axes[1].plot(stats["time"] * 1e3,
             stats["volume_steel"] / stats["volume_steel"][0],
             label="steel volume")
axes[1].set_ylabel("/ initial")
axes[1].legend(fontsize=8)
axes[2].plot(stats["time"] * 1e3, stats["volume_regolith"] -
             stats["volume_regolith"][0])
axes[2].set_ylabel("regolith volume change [m^2]")
for ax in axes:
    ax.set_xlabel("t [ms]")
fig.tight_layout()
budget = figure.replace(".png", "_budget.png")
fig.savefig(budget, dpi=110)
print("wrote", budget)
for row in (0, len(stats) // 2, len(stats) - 1):
    print("t = %.3e s: energy %.6f of the initial, steel mass %.9f, steel "
          "volume %.4f, regolith volume change %.4f m^2"
          % (stats["time"][row], stats["energy"][row] / stats["energy"][0],
             stats["mass_steel"][row] / stats["mass_steel"][0],
             stats["volume_steel"][row] / stats["volume_steel"][0],
             stats["volume_regolith"][row] - stats["volume_regolith"][0]))
