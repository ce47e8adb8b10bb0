// What the two scene targets (fuzz_scene_prm, fuzz_scene_json) do with an
// input: read it as `heartloop run SCENE` does, then every module's parse().
#pragma once

#include "app/scene/heartloop_parameters.h"
#include "solver/core/input_error.h"
#include "solver/core/scene.h"

#include <filesystem>

namespace fuzz_support
{
  /// Reads and parses the scene @p file; an InputError is the documented
  /// refusal, anything else escapes as a finding.
  inline void
  read_and_parse_scene(const std::filesystem::path &file)
  {
    try
      {
        solver::core::Scene scene(app::HeartloopParameters::declare);
        scene.read(file);
        app::HeartloopParameters parameters;
        parameters.parse(scene);
      }
    catch (const solver::core::InputError &)
      {
        // the documented refusal
      }
  }
} // namespace fuzz_support
