#!/usr/bin/python3
# SPDX-License-Identifier: LGPL-2.1-or-later
# SPDX-FileCopyrightText: 2026 the regolith authors
"""Yield and standoff sweep of an r-z standoff case (doc/standoff.md): runs
PRM once per (energy, standoff distance) pair with `--set` overrides, each
into its own output directory, and tabulates the deflection at the end
time from statistics.csv: the body's momentum (body_momentum), its mean
velocity (momentum over the regolith mass inside its initial region), the
bound material's velocity along the axis, the crushed depth and the
ablated mass above its t = 0 baseline. Writes OUT.csv and OUT.md.

  /usr/bin/python3 scripts/standoff_sweep.py PRM OUT \\
      --energies 95,190,380 --standoffs 80,160,320 \\
      [--end-time 0.02] [--ranks 2] [--regolith build/regolith] \\
      [--set "Section/Name=value" ...]

Energies in kt (Energy deposition/Energy), standoffs in m (Energy
deposition/Standoff distance). With `Energy is = deposited` (the shipped
prm) the body receives the energy at every standoff, which then moves
only the fluence's spread; for a device of fixed yield add
--set "Energy deposition/Energy is=device yield". A run that stops (exit status != 0) is
tabulated with its status and last row.
"""
import argparse
import csv
import os
import subprocess
import sys


def last_row(directory):
    with open(os.path.join(directory, "statistics.csv")) as f:
        rows = list(csv.DictReader(f))
    return {k: float(v) for k, v in rows[0].items()}, \
        {k: float(v) for k, v in rows[-1].items()}


def main():
    parser = argparse.ArgumentParser(usage=__doc__)
    parser.add_argument("prm")
    parser.add_argument("out")
    parser.add_argument("--energies", required=True)
    parser.add_argument("--standoffs", required=True)
    parser.add_argument("--end-time", type=float, default=None)
    parser.add_argument("--ranks", type=int, default=1)
    parser.add_argument("--regolith", default=os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "..", "build",
        "regolith"))
    parser.add_argument("--set", action="append", default=[])
    args = parser.parse_args()
    energies = [float(x) for x in args.energies.split(",")]
    standoffs = [float(x) for x in args.standoffs.split(",")]
    rows = []
    for energy in energies:
        for standoff in standoffs:
            directory = "%s_E%g_d%g" % (args.out, energy, standoff)
            command = ([] if args.ranks == 1 else
                       ["mpirun", "-np", str(args.ranks)])
            command += [args.regolith, args.prm,
                        "--set", "Output/Output directory=" + directory,
                        "--set", "Energy deposition/Energy=%g" % energy,
                        "--set", "Energy deposition/Standoff distance=%g"
                        % standoff]
            if args.end_time is not None:
                command += ["--set", "Time stepping/End time=%g"
                            % args.end_time]
            for extra in args.set:
                command += ["--set", extra]
            print("run:", " ".join(command), flush=True)
            with open(directory + ".log", "w") as log:
                status = subprocess.call(command, stdout=log,
                                         stderr=subprocess.STDOUT)
            try:
                first, last = last_row(directory)
            except (OSError, IndexError):
                rows.append(dict(energy_kt=energy, standoff_m=standoff,
                                 status=status))
                continue
            body = last["mass_regolith"] - last["ablated_mass"]
            rows.append(dict(
                energy_kt=energy, standoff_m=standoff, status=status,
                time=last["time"],
                body_momentum=last["body_momentum"],
                body_velocity=last["body_momentum"] / body,
                bound_velocity=-last.get("bound_velocity_z", float("nan")),
                crushed_depth=last["crushed_depth"],
                ablated_mass=last["ablated_mass"] - first["ablated_mass"]))
    keys = ["energy_kt", "standoff_m", "status", "time", "body_momentum",
            "body_velocity", "bound_velocity", "crushed_depth",
            "ablated_mass"]
    with open(args.out + ".csv", "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=keys, restval="")
        writer.writeheader()
        writer.writerows(rows)
    with open(args.out + ".md", "w") as f:
        f.write("| energy (kt) | standoff (m) | status | t (s) | body "
                "momentum (kg m/s) | body's mean velocity (m/s) | bound "
                "material (m/s) | crushed depth (m) | ablated mass (kg) |\n")
        f.write("|" + "---|" * 9 + "\n")
        for r in rows:
            if "time" not in r:
                f.write("| %g | %g | %d | no statistics |||||\n"
                        % (r["energy_kt"], r["standoff_m"], r["status"]))
                continue
            f.write("| %g | %g | %d | %.4g | %.3e | %.3g | %.3g | %.3g | "
                    "%.3e |\n" % tuple(r[k] for k in keys))
    print("wrote", args.out + ".csv", "and", args.out + ".md")
    return 0 if all(r["status"] == 0 for r in rows) else 2


if __name__ == "__main__":
    sys.exit(main())
