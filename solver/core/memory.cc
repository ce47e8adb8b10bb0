#include "solver/core/memory.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#if defined(__GLIBC__)
#  include <malloc.h>
#endif

namespace solver::core
{
  void
  release_free_memory()
  {
#if defined(__GLIBC__)
    malloc_trim(0);
#endif
  }

  namespace
  {
    /// The entry @p name ("VmHWM:", "VmRSS:") of /proc/self/status [bytes].
    std::size_t
    status_bytes(const std::string &name)
    {
      std::ifstream status("/proc/self/status");
      std::string   key;
      while (status >> key)
        {
          if (key == name)
            {
              std::size_t kilobytes = 0;
              status >> kilobytes;
              return kilobytes * 1024;
            }
          status.ignore(1 << 16, '\n');
        }
      return 0;
    }
  } // namespace

  std::size_t
  peak_resident_bytes()
  {
    return status_bytes("VmHWM:");
  }

  std::size_t
  resident_bytes()
  {
    return status_bytes("VmRSS:");
  }

  std::size_t
  heap_in_use_bytes()
  {
#if defined(__GLIBC__) && (__GLIBC__ > 2 || __GLIBC_MINOR__ >= 33)
    const struct mallinfo2 info = mallinfo2();
    return info.uordblks + info.hblkhd;
#else
    return 0;
#endif
  }

  void
  log_memory(const char *what, const MPI_Comm communicator)
  {
    static const bool enabled = std::getenv("HEARTLOOP_MEMORY_LOG") != nullptr;
    if (!enabled)
      return;
    const double mine[2] = {resident_bytes() / 1e9, heap_in_use_bytes() / 1e9};
    int          rank = 0, size = 1;
    MPI_Comm_rank(communicator, &rank);
    MPI_Comm_size(communicator, &size);
    std::vector<double> all(2 * size);
    MPI_Gather(mine, 2, MPI_DOUBLE, all.data(), 2, MPI_DOUBLE, 0, communicator);
    if (rank != 0)
      return;
    // Entry @p which (0 resident, 1 heap) of every rank, in GB.
    const auto every_rank = [&](const unsigned which) {
      std::string numbers;
      char        number[32];
      for (int r = 0; r < size; ++r)
        {
          std::snprintf(number, sizeof number, " %.3f", all[2 * r + which]);
          numbers += number;
        }
      return numbers;
    };
    std::printf("memory %s: resident%s GB, heap%s GB\n",
                what,
                every_rank(0).c_str(),
                every_rank(1).c_str());
    std::fflush(stdout);
  }
} // namespace solver::core
