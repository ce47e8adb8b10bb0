// heartloop params [SCENE] [--set section/entry=value ...]
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace app
{
  struct ParamsOptions
  {
    std::string              scene_file;
    std::vector<std::string> overrides;
  };

  /// Declares the subcommand and its options; returns it.
  CLI::App *
  add_params_command(CLI::App &app, ParamsOptions &options);

  /// Prints every entry with value, default, allowed values, unit and doc.
  int
  print_params(const ParamsOptions &options);
} // namespace app
