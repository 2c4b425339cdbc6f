#!/usr/bin/python3
# SPDX-License-Identifier: LGPL-2.1-or-later
# SPDX-FileCopyrightText: 2026 the regolith authors
"""Refinement study of the r-z impact (parameter_files/impact_phi010.prm and
impact_phi040.prm, doc/impact.md): runs both targets at several coarse cell
sizes (each refined once more by the prm's Mesh refinement) and prints the
impact diagnostics at the end time per resolution, with the change from the
next coarser one, and the cost (wall time, peak memory summed over ranks).

  /usr/bin/python3 scripts/impact_refinement_study.py run \
      [--np N] [--cells "2 1 0.5"] [--end 1e-2] [--out DIR] \
      [--targets 010,040] [--binary build/regolith]
  /usr/bin/python3 scripts/impact_refinement_study.py table DIR [--end T]

--cells gives the coarse cell sizes in metres: each target's domain (its
prm's Geometry/Box corners) is divided into cells of that size, and the
finest cell (at interfaces, shocks, the compaction front) is half of it.
`run` skips a run whose summary.json exists (delete it to redo) and writes
DIR/<target>_h<size>/ with the run's output and cost.txt; `table` only
reads them.
"""
import argparse
import csv
import json
import os
import subprocess
import sys
import time

top = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

columns = [
    ("compaction_front_depth", "compaction depth (m)"),
    ("compaction_front_radius", "compaction radius (m)"),
    ("crater_depth", "crater depth (m)"),
    ("crater_radius", "crater radius (m)"),
    ("compacted_volume_regolith", "compacted volume (m^3)"),
    ("damaged_volume_regolith", "damaged volume (m^3)"),
    ("beta", "beta (in the domain)"),
    ("beta_total", "beta with the momentum out"),
    ("beta_ejecta", "1 + p_ej/(m v) (in the domain)"),
    ("beta_ejecta_total", "1 + p_ej/(m v) with the top's"),
    ("escaping_mass", "escaping mass (kg)"),
    ("shock_pressure", "axis peak pressure (Pa)"),
    ("shock_depth", "its depth (m)"),
    ("removed_energy", "energy removed at ceilings (J)"),
]


def run_dir(out, target, cell):
    return os.path.join(out, "phi%s_h%g" % (target, cell))


def prm_file(target):
    return os.path.join(top, "parameter_files", "impact_phi%s.prm" % target)


def subdivisions(target, cell):
    """Cells of size @p cell across the prm's box (Geometry/Box)."""
    corners = {}
    for line in open(prm_file(target)):
        words = line.split("=")
        key = words[0].replace("set", "").strip()
        if key in ("Lower corner", "Upper corner"):
            corners[key] = [float(x) for x in words[1].split("#")[0].split(",")]
    lower, upper = corners["Lower corner"], corners["Upper corner"]
    counts = []
    for a, b in zip(lower, upper):
        n = (b - a) / cell
        if abs(n - round(n)) > 1e-9 or round(n) < 1:
            sys.exit("--cells %g does not divide the box of %s (%g m)"
                     % (cell, prm_file(target), b - a))
        counts.append(int(round(n)))
    return counts


def run(args):
    cells = [float(h) for h in args.cells.split()]
    for cell in cells:
        for target in args.targets.split(","):
            directory = run_dir(args.out, target, cell)
            if os.path.exists(os.path.join(directory, "summary.json")):
                print("done:", directory)
                continue
            os.makedirs(directory, exist_ok=True)
            rss = os.path.join(directory, "rss.txt")
            if os.path.exists(rss):
                os.remove(rss)
            mesh = subdivisions(target, cell)
            command = [args.binary, prm_file(target),
                       "--set", "Geometry/Box/Subdivisions=%d, %d" % tuple(mesh),
                       "--set", "Output/Output directory=" + directory,
                       "--set", "Time stepping/End time=%g" % args.end,
                       "--set", "Output/Screen output=quiet"]
            wrapper = [sys.executable,
                       os.path.join(top, "benchmarks", "measure_rss.py"), rss]
            if args.np > 1:
                command = ["mpirun", "-np", str(args.np)] + wrapper + command
            else:
                command = wrapper + command
            print("running:", " ".join(command), flush=True)
            start = time.time()
            status = subprocess.call(command)
            wall = time.time() - start
            memory = sum(int(line.split()[1]) for line in open(rss))
            with open(os.path.join(directory, "cost.txt"), "w") as f:
                f.write("ranks %d\nwall_s %.1f\npeak_rss_MB %.1f\nstatus %d\n"
                        % (args.np, wall, memory / 1024.0, status))
            if status != 0:
                sys.exit("run failed (%d): %s" % (status, directory))


