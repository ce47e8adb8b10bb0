// This process's memory: its resident set, and returning freed heap pages
// to the operating system.
#pragma once

#include <mpi.h>

#include <cstddef>

namespace solver::core
{
  /// Returns the heap's free pages to the operating system (glibc's
  /// malloc_trim). The set-up's transients (the fiber solves' AMG on the EP
  /// mesh) and each output's DataOut patches are freed in many small blocks
  /// that glibc keeps mapped; without this the resident set would stay at
  /// the largest transient so far. No effect without glibc.
  void
  release_free_memory();

  /// The largest resident set of this process so far (VmHWM of
  /// /proc/self/status) [bytes]; 0 where unknown.
  std::size_t
  peak_resident_bytes();

  /// This process's resident set now (VmRSS) [bytes]; 0 where unknown.
  std::size_t
  resident_bytes();

  /// Heap bytes in use by the program (glibc's mallinfo2: small blocks and
  /// mmapped ones), the resident set without what the allocator keeps free;
  /// 0 without glibc.
  std::size_t
  heap_in_use_bytes();

  /// With HEARTLOOP_MEMORY_LOG set in the environment of every rank
  /// (mpirun -x HEARTLOOP_MEMORY_LOG), rank 0 prints one
  /// line "memory <what>: resident a b ... GB, heap c d ... GB" with every
  /// rank's figures (collective). How the set-up's memory was itemized
  /// (docs/performance.md); silent otherwise.
  void
  log_memory(const char *what, MPI_Comm communicator);
} // namespace solver::core
