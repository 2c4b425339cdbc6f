#!/usr/bin/python3
"""Water-air shock tube (parameter_files/water_air_shock_tube.prm) against
its exact solution: density, velocity, pressure and the water volume
fraction of the last line probe, and the L1 errors of density and
pressure. The exact solution: a water rarefaction (stiffened gas, gamma
4.4, pi 6e8 Pa: p + pi behaves as an ideal gas), the contact and an air
shock, with the star state p* = 1.41905e7 Pa, u* = 482.610 m/s of
PHYSICS_NOTES section 8.
Usage: scripts/plot_water_air.py [results/water_air_shock_tube] [out.png]
"""
import glob
import os
import sys

import numpy as np

directory = sys.argv[1] if len(sys.argv) > 1 else "results/water_air_shock_tube"
figure = sys.argv[2] if len(sys.argv) > 2 else "doc/figures/water_air_shock_tube.png"

g_w, pi_w, rho_w, p_w = 4.4, 6e8, 1000.0, 1e9
g_a, rho_a, p_a = 1.4, 50.0, 1e5
p_star, u_star, x0, t = 1.41905e7, 482.610, 0.7, 240e-6


def exact(x):
    c_w = np.sqrt(g_w * (p_w + pi_w) / rho_w)
    rho_sw = rho_w * ((p_star + pi_w) / (p_w + pi_w)) ** (1.0 / g_w)
    c_sw = np.sqrt(g_w * (p_star + pi_w) / rho_sw)
    ratio = (p_star / p_a + (g_a - 1) / (g_a + 1)) / (
        (g_a - 1) / (g_a + 1) * p_star / p_a + 1)
    rho_sa = rho_a * ratio
    s_shock = u_star * rho_sa / (rho_sa - rho_a)
    xi = (x - x0) / t
    rho, u, p, alpha = (np.empty_like(x) for _ in range(4))
    for i, v in enumerate(xi):
        if v < -c_w:
            rho[i], u[i], p[i], alpha[i] = rho_w, 0.0, p_w, 1.0
        elif v < u_star - c_sw:
            c = 2.0 / (g_w + 1) * (c_w - v * (g_w - 1) / 2.0)
            u[i] = 2.0 / (g_w + 1) * (c_w + v)
            rho[i] = rho_w * (c / c_w) ** (2.0 / (g_w - 1))
            p[i] = (p_w + pi_w) * (rho[i] / rho_w) ** g_w - pi_w
            alpha[i] = 1.0
        elif v < u_star:
            rho[i], u[i], p[i], alpha[i] = rho_sw, u_star, p_star, 1.0
        elif v < s_shock:
            rho[i], u[i], p[i], alpha[i] = rho_sa, u_star, p_star, 0.0
        else:
            rho[i], u[i], p[i], alpha[i] = rho_a, 0.0, p_a, 0.0
    return rho, u, p, alpha


files = sorted(glob.glob(os.path.join(directory, "line_probe_*.csv")))
if not files:
    sys.exit("no line probe in " + directory + "; run "
             "build/regolith parameter_files/water_air_shock_tube.prm first")
data = np.genfromtxt(files[-1], delimiter=",", names=True)
x = data["x"]
rho, u, p, alpha = exact(x)
dx = x[1] - x[0]
print("L1 error density %.4g kg/m^2, pressure %.4g Pa m"
      % (np.sum(np.abs(data["density"] - rho)) * dx,
         np.sum(np.abs(data["pressure"] - p)) * dx))

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

fig, axes = plt.subplots(2, 2, figsize=(10, 7), sharex=True)
panels = [("density", rho, "density [kg/m$^3$]", False),
          ("velocity_x", u, "velocity [m/s]", False),
          ("pressure", p, "pressure [Pa]", True),
          ("volume_fraction_water", alpha, "water volume fraction", False)]
for ax, (name, reference, label, log) in zip(axes.flat, panels):
    ax.plot(x, reference, "k-", lw=1, label="exact")
    ax.plot(x, data[name], "r.", ms=2, label="regolith DG")
    ax.set_ylabel(label)
    if log:
        ax.set_yscale("log")
    ax.grid(alpha=0.3)
axes[0, 0].legend()
for ax in axes[1]:
    ax.set_xlabel("x [m]")
fig.suptitle("Water-air shock tube, t = 240 us, 400 cells, degree 1")
fig.tight_layout()
fig.savefig(figure, dpi=120)
print("wrote", figure)
