#include "solver/core/memory.h"

#include <fstream>
#include <string>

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

  std::size_t
  peak_resident_bytes()
  {
    std::ifstream status("/proc/self/status");
    std::string   key;
    while (status >> key)
      {
        if (key == "VmHWM:")
          {
            std::size_t kilobytes = 0;
            status >> kilobytes;
            return kilobytes * 1024;
          }
        status.ignore(1 << 16, '\n');
      }
    return 0;
  }
} // namespace solver::core
