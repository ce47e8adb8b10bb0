// What the fuzz targets share: the input as a file (every reader under test
// takes a path), and seeds written by the project's own writers.
//
// A target catches only the error type its reader documents; any other
// exception escapes, and libFuzzer reports it as a crash: a reader that
// throws something else for a bad file is a finding like a segfault.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace fuzz_support
{
  /// A folder of this process for the inputs as files: in memory (/dev/shm)
  /// where there is one, since a target writes a file per execution.
  inline const std::filesystem::path &
  scratch()
  {
    static const std::filesystem::path folder = [] {
      const std::filesystem::path shm("/dev/shm");
      const auto                  base = std::filesystem::is_directory(shm)
                                           ? shm
                                           : std::filesystem::temp_directory_path();
      const auto path = base / ("heartloop_fuzz_" + std::to_string(::getpid()));
      std::filesystem::create_directories(path);
      return path;
    }();
    return folder;
  }

  inline void
  write_file(const std::filesystem::path &file,
             const std::uint8_t          *data,
             std::size_t                  size)
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char *>(data),
              static_cast<std::streamsize>(size));
  }

  /// @p name in scratch() holding the input.
  inline std::filesystem::path
  input_file(const std::string  &name,
             const std::uint8_t *data,
             std::size_t         size)
  {
    const auto file = scratch() / name;
    write_file(file, data, size);
    return file;
  }

  /// The folder named by HEARTLOOP_FUZZ_WRITE_SEEDS, or "" (scripts/fuzz.sh
  /// sets it once per target: the target writes its seeds there and exits).
  inline std::filesystem::path
  seed_folder()
  {
    const char *folder = std::getenv("HEARTLOOP_FUZZ_WRITE_SEEDS");
    return folder == nullptr ? std::filesystem::path() : folder;
  }

  /// Removes scratch() at exit (libFuzzer leaves through exit()).
  inline void
  clean_scratch_at_exit()
  {
    scratch();
    std::atexit([] {
      std::error_code ignored;
      std::filesystem::remove_all(scratch(), ignored);
    });
  }
} // namespace fuzz_support