def last_row(directory, end):
    """The statistics row nearest the end time."""
    with open(os.path.join(directory, "statistics.csv")) as f:
        rows = list(csv.DictReader(f))
    return min(rows, key=lambda r: abs(float(r["time"]) - end))


def cost(directory):
    values = {}
    path = os.path.join(directory, "cost.txt")
    if os.path.exists(path):
        for line in open(path):
            key, value = line.split()
            values[key] = float(value)
    summary = os.path.join(directory, "summary.json")
    if os.path.exists(summary):
        values["steps"] = json.load(open(summary)).get("n_steps", 0)
    return values


def table(args):
    """Per target: one row per diagnostic, one column per resolution (the
    change from the next coarser one in brackets), then the cost."""
    runs = {}
    for name in sorted(os.listdir(args.dir)):
        directory = os.path.join(args.dir, name)
        if not os.path.exists(os.path.join(directory, "statistics.csv")):
            continue
        target, mesh = name.split("_")
        if not mesh.startswith("h"):
            continue
        runs.setdefault(target, []).append((float(mesh[1:]) / 2, directory))
    for target in sorted(runs):
        print("\n### phi0 = 0.%s (t = %g ms)\n" % (target[-2:], args.end * 1e3))
        resolutions = sorted(runs[target], reverse=True)
        rows = [last_row(d, args.end) for _, d in resolutions]
        costs = [cost(d) for _, d in resolutions]
        print("| finest cell (m) | " +
              " | ".join("%.3g" % h for h, _ in resolutions) + " |")
        print("|---|" + "---|" * len(resolutions))
        print("| t reached (ms) | " + " | ".join(
            "%.2f" % (float(r["time"]) * 1e3) for r in rows) + " |")
        for key, label in columns:
            cells, previous = [], None
            for r in rows:
                if key not in r:
                    cells.append("-")
                    previous = None
                    continue
                v = float(r[key])
                text = "%.3g" % v
                if previous is not None and previous != 0.0:
                    text += " (%+.0f%%)" % (100.0 * (v - previous) /
                                            abs(previous))
                cells.append(text)
                previous = v
            print("| " + label + " | " + " | ".join(cells) + " |")
        for key, label, form in (("steps", "steps", "%d"),
                                 ("wall_s", "wall time (s)", "%.0f"),
                                 ("ranks", "ranks", "%d"),
                                 ("peak_rss_MB", "peak memory (MB)", "%.0f")):
            print("| " + label + " | " + " | ".join(
                form % c.get(key, 0) for c in costs) + " |")
    print("\n(in brackets: the change from the next coarser resolution)")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = parser.add_subparsers(dest="mode", required=True)
    r = sub.add_parser("run")
    r.add_argument("--np", type=int, default=1)
    r.add_argument("--cells", default="2 1 0.5")
    r.add_argument("--end", type=float, default=1e-2)
    r.add_argument("--out", default="results/impact_study")
    r.add_argument("--targets", default="010,040")
    r.add_argument("--binary", default=os.path.join(top, "build", "regolith"))
    t = sub.add_parser("table")
    t.add_argument("dir")
    t.add_argument("--end", type=float, default=1e-2)
    args = parser.parse_args()
    run(args) if args.mode == "run" else table(args)


if __name__ == "__main__":
    main()
