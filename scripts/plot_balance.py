#!/usr/bin/python3
# SPDX-License-Identifier: LGPL-2.1-or-later
# SPDX-FileCopyrightText: 2026 the regolith authors
"""The discrete balances of a DG run from its statistics.csv.

Plots, relative to the initial values, the total energy, energy + the energy
removed at energy ceilings, and energy + removed + what left through the
boundary (boundary_flux_energy), and the same for the mass; the last curve
of each is the balance, which stays at round-off (doc/user_guide.md,
statistics.csv). Prints the final numbers.

  /usr/bin/python3 scripts/plot_balance.py RUN_DIR [OUT.png]
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    run = sys.argv[1]
    out = sys.argv[2] if len(sys.argv) > 2 else run + "/balance.png"
    s = read(run + "/statistics.csv")
    if "boundary_flux_energy" not in s:
        sys.exit("statistics.csv has no boundary_flux_* columns (an FV run, "
                 "or written before 2026-12-21)")
    t = [x * 1e3 for x in s["time"]]
    zero = [0.0] * len(t)
    removed = s.get("removed_energy", zero)
    e0, m0 = s["energy"][0], s["mass"][0]

    def rel(values, ref):
        return [v / ref - 1.0 for v in values]

    e = s["energy"]
    e_r = [a + b for a, b in zip(e, removed)]
    e_rb = [a + b for a, b in zip(e_r, s["boundary_flux_energy"])]
    m = s["mass"]
    m_b = [a + b for a, b in zip(m, s["boundary_flux_mass"])]

    fig, ax = plt.subplots(1, 2, figsize=(10, 3.8))
    ax[0].plot(t, rel(e, e0), label="energy")
    ax[0].plot(t, rel(e_r, e0), label="+ removed at ceilings")
    ax[0].plot(t, rel(e_rb, e0), label="+ out through the boundary")
    ax[0].set_ylabel("relative to the initial energy")
    ax[1].plot(t, rel(m, m0), label="mass")
    ax[1].plot(t, rel(m_b, m0), label="+ out through the boundary")
    ax[1].set_ylabel("relative to the initial mass")
    for a in ax:
        a.set_xlabel("time (ms)")
        a.axhline(0.0, color="0.7", lw=0.5)
        a.legend(fontsize=8)
    fig.suptitle(run)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print("energy: change %.3e, removed %.3e, out %.3e, balance %.3e"
          % (e[-1] / e0 - 1, removed[-1] / e0,
             s["boundary_flux_energy"][-1] / e0, e_rb[-1] / e0 - 1))
    print("mass: change %.3e, out %.3e, balance %.3e"
          % (m[-1] / m0 - 1, s["boundary_flux_mass"][-1] / m0,
             m_b[-1] / m0 - 1))
    print("figure:", out)


if __name__ == "__main__":
    main()
