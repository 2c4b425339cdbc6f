#!/usr/bin/python3
"""Shock-helium bubble (parameter_files/shock_helium_bubble_2d.prm): the
line probes along the axis y = 0 as an x-t diagram (pressure, and the
helium volume fraction 1/2 contour), the incident shock's speed before it
reaches the bubble against the Mach 1.22 value 1.22 * sqrt(1.4 p / rho) =
385.8 m/s, and the speeds of the bubble's upstream (right) and downstream
(left) interfaces on the axis from linear fits; and snapshots of the density and the helium fraction 1/2 from the field
output (doc/figures/shock_helium_bubble_snapshots.png).
Usage: scripts/plot_shock_bubble.py [results/shock_helium_bubble_2d] [out_xt.png]
"""
import glob
import os
import sys

import numpy as np

directory = sys.argv[1] if len(sys.argv) > 1 else "results/shock_helium_bubble_2d"
figure = sys.argv[2] if len(sys.argv) > 2 else "doc/figures/shock_helium_bubble_xt.png"
interval = 2e-5  # Output interval of the prm
files = sorted(glob.glob(os.path.join(directory, "line_probe_*.csv")))
if len(files) < 3:
    sys.exit("run the prm first: " + directory)
probes = [np.genfromtxt(f, delimiter=",", names=True) for f in files]
times = np.arange(len(probes)) * interval
x = probes[0]["x"]


def crossings(values, level):
    s = np.sign(values - level)
    idx = np.where(s[:-1] * s[1:] < 0)[0]
    return [x[i] + (level - values[i]) / (values[i + 1] - values[i]) * (x[i + 1] - x[i])
            for i in idx]


# Incident shock: where the pressure crosses the mean of the two states,
# right of the bubble (x > 0.2), before it arrives (t < 60 us).
shock = [(t, max(crossings(p["pressure"], 0.5 * (1e5 + 1.5698e5))))
         for t, p in zip(times, probes)
         if 0 < t < 6e-5 and any(c > 0.2 for c in crossings(p["pressure"], 1.28e5))]
interfaces = []
for t, p in zip(times, probes):
    c = crossings(p["volume_fraction_helium"], 0.5)
    if len(c) >= 2:
        interfaces.append((t, min(c), max(c)))
lines = []
if len(shock) >= 2:
    ts, xs = np.array(shock).T
    speed = -np.polyfit(ts, xs, 1)[0]
    lines.append("incident shock %.1f m/s (Mach 1.22: 385.8 m/s)" % speed)
if len(interfaces) >= 4:
    ti, left, right = np.array(interfaces).T
    late = ti >= 1.0e-4
    if late.sum() >= 2:
        lines.append("upstream (right) interface %.1f m/s, downstream (left) "
                     "%.1f m/s on the axis, t >= 100 us"
                     % (-np.polyfit(ti[late], right[late], 1)[0],
                        -np.polyfit(ti[late], left[late], 1)[0]))
for line in lines:
    print(line)

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

pressure = np.array([p["pressure"] for p in probes])
alpha = np.array([p["volume_fraction_helium"] for p in probes])
fig, ax = plt.subplots(figsize=(8, 5))
mesh = ax.pcolormesh(x * 1e3, times * 1e6, pressure / 1e5, shading="nearest",
                     cmap="viridis")
fig.colorbar(mesh, label="pressure [bar]")
ax.contour(x * 1e3, times * 1e6, alpha, levels=[0.5], colors="w",
           linewidths=1.5)
ax.set_xlabel("x on the axis [mm]")
ax.set_ylabel("t [us]")
ax.set_title("Shock-helium bubble, axis: pressure and helium fraction 1/2 (white)")
fig.tight_layout()
fig.savefig(figure, dpi=120)
print("wrote", figure)

# Snapshots of the field output: density (grey, log scale) and the helium
# fraction 1/2 contour, mirrored about the symmetry wall y = 0.
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from vtu_fields import read_step  # noqa: E402
from matplotlib.tri import Triangulation  # noqa: E402

steps = sorted(int(os.path.basename(f)[9:13])
               for f in glob.glob(os.path.join(directory, "solution_*.0.vtu")))
# Four snapshots from the first step past t = 0 to the last.
chosen = sorted(set(steps[1 + (len(steps) - 2) * i // 3] for i in range(4)))
fig, axes = plt.subplots(2, 2, figsize=(10, 4.6))
for ax, step in zip(np.ravel(axes), chosen):
    tri, fields, time = read_step(directory, step)
    for sign in (1, -1):
        mirrored = Triangulation(tri.x, sign * tri.y, tri.triangles)
        ax.tripcolor(mirrored, np.log10(fields["density"]), shading="gouraud",
                     cmap="gray", vmin=np.log10(0.15), vmax=np.log10(2.5))
        ax.tricontour(mirrored, fields["volume_fraction_helium"], levels=[0.5],
                      colors="tab:red", linewidths=0.8)
    ax.set_aspect("equal")
    ax.set_xlim(0.09, 0.24)
    ax.set_ylim(-0.0445, 0.0445)
    ax.set_title("t = %.0f us" % (time * 1e6), fontsize=9)
    ax.tick_params(labelsize=7)
fig.suptitle("Shock-helium bubble (Mach 1.22, moving left): log density "
             "(0.15 black to 2.5 kg/m^3 white), helium fraction 1/2 (red)",
             fontsize=9)
fig.tight_layout()
snapshots = figure.replace("_xt.png", "_snapshots.png")
fig.savefig(snapshots, dpi=130)
print("wrote", snapshots)
