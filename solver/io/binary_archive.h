// The binary files of a checkpoint: named records of plain data, written
// atomically, read back with a clear error for a truncated or foreign file.
#pragma once

#include "solver/io/atomic_file.h"

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace solver::io
{
  /// A checkpoint file that is truncated, of another version or layout.
  class ArchiveError : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  /**
   * Writes records (name, byte count, bytes) to a file that appears on
   * commit() only (AtomicFile). Values are stored bit for bit, so a reader
   * gets back exactly the doubles that were written.
   */
  class BinaryWriter
  {
  public:
    explicit BinaryWriter(const std::filesystem::path &path);

    template <typename T>
    void
    put(const std::string &name, const T &value)
    {
      static_assert(std::is_trivially_copyable_v<T>);
      put_bytes(name, &value, sizeof(T));
    }

    template <typename T>
    void
    put(const std::string &name, const std::vector<T> &values)
    {
      static_assert(std::is_trivially_copyable_v<T>);
      put_bytes(name, values.data(), values.size() * sizeof(T));
    }

    void
    put(const std::string &name, const std::string &text)
    {
      put_bytes(name, text.data(), text.size());
    }

    /// Flushes and renames the file into place.
    void
    commit();

  private:
    void
    put_bytes(const std::string &name, const void *data, std::uint64_t size);

    AtomicFile file_;
  };

  /// Reads the records of a BinaryWriter in the order they were written;
  /// every mismatch (name, size, end of file) throws ArchiveError naming
  /// the file and the record.
  class BinaryReader
  {
  public:
    explicit BinaryReader(const std::filesystem::path &path);

    template <typename T>
    void
    get(const std::string &name, T &value)
    {
      static_assert(std::is_trivially_copyable_v<T>);
      const std::uint64_t size = begin_record(name);
      if (size != sizeof(T))
        expect_size(name, size, sizeof(T));
      read_bytes(name, &value, size);
    }

    /// Resizes @p values to the record's length.
    template <typename T>
    void
    get(const std::string &name, std::vector<T> &values)
    {
      static_assert(std::is_trivially_copyable_v<T>);
      const std::uint64_t size = begin_record(name);
      if (size % sizeof(T) != 0)
        expect_size(name, size, sizeof(T) * (size / sizeof(T) + 1));
      values.resize(size / sizeof(T));
      read_bytes(name, values.data(), size);
    }

    /// Like get(), but the record must have exactly @p n values.
    template <typename T>
    void
    get(const std::string &name, std::vector<T> &values, std::size_t n)
    {
      get(name, values);
      if (values.size() != n)
        expect_size(name, values.size() * sizeof(T), n * sizeof(T));
    }

    void
    get(const std::string &name, std::string &text);

    const std::filesystem::path &
    path() const
    {
      return path_;
    }

  private:
    std::uint64_t
    begin_record(const std::string &name);
    void
    read_bytes(const std::string &name, void *data, std::uint64_t size);
    [[noreturn]] void
    expect_size(const std::string &name,
                std::uint64_t      found,
                std::uint64_t      expected) const;

    std::filesystem::path path_;
    std::ifstream         stream_;
    /// Bytes in the file: a record's declared size is checked against what
    /// is left before anything is allocated for it.
    std::uint64_t file_size_ = 0;
  };
} // namespace solver::io
