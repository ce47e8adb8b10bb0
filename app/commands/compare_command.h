// heartloop compare A.png B.png [--threshold X] [--diff OUT.png]
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace app
{
  struct CompareOptions
  {
    std::string first, second;
    double      threshold = 1e-3;
    std::string difference_file;
    int         pixel_tolerance = 8;
  };

  /// Declares the subcommand and its options; returns it.
  CLI::App *
  add_compare_command(CLI::App &app, CompareOptions &options);

  /// 0 when 1 - SSIM <= threshold, 1 when above (or sizes differ), 2 when a
  /// file cannot be read.
  int
  compare(const CompareOptions &options);
} // namespace app
