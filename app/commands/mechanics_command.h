// heartloop mechanics SCENE [--out DIR] [--set section/entry=value ...]
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace app
{
  struct MechanicsOptions
  {
    std::string              scene_file;
    std::string              output_directory;
    std::vector<std::string> overrides;
  };

  CLI::App *
  add_mechanics_command(CLI::App &app, MechanicsOptions &options);

  /// Tissue mechanics alone on the scene's biventricle: quasi-static
  /// inflation (the EDPVR of both ventricles), optionally followed by one
  /// twitch driven by the prescribed calcium transient through RDQ18-ANN
  /// at fixed cavity pressures. VTU series, PNG frames, edpvr.csv,
  /// traces.csv, plots/edpvr.png and mechanics_report.json.
  int
  mechanics(const MechanicsOptions &options);
} // namespace app
