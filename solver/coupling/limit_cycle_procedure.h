// The 3D-0D-3D procedure of paper Sec. 3.3 (Regazzoni & Quarteroni 2021,
// Comput Biol Med): 3D-0D beats, a 0D emulator of each ventricle fitted to
// them, the circulation with the emulators run to its limit cycle, and the
// state from which the 3D-0D model restarts.
#pragma once

#include "solver/circulation/circulation_state.h"
#include "solver/circulation/limit_cycle.h"
#include "solver/circulation/ventricle_emulator.h"
#include "solver/coupling/electromechanics.h"
#include "solver/coupling/model_parameters.h"

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace solver::coupling
{
  struct LimitCycleApproach
  {
    /// The 3D-0D samples of every step (t [s], V [mL], p [mmHg]; the
    /// pressures are the multipliers), LV and RV.
    std::vector<circulation::PressureVolumeSample> lv, rv;
    /// EDV and ESV of each 3D-0D beat.
    std::vector<circulation::BeatVolumes> beats;
    /// True once every 3D-0D beat is done (a failure after it is the fit's
    /// or the emulators').
    bool                                          beats_done = false;
    std::optional<circulation::VentricleEmulator> lv_emulator, rv_emulator;
    /// The circulation with the emulators, beat by beat.
    std::optional<circulation::LimitCycleRun> emulator_run;
    /// The circulation state at the end of the emulator's last beat.
    circulation::CirculationState restart;
    /// Non-empty if a 3D-0D step failed (where and when) or the fit or the
    /// emulators' run failed.
    std::string failure;
  };

  /// The steps of @p time_step [s] in a heartbeat of @p period [s]; none if
  /// they do not divide it (the procedure needs whole beats).
  std::optional<unsigned>
  steps_per_beat(double time_step, double period);

  /// Advances @p model by coupling/limit cycle/beats before emulator beats
  /// (calling @p after_step with the time after each step), then fits and
  /// runs the emulators. @p inflation: the (V, p) of the end-diastolic
  /// inflation's steps, LV and RV, a simulated passive EDPVR the end-
  /// diastolic fit uses besides the last eighth of every beat.
  LimitCycleApproach
  approach_limit_cycle(
    Electromechanics      &model,
    const ModelParameters &parameters,
    const std::array<std::vector<circulation::PressureVolumeSample>, 2>
                                      &inflation,
    const std::function<void(double)> &after_step = {});
} // namespace solver::coupling
