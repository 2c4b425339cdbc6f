#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-2.1-or-later
"""Writes a copy of deal.II's step-67 set up for the throughput benchmark.

Usage: patch_step67.py <step-67.cc> <output.cc> <dim> <degree> <refinements>

Changes only run parameters, never the numerics: the dimension, degree and
global refinements (test case 0, the isentropic vortex on [0,10]x[-5,5]^(d-1)
with 4^d coarse cells); the loop stops after $STEP67_STEPS time steps (read
at run time; unlimited if unset); no VTU output
(the errors are still printed, also at the end). In 3D, test case 0 becomes the vortex tube
along z (the 2D solution, independent of z, zero z-momentum), since step-67
defines it in 2D only.
"""
import re
import sys

src, out, dim, degree, refinements = sys.argv[1:6]
text = open(src).read()


def sub(pattern, replacement, count=1):
    global text
    new, n = re.subn(pattern, replacement, text, count=count)
    if n != count:
        sys.exit(f"patch_step67.py: pattern not found: {pattern}")
    text = new


sub(r"constexpr unsigned int dimension\s*=\s*\d+;",
    f"constexpr unsigned int dimension = {dim};")
sub(r"constexpr unsigned int fe_degree\s*=\s*\d+;",
    f"constexpr unsigned int fe_degree = {degree};")
sub(r"constexpr unsigned int n_global_refinements\s*=\s*\d+;",
    f"constexpr unsigned int n_global_refinements = {refinements};")
# Stop after the given number of steps.
sub(r"while \(time < final_time - 1e-12\)",
    "while (time < final_time - 1e-12 && timestep_number < max_steps)")
sub(r"(\n\s*)unsigned int timestep_number = 0;",
    r"\1unsigned int timestep_number = 0;"
    r'\1const char *steps_env = std::getenv("STEP67_STEPS");'
    r"\1const unsigned int max_steps ="
    r"\1  steps_env ? std::atoi(steps_env) : 1000000000;")
sub(r"(#include <deal.II/base/conditional_ostream.h>)",
    r"\1\n#include <cstdlib>")
# Keep the error report of output_results(), drop the VTU writing.
sub(r"\{\n(\s*)TimerOutput::Scope t\(timer, \"output\"\);",
    r'if (false)\n\1{\n\1TimerOutput::Scope t(timer, "output");')
# After the loop: the errors at the final time, the step count.
sub(r"(\n\s*)timer\.print_wall_time_statistics\(MPI_COMM_WORLD\);",
    r"\1output_results(1);"
    r'\1pcout << "Benchmark: " << timestep_number << " steps, final time " '
    r'<< time << ", last dt " << time_step << std::endl;'
    r"\1timer.print_wall_time_statistics(MPI_COMM_WORLD);")
if dim == "3":
    # The vortex tube: measure the distance in the x-y plane only.
    sub(r"(\n\s*)x0\[0\] = 5\.;",
        r"\1x0[0] = 5.;\1x0[dim - 1] = (dim == 3 ? x[dim - 1] : x0[dim - 1]);")
    sub(r"else if \(component == 2\)\n(\s*)return density \* v;",
        r"else if (component == 2)\n\1return density * v;\n"
        r"            else if (component == 3 && dim == 3)\n\1return 0.;")
open(out, "w").write(text)
