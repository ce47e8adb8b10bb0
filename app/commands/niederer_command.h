// heartloop niederer [SCENE] [--dx LIST] [--dt LIST] [--out DIR] [--report
// FILE]
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace app
{
  struct NiedererOptions
  {
    std::string         scene_file = "scenes/niederer_slab.prm";
    std::vector<double> dx; ///< [mm]; empty: the scene's list
    std::vector<double> dt; ///< [ms]; empty: the scene's list
    /// [mm]: extra rows with conductivities calibrated to these spacings
    /// (and each dt; solver/ep/conduction_velocity.h).
    std::vector<double> calibrated;
    std::string         output_directory;
    std::string         report; ///< markdown report; empty: <out>/niederer.md
  };

  CLI::App *
  add_niederer_command(CLI::App &app, NiedererOptions &options);

  /// The Niederer et al. 2011 grid study: one run per (dx, dt), activation
  /// times at P1-P9 and along the diagonal, wall times; a markdown report
  /// with the table and a plot.
  int
  niederer(const NiedererOptions &options);
} // namespace app
