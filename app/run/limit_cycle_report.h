// The limit-cycle procedure (paper Sec. 3.3) of a coupled run: run with its
// progress on stderr, and its record in coupled_report.json.
#pragma once

#include "solver/coupling/limit_cycle_procedure.h"

#include <nlohmann/json.hpp>

namespace app
{
  /// solver::coupling::approach_limit_cycle() with its progress on stderr
  /// of the root rank.
  solver::coupling::LimitCycleApproach
  approach_limit_cycle(
    solver::coupling::Electromechanics      &model,
    const solver::coupling::ModelParameters &parameters,
    const std::array<std::vector<solver::circulation::PressureVolumeSample>, 2>
        &inflation,
    bool is_root);

  /// "3d_beats" (EDV/ESV per beat and their beat-to-beat change),
  /// "3d_samples", the two emulators, "emulator_beats" (the same per 0D
  /// beat), whether the 0D run converged, its blood-volume drift.
  nlohmann::ordered_json
  limit_cycle_report(const solver::coupling::LimitCycleApproach &approach);
} // namespace app
