// heartloop tune-cv SCENE [--sizes LIST] [--set ...] [--out DIR]
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace app
{
  struct TuneCvOptions
  {
    std::string              scene_file;
    std::vector<double>      sizes; ///< [mm]; empty: the scene's EP mesh
    std::vector<std::string> overrides;
    std::string              output_directory;
  };

  CLI::App *
  add_tune_cv_command(CLI::App &app, TuneCvOptions &options);

  /// Calibrates the scene's conductivities (electrophysiology/conduction
  /// velocity) for each EP element size: a table of sigma and the
  /// velocities reached, cv_calibration.md and .json.
  int
  tune_cv(const TuneCvOptions &options);
} // namespace app
