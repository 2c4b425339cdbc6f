#!/usr/bin/python3
# SPDX-License-Identifier: LGPL-2.1-or-later
# SPDX-FileCopyrightText: 2026 the regolith authors
"""Density L1 distance between a 1D line probe and a reference line probe.

    /usr/bin/python3 scripts/compare_with_reference.py PROBE.csv REFERENCE.csv

Both files are line_probe_NNNN.csv files (x, y, z, density, ...). The
reference (a much finer run) is interpolated linearly to the probe's points
and the L1 norm of the density difference is integrated with the
trapezoidal rule over the probe's segment. Prints "density L1 <value>".
"""
import csv
import sys


def read_probe(name):
    with open(name) as f:
        rows = list(csv.DictReader(f))
    return [float(r["x"]) for r in rows], [float(r["density"]) for r in rows]


def interpolate(xs, ys, x):
    """Linear interpolation in the sorted table (xs, ys); clamps at the ends."""
    lo, hi = 0, len(xs) - 1
    if x <= xs[0]:
        return ys[0]
    if x >= xs[-1]:
        return ys[-1]
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if xs[mid] <= x:
            lo = mid
        else:
            hi = mid
    w = (x - xs[lo]) / (xs[hi] - xs[lo])
    return (1 - w) * ys[lo] + w * ys[hi]


def density_l1(probe, reference):
    x, rho = read_probe(probe)
    xr, rhor = read_probe(reference)
    diff = [abs(r - interpolate(xr, rhor, xi)) for xi, r in zip(x, rho)]
    return sum(0.5 * (diff[i] + diff[i + 1]) * (x[i + 1] - x[i])
               for i in range(len(x) - 1))


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    print("density L1 %.6e" % density_l1(sys.argv[1], sys.argv[2]))
