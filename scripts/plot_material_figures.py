#!/usr/bin/python3
# SPDX-License-Identifier: LGPL-2.1-or-later
# SPDX-FileCopyrightText: 2026 the regolith authors
"""Runs the four material-point cases and draws the three material figures.

    /usr/bin/python3 scripts/plot_material_figures.py [--regolith EXE]
                                                      [--work-dir DIR]
                                                      [--skip-run]

Runs `regolith parameter_files/material_point_*.prm` in DIR (default
build-mat/figures-run), reads the CSV files from DIR/output/material_point and
writes doc/figures/{hugoniot_cicm.png, temperature_uniaxial.png,
crush_curves.png}:
  1. Figure 1 analogue: pressure vs density Hugoniots of the solid CI/CM
     Tillotson fit and of the 50 % porous breakage-model material;
  2. Figure 2 analogue: temperature vs pressure under uniaxial strain to
     30 GPa from 10 K and 1600 K, with solidus and liquidus;
  3. crush curves (pressure vs porosity) for phi0 = 0.1 and 0.4 at equal bulk
     density 1260 kg/m^3.
Only Debian's python3-matplotlib (and the standard library) is needed.
"""
import argparse
import csv
import glob
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CASES = ["hugoniot_solid", "hugoniot_porous", "uniaxial_temperature",
         "crush_curves"]


def read_csv(path):
    """Returns the columns of a CSV file as a dict of float lists."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {key: [float(r[key]) for r in rows] for key in rows[0]}


def find_regolith():
    """build-mat/regolith if it exists, else the newest build*/regolith."""
    own = os.path.join(REPO, "build-mat", "regolith")
    if os.path.exists(own):
        return own
    candidates = glob.glob(os.path.join(REPO, "build*", "regolith"))
    return max(candidates, key=os.path.getmtime) if candidates else "regolith"


def run_cases(exe, work_dir):
    os.makedirs(work_dir, exist_ok=True)
    for case in CASES:
        prm = os.path.join(REPO, "parameter_files",
                           "material_point_" + case + ".prm")
        result = subprocess.run([exe, prm], cwd=work_dir,
                                capture_output=True, text=True)
        if result.returncode != 0:
            sys.exit("regolith failed on %s:\n%s%s"
                     % (prm, result.stdout, result.stderr))


def figure_hugoniot(data_dir, out):
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for name, label, style in [
            ("hugoniot_solid", "(1) solid CI/CM Tillotson", "k-"),
            ("hugoniot_porous", "(2) 50 % porous, breakage model", "C3--")]:
        d = read_csv(os.path.join(data_dir, name + ".csv"))
        ax.plot([r / 1e3 for r in d["density"]],
                [-s / 1e9 for s in d["stress_xx"]], style, label=label)
        crushed = [i for i, f in enumerate(d["porosity"]) if f < 1e-3]
        if name == "hugoniot_porous" and crushed:
            i = crushed[0]
            ax.plot(d["density"][i] / 1e3, -d["stress_xx"][i] / 1e9, "C3o",
                    label=r"pores crushed out ($\phi < 10^{-3}$)")
    ax.set_xlabel(r"density  [g/cm$^3$]")
    ax.set_ylabel(r"shock normal stress $-\sigma_{xx}$  [GPa]")
    ax.set_ylim(0, 100)
    ax.set_title("Hugoniots of CI/CM chondrite (cf. paper Fig. 1)")
    ax.grid(alpha=0.3)
    ax.legend(loc="upper left")
    fig.tight_layout()
    fig.savefig(out, dpi=150)


def figure_temperature(data_dir, out):
    fig, ax = plt.subplots(figsize=(6, 4.5))
    styles = {"T10": "C0", "T1600": "C1"}
    melt = None
    for path in sorted(glob.glob(
            os.path.join(data_dir, "uniaxial_temperature_*.csv"))):
        label = os.path.basename(path)[len("uniaxial_temperature_"):-4]
        start, phi = label.split("_")
        d = read_csv(path)
        ax.plot([p / 1e9 for p in d["pressure"]], d["temperature"],
                color=styles.get(start, "k"),
                linestyle="-" if phi == "phi0.05" else "--",
                label="from %s K, $\\phi_0$ = %s" % (start[1:], phi[3:]))
        if melt is None or max(d["pressure"]) > max(melt["pressure"]):
            melt = d
    pairs = sorted(zip(melt["pressure"], melt["solidus"], melt["liquidus"]))
    ax.plot([p / 1e9 for p, _, _ in pairs], [s for _, s, _ in pairs], "b-",
            lw=2, label="solidus")
    ax.plot([p / 1e9 for p, _, _ in pairs], [t for _, _, t in pairs], "r-",
            lw=2, label="liquidus")
    ax.set_xlim(0, 30)
    ax.set_xlabel("pressure  [GPa]")
    ax.set_ylabel("temperature  [K]")
    ax.set_title("Uniaxial strain compression (cf. paper Fig. 2)")
    ax.grid(alpha=0.3)
    ax.legend(loc="upper left", fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=150)


def figure_crush(data_dir, out):
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for name, color in [("phi0.1", "C0"), ("phi0.4", "C3")]:
        d = read_csv(os.path.join(data_dir, "crush_curves_" + name + ".csv"))
        pts = [(f, p / 1e9) for f, p in zip(d["porosity"], d["pressure"])
               if p > 0.]
        ax.semilogy([f for f, _ in pts], [p for _, p in pts], color=color,
                    label=r"$\phi_0$ = %s, grain %.0f kg/m$^3$"
                    % (name[3:], d["solid_density"][0]))
    ax.set_xlabel(r"porosity $\phi$")
    ax.set_ylabel("pressure  [GPa]")
    ax.set_title("Crush curves, uniaxial strain, bulk density 1.26 g/cm$^3$")
    ax.grid(alpha=0.3, which="both")
    ax.legend(loc="upper right")
    fig.tight_layout()
    fig.savefig(out, dpi=150)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--regolith", default=find_regolith(),
                        help="the regolith executable")
    parser.add_argument("--work-dir",
                        default=os.path.join(REPO, "build-mat",
                                             "figures-run"),
                        help="directory in which the cases run")
    parser.add_argument("--skip-run", action="store_true",
                        help="only plot existing CSV files")
    args = parser.parse_args()
    if not args.skip_run:
        exe = args.regolith
        if os.sep in exe:
            exe = os.path.abspath(exe)
        run_cases(exe, os.path.abspath(args.work_dir))
    data_dir = os.path.join(args.work_dir, "output", "material_point")
    fig_dir = os.path.join(REPO, "doc", "figures")
    os.makedirs(fig_dir, exist_ok=True)
    figure_hugoniot(data_dir, os.path.join(fig_dir, "hugoniot_cicm.png"))
    figure_temperature(data_dir,
                       os.path.join(fig_dir, "temperature_uniaxial.png"))
    figure_crush(data_dir, os.path.join(fig_dir, "crush_curves.png"))
    print("wrote", ", ".join(sorted(os.listdir(fig_dir))), "in", fig_dir)


if __name__ == "__main__":
    main()
