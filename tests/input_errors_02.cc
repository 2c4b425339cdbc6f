// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// The bad-input corpus (issue 11): each case runs the regolith executable
// (directly on 1 rank, under mpirun on 2) on a small valid 1D or 2D case made
// malformed in one way: the file, the command line, values and ranges,
// expressions, boundaries, probes, output directories, materials, meshes and
// resumes. Each must end within 60 s (no hang, also when only one rank finds
// the error) with the documented exit status (1: bad input), a message on
// stderr that names the file or entry, and nothing written: the output
// directory does not exist afterwards, or, for resumes, is unchanged.
// The last cases are runs that turn unphysical in their first and only step
// (Courant number 50, no step retries): exit status 2, the step named, and
// the last good state written (the checkpoint of step 0), not a success.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

namespace
{
  namespace fs = std::filesystem;

  const std::string base_1d = R"(set Dimension = 1
subsection Geometry
  set Global refinements = 4
end
subsection Initial conditions
  subsection Expressions
    set Density = 1 + 0.1*x
  end
end
subsection Boundary conditions
  set Types = 0: outflow, 1: outflow
end
subsection Discretization
  set Polynomial degree = 1
end
subsection Time stepping
  set End time = 0.01
end
subsection Output
  set Output directory = out
  set Screen output = quiet
end
)";

  const std::string base_2d = R"(set Dimension = 2
subsection Geometry
  set Global refinements = 2
end
subsection Discretization
  set Polynomial degree = 1
end
subsection Time stepping
  set End time = 0.01
end
subsection Output
  set Output directory = out
  set Screen output = quiet
