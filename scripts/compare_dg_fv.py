#!/usr/bin/python3
# SPDX-License-Identifier: LGPL-2.1-or-later
# SPDX-FileCopyrightText: 2026 the regolith authors
"""DG-vs-FV comparison study: one command, tables and plots in doc/comparisons.

Runs regolith with the DG driver (degrees 0-3) and the finite-volume driver
(MUSCL-Hancock) at several resolutions on Sod and LeBlanc (errors against the
exact Riemann solution), Shu-Osher (against a fine FV run), the 2D isentropic
vortex (against the exact solution) and a 2D Sedov blast (shock radius and
density profile against a fine FV run and the self-similar radius). Writes
doc/comparisons/{results.csv, *.md tables, *.png plots}.

    /usr/bin/python3 scripts/compare_dg_fv.py [--executable build-fv/regolith]
        [--work-dir /tmp/regolith_compare] [--quick]

A DG run that stops (no shock limiter yet: "Unphysical state") is recorded as
failed in the tables, not dropped.
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(ROOT, "doc", "comparisons")

GAS = """subsection Material
  subsection Equation of state
    set Model = ideal gas
    subsection Ideal gas
      set Gamma = {gamma}
    end
  end
end
"""

RIEMANN_1D = """set Dimension = 1
{gas}
subsection Geometry
  set Global refinements = {refinements}
  subsection Box
    set Lower corner = {lower}
    set Upper corner = {upper}
    set Subdivisions = {subdivisions}
  end
end
subsection Initial conditions
  set Type = Riemann problem
  subsection Riemann problem
    set Left state         = {left}
    set Right state        = {right}
    set Interface position = {interface}
  end
end
subsection Boundary conditions
  set Types = 0: outflow, 1: outflow
end
subsection Time stepping
  set End time = {end_time}
end
subsection Output
  set Write fields = false
  set Screen output = quiet
  subsection Line probe
    set Number of points = {probe_points}
    set Start point      = {lower}
    set End point        = {upper}
  end
end
"""

SHU_OSHER = """set Dimension = 1
{gas}
subsection Geometry
  set Global refinements = {refinements}
  subsection Box
    set Lower corner = -5
    set Upper corner = 5
    set Subdivisions = {subdivisions}
  end
end
subsection Initial conditions
  set Type = expressions
  subsection Expressions
    set Density  = x < -4 ? 3.857143 : 1 + 0.2 * sin(5 * x)
    set Velocity = x < -4 ? 2.629369 : 0
    set Pressure = x < -4 ? 10.33333 : 1
  end
end
subsection Boundary conditions
  set Types = 0: outflow, 1: outflow
end
subsection Time stepping
  set End time = 1.8
end
subsection Output
  set Write fields = false
  set Screen output = quiet
  subsection Line probe
    set Number of points = 2000
    set Start point      = -5
    set End point        = 5
  end
end
"""

VORTEX = """set Dimension = 2
{gas}
subsection Geometry
  set Global refinements = {refinements}
  subsection Box
    set Lower corner = 0, 0
    set Upper corner = 10, 10
    set Subdivisions = {subdivisions}
  end
end
subsection Initial conditions
  set Type = isentropic vortex
end
subsection Boundary conditions
  set Types = 0: periodic, 1: periodic, 2: periodic, 3: periodic
end
subsection Time stepping
  set End time = 2
end
subsection Output
  set Write fields = false
  set Screen output = quiet
end
"""

# Cylindrical Sedov blast on the quarter plane [0, 1.2]^2 (walls on the
# axes), energy E = 0.311357 J/m in the whole plane (a quarter in the
# domain) as a Gaussian of width 0.04 m, so the initial data are smooth on
# every mesh. Self-similar radius R = (E t^2 / (alpha rho))^(1/4) with
# Sedov's cylindrical constant alpha = 0.984 for gamma = 1.4: R(1) = 0.750.
SEDOV_ENERGY = 0.311357
SEDOV = """set Dimension = 2
{gas}
subsection Geometry
  set Global refinements = {refinements}
  subsection Box
    set Lower corner = 0, 0
    set Upper corner = 1.2, 1.2
    set Subdivisions = {subdivisions}
  end
end
subsection Initial conditions
  set Type = expressions
  subsection Expressions
    set Density  = 1
    set Velocity = 0, 0
    set Pressure = 1e-5 + 0.4 * {energy} / (pi * 0.04^2) * exp(-(x^2 + y^2) / 0.04^2)
  end
