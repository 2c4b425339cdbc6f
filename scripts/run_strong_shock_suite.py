#!/usr/bin/python3
# SPDX-License-Identifier: LGPL-2.1-or-later
# SPDX-FileCopyrightText: 2026 the regolith authors
"""Runs the strong-shock suite (issue 3) and writes its table.

Every case of parameter_files/{sod, lax, toro_123, toro_3, leblanc,
shu_osher, woodward_colella, sedov_2d, noh_2d, double_mach_reflection}.prm
runs at DG degrees 1, 2, 3 with indicator blending and the positivity
limiter on; a run
passes if it reaches its end time (exit code 0: no negative density, no NaN).
 - 1D Riemann problems: refinement study (64 ... 512 cells) against the exact
   solution, density L1 errors and EOCs from convergence.csv;
 - Shu-Osher, Woodward-Colella: 256/512/1024 cells, density L1 distance to
   the fine finite-volume reference (doc/strong_shocks/*_reference.csv,
   made with --make-references) by scripts/compare_with_reference.py;
 - Noh: refinement study in 2D against the exact solution;
 - Sedov: 24^2 and 48^2 cells, density L1 against the similarity solution,
   shock radius from the line probe (scripts/sedov_shock_radius.py), energy
   conservation;
 - double Mach reflection: runs to t = 0.2 (qualitative).
With --adaptive, every case instead runs once per degree on an adaptive
mesh (Mesh refinement on density and pressure gradients, every 4 steps,
from 2 levels below to the level of the finest uniform mesh above) and the
table gives exit code, final and largest cell counts, and the same error
measures, to compare with the uniform rows.
Writes WORK/results.csv and WORK/results.md (copy the table to
doc/strong_shocks.md).

    /usr/bin/python3 scripts/run_strong_shock_suite.py [--executable E]
        [--work-dir W] [--cases sod,lax,...] [--degrees 1,2,3]
        [--make-references] [--adaptive]
"""
import argparse
import csv
import json
import os
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
from compare_with_reference import density_l1  # noqa: E402

RIEMANN = ["sod", "lax", "toro_123", "toro_3", "leblanc"]
REFERENCE = ["shu_osher", "woodward_colella"]
ALL = RIEMANN + REFERENCE + ["noh_2d", "sedov_2d", "double_mach_reflection"]


def run(args, prm, out, settings, study=0):
    cmd = [args.executable, os.path.join(ROOT, "parameter_files", prm + ".prm"),
           "--set", "Output/Output directory=" + out,
           "--set", "Output/Screen output=quiet"]
    if "Driver=finite volume" not in settings:
        # The suite runs with both limiters (sod.prm itself has none).
        cmd += ["--set", "Shock capturing/Indicator blending=true",
                "--set", "Shock capturing/Positivity limiter=true"]
    for s in settings:
        cmd += ["--set", s]
    if study:
        cmd += ["--refinement-study", str(study)]
    start = time.time()
    p = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.time() - start
    with open(out + ".log", "w") as f:
        f.write(" ".join(cmd) + "\n" + p.stdout + p.stderr)
    return p.returncode, wall, p.stdout + p.stderr


def convergence(out):
    with open(os.path.join(out, "convergence.csv")) as f:
        return list(csv.DictReader(f))


