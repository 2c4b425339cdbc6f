#!/usr/bin/python3
# SPDX-License-Identifier: LGPL-2.1-or-later
# SPDX-FileCopyrightText: 2026 the regolith authors
"""Shock radius of a Sedov blast from a radial line probe.

    /usr/bin/python3 scripts/sedov_shock_radius.py PROBE.csv [--center 0,0]
        [--time 1 --energy 0.311357 --density 1 --alpha 0.98407 --dim 2]

The probe must start at the blast centre. The shock radius is taken where
the density, coming in from outside, first reaches half-way between the
ambient density and the peak (the middle of the captured jump); the peak
position is printed too. With --time etc. it also prints the similarity
radius R = (E t^2/(alpha rho0))^(1/(dim+2)) and the relative difference.
alpha = 0.98407 is the cylindrical value for gamma = 1.4 (regolith computes
it in SedovBlast; Kamm & Timmes 2007 give 0.9840).
"""
import argparse
import csv
import math


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("probe")
    parser.add_argument("--center", default="0,0,0")
    parser.add_argument("--time", type=float)
    parser.add_argument("--energy", type=float, default=0.311357)
    parser.add_argument("--density", type=float, default=1.0)
    parser.add_argument("--alpha", type=float, default=0.98407)
    parser.add_argument("--dim", type=int, default=2)
    args = parser.parse_args()

    c = [float(v) for v in args.center.split(",")] + [0.0] * 3
    with open(args.probe) as f:
        rows = list(csv.DictReader(f))
    r = [math.sqrt(sum((float(row[k]) - c[i]) ** 2
                       for i, k in enumerate("xyz"))) for row in rows]
    rho = [float(row["density"]) for row in rows]
    peak = max(range(len(rho)), key=lambda i: rho[i])
    ambient = rho[-1]
    half = 0.5 * (ambient + rho[peak])
    shock = r[peak]
    for i in range(len(rho) - 1, peak, -1):
        if rho[i - 1] >= half:
            w = (half - rho[i]) / (rho[i - 1] - rho[i])
            shock = r[i] + w * (r[i - 1] - r[i])
            break
    print("peak density %.6f at r = %.6f" % (rho[peak], r[peak]))
    print("shock radius (half jump) %.6f" % shock)
    if args.time is not None:
        exact = (args.energy * args.time ** 2 /
                 (args.alpha * args.density)) ** (1.0 / (args.dim + 2))
        print("similarity radius %.6f, relative difference %.2e" %
              (exact, (shock - exact) / exact))


if __name__ == "__main__":
    main()
