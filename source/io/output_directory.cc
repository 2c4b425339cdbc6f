// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <deal.II/base/mpi.h>

#include <regolith/base/exceptions.h>
#include <regolith/io/output_directory.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

namespace regolith::io
{
  namespace fs = std::filesystem;

  namespace
  {
    const char *lock_name = ".regolith.lock";

    /// Creates @p path and its missing parents; records those it made,
    /// deepest first. Returns an error text or "".
    std::string
    create_directories(const fs::path &path, std::vector<std::string> &created)
    {
      std::vector<fs::path> missing;
      std::error_code       error;
      for (fs::path p = path; !p.empty(); p = p.parent_path())
        {
          if (fs::exists(p, error))
            {
              if (!fs::is_directory(p, error))
                return "'" + p.string() + "' exists and is not a directory";
              break;
            }
          missing.push_back(p);
          if (p == p.parent_path())
            break;
        }
      for (auto p = missing.rbegin(); p != missing.rend(); ++p)
        {
          if (::mkdir(p->c_str(), 0777) != 0 && errno != EEXIST)
            return "cannot create '" + p->string() +
                   "': " + std::strerror(errno);
          created.insert(created.begin(), p->string());
        }
      return "";
    }
  } // namespace


  OutputDirectory::OutputDirectory(const std::string &path,
                                   const std::string &entry,
                                   MPI_Comm           comm)
    : directory(path)
    , root(dealii::Utilities::MPI::this_mpi_process(comm) == 0)
  {
    std::string error;
    if (root)
      {
        if (path.empty())
          error = "is empty";
        if (error.empty())
          error = create_directories(fs::path(path), created);
        if (error.empty())
          {
            const std::string lock = path + "/" + lock_name;
            lock_fd = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
            if (lock_fd < 0)
              error = "cannot write to '" + path + "': " + std::strerror(errno);
            else if (::flock(lock_fd, LOCK_EX | LOCK_NB) != 0)
              {
                char      owner[64] = {};
                const int n = ::pread(lock_fd, owner, sizeof(owner) - 1, 0);
                error = "'" + path + "' is in use by another regolith run" +
                        (n > 0 ? " (pid " + std::string(owner, n) + ")" : "") +
                        "; wait for it to finish or choose another directory";
                ::close(lock_fd);
                lock_fd = -1;
              }
            else
              {
                const std::string pid = std::to_string(::getpid());
                if (::ftruncate(lock_fd, 0) != 0 ||
                    ::pwrite(lock_fd, pid.data(), pid.size(), 0) !=
                      static_cast<ssize_t>(pid.size()))
                  error =
                    "cannot write to '" + path + "': " + std::strerror(errno);
              }
          }
      }
    error = dealii::Utilities::MPI::broadcast(comm, error, 0);
    if (!error.empty())
      {
        if (root)
          {
            if (lock_fd >= 0)
              ::close(lock_fd);
            lock_fd = -1;
            std::error_code ignored;
            for (const auto &d : created)
              fs::remove(d, ignored);
          }
        throw InputError("Parameter <" + entry + ">: " + error);
      }
  }


  OutputDirectory::~OutputDirectory()
  {
    if (!root || lock_fd < 0)
      return;
    std::error_code ignored;
    fs::remove(fs::path(directory) / lock_name, ignored);
    ::close(lock_fd);
    // fs::remove() removes only empty directories: what a run wrote stays.
    for (const auto &d : created)
      fs::remove(d, ignored);
  }
} // namespace regolith::io
