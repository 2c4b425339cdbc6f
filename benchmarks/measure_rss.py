#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-2.1-or-later
"""Runs a command and appends its peak resident set size (kB) to a file.

Usage (one per MPI rank): mpirun -np N measure_rss.py <file> <command...>
Each rank's wrapper adds one line "<rank> <peak RSS kB>"; the sum over the
lines is the program's peak memory.
"""
import os
import resource
import subprocess
import sys

result = subprocess.run(sys.argv[2:])
peak_kb = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
rank = os.environ.get("OMPI_COMM_WORLD_RANK", os.environ.get("PMI_RANK", "0"))
with open(sys.argv[1], "a") as f:
    f.write(f"{rank} {peak_kb}\n")
sys.exit(result.returncode)
