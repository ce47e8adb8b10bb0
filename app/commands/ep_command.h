// heartloop ep SCENE [--out DIR] [--set section/entry=value ...]
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace app
{
  struct EpOptions
  {
    std::string              scene_file;
    std::string              output_directory;
    std::vector<std::string> overrides;
  };

  CLI::App *
  add_ep_command(CLI::App &app, EpOptions &options);

  /// Electrophysiology alone on the scene's biventricle (or slab): mesh,
  /// fibers, monodomain with TTP06 for the scene's duration; VTU series,
  /// potential and calcium frames, the activation map and ep_report.json.
  int
  ep(const EpOptions &options);
} // namespace app
