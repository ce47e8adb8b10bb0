// `heartloop run` for a scene with coupling/enabled = true: the 3D-0D
// electromechanics (paper eq. (EM)).
#pragma once

#include "app/scene/heartloop_parameters.h"
#include "solver/circulation/circulation_state.h"
#include "solver/core/scene.h"

#include <filesystem>
#include <string>

namespace app
{
  /**
   * Meshes (mechanics, and the nested EP mesh), fibers on both, the cells
   * and the force model, the end-diastolic inflation to the circulation's
   * V_LV, V_RV; then the SIS time loop with outputs into @p out:
   * scene.resolved.prm, traces.csv (every step), vtu/mechanics_NNNN.vtu and
   * vtu/ep_NNNN.vtu with electromechanics.pvd, images/ (calcium,
   * displacement, S_ff, S_ss, S_nn) every coupling/output interval,
   * plots/pv_loop.png etc., biomarkers.json, final_state.json and
   * coupled_report.json (Newton effort and the wall time per model).
   *
   * Checkpoints go to checkpoints/ (CoupledCheckpoints): every
   * coupling/checkpoint interval, at the end, and on SIGINT/SIGTERM, after
   * which the run stops. With @p resume the run continues from the latest
   * checkpoint in @p out (same scene but for its length, same number of
   * ranks) instead of Omega_0, the inflation and the limit cycle.
   *
   * @return exit code: 2 for bad input (nothing written), 1 for a failed
   *   run (what exists is written, the message says where and when), 3 when
   *   interrupted by a signal (checkpoint and records written), 0.
   */
  int
  run_coupled(solver::core::Scene                         &scene,
              const HeartloopParameters                   &parameters,
              const solver::circulation::CirculationState &initial_state,
              const std::string                           &scene_file,
              const std::filesystem::path                 &out,
              bool                                         resume = false);
} // namespace app
