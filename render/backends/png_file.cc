// libpng through its simplified API (png_image), which handles every input
// format and the conversion to RGBA.
#include "render/backends/png_file.h"

#include <png.h>
#include <unistd.h>

#include <cstring>
#include <string>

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
    // A few bytes of header can declare gigapixels; refuse what heartloop
    // never writes before allocating it (render's --width/--height: 8000).
    if (png.width > max_png_side || png.height > max_png_side)
      {
        png_image_free(&png);
        throw PngError(file.string() + ": declares " +
                       std::to_string(png.width) + " x " +
                       std::to_string(png.height) + " px, above the " +
                       std::to_string(max_png_side) + " x " +
                       std::to_string(max_png_side) + " heartloop reads");
      }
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
    // The full libpng API, for a fast setting: zlib level 1 and the Sub
    // filter encode about four times faster than the defaults, and the
    // replay sends a frame per input.
    png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (info == nullptr)
      {
        png_destroy_write_struct(&png, nullptr);
        throw PngError("cannot encode PNG (out of memory)");
      }
    std::vector<std::uint8_t> bytes;
    if (setjmp(png_jmpbuf(png)))
      {
        png_destroy_write_struct(&png, &info);
        throw PngError("cannot encode PNG");
      }
    png_set_write_fn(
      png,
      &bytes,
      [](png_structp writer, png_bytep data, png_size_t length) {
        auto *out =
          static_cast<std::vector<std::uint8_t> *>(png_get_io_ptr(writer));
        out->insert(out->end(), data, data + length);
      },
      nullptr);
    png_set_IHDR(png,
                 info,
                 image.width,
                 image.height,
                 8,
                 PNG_COLOR_TYPE_RGBA,
                 PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    png_set_compression_level(png, 1);
    png_set_filter(png, 0, PNG_FILTER_SUB);
    png_write_info(png, info);
    for (unsigned y = 0; y < image.height; ++y)
      png_write_row(png, const_cast<png_bytep>(image.pixel(0, y)));
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    return bytes;
  }
} // namespace render
