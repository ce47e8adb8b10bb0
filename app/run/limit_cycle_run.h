// The 3D-0D-3D procedure of paper Sec. 3.3 (Regazzoni & Quarteroni 2021):
// 3D-0D beats, a 0D emulator of each ventricle fitted to them, the
// circulation with the emulators run to its limit cycle, and the state from
// which the 3D-0D model restarts.
#pragma once

#include "app/scene/heartloop_parameters.h"
#include "solver/circulation/circulation_state.h"
#include "solver/circulation/ventricle_emulator.h"
#include "solver/coupling/electromechanics.h"

#include <nlohmann/json.hpp>

#include <array>
#include <string>
#include <vector>

namespace app
{
  struct LimitCycleApproach
  {
    /// "3d_beats" (EDV/ESV per beat and their beat-to-beat change), the
    /// two emulators, "emulator_beats" (the same per 0D beat), whether the
    /// 0D run converged.
    nlohmann::ordered_json report;
    /// The circulation state at the end of the emulator's last beat.
    solver::circulation::CirculationState restart;
    /// Non-empty if a 3D-0D step failed (where and when) or the fit failed.
    std::string failure;
  };

  /// Advances @p model by coupling/limit cycle/beats before emulator beats,
  /// then fits and runs the emulators (progress on stderr of the root rank).
  /// @p inflation: the (V, p) of the end-diastolic inflation's steps, LV
  /// and RV, a simulated passive EDPVR the EDPV fit uses besides the last
  /// eighth of every beat (the emulator may use a simulated EDPVR:
  /// Regazzoni & Quarteroni 2021, Comput Biol Med; docs/coupling.md).
  LimitCycleApproach
  approach_limit_cycle(
    solver::coupling::Electromechanics &model,
    const HeartloopParameters          &parameters,
    const std::array<std::vector<solver::circulation::PressureVolumeSample>, 2>
        &inflation,
    bool is_root);
} // namespace app