end
)";

  struct Case
  {
    std::string              name;
    std::string              file_text; ///< written to case.prm
    std::vector<std::string> arguments; ///< after the file name
    std::string              expected;  ///< must appear in stderr
    unsigned int             ranks  = 1;
    int                      status = 1;
    /// Runs before the case (e.g. a valid run that leaves a checkpoint).
    std::vector<std::string> setup_arguments = {};
  };

  std::string
  executable()
  {
    // The tests run in build/tests/NAME.release/; regolith is in build/.
    for (fs::path p = fs::current_path(); !p.empty() && p != p.root_path();
         p          = p.parent_path())
      if (fs::is_regular_file(p / "regolith"))
        return (p / "regolith").string();
    return "regolith";
  }

  std::string
  quote(const std::string &s)
  {
    std::string q = "'";
    for (const char c : s)
      q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
  }

  /// Exit status of a command run through the shell within 60 s; 124 means
  /// it was killed at the time limit.
  int
  run(const std::string &command)
  {
    const int status = std::system(("timeout -k 5 60 " + command).c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
  }

  std::string
  command(const Case &c, const std::vector<std::string> &arguments)
  {
    std::string line =
      c.ranks > 1 ? "mpirun -np " + std::to_string(c.ranks) + " " : "";
    line += quote(executable());
    for (const auto &a : arguments)
      line += " " + quote(a);
    return line;
  }

  /// Names and sizes of everything under @p directory ("" if missing).
  std::string
  listing(const std::string &directory)
  {
    if (!fs::exists(directory))
      return "";
    std::vector<std::string> entries;
    for (const auto &e : fs::recursive_directory_iterator(directory))
      entries.push_back(e.path().string() + " " +
                        (e.is_regular_file() ? std::to_string(e.file_size()) :
                                               std::string("dir")));
    std::sort(entries.begin(), entries.end());
    std::string text;
    for (const auto &e : entries)
      text += e + "\n";
    return text;
  }

  std::string
  read(const std::string &file)
  {
    std::ifstream      in(file);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }

  std::string
  replaced(std::string text, const std::string &from, const std::string &to)
  {
    const auto at = text.find(from);
    if (at != std::string::npos)
      text.replace(at, from.size(), to);
    return text;
  }

  std::vector<Case>
  corpus()
  {
    const std::string set = "--set";
    std::vector<Case> cases;
    const auto        add = [&](const std::string              &name,
                         const std::string              &text,
                         const std::vector<std::string> &args,
                         const std::string              &expected,
                         const unsigned int              ranks = 1) {
      cases.push_back({name, text, args, expected, ranks});
    };
    const auto bad_set = [&](const std::string &name,
                             const std::string &assignment,
                             const std::string &expected,
                             const unsigned int ranks = 1,
                             const std::string &text  = base_1d) {
      add(name, text, {set, assignment}, expected, ranks);
    };

    // The file and the command line.
    add("missing file", "", {"--no-file"}, "cannot open parameter file");
    add("empty file", "", {}, "the parameter file is empty");
    add("comments only", "# nothing\n\n   # more\n", {}, "is empty");
    add("unknown entry", base_1d + "set Colour = red\n", {}, "Colour");
    add("unknown subsection",
        base_1d + "subsection Physics\n  set Gamma = 2\nend\n",
        {},
        "Physics");
    add("missing end",
        base_1d + "subsection Geometry\n  set Global refinements = 3\n",
        {},
        "unequal numbers of 'subsection' and 'end'");
    add("--set without argument", base_1d, {set}, "--set needs an argument");
    add("--set without '='", base_1d, {set, "Dimension"}, "--set Dimension");
    add("--set of an unknown entry",
        base_1d,
        {set, "Geometry/Colour=red"},
        "Colour");
    add("--refinement-study without argument",
        base_1d,
        {"--refinement-study"},
        "--refinement-study needs an argument");
    add("--refinement-study 1",
        base_1d,
        {"--refinement-study", "1"},
        "--refinement-study");
    add("unknown option", base_1d, {"--fast"}, "unknown option '--fast'");
    add("two parameter files",
        base_1d,
        {"other.prm"},
        "give one parameter file");

    // Values and ranges.
    bad_set("degree out of range",
            "Discretization/Polynomial degree=9",
            "Discretization/Polynomial degree");
    bad_set("dimension 4", "Dimension=4", "Dimension");
    bad_set("unknown driver", "Driver=spectral", "Driver");
    bad_set("unknown flux",
            "Discretization/Numerical flux=Roe",
            "Numerical flux");
    bad_set("unknown scheme", "Time stepping/Scheme=Euler", "Scheme");
    bad_set("Courant number 0",
            "Time stepping/Courant number=0",
            "Time stepping/Courant number");
    bad_set("end time 0", "Time stepping/End time=0", "Time stepping/End time");
    bad_set("negative end time", "Time stepping/End time=-1", "End time");
    bad_set("zero subdivisions", "Geometry/Box/Subdivisions=0", "Subdivisions");
    bad_set("inverted box",
            "Geometry/Box/Upper corner=-1",
            "Geometry/Box/Upper corner");
    bad_set("statistics interval 0",
            "Output/Statistics interval=0",
            "Statistics interval");
    bad_set("adaptive levels exclude the mesh",
            "Mesh refinement/Enable=true",
            "Mesh refinement/Maximum level");
    add("interface refinement with one material",
        base_1d,
        {set,
         "Mesh refinement/Enable=true",
         set,
         "Mesh refinement/Maximum level=5",
         set,
         "Mesh refinement/Criteria=interface"},
        "'interface' needs several materials");

    // Initial data.
    bad_set("negative density expression",
            "Initial conditions/Expressions/Density=1 - 2*x",
            "Initial conditions/Expressions/Density");
    bad_set("negative density on 2 ranks",
            "Initial conditions/Expressions/Density=1 - 2*x",
            "Initial conditions/Expressions/Density",
            2);
    bad_set("density that is not finite",
            "Initial conditions/Expressions/Density=1/(x - 0.3)",
            "Initial conditions/Expressions/Density");
    bad_set("negative ideal-gas pressure",
            "Initial conditions/Expressions/Pressure=-1 + 0.5*x",
            "Initial conditions/Expressions/Pressure");
    bad_set("velocity that is not a number",
            "Initial conditions/Expressions/Velocity=sqrt(x - 2)",
            "Initial conditions/Expressions/Velocity");
    bad_set("unparsable expression",
            "Initial conditions/Expressions/Density=rho0*(1+x)",
            "Initial conditions/Expressions/Density");
    bad_set("malformed constants",
            "Initial conditions/Expressions/Constants=a",
            "Initial conditions/Expressions/Constants");
    bad_set("Riemann state with negative density",
            "Initial conditions/Riemann problem/Left state=-1, 0, 1",
            "Riemann problem/Left state",
            1,
            replaced(base_1d,
                     "subsection Initial conditions\n",
                     "subsection Initial conditions\n  set Type = Riemann "
                     "problem\n"));

    // Boundaries.
    bad_set("boundary id that does not exist",
            "Boundary conditions/Types=7: outflow",
            "Boundary conditions/Types");
    bad_set("periodic on one side only",
            "Boundary conditions/Types=0: periodic, 1: outflow",
            "periodic must be set on both");
    bad_set("unknown boundary type",
            "Boundary conditions/Types=0: absorbing",
            "Boundary conditions/Types");
    bad_set("exact solution without one",
            "Boundary conditions/Types=0: exact solution",
            "Boundary conditions/Types");

    // Line probes.
    add("probe point outside (1D)",
        base_1d,
        {set,
         "Output/Line probe/Number of points=5",
         set,
         "Output/Line probe/End point=1.5"},
        "Output/Line probe/End point");
    add("probe point outside (2D, 2 ranks)",
        base_2d,
        {set,
         "Output/Line probe/Number of points=5",
         set,
         "Output/Line probe/Start point=-0.5, 0.5"},
        "Output/Line probe/Start point",
        2);
    bad_set("probe with one point",
            "Output/Line probe/Number of points=1",
            "Output/Line probe/Number of points");

    // Output directories.
    bad_set("output directory under a file",
            "Output/Output directory=a_file/out",
            "Output/Output directory");
    bad_set("output directory under /proc",
            "Output/Output directory=/proc/regolith_out",
            "Output/Output directory");
    bad_set("output directory under /proc on 2 ranks",
            "Output/Output directory=/proc/regolith_out",
            "Output/Output directory",
            2,
            base_2d);
    bad_set("empty output directory name",
            "Output/Output directory=",
            "Output/Output directory");
    bad_set("output directory in use",
            "Output/Output directory=locked",
            "in use by another regolith run");

    // Materials.
    bad_set("ideal gas gamma 1",
            "Material/Equation of state/Ideal gas/Gamma=1",
            "Material/Equation of state/Ideal gas/Gamma");
    bad_set("unknown EOS",
            "Material/Equation of state/Model=van der Waals",
            "Model");
    bad_set("unknown Tillotson set",
            "Material/Equation of state/Tillotson/Parameter set=cheese",
            "Parameter set");
    bad_set("isentropic vortex in a stiffened gas",
            "Material/Equation of state/Model=stiffened gas",
            "Initial conditions/Type",
            1,
            replaced(base_2d,
                     "subsection Discretization",
                     "subsection Initial conditions\n  set Type = isentropic "
                     "vortex\nend\nsubsection Discretization"));

    // Solids (doc/solids.md), on a 1D aluminium bar with strength.
    const std::string solid_1d = R"(set Dimension = 1
subsection Geometry
  subsection Box
    set Subdivisions = 16
  end
end
subsection Boundary conditions
  set Types = 0: reflective wall, 1: outflow
end
subsection Discretization
  set Polynomial degree = 1
  set Numerical flux    = local Lax-Friedrichs
end
subsection Time stepping
  set End time = 1e-6
end
subsection Output
  set Output directory = out
  set Screen output = quiet
end
subsection Multi-material
  set Number of materials = 1
  subsection Material 1
    set Name = aluminium
    subsection Equation of state
      set Model = Mie-Gruneisen
    end
    subsection Constitutive model
      set Model = von Mises
    end
    subsection Initial state
      set Density  = 7830
      set Velocity = -100
      set Pressure = 0
    end
  end
end
)";
    const std::string model    = "Multi-material/Material 1/Constitutive model";
    bad_set("von Mises on an ideal gas",
            "Multi-material/Material 1/Equation of state/Model=ideal gas",
            model + "/Model",
            1,
            solid_1d);
    bad_set("shear modulus 0",
            model + "/Von Mises/Shear modulus=0",
            model + "/Von Mises/Shear modulus",
            1,
            solid_1d);
    bad_set("negative yield strength",
            model + "/Von Mises/Yield strength=-1",
            "Yield strength",
            1,
            solid_1d);
    add("epsilon-alpha with porosity 1",
        solid_1d,
        {set,
         model + "/Model=epsilon-alpha",
         set,
         model + "/Epsilon-alpha/Initial porosity=1"},
        "Epsilon-alpha/Initial porosity");
    add("P-alpha with porosity 1",
        solid_1d,
        {set,
         model + "/Model=P-alpha",
         set,
         model + "/P-alpha/Initial porosity=1"},
        "P-alpha/Initial porosity");
    bad_set("HLLC with a solid",
            "Discretization/Numerical flux=HLLC",
            "Discretization/Numerical flux",
            1,
            solid_1d);
    bad_set("a solid at degree 3",
            "Discretization/Polynomial degree=3",
            "Discretization/Polynomial degree",
            2,
            solid_1d);

    // Resumes (after a valid run that leaves a checkpoint in out/).
    const std::vector<std::string> checkpointed = {
      set,
      "Checkpointing/Interval=1",
      set,
      "Time stepping/Maximum number of steps=2"};
    bad_set("resume without a checkpoint",
            "Checkpointing/Resume=true",
            "Checkpointing/Resume");
    cases.push_back({"resume with another degree",
                     base_1d,
                     {set,
                      "Checkpointing/Resume=true",
                      set,
                      "Discretization/Polynomial degree=2"},
                     "egree",
                     1,
                     1,
                     checkpointed});
    cases.push_back(
      {"resume on another mesh (2 ranks)",
       base_2d,
       {set, "Checkpointing/Resume=true", set, "Geometry/Box/Subdivisions=2"},
       "checkpoint",
       2,
       1,
       checkpointed});
    // Runs that turn unphysical in their last step.
    for (const unsigned int ranks : {1u, 2u})
      cases.push_back({"Courant number 50, one step",
                       base_1d,
                       {set,
                        "Time stepping/Courant number=50",
                        set,
                        "Time stepping/Maximum number of steps=1",
                        set,
                        "Time stepping/End time=1",
                        set,
                        "Time stepping/Step retries=0",
                        set,
                        "Initial conditions/Expressions/Pressure=1 + "
                        "0.5*sin(6.28*x)"},
                       "Unphysical state after step 1",
                       ranks,
                       2});
    return cases;
  }
} // namespace


