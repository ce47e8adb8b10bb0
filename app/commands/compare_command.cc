// The compare command: SSIM score, thresholded pixel count, difference image.
#include "app/commands/compare_command.h"
#include "app/commands/option_checks.h"

#include "app/exit_codes.h"
#include "app/scene/scene_loading.h"

#include "render/backends/png_file.h"
#include "render/compare/image_comparison.h"

#include <cstdio>
#include <iostream>

namespace app
{
  CLI::App *
  add_compare_command(CLI::App &app, CompareOptions &options)
  {
    CLI::App *command = app.add_subcommand(
      "compare",
      "Compare two rendered images by their 1 - SSIM score\n\n"
      "Compare two rendered images. Score: 1 - SSIM (mean structural "
      "similarity over R, G, B; 11x11 Gaussian window, sigma 1.5 px); 0 for "
      "identical images. Exit 0 if score <= threshold, 1 if above or the "
      "sizes differ, 2 if a file cannot be read.");
    command
      ->add_option("A", options.first, "first PNG (for example the baseline)")
      ->required();
    command->add_option("B", options.second, "second PNG")->required();
    command
      ->add_option("--threshold",
                   options.threshold,
                   "largest accepted score 1 - SSIM")
      ->check(finite_number)
      ->check(CLI::Range(0.0, 2.0))
      ->capture_default_str();
    command->add_option("--diff",
                        options.difference_file,
                        "write a difference image: A faded, differing pixels "
                        "in red");
    command
      ->add_option("--pixel-tolerance",
                   options.pixel_tolerance,
                   "channel difference (0-255) above which a pixel counts as "
                   "differing in the report and the difference image")
      ->check(CLI::Range(0, 255))
      ->capture_default_str();
    return command;
  }

  int
  compare(const CompareOptions &options)
  {
    if (!options.difference_file.empty())
      if (const std::string refusal =
            output_refusal("--diff", options.difference_file, false);
          !refusal.empty())
        {
          std::cerr << "heartloop: error: " << refusal << '\n';
          return bad_input;
        }
    render::Image a, b;
    try
      {
        a = render::read_png(options.first);
        b = render::read_png(options.second);
      }
    catch (const render::PngError &error)
      {
        std::cerr << "heartloop: error: " << error.what() << '\n';
        return bad_input;
      }

    const render::ImageComparison result =
      render::compare_images(a, b, options.pixel_tolerance);
    if (!result.same_size)
      {
        std::printf("different sizes: %ux%u vs %ux%u\nFAIL\n",
                    a.width,
                    a.height,
                    b.width,
                    b.height);
        return run_failure;
      }
    const bool pass = result.dissimilarity <= options.threshold;
    std::printf("score (1 - SSIM) = %.6g  threshold = %.6g\n"
                "differing pixels = %zu of %zu (channel difference > %d), "
                "largest channel difference = %d\n%s\n",
                result.dissimilarity,
                options.threshold,
                result.n_differing_pixels,
                std::size_t(a.width) * a.height,
                options.pixel_tolerance,
                result.max_channel_difference,
                pass ? "PASS" : "FAIL");
    if (!options.difference_file.empty())
      {
        try
          {
            render::write_png(options.difference_file, result.difference);
          }
        catch (const render::PngError &error)
          {
            std::cerr << "heartloop: error: " << error.what() << '\n';
            return bad_input;
          }
      }
    return pass ? success : run_failure;
  }
} // namespace app
