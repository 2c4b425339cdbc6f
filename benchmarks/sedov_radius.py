#!/usr/bin/python3
"""Shock radius, cell counts and their ratios of the Sedov runs
(benchmarks/sedov_amr.sh). Usage: sedov_radius.py <benchmark_results>.

Two measures of the shock radius at the last output:
- radially averaged: the density of the final VTU output (all nodes of the
  higher-order cells, all ranks' pieces) averaged over shells of width
  0.0025; the radius is where this profile falls to (1 + peak)/2 outside
  its peak (linear interpolation);
- diagonal: the same on the density of the last line probe (the diagonal).
"""
import base64
import csv
import glob
import json
import math
import os
import re
import struct
import sys
import zlib

import numpy as np


def read_array(text, dtype):
    """A zlib-compressed, base64-encoded VTK DataArray (UInt32 header)."""
    text = text.strip()
    n_blocks = struct.unpack('<I', base64.b64decode(text[:8])[:4])[0]
    header_bytes = (3 + n_blocks) * 4
    header_length = 4 * ((header_bytes + 2) // 3)
    sizes = struct.unpack('<%dI' % (3 + n_blocks),
                          base64.b64decode(text[:header_length])
                          [:header_bytes])[3:]
    data = base64.b64decode(text[header_length:])
    blocks, position = [], 0
    for size in sizes:
        blocks.append(zlib.decompress(data[position:position + size]))
        position += size
    return np.frombuffer(b''.join(blocks), dtype=dtype)


def load_vtu(path):
    text = open(path).read()
    points = re.search(r'<Points>\s*<DataArray[^>]*>(.*?)</DataArray>', text,
                       re.S).group(1)
    density = re.search(r'<DataArray[^>]*Name="density"[^>]*>(.*?)</DataArray>',
                        text, re.S).group(1)
    return read_array(points, '<f4').reshape(-1, 3), read_array(density, '<f4')


def half_jump(r, rho):
    """Where rho(r) (sorted by r) falls to (1 + peak)/2 outside the peak."""
    i = int(np.nanargmax(rho))
    half = 0.5 * (1. + rho[i])
    j = i
    while j + 1 < len(rho) and rho[j + 1] > half:
        j += 1
    return (r[j] + (rho[j] - half) / (rho[j] - rho[j + 1]) * (r[j + 1] - r[j]),
            r[i], rho[i])


def radial_average(directory, width=0.0025):
    last = sorted(glob.glob(os.path.join(directory, 'solution_*.pvtu')))[-1]
    pieces = glob.glob(last.replace('.pvtu', '.*.vtu'))
    points, density = zip(*(load_vtu(p) for p in pieces))
    points, density = np.concatenate(points), np.concatenate(density)
    r = np.hypot(points[:, 0], points[:, 1])
    shell = (r / width).astype(int)
    n = shell.max() + 1
    counts = np.bincount(shell, minlength=n)
    sums = np.bincount(shell, weights=density, minlength=n)
    mean = np.where(counts > 0, sums / np.maximum(counts, 1), np.nan)
    return half_jump((np.arange(n) + 0.5) * width, mean)


def diagonal(directory):
    probe = sorted(glob.glob(os.path.join(directory, 'line_probe_*.csv')))[-1]
    rows = list(csv.DictReader(open(probe)))
    r = np.array([math.hypot(float(p['x']), float(p['y'])) for p in rows])
    return half_jump(r, np.array([float(p['density']) for p in rows]))


results = {}
for case in ('sedov_amr', 'sedov_uniform'):
    d = os.path.join(sys.argv[1], case)
    if not os.path.exists(os.path.join(d, 'summary.json')):
        continue
    s = json.load(open(os.path.join(d, 'summary.json')))
    cells = [int(row['n_cells'])
             for row in csv.DictReader(open(os.path.join(d, 'statistics.csv')))]
    averaged, along = radial_average(d), diagonal(d)
    results[case] = (averaged[0], along[0], s['n_cells'], max(cells))
    print(f"{case}: t = {s['final_time']:.4f}, shock radius {averaged[0]:.4f} "
          f"radially averaged (peak {averaged[2]:.3f} at r = {averaged[1]:.4f}), "
          f"{along[0]:.4f} on the diagonal; exact 0.75; cells final "
          f"{s['n_cells']}, max {max(cells)}; {s['n_steps']} steps, wall "
          f"{s['wall_time']:.1f} s")
if len(results) == 2:
    a, u = results['sedov_amr'], results['sedov_uniform']
    print(f"AMR / uniform: shock radius {a[0] / u[0]:.4f} radially averaged "
          f"({100 * abs(a[0] / u[0] - 1):.2f} % off), {a[1] / u[1]:.4f} on the "
          f"diagonal ({100 * abs(a[1] / u[1] - 1):.2f} % off); cells final "
          f"{a[2] / u[2]:.3f}, max {a[3] / u[2]:.3f}")
