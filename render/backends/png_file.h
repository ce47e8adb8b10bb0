// PNG reading and writing through libpng (8-bit RGBA).
#pragma once

#include "render/core/image.h"

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace render
{
  /// A PNG file that cannot be read or written; what() names the file.
  class PngError : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  /// The largest side read_png accepts [px]: heartloop renders at most 8000
  /// px a side, and a layout of several frames stays below this.
  inline constexpr unsigned max_png_side = 16384;

  /// Reads any PNG libpng understands, converted to RGBA8; one declaring a
  /// side above max_png_side is refused before its pixels are allocated.
  /// Throws PngError.
  Image
  read_png(const std::filesystem::path &file);

  /// Writes @p image as RGBA8 PNG, atomically (temporary file, then rename).
  /// Throws PngError.
  void
  write_png(const std::filesystem::path &file, const Image &image);

  /// @p image as the bytes of an RGBA8 PNG (for a web server). Throws
  /// PngError.
  std::vector<std::uint8_t>
  encode_png(const Image &image);
} // namespace render
