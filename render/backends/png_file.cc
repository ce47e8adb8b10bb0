// libpng through its simplified API (png_image), which handles every input
// format and the conversion to RGBA.
#include "render/backends/png_file.h"

#include <png.h>
#include <unistd.h>

#include <cstring>

namespace render
{
  Image
  read_png(const std::filesystem::path &file)
  {
    png_image png;
    std::memset(&png, 0, sizeof png);
    png.version = PNG_IMAGE_VERSION;
    std::error_code error;
    if (!std::filesystem::is_regular_file(file, error))
      throw PngError(file.string() + ": file not found");
    if (!png_image_begin_read_from_file(&png, file.c_str()))
      throw PngError(file.string() + ": not a readable PNG (" + png.message +
                     ")");
    png.format = PNG_FORMAT_RGBA;
    Image image(png.width, png.height);
    if (!png_image_finish_read(&png, nullptr, image.rgba.data(), 0, nullptr))
      {
        png_image_free(&png);
        throw PngError(file.string() + ": " + png.message);
      }
    return image;
  }

  void
  write_png(const std::filesystem::path &file, const Image &image)
  {
    png_image png;
    std::memset(&png, 0, sizeof png);
    png.version = PNG_IMAGE_VERSION;
    png.width   = image.width;
    png.height  = image.height;
    png.format  = PNG_FORMAT_RGBA;
    const std::string temporary =
      file.string() + ".tmp" + std::to_string(::getpid());
    if (!png_image_write_to_file(
          &png, temporary.c_str(), 0, image.rgba.data(), 0, nullptr))
      {
        std::filesystem::remove(temporary);
        throw PngError(file.string() + ": cannot write PNG (" + png.message +
                       ")");
      }
    std::error_code error;
    std::filesystem::rename(temporary, file, error);
    if (error)
      {
        std::filesystem::remove(temporary, error);
        throw PngError(file.string() + ": cannot write PNG (" +
                       error.message() + ")");
      }
  }

  std::vector<std::uint8_t>
  encode_png(const Image &image)
  {
    png_image png;
    std::memset(&png, 0, sizeof png);
    png.version = PNG_IMAGE_VERSION;
    png.width   = image.width;
    png.height  = image.height;
    png.format  = PNG_FORMAT_RGBA;
    png_alloc_size_t size = 0;
    if (!png_image_write_to_memory(
          &png, nullptr, &size, 0, image.rgba.data(), 0, nullptr))
      throw PngError(std::string("cannot encode PNG (") + png.message + ")");
    std::vector<std::uint8_t> bytes(size);
    if (!png_image_write_to_memory(
          &png, bytes.data(), &size, 0, image.rgba.data(), 0, nullptr))
      throw PngError(std::string("cannot encode PNG (") + png.message + ")");
    bytes.resize(size);
    return bytes;
  }
} // namespace render
