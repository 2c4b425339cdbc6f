#!/usr/bin/python3
# SPDX-License-Identifier: LGPL-2.1-or-later
# SPDX-FileCopyrightText: 2026 the regolith authors
"""Figures of the strong-shock suite (doc/figures/).

    /usr/bin/python3 scripts/plot_strong_shocks.py dmr OUTPUT_DIR [PNG]
        density contours (30 levels, 1.73 to 20.92 as in Woodward & Colella
        1984) of the last solution_*.pvtu of a double Mach reflection run
    /usr/bin/python3 scripts/plot_strong_shocks.py profile PNG TITLE
        LABEL=PROBE.csv [LABEL=PROBE.csv ...] [--reference REF.csv]
        [--radial] [--noh T] [--sedov T]
        density along line probes; --radial plots against the distance from
        the first point; --noh/--sedov add the exact/similarity density at
        time T (gamma 5/3 resp. 1.4, the set-ups of noh_2d.prm/sedov_2d.prm)

Reads deal.II's zlib-compressed VTU without VTK.
"""
import base64
import csv
import glob
import math
import os
import re
import struct
import sys
import zlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def decode_array(text, dtype):
    """A VTK 'binary' DataArray with the zlib compressor (UInt32 header)."""
    text = "".join(text.split())
    first = base64.b64decode(text[:24])
    nblocks = struct.unpack("<I", first[:4])[0]
    header_bytes = 4 * (3 + nblocks)
    header_chars = 4 * ((header_bytes + 2) // 3)
    header = struct.unpack("<%dI" % (3 + nblocks),
                           base64.b64decode(text[:header_chars])[:header_bytes])
    data = base64.b64decode(text[header_chars:])
    out, pos = b"", 0
    for size in header[3:]:
        out += zlib.decompress(data[pos:pos + size])
        pos += size
    return np.frombuffer(out, dtype=dtype)


def read_vtu(name, field):
    with open(name) as f:
        xml = f.read()
    arrays = re.findall(r'<DataArray([^>]*)>(.*?)</DataArray>', xml, re.S)
    points = values = None
    types = {"Float32": "<f4", "Float64": "<f8"}
    for attributes, body in arrays:
        kind = re.search(r'type="(\w+)"', attributes).group(1)
        name_match = re.search(r'Name="(\w+)"', attributes)
        if name_match is None and 'NumberOfComponents="3"' in attributes:
            points = decode_array(body, types[kind]).reshape(-1, 3)
        elif name_match and name_match.group(1) == field:
            values = decode_array(body, types[kind])
    return points, values


def plot_dmr(directory, png):
    records = sorted(glob.glob(os.path.join(directory, "solution_*.pvtu")))
    last = records[-1]
    with open(last) as f:
        pieces = re.findall(r'Source="([^"]+)"', f.read())
    xs, ys, rho = [], [], []
    for piece in pieces:
        p, v = read_vtu(os.path.join(directory, piece), "density")
        xs.append(p[:, 0])
        ys.append(p[:, 1])
        rho.append(v)
    x, y, rho = np.concatenate(xs), np.concatenate(ys), np.concatenate(rho)
    keep = x <= 3.0
    from scipy.interpolate import griddata
    gx, gy = np.meshgrid(np.linspace(0, 3, 1201), np.linspace(0, 1, 401))
    grid = griddata((x[keep], y[keep]), rho[keep], (gx, gy), method="linear")
    fig, ax = plt.subplots(figsize=(12, 4.4))
    ax.contour(gx, gy, grid, levels=np.linspace(1.731, 20.92, 30),
               colors="k", linewidths=0.5)
    ax.set_aspect("equal")
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_title("Double Mach reflection, density, 30 contours 1.731-20.92 "
                 "(%s)" % os.path.basename(os.path.normpath(directory)))
    fig.tight_layout()
    fig.savefig(png, dpi=130)
    print("wrote", png, "from", last, "density range %.3f %.3f"
          % (np.nanmin(rho), np.nanmax(rho)))


def read_probe(name, radial):
    with open(name) as f:
        rows = list(csv.DictReader(f))
    p = np.array([[float(r[k]) for k in "xyz"] for r in rows])
    rho = np.array([float(r["density"]) for r in rows])
    s = np.linalg.norm(p - p[0], axis=1) if radial else p[:, 0]
    return s, rho


def sedov_density(r, t, gamma=1.4, energy=0.311357, rho0=1.0, nu=2):
    from scipy.integrate import solve_ivp
    d = 2.0 / (nu + 2)
    a = (d - 1) / d

    def rhs(xi, y):
        G, U, P = y
        W = U - xi
        dU = (-a * U * W + (nu - 1) * gamma * P * U / (G * xi)
              + 2 * a * P / G) / (W * W - gamma * P / G)
        dG = -G * (dU + (nu - 1) * U / xi) / W
        return [dG, dU, P * (gamma * dG / G - 2 * a / W)]
    y0 = [(gamma + 1) / (gamma - 1), 2 / (gamma + 1), 2 / (gamma + 1)]
    sol = solve_ivp(rhs, [1, 1e-4], y0, rtol=1e-10, atol=1e-14,
                    dense_output=True)
    xi = np.linspace(1, 1e-4, 20001)
    G, U, P = sol.sol(xi)
    integral = -np.trapz((G * U ** 2 / 2 + P / (gamma - 1)) * xi ** (nu - 1),
                         xi)
    alpha = 2 * math.pi * d * d * integral
    R = (energy * t * t / (alpha * rho0)) ** (1 / (nu + 2))
    out = np.where(r < R, rho0 * np.interp(r / R, xi[::-1], G[::-1]), rho0)
    return out, R


def plot_profile(png, title, items, reference, radial, noh, sedov):
    fig, ax = plt.subplots(figsize=(7, 4.5))
    if reference:
        s, rho = read_probe(reference, radial)
        ax.plot(s, rho, "k-", lw=1, label="reference")
    for item in items:
        label, name = item.rsplit("=", 1)
        s, rho = read_probe(name, radial)
        ax.plot(s, rho, lw=1, label=label)
    if noh is not None:
        r = np.linspace(1e-4, s[-1], 2000)
        ax.plot(r, np.where(r < noh / 3, 16.0, 1 + noh / r), "k--", lw=1,
                label="exact")
    if sedov is not None:
        r = np.linspace(0, s[-1], 2000)
        rho, R = sedov_density(r, sedov)
        ax.plot(r, rho, "k--", lw=1, label="similarity (R = %.4f)" % R)
    ax.set_xlabel("r" if radial else "x")
    ax.set_ylabel("density")
    ax.set_title(title)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(png, dpi=130)
    print("wrote", png)


if __name__ == "__main__":
    if len(sys.argv) >= 3 and sys.argv[1] == "dmr":
        plot_dmr(sys.argv[2], sys.argv[3] if len(sys.argv) > 3 else
                 "doc/figures/double_mach_reflection.png")
    elif len(sys.argv) >= 5 and sys.argv[1] == "profile":
        rest = sys.argv[4:]
        opts = {"--reference": None, "--noh": None, "--sedov": None}
        items, radial, i = [], False, 0
        while i < len(rest):
            if rest[i] == "--radial":
                radial = True
            elif rest[i] in opts:
                opts[rest[i]] = rest[i + 1]
                i += 1
            else:
                items.append(rest[i])
            i += 1
        plot_profile(sys.argv[2], sys.argv[3], items, opts["--reference"],
                     radial,
                     float(opts["--noh"]) if opts["--noh"] else None,
                     float(opts["--sedov"]) if opts["--sedov"] else None)
    else:
        sys.exit(__doc__)