int
main()
{
  std::ofstream("a_file") << "a regular file\n";
  const auto   cases     = corpus();
  unsigned int n_correct = 0;
  for (unsigned int i = 0; i < cases.size(); ++i)
    {
      const Case &c = cases[i];
      fs::remove_all("out");
      fs::remove_all("locked");
      std::ofstream("case.prm") << c.file_text;
      std::vector<std::string> arguments = {"case.prm"};
      if (!c.arguments.empty() && c.arguments[0] == "--no-file")
        arguments = {"no_such_file.prm"};
      else
        arguments.insert(arguments.end(),
                         c.arguments.begin(),
                         c.arguments.end());
      if (c.name == "two parameter files")
        std::ofstream("other.prm") << c.file_text;

      if (!c.setup_arguments.empty())
        {
          std::vector<std::string> setup = {"case.prm"};
          setup.insert(setup.end(),
                       c.setup_arguments.begin(),
                       c.setup_arguments.end());
          run(command(c, setup) + " > /dev/null 2>&1");
        }
      // Another run holds the directory: take its lock here.
      int lock = -1;
      if (c.name == "output directory in use")
        {
          fs::create_directories("locked");
          lock = ::open("locked/.regolith.lock", O_RDWR | O_CREAT, 0644);
          ::flock(lock, LOCK_EX | LOCK_NB);
        }
      const std::string before = listing("out") + listing("locked");
      const int         status =
        run(command(c, arguments) + " > stdout.txt 2> stderr.txt");
      if (lock >= 0)
        ::close(lock);
      const std::string after   = listing("out") + listing("locked");
      const std::string message = read("stderr.txt");

      const bool right_status = status == c.status;
      const bool named        = message.find(c.expected) != std::string::npos;
      // Bad input writes nothing; an unphysical run its last good state.
      const bool nothing =
        c.status == 1 ? after == before :
                        fs::is_directory("out/checkpoints/checkpoint_00000000");
      n_correct += right_status && named && nothing;
      std::cout << i + 1 << " " << c.name << " (" << c.ranks << " rank"
                << (c.ranks > 1 ? "s" : "") << "): exit " << status
                << (status == 124 ? " (time limit)" : "") << ", names '"
                << c.expected << "': " << (named ? "yes" : "no")
                << (c.status == 1 ? ", nothing written: " :
                                    ", last good state written: ")
                << (nothing ? "yes" : "no") << std::endl;
      if (!(right_status && named && nothing))
        std::cout << "   stderr: " << message.substr(0, 400) << std::endl;
    }
  std::cout << n_correct << " of " << cases.size()
            << " cases ended as documented" << std::endl;
}
