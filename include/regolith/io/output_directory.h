// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/mpi.h>

#include <string>
#include <vector>

namespace regolith::io
{
  /**
   * The output directory of a run, held for the run's lifetime: creates it
   * (and missing parents) on rank 0 and takes an exclusive lock on
   * `DIR/.regolith.lock` (flock, released by the kernel if the process
   * dies), so that a second run on the same directory is refused instead of
   * corrupting the first one's checkpoints. Collective: every rank gets the
   * same InputError, naming @p entry, if the directory cannot be created or
   * written, or is locked by another run.
   *
   * On destruction the lock file is removed and, if the run wrote nothing
   * (an input error found later), so are the directories it created: bad
   * input leaves no output behind.
   */
  class OutputDirectory
  {
  public:
    OutputDirectory(const std::string &path,
                    const std::string &entry,
                    MPI_Comm           comm);
    ~OutputDirectory();

    OutputDirectory(const OutputDirectory &) = delete;
    OutputDirectory &
    operator=(const OutputDirectory &) = delete;

    const std::string &
    path() const
    {
      return directory;
    }

  private:
    std::string              directory;
    bool                     root;
    int                      lock_fd = -1;
    std::vector<std::string> created; ///< deepest first
  };
} // namespace regolith::io
