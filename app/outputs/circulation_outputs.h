// The outputs of a circulation trace: biomarkers and plots (the 0D run and
// the coupled 3D-0D run).
#pragma once

#include "app/scene/heartloop_parameters.h"
#include "solver/circulation/circulation_simulation.h"
#include "solver/core/time_parameters.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace app
{
  /// Biomarkers of every completed beat (beats of time.n_steps_per_beat()
  /// samples), the last beat, its change from the beat before, and the
  /// blood-volume drift.
  nlohmann::ordered_json
  biomarkers_json(const solver::circulation::CirculationTrace &trace,
                  const solver::core::TimeParameters          &time,
                  const std::string                           &scene_file);

  /// plots/pv_loop.png, pressures.png, volumes.png.
  void
  write_plots(const solver::circulation::CirculationTrace &trace,
              const HeartloopParameters                   &parameters,
              const std::filesystem::path                 &folder);

  /// Removes the plots of an earlier run, which would no longer match.
  void
  remove_plots(const std::filesystem::path &folder);
} // namespace app
