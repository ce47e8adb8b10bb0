// Keys of cached results (prepaced cells, calibrated conductivities): every
// input written as text, doubles to the last bit, hashed to a file name.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>

namespace solver::io
{
  /// @p value with 17 significant digits: reads back to the same double.
  inline std::string
  round_trip(const double value)
  {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", value);
    return buffer;
  }

  /// The 64-bit FNV-1a hash of @p text as 16 hex digits.
  inline std::string
  cache_key(const std::string &text)
  {
    std::uint64_t hash = 14695981039346656037ull;
    for (const unsigned char c : text)
      {
        hash ^= c;
        hash *= 1099511628211ull;
      }
    char buffer[17];
    std::snprintf(buffer,
                  sizeof buffer,
                  "%016llx",
                  static_cast<unsigned long long>(hash));
    return buffer;
  }
} // namespace solver::io
