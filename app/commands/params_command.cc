// The params command: a complete, commented scene file on stdout.
#include "app/commands/params_command.h"

#include "app/exit_codes.h"
#include "app/scene/heartloop_parameters.h"

#include "solver/core/input_error.h"
#include "solver/core/scene.h"

#include <iostream>

namespace app
{
  CLI::App *
  add_params_command(CLI::App &app, ParamsOptions &options)
  {
    CLI::App *command = app.add_subcommand(
      "params",
      "Print every scene entry: a complete, commented scene file\n\n"
      "Print every scene entry with its value, default, allowed values, unit "
      "and documentation: a complete, commented scene file. With SCENE, the "
      "values are that scene's.");
    command->add_option("SCENE",
                        options.scene_file,
                        "scene file (.prm or .json)");
    command->add_option("--set",
                        options.overrides,
                        "override an entry: section/entry=value (repeatable)");
    return command;
  }

  int
  print_params(const ParamsOptions &options)
  {
    solver::core::Scene scene(HeartloopParameters::declare);
    try
      {
        if (!options.scene_file.empty())
          scene.read(options.scene_file);
        for (const auto &assignment : options.overrides)
          scene.override_entry(assignment);
        HeartloopParameters parameters;
        parameters.parse(scene);
      }
    catch (const std::exception &error)
      {
        std::cerr << "heartloop: error: " << error.what() << '\n';
        return bad_input;
      }
    scene.print(std::cout);
    return success;
  }
} // namespace app