end
subsection Boundary conditions
  set Types = 0: reflective wall, 1: outflow, 2: reflective wall, 3: outflow
end
subsection Time stepping
  set End time = 1
end
subsection Output
  set Write fields = false
  set Screen output = quiet
  subsection Line probe
    set Number of points = 600
    set Start point      = 0, 0
    set End point        = 0.84852814, 0.84852814
  end
end
"""


def dg_settings(degree, scheme, courant):
    return ["Driver=dg", "Discretization/Polynomial degree=%d" % degree,
            "Discretization/Numerical flux=HLLC",
            "Time stepping/Scheme=%s" % scheme,
            "Time stepping/Courant number=%g" % courant]


def fv_settings(courant=0.8, limiter="MC", riemann="HLLC"):
    return ["Driver=finite volume",
            "Finite volume/Reconstruction limiter=%s" % limiter,
            "Finite volume/Riemann solver=%s" % riemann,
            "Finite volume/Splitting=Strang",
            "Time stepping/Courant number=%g" % courant]


class Runner:
    def __init__(self, executable, work_dir):
        self.executable = executable
        self.work_dir = work_dir
        os.makedirs(work_dir, exist_ok=True)

    def run(self, name, prm_text, settings):
        """Runs one case; returns a dict with status, summary and probe."""
        directory = os.path.join(self.work_dir, name)
        os.makedirs(directory, exist_ok=True)
        prm = os.path.join(directory, "case.prm")
        with open(prm, "w") as f:
            f.write(prm_text)
        command = [self.executable, prm,
                   "--set", "Output/Output directory=" + directory]
        for s in settings:
            command += ["--set", s]
        # A run whose command and status are stored is not repeated
        # (delete the work directory to redo everything).
        stamp = os.path.join(directory, "status.json")
        cached = None
        if os.path.isfile(stamp):
            with open(stamp) as f:
                cached = json.load(f)
            if cached.get("command") != command or \
                    cached.get("prm") != prm_text:
                cached = None
        if cached is None:
            process = subprocess.run(command, capture_output=True, text=True)
            message = (process.stderr or process.stdout).strip().splitlines()
            cached = {"command": command, "prm": prm_text,
                      "returncode": process.returncode,
                      "message": message[-1] if message else ""}
            with open(stamp, "w") as f:
                json.dump(cached, f)
        result = {"name": name, "status": "ok", "wall": 0.}
        if cached["returncode"] != 0:
            result["status"] = "failed: " + (
                "unphysical state" if cached["returncode"] == 2 else
                (cached["message"] or "exit %d" % cached["returncode"]))
            print("  %-40s %s" % (name, result["status"]), flush=True)
            return result
        with open(os.path.join(directory, "summary.json")) as f:
            result["summary"] = json.load(f)
        result["wall"] = result["summary"]["wall_time"]
        probes = sorted(p for p in os.listdir(directory)
                        if p.startswith("line_probe_"))
        if probes:
            result["probe"] = read_probe(os.path.join(directory, probes[-1]))
        print("  %-40s %8.2f s" % (name, result["wall"]), flush=True)
        return result


def read_probe(file_name):
    with open(file_name) as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def probe_l1(probe, reference, length):
    """Mean absolute density difference along the probe times its length."""
    a, b = probe["density"], reference["density"]
    return length * sum(abs(x - y) for x, y in zip(a, b)) / len(a)


def shock_radius(probe):
    """Distance from the origin of the density maximum along the probe."""
    i = max(range(len(probe["density"])), key=lambda k: probe["density"][k])
    return math.hypot(probe["x"][i], probe["y"][i])


def record(rows, case, method, result, error, extra=""):
    s = result.get("summary", {})
    rows.append({"case": case, "method": method,
                 "cells": s.get("n_cells", ""), "dofs": s.get("n_dofs", ""),
                 "error": error if result["status"] == "ok" else "",
                 "wall_time": "%.3f" % result["wall"]
                 if result["status"] == "ok" else "",
                 "status": result["status"], "extra": extra})


def exact_error(result, norm):
    e = result["summary"]["errors"]["density"][norm]
    return e


def study_1d(runner, rows, case, template, fields, levels_dg, levels_fv,
             norm_label, reference=None, length=None):
    """DG degrees 0-3 and FV on a 1D case; errors vs exact or reference."""
    for degree in range(4):
        for refinements in levels_dg:
            r = runner.run("%s_dg%d_r%d" % (case, degree, refinements),
                           template.format(refinements=refinements, **fields),
                           dg_settings(degree, "SSP RK3", 0.5))
            err = ""
            if r["status"] == "ok":
                err = exact_error(r, "L1") if reference is None else \
                    probe_l1(r["probe"], reference, length)
            record(rows, case, "DG k=%d" % degree, r, err)
    for refinements in levels_fv:
        r = runner.run("%s_fv_r%d" % (case, refinements),
                       template.format(refinements=refinements, **fields),
                       fv_settings())
        err = ""
        if r["status"] == "ok":
            err = exact_error(r, "L1") if reference is None else \
                probe_l1(r["probe"], reference, length)
        record(rows, case, "FV MUSCL-Hancock", r, err)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--executable",
                        default=os.path.join(ROOT, "build-fv", "regolith"))
    parser.add_argument("--work-dir", default="/tmp/regolith_compare")
    parser.add_argument("--quick", action="store_true",
                        help="fewer resolutions (a smoke test)")
    args = parser.parse_args()
    executable = os.path.abspath(args.executable)
    if not os.path.isfile(executable):
        sys.exit("no regolith executable at %s (use --executable)" % executable)
    runner = Runner(executable, args.work_dir)
    os.makedirs(OUT, exist_ok=True)
    rows, notes = [], {}
    q = args.quick

    print("Sod", flush=True)
    sod = dict(gas=GAS.format(gamma=1.4), lower=0, upper=1, subdivisions=1,
               left="1, 0, 1", right="0.125, 0, 0.1", interface=0.5,
               end_time=0.2, probe_points=1000)
    study_1d(runner, rows, "Sod", RIEMANN_1D, sod,
             [6, 7, 8] if q else [5, 6, 7, 8, 9],
             [6, 7, 8] if q else [6, 7, 8, 9, 10, 11], "L1")

    print("LeBlanc", flush=True)
    leblanc = dict(gas=GAS.format(gamma=5. / 3.), lower=0, upper=9,
                   subdivisions=9, left="1, 0, 0.0666666666667",
                   right="0.001, 0, 6.66666666667e-11", interface=3,
                   end_time=6, probe_points=1800)
    study_1d(runner, rows, "LeBlanc", RIEMANN_1D, leblanc,
             [4, 5, 6] if q else [4, 5, 6, 7],
             [4, 5, 6] if q else [4, 5, 6, 7, 8, 9], "L1")

    print("Shu-Osher", flush=True)
    shu = dict(gas=GAS.format(gamma=1.4), subdivisions=10)
    ref = runner.run("ShuOsher_fv_reference",
                     SHU_OSHER.format(refinements=11 if q else 12, **shu),
                     fv_settings())
    notes["Shu-Osher"] = "reference: FV on %d cells" % (
        10 * 2 ** (11 if q else 12))
    study_1d(runner, rows, "Shu-Osher", SHU_OSHER, shu,
             [4, 5, 6] if q else [4, 5, 6, 7, 8],
             [4, 5, 6] if q else [4, 5, 6, 7, 8, 9], "L1",
             reference=ref["probe"], length=10.)

    print("Isentropic vortex", flush=True)
    for degree in range(4):
        for refinements in ([2, 3] if q else [2, 3, 4]):
            r = runner.run("vortex_dg%d_r%d" % (degree, refinements),
                           VORTEX.format(gas=GAS.format(gamma=1.4),
                                         refinements=refinements,
                                         subdivisions=4),
                           dg_settings(degree, "low storage RK54", 0.4))
            record(rows, "isentropic vortex", "DG k=%d" % degree, r,
                   exact_error(r, "L2") if r["status"] == "ok" else "")
    for refinements in ([3, 4] if q else [3, 4, 5, 6]):
        r = runner.run("vortex_fv_r%d" % refinements,
                       VORTEX.format(gas=GAS.format(gamma=1.4),
                                     refinements=refinements, subdivisions=4),
                       fv_settings())
        record(rows, "isentropic vortex", "FV MUSCL-Hancock", r,
               exact_error(r, "L2") if r["status"] == "ok" else "")

    print("Sedov", flush=True)
    sedov = dict(gas=GAS.format(gamma=1.4), subdivisions=3,
                 energy=SEDOV_ENERGY)
    sref = runner.run("sedov_fv_reference",
                      SEDOV.format(refinements=6 if q else 7, **sedov),
                      fv_settings())
    notes["Sedov"] = ("reference: FV on %d^2 cells, shock radius %.4f; "
                      "self-similar radius (E / 0.984)^(1/4) = %.3f" % (3 * 2 ** (6 if q else 7),
                                                 shock_radius(sref["probe"]),
                                                 (SEDOV_ENERGY / 0.984) ** 0.25))
    sedov_profiles = {"FV reference": sref["probe"]}
    runs = [("DG k=%d" % k, "sedov_dg%d_r%d" % (k, r), r,
             dg_settings(k, "SSP RK3", 0.4)) for k in range(4)
            for r in ([4] if q else [4, 5])]
    runs += [("FV MUSCL-Hancock", "sedov_fv_r%d" % r, r, fv_settings())
             for r in ([4, 5] if q else [4, 5, 6])]
    for method, name, refinements, settings in runs:
        r = runner.run(name, SEDOV.format(refinements=refinements, **sedov),
                       settings)
        err, extra = "", ""
        if r["status"] == "ok":
            err = probe_l1(r["probe"], sref["probe"], 1.2)
            extra = "%.4f" % shock_radius(r["probe"])
            sedov_profiles["%s, %d^2 cells" % (
                method, 3 * 2 ** refinements)] = r["probe"]
        record(rows, "Sedov", method, r, err, extra)

    write_outputs(rows, notes, sedov_profiles)


def write_outputs(rows, notes, sedov_profiles):
    with open(os.path.join(OUT, "results.csv"), "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        writer.writeheader()
        writer.writerows(rows)
    labels = {"Sod": "density L1 error vs exact",
              "LeBlanc": "density L1 error vs exact",
              "Shu-Osher": "density L1 difference vs fine FV run",
              "isentropic vortex": "density L2 error vs exact",
              "Sedov": "density L1 difference along the diagonal vs fine FV"}
    with open(os.path.join(OUT, "tables.md"), "w") as f:
        f.write("# DG vs FV: measured tables\n\nWritten by "
                "`scripts/compare_dg_fv.py`; wall times are serial runs on "
                "this machine (one MPI rank).\n")
        for case in labels:
            f.write("\n## %s\n\n%s. %s\n\n" % (case, labels[case],
                                                notes.get(case, "")))
            extra = " shock radius |" if case == "Sedov" else ""
            f.write("| method | cells | DoFs | error | wall (s) | status |%s\n"
                    % extra)
            f.write("|---|---:|---:|---:|---:|---|%s\n"
                    % ("---:|" if extra else ""))
            for r in rows:
                if r["case"] != case:
                    continue
                err = "%.3e" % r["error"] if r["error"] != "" else "-"
                f.write("| %s | %s | %s | %s | %s | %s |%s\n" % (
                    r["method"], r["cells"], r["dofs"], err,
                    r["wall_time"] or "-", r["status"],
                    " %s |" % (r["extra"] or "-") if extra else ""))

    for case in labels:
        fig, axes = plt.subplots(1, 2, figsize=(10, 4))
        methods = sorted({r["method"] for r in rows if r["case"] == case})
        for m in methods:
            ok = [r for r in rows if r["case"] == case and r["method"] == m
                  and r["error"] != ""]
            if not ok:
                continue
            style = "s-" if m.startswith("FV") else "o--"
            axes[0].loglog([r["dofs"] for r in ok], [r["error"] for r in ok],
                           style, label=m)
            axes[1].loglog([float(r["wall_time"]) for r in ok],
                           [r["error"] for r in ok], style, label=m)
        axes[0].set_xlabel("DoFs")
        axes[1].set_xlabel("wall time (s)")
        for ax in axes:
            ax.set_ylabel(labels[case])
            ax.grid(True, which="both", alpha=0.3)
        axes[0].legend(fontsize=8)
        fig.suptitle(case)
        fig.tight_layout()
        fig.savefig(os.path.join(OUT, case.replace(" ", "_").replace(
            "-", "_").lower() + ".png"), dpi=110)
        plt.close(fig)

    fig, ax = plt.subplots(figsize=(6, 4))
    for label, probe in sedov_profiles.items():
        r = [math.hypot(x, y) for x, y in zip(probe["x"], probe["y"])]
        ax.plot(r, probe["density"], label=label,
                lw=2 if label == "FV reference" else 1)
    ax.set_xlabel("r (m)")
    ax.set_ylabel("density (kg/m^3) along the diagonal")
    ax.axvline((SEDOV_ENERGY / 0.984) ** 0.25, color="k", lw=0.5, ls=":")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(OUT, "sedov_profile.png"), dpi=110)
    plt.close(fig)
    print("Tables and plots in", OUT)


if __name__ == "__main__":
    main()
