// The circulation run beat by beat to its limit cycle (paper Sec. 3.3):
// with 0D emulators in place of the 3D ventricles, the middle stage of the
// 3D-0D-3D procedure.
#pragma once

#include "solver/circulation/circulation_parameters.h"
#include "solver/circulation/circulation_state.h"
#include "solver/circulation/ventricle_model.h"

#include <vector>

namespace solver::circulation
{
  /// EDV (largest) and ESV (smallest volume) of each ventricle in one beat
  /// [mL].
  struct BeatVolumes
  {
    double lv_edv, lv_esv, rv_edv, rv_esv;

    /// max over the four of |b - a| / |a| (a: this beat, b: @p next).
    double
    largest_change(const BeatVolumes &next) const;
  };

  struct LimitCycleRun
  {
    std::vector<BeatVolumes> beats;
    /// The state at the end of the last beat (t = a multiple of T_hb).
    CirculationState state;
    bool             converged = false;
    bool             diverged  = false;  ///< a non-finite state: stopped
    double           blood_volume_drift; ///< relative, over the run
  };

  /**
   * RK4 steps of @p time_step (dividing @p heartbeat_period) from
   * @p initial at t = 0, beat after beat, until the EDV and ESV of both
   * ventricles change by less than @p tolerance (relative) from one beat to
   * the next, or @p max_beats, or a non-finite state (diverged; the state
   * is then the last finite one).
   */
  LimitCycleRun
  run_to_limit_cycle(const CirculationParameters &parameters,
                     double                       heartbeat_period,
                     const VentricleModel        &left_ventricle,
                     const VentricleModel        &right_ventricle,
                     const CirculationState      &initial,
                     double                       time_step,
                     double                       tolerance,
                     unsigned                     max_beats);

  /// How settle_circulation() runs: RK4 steps of the paper's Delta t
  /// [s], the beat-to-beat tolerance on EDV and ESV, the most beats.
  constexpr double   settling_time_step = 0.5e-3;
  constexpr double   settling_tolerance = 1e-4;
  constexpr unsigned settling_max_beats = 500;

  /**
   * The circulation run to its own limit cycle, with the 0D elastance
   * ventricles of @p parameters standing in for the 3D ones, from
   * @p initial at RK4 steps of settling_time_step until EDV and ESV change
   * by less than settling_tolerance between beats. Its state at the start of a
   * beat is a consistent initial state for a 3D-0D run: the blood sits
   * where the loop's own heartbeat puts it, not where a guess put it.
   * Throws std::runtime_error when the 0D model diverges or is not periodic
   * within settling_max_beats.
   */
  LimitCycleRun
  settle_circulation(const CirculationParameters &parameters,
                     double                       heartbeat_period,
                     const CirculationState      &initial);
} // namespace solver::circulation
