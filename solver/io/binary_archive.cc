// Named binary records for checkpoints.
#include "solver/io/binary_archive.h"

#include <cstring>

namespace solver::io
{
  namespace
  {
    constexpr char          magic[8] = {'H', 'L', 'C', 'K', 'P', 'T', '0', '1'};
    constexpr std::uint32_t max_name = 256;
  } // namespace

  BinaryWriter::BinaryWriter(const std::filesystem::path &path)
      : file_(path, std::ios::binary)
  {
    file_.stream().write(magic, sizeof magic);
  }

  void
  BinaryWriter::put_bytes(const std::string  &name,
                          const void         *data,
                          const std::uint64_t size)
  {
    const auto     length = static_cast<std::uint32_t>(name.size());
    std::ofstream &out    = file_.stream();
    out.write(reinterpret_cast<const char *>(&length), sizeof length);
    out.write(name.data(), length);
    out.write(reinterpret_cast<const char *>(&size), sizeof size);
    if (size > 0)
      out.write(static_cast<const char *>(data), size);
  }

  void
  BinaryWriter::commit()
  {
    file_.commit();
  }

  BinaryReader::BinaryReader(const std::filesystem::path &path)
      : path_(path)
      , stream_(path, std::ios::binary)
  {
    if (!stream_)
      throw ArchiveError(path.string() + ": cannot be read");
    char header[sizeof magic];
    if (!stream_.read(header, sizeof header) ||
        std::memcmp(header, magic, sizeof magic) != 0)
      throw ArchiveError(path.string() +
                         ": not a heartloop checkpoint file (version 01)");
    stream_.seekg(0, std::ios::end);
    file_size_ = static_cast<std::uint64_t>(stream_.tellg());
    stream_.seekg(sizeof magic);
  }

  std::uint64_t
  BinaryReader::begin_record(const std::string &name)
  {
    std::uint32_t length = 0;
    if (!stream_.read(reinterpret_cast<char *>(&length), sizeof length) ||
        length > max_name)
      throw ArchiveError(path_.string() + ": truncated before record '" + name +
                         "'");
    std::string   found(length, '\0');
    std::uint64_t size = 0;
    if (!stream_.read(found.data(), length) ||
        !stream_.read(reinterpret_cast<char *>(&size), sizeof size))
      throw ArchiveError(path_.string() + ": truncated before record '" + name +
                         "'");
    if (found != name)
      throw ArchiveError(path_.string() + ": record '" + found + "' where '" +
                         name + "' was expected (written by another layout)");
    // A damaged size would otherwise be allocated before the read fails.
    const auto left = file_size_ - static_cast<std::uint64_t>(stream_.tellg());
    if (size > left)
      throw ArchiveError(path_.string() + ": record '" + name +
                         "' is truncated (it declares " + std::to_string(size) +
                         " bytes, " + std::to_string(left) +
                         " are left in the file)");
    return size;
  }

  void
  BinaryReader::read_bytes(const std::string  &name,
                           void               *data,
                           const std::uint64_t size)
  {
    if (size > 0 && !stream_.read(static_cast<char *>(data), size))
      throw ArchiveError(path_.string() + ": record '" + name +
                         "' is truncated");
  }

  void
  BinaryReader::expect_size(const std::string  &name,
                            const std::uint64_t found,
                            const std::uint64_t expected) const
  {
    throw ArchiveError(path_.string() + ": record '" + name + "' has " +
                       std::to_string(found) + " bytes, " +
                       std::to_string(expected) +
                       " expected (another mesh, degree or rank count)");
  }

  void
  BinaryReader::get(const std::string &name, std::string &text)
  {
    const std::uint64_t size = begin_record(name);
    text.assign(size, '\0');
    read_bytes(name, text.data(), size);
  }
} // namespace solver::io