def write_compact(rows, name):
    """One line per case and degree: errors on each mesh, last EOC, time."""
    groups = {}
    for r in rows:
        groups.setdefault((r["case"], r["degree"]), []).append(r)
    with open(name, "w") as f:
        f.write("| case | k | meshes | density L1 on each mesh | EOC (finest)"
                " | wall s (sum) | all runs reached t_end |\n")
        f.write("|---|---|---|---|---|---|---|\n")
        for (case, k), group in groups.items():
            errors = [g["density_L1"] for g in group if g["density_L1"]]
            eocs = [g["EOC"] for g in group if g["EOC"]]
            f.write("| %s | %d | %s | %s | %s | %.1f | %s |\n" % (
                case, k, ", ".join(str(g["cells"]) for g in group),
                ", ".join(errors) if errors else "-",
                eocs[-1] if eocs else "-",
                sum(float(g["wall_s"]) for g in group),
                "yes" if all(g["exit_code"] == 0 for g in group) else "NO"))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--executable",
                        default=os.path.join(ROOT, "build", "regolith"))
    parser.add_argument("--work-dir", default="/tmp/regolith_strong_shocks")
    parser.add_argument("--cases", default=",".join(ALL))
    parser.add_argument("--degrees", default="1,2,3")
    parser.add_argument("--make-references", action="store_true")
    parser.add_argument("--adaptive", action="store_true")
    args = parser.parse_args()
    os.makedirs(args.work_dir, exist_ok=True)
    degrees = [int(k) for k in args.degrees.split(",")]
    cases = args.cases.split(",")
    refdir = os.path.join(ROOT, "doc", "strong_shocks")

    if args.make_references:
        # MUSCL-Hancock (MC limiter, HLLC) on 16384 cells.
        for case in REFERENCE:
            out = os.path.join(args.work_dir, "reference_" + case)
            rc, wall, _ = run(args, case, out,
                              ["Driver=finite volume",
                               "Geometry/Global refinements=14",
                               "Output/Line probe/Number of points=4001",
                               "Time stepping/Courant number=0.8",
                               "Finite volume/Reconstruction limiter=MC"])
            assert rc == 0, case
            os.makedirs(refdir, exist_ok=True)
            with open(os.path.join(out, "line_probe_0001.csv")) as f, \
                    open(os.path.join(refdir, case + "_reference.csv"),
                         "w") as g:
                g.write(f.read())
            print("reference %s: %.1f s" % (case, wall))

    rows = []

    def record(case, k, cells, rc, wall, error, eoc, note=""):
        rows.append(dict(case=case, degree=k, cells=cells, exit_code=rc,
                         wall_s="%.1f" % wall,
                         density_L1="" if error is None else "%.3e" % error,
                         EOC="" if eoc is None else "%.2f" % eoc, note=note))
        print(rows[-1], flush=True)

    if args.adaptive:
        for case in cases:
            for k in degrees:
                adaptive_case(args, case, k, refdir, record)
        return finish(args, rows)

    for case in cases:
        for k in degrees:
            deg = "Discretization/Polynomial degree=%d" % k
            out = os.path.join(args.work_dir, "%s_k%d" % (case, k))
            if case in RIEMANN:
                rc, wall, _ = run(args, case, out,
                                  [deg, "Geometry/Global refinements=6"], 4)
                if rc == 0:
                    for r in convergence(out):
                        eoc = r["density_L1_eoc"]
                        record(case, k, r["cells"], rc, float(r["wall_time"]),
                               float(r["density_L1"]),
                               float(eoc) if eoc else None, "vs exact")
                else:
                    record(case, k, "64-512", rc, wall, None, None, "FAILED")
            elif case in REFERENCE:
                ref = os.path.join(refdir, case + "_reference.csv")
                previous = None
                for level in (8, 9, 10):
                    o = "%s_n%d" % (out, 2 ** level)
                    rc, wall, _ = run(args, case, o,
                                      [deg, "Geometry/Global refinements=%d"
                                       % level])
                    error = eoc = None
                    if rc == 0:
                        error = density_l1(
                            os.path.join(o, "line_probe_0001.csv"), ref)
                        if previous:
                            import math
                            eoc = math.log(previous / error, 2)
                        previous = error
                    record(case, k, 2 ** level, rc, wall, error, eoc,
                           "vs FV reference" if rc == 0 else "FAILED")
            elif case == "noh_2d":
                rc, wall, _ = run(args, case, out,
                                  [deg, "Geometry/Global refinements=4",
                                   "Output/Write fields=false"], 3)
                if rc == 0:
                    for r in convergence(out):
                        eoc = r["density_L1_eoc"]
                        n = int(round(float(r["cells"]) ** 0.5))
                        record(case, k, "%dx%d" % (n, n), rc,
                               float(r["wall_time"]), float(r["density_L1"]),
                               float(eoc) if eoc else None, "vs exact")
                else:
                    record(case, k, "16-64^2", rc, wall, None, None, "FAILED")
            elif case == "sedov_2d":
                for level in (0, 1):
                    n = 24 * 2 ** level
                    o = "%s_n%d" % (out, n)
                    rc, wall, text = run(args, case, o,
                                         [deg, "Geometry/Global refinements=%d"
                                          % level, "Output/Write fields=false"])
                    note = "FAILED"
                    error = None
                    if rc == 0:
                        with open(os.path.join(o, "summary.json")) as f:
                            summary = json.load(f)
                        error = summary["errors"]["density"]["L1"]
                        radius = subprocess.run(
                            [sys.executable,
                             os.path.join(ROOT, "scripts",
                                          "sedov_shock_radius.py"),
                             os.path.join(o, "line_probe_0002.csv"),
                             "--time", "1"],
                            capture_output=True, text=True).stdout
                        note = "; ".join(radius.strip().splitlines()) + \
                            "; energy change %.1e" % summary["energy_change"]
                    record(case, k, "%dx%d" % (n, n), rc, wall, error, None,
                           note)
            else:
                rc, wall, _ = run(args, case, out,
                                  [deg, "Geometry/Global refinements=2"])
                record(case, k, "96x24", rc, wall, None, None,
                       "reached t = 0.2" if rc == 0 else "FAILED")

    return finish(args, rows)


