// Feeds PNG files to read_png (libpng's simplified API behind our header
// checks): `heartloop compare`, `movie` and the visual tests read PNGs that
// may come from anywhere. libpng itself is not instrumented, so coverage
// guides through our code and the bytes libpng hands back. Seeds: the PNGs
// under tests/ and a few images of odd sizes written by write_png.
#include "render/backends/png_file.h"
#include "tests/fuzz/fuzz_support.h"

#include <cstdint>

namespace fs = std::filesystem;

extern "C" int
LLVMFuzzerInitialize(int *, char ***)
{
  fuzz_support::clean_scratch_at_exit();
  if (const fs::path seeds = fuzz_support::seed_folder(); !seeds.empty())
    {
      for (const auto &[w, h] : {std::pair{1u, 1u}, {3u, 2u}, {17u, 5u}})
        {
          render::Image image(w, h);
          for (std::size_t i = 0; i < image.rgba.size(); ++i)
            image.rgba[i] = static_cast<std::uint8_t>(37 * i);
          render::write_png(seeds / ("written_" + std::to_string(w) + "x" +
                                     std::to_string(h) + ".png"),
                            image);
        }
      std::exit(0);
    }
  return 0;
}

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
  const fs::path file = fuzz_support::input_file("image.png", data, size);
  try
    {
      const render::Image image = render::read_png(file);
      // What every user of an Image relies on.
      if (image.rgba.size() != std::size_t(image.width) * image.height * 4)
        std::abort();
    }
  catch (const render::PngError &)
    {
      // the documented refusal
    }
  return 0;
}
