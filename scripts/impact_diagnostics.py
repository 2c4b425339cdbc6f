#!/usr/bin/python3
# SPDX-License-Identifier: LGPL-2.1-or-later
# SPDX-FileCopyrightText: 2026 the regolith authors
"""Crater and momentum diagnostics of an r-z impact run (parameter_files/
impact_phi*.prm) from its field outputs, one row per output time, written
as RUN_DIR/impact_diagnostics.csv and printed:

- compaction front: the deepest point below the original surface z0 and the
  largest radius where the regolith (volume fraction > 1/2) has lost more
  than 0.01 of porosity (phi0 - phi > 0.01);
- crater: the cavity the impactor opened (regolith fraction below 1/2:
  steel, gas), found as the solver's postprocessor finds it (doc/impact.md):
  the regolith fraction averaged over square (r, depth) bins of BIN m
  (default 0.25; here each output triangle counts in the bin of its
  centroid), the bins below 1/2 connected to the axis column's; the depth
  is the deepest such axis bin, the radius their outermost bin, each with
  the cavity shares of the last bin and the next;
- the target's momentum in the impact direction (-z) without the escaping
  ejecta, sum over the cells of
  the regolith's partial density times the velocity, weighted by 2 pi r,
  and beta = (that momentum) / (m_imp v_imp) for the half-space;
- the regolith mass above z0 moving up faster than the escape speed, and
  beta_ejecta = 1 + its upward momentum / (m_imp v_imp).

Interim: computed from the outputs (linear interpolation on the VTU's
triangles), not yet a statistics.csv postprocessor of the solver.

  /usr/bin/python3 scripts/impact_diagnostics.py RUN_DIR PHI0 \
      [IMPACTOR_MASS=10000] [SPEED=5000] [ESCAPE_SPEED=0.2] [Z0=0] [BIN=0.25]
"""
import glob
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from vtu_fields import read_step  # noqa: E402


def crater(r, depth, area, fraction, h):
    """Depth and radius of the cavity connected to the axis bin at the
    surface (fraction < 1/2 in bins of size h; the solver's
    postprocess::ImpactDiagnostics)."""
    below = depth >= 0.0
    n_r = max(1, int(np.ceil(r[below].max() / h))) if below.any() else 1
    n_d = max(1, int(np.ceil(depth[below].max() / h))) if below.any() else 1
    i = np.minimum((r[below] / h).astype(int), n_r - 1)
    j = np.minimum((depth[below] / h).astype(int), n_d - 1)
    a = np.zeros((n_d, n_r))
    w = np.zeros((n_d, n_r))
    np.add.at(a, (j, i), area[below] * fraction[below])
    np.add.at(w, (j, i), area[below])
    f = np.where(w > 0.0, a / np.where(w > 0.0, w, 1.0), 1.0)
    inside = np.zeros_like(f, dtype=bool)
    cavity_on_axis = np.nonzero(f[:, 0] < 0.5)[0]
    if len(cavity_on_axis) == 0:
        return 0.0, 0.0
    front = [(j, 0) for j in cavity_on_axis]
    for j in cavity_on_axis:
        inside[j, 0] = True
    while front:
        jj, ii = front.pop()
        for b, c in ((jj - 1, ii), (jj + 1, ii), (jj, ii - 1), (jj, ii + 1)):
            if 0 <= b < n_d and 0 <= c < n_r and not inside[b, c] \
                    and f[b, c] < 0.5:
                inside[b, c] = True
                front.append((b, c))

    def extent(values, member, last):
        e = last + 1.0 - values[last]
        if last + 1 < len(values) and not member[last + 1]:
            e += 1.0 - values[last + 1]
        return e * h

    depth_c = extent(f[:, 0], inside[:, 0], cavity_on_axis[-1])
    radius_c = 0.0
    for jj in range(n_d):
        members = np.nonzero(inside[jj])[0]
        if len(members):
            radius_c = max(radius_c, extent(f[jj], inside[jj], members[-1]))
    return depth_c, radius_c


def diagnostics(directory, step, phi0, m_imp, speed, v_escape, z0, h):
    tri, f, time = read_step(directory, step)
    t = tri.triangles
    x, z = tri.x[t], tri.y[t]
    # Triangle areas and centroids; 2 pi r dA weights.
    area = 0.5 * np.abs((x[:, 1] - x[:, 0]) * (z[:, 2] - z[:, 0]) -
                        (x[:, 2] - x[:, 0]) * (z[:, 1] - z[:, 0]))
    r_c, z_c = x.mean(axis=1), z.mean(axis=1)
    weight = 2.0 * np.pi * np.abs(r_c) * area

    def mean(name):
        v = f[name]
        return v[t].mean(axis=1) if v.ndim == 1 else v[t].mean(axis=1)

    regolith = mean("volume_fraction_regolith")
    inside = regolith > 0.5
    compacted = inside & (phi0 - mean("porosity_regolith") > 0.01)
    depth = z0 - z_c[compacted].min() if compacted.any() else 0.0
    radius = np.abs(r_c[compacted]).max() if compacted.any() else 0.0
    crater_depth, crater_radius = crater(np.abs(r_c), z0 - z_c, area,
                                         regolith, h)
    partial = regolith * mean("density_regolith")
    velocity = f["velocity"][t].mean(axis=1)
    u_r, u_z = velocity[:, 0], velocity[:, 1]
    speed_c = np.hypot(u_r, u_z)
    escaping = (z_c > z0) & (u_z > 0.0) & (speed_c > v_escape)
    escaping_mass = np.sum(weight[escaping] * partial[escaping])
    # The escaping ejecta leave the target (Holsapple & Housen 2012).
    momentum = np.sum((weight * partial * (-u_z))[~escaping])
    ejecta = np.sum((weight * partial * u_z)[escaping])
    return (time, depth, radius, crater_depth, crater_radius, momentum,
            momentum / (m_imp * speed), escaping_mass,
            1.0 + ejecta / (m_imp * speed))


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    directory, phi0 = sys.argv[1], float(sys.argv[2])
    extra = [float(a) for a in sys.argv[3:]]
    m_imp, speed, v_escape, z0, h = (extra + [10000.0, 5000.0, 0.2, 0.0, 0.25][
        len(extra):])[:5]
    steps = sorted(int(os.path.basename(p)[9:13]) for p in
                   glob.glob(os.path.join(directory, "solution_*.0.vtu")))
    header = ("time,compaction_depth,compaction_radius,crater_depth,"
              "crater_radius,target_momentum_down,beta,escaping_mass,"
              "beta_ejecta")
    rows = [diagnostics(directory, s, phi0, m_imp, speed, v_escape, z0, h)
            for s in steps]
    out = os.path.join(directory, "impact_diagnostics.csv")
    with open(out, "w") as f:
        f.write(header + "\n")
        for row in rows:
            f.write(",".join("%.6g" % v for v in row) + "\n")
    print(header.replace(",", "  "))
    for row in rows:
        print("  ".join("%.4g" % v for v in row))
    print("wrote", out)


if __name__ == "__main__":
    main()