# Adaptive runs: (coarse level, finest level, extra settings) per case. The
# finest level is that of the finest uniform mesh of the uniform suite.
ADAPTIVE = {"sod": (6, 9, []), "lax": (6, 9, []), "toro_123": (6, 9, []),
            "toro_3": (6, 9, []), "leblanc": (6, 9, []),
            "shu_osher": (7, 10, []), "woodward_colella": (7, 10, []),
            "noh_2d": (4, 6, ["Output/Write fields=false"]),
            "sedov_2d": (0, 1, ["Output/Write fields=false"]),
            "double_mach_reflection": (1, 2, [])}


def adaptive_case(args, case, k, refdir, record):
    base, finest, extra = ADAPTIVE[case]
    out = os.path.join(args.work_dir, "%s_k%d_adaptive" % (case, k))
    settings = ["Discretization/Polynomial degree=%d" % k,
                "Geometry/Global refinements=%d" % base,
                "Mesh refinement/Enable=true",
                "Mesh refinement/Interval=4",
                "Mesh refinement/Criteria=density gradient, pressure gradient",
                "Mesh refinement/Minimum level=%d" % max(base - 2, 0),
                "Mesh refinement/Maximum level=%d" % finest,
                "Mesh refinement/Refine threshold=0.1",
                "Mesh refinement/Coarsen threshold=0.02",
                "Mesh refinement/Initial refinement cycles=%d"
                % (finest - base)] + extra
    rc, wall, _ = run(args, case, out, settings)
    error, note = None, "FAILED"
    if rc == 0:
        with open(os.path.join(out, "summary.json")) as f:
            summary = json.load(f)
        with open(os.path.join(out, "statistics.csv")) as f:
            largest = max(int(r["n_cells"]) for r in csv.DictReader(f))
        note = "final %d cells, at most %d" % (summary["n_cells"], largest)
        probes = sorted(n for n in os.listdir(out)
                        if n.startswith("line_probe_"))
        if case in REFERENCE:
            error = density_l1(os.path.join(out, probes[-1]),
                               os.path.join(refdir, case + "_reference.csv"))
            note += ", vs FV reference"
        elif "errors" in summary and case != "double_mach_reflection":
            error = summary["errors"]["density"]["L1"]
            note += ", vs exact"
        if case == "sedov_2d":
            radius = subprocess.run(
                [sys.executable,
                 os.path.join(ROOT, "scripts", "sedov_shock_radius.py"),
                 os.path.join(out, probes[-1]), "--time", "1"],
                capture_output=True, text=True).stdout
            note += "; " + "; ".join(radius.strip().splitlines())
    dims = 2 if case in ("noh_2d", "sedov_2d", "double_mach_reflection") \
        else 1
    record(case, k, "adaptive, levels %d-%d (%dD)" % (max(base - 2, 0),
                                                      finest, dims),
           rc, wall, error, None, note)


def finish(args, rows):
    with open(os.path.join(args.work_dir, "results.csv"), "w") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    with open(os.path.join(args.work_dir, "results.md"), "w") as f:
        keys = list(rows[0].keys())
        f.write("| " + " | ".join(keys) + " |\n")
        f.write("|" + "---|" * len(keys) + "\n")
        for r in rows:
            f.write("| " + " | ".join(str(r[k]) for k in keys) + " |\n")
    write_compact(rows, os.path.join(args.work_dir, "summary.md"))
    failed = [r for r in rows if r["exit_code"] != 0]
    print("%d runs, %d failed; table in %s/results.md"
          % (len(rows), len(failed), args.work_dir))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
