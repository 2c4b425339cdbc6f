#!/usr/bin/python3
# SPDX-License-Identifier: LGPL-2.1-or-later
# SPDX-FileCopyrightText: 2026 the regolith authors
"""The impact diagnostics of r-z runs side by side (statistics.csv with the
`Impact diagnostics` columns, doc/impact.md): compaction front, crater,
compacted and damaged volume, beta (target momentum without the escaping
ejecta over m v, and 1 + ejecta momentum over m v) and escaping mass
against time, and the shock's decay (the target's largest pressure on the
axis against its depth). Each run is LABEL=DIRECTORY.

  /usr/bin/python3 scripts/plot_impact_diagnostics.py OUT.png \
      "phi0 = 0.1=results/impact_phi010" "phi0 = 0.4=results/impact_phi040"
"""
import csv
import os
import sys

import numpy as np

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(directory):
    with open(os.path.join(directory, "statistics.csv")) as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    out = sys.argv[1]
    runs = [arg.rsplit("=", 1) for arg in sys.argv[2:]]
    fig, axes = plt.subplots(2, 3, figsize=(14, 7.5))
    for (label, directory), colour in zip(runs, plt.cm.tab10.colors):
        s = read(directory)
        t = s["time"] * 1e3
        a = axes[0][0]
        a.plot(t, s["compaction_front_depth"], color=colour,
               label=label + ": depth")
        a.plot(t, s["compaction_front_radius"], "--", color=colour,
               label=label + ": radius")
        a = axes[0][1]
        a.plot(t, s["crater_depth"], color=colour, label=label + ": depth")
        a.plot(t, s["crater_radius"], "--", color=colour,
               label=label + ": radius")
        a = axes[0][2]
        a.plot(t, s["compacted_volume_regolith"], color=colour,
               label=label + ": compacted")
        a.plot(t, s["damaged_volume_regolith"], "--", color=colour,
               label=label + ": damaged (B > 0.1)")
        # With the momentum carried out through the boundaries where the
        # run has it (beta_total), else in the domain.
        total = "beta_total" in s
        axes[1][0].plot(t, s["beta_total" if total else "beta"],
                        color=colour, label=label + ": beta")
        if "beta_ejecta" in s:
            axes[1][0].plot(t, s["beta_ejecta_total" if total else
                                 "beta_ejecta"], "--", color=colour,
                            label=label + ": 1 + p_ejecta / (m v)")
        axes[1][1].plot(t, s["escaping_mass"], color=colour, label=label)
        # The shock's decay: the largest pressure at each depth reached.
        depth, pressure = s["shock_depth"], s["shock_pressure"]
        order = np.argsort(depth)
        envelope = np.maximum.accumulate(pressure[order][::-1])[::-1]
        keep = depth[order] > 0
        axes[1][2].loglog(depth[order][keep], envelope[keep] / 1e9,
                          color=colour, label=label)
    titles = [("compaction front (phi0 - phi > 0.01)", "m"),
              ("crater (target fraction < 1/2)", "m"),
              ("regolith volume", "m^3"),
              ("momentum transfer", ""),
              ("target mass above z0 faster than 0.2 m/s upward", "kg"),
              ("shock decay: peak pressure on the axis", "GPa")]
    for a, (title, unit) in zip(axes.flat, titles):
        a.set_title(title, fontsize=9)
        a.set_ylabel(unit)
        a.set_xlabel("t (ms)")
        a.grid(alpha=0.3)
        a.legend(fontsize=7)
    axes[1][2].set_xlabel("depth below the surface (m)")
    fig.suptitle("10 t steel sphere at 5 km/s into CI/CM regolith (r-z, "
                 "breakage model): impact diagnostics", fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    print("wrote", out)


if __name__ == "__main__":
    main()
