// This process's memory: its resident set, and returning freed heap pages
// to the operating system.
#pragma once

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
} // namespace solver::core
