// heartloop run SCENE [--out DIR] [--set section/entry=value ...]
//               [--resume RUN_DIR]
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace app
{
  struct RunOptions
  {
    std::string              scene_file;
    std::string              output_directory;
    std::vector<std::string> overrides;
    /// A 3D-0D run's folder to continue from its latest checkpoint.
    std::string resume_directory;
  };

  /// Declares the subcommand and its options; returns it.
  CLI::App *
  add_run_command(CLI::App &app, RunOptions &options);

  int
  run(const RunOptions &options);
} // namespace app
