// heartloop fibers SCENE [--method rrbm|brbm|drbm|all] [--out DIR] [--set ...]
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace app
{
  struct FibersOptions
  {
    std::string              scene_file;
    std::string              output_directory;
    std::string              method; ///< empty: the scene's fibers/method
    std::vector<std::string> overrides;
  };

  CLI::App *
  add_fibers_command(CLI::App &app, FibersOptions &options);

  /// Generates the rule-based fibers of the scene's mesh with one or all
  /// methods; writes fibers.vtu, fibers_report.json and images.
  int
  fibers(const FibersOptions &options);
} // namespace app
