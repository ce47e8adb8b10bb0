// `heartloop run` for a scene with coupling/enabled = true: the 3D-0D
// electromechanics (paper eq. (EM)).
#pragma once

#include "app/run/coupled_checkpoint.h"
#include "app/run/run_sink.h"
#include "app/scene/heartloop_parameters.h"
#include "solver/circulation/circulation_state.h"
#include "solver/core/scene.h"
#include "solver/coupling/coupled_model.h"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace app
{
  class TraceSink;
  class VtuSeriesSink;

  /**
   * One coupled run: set-up -> loop -> records.
   *
   * The set-up builds the meshes (mechanics, and the nested EP mesh),
   * fibers on both, the cells and the force model (CoupledModel), recovers
   * Omega_0 (Sec. 2.3), inflates to the circulation's V_LV, V_RV and, with
   * the emulator, approaches the limit cycle (Sec. 3.3). The loop runs the
   * SIS scheme and feeds the sinks (run_sink.h) into @p out: traces.csv and
   * wall_traces.csv (every step), vtu/mechanics_NNNN.vtu and
   * vtu/ep_NNNN.vtu with electromechanics.pvd, the saved states
   * vtu/mechanics_surface_NNNN.vtu and vtu/ep_surface_NNNN.vtu, images/
   * (calcium, displacement, S_ff, S_ss, S_nn, fibers, PV loop) every
   * coupling/output interval, and checkpoints/ (CoupledCheckpoints) every
   * coupling/checkpoint interval, at the end, and on SIGINT/SIGTERM, after
   * which the run stops. The records: plots/, biomarkers.json, report.md,
   * final_state.json and coupled_report.json (Newton effort and the wall time
   * per model), also after a failure.
   *
   * With @p resume the run continues from the latest checkpoint in @p out
   * (same scene but for its length, same number of ranks) instead of
   * Omega_0, the inflation and the limit cycle.
   */
  class CoupledRun
  {
  public:
    CoupledRun(solver::core::Scene                         &scene,
               const HeartloopParameters                   &parameters,
               const solver::circulation::CirculationState &initial_state,
               std::string                                  scene_file,
               std::vector<std::string>                     overrides,
               std::filesystem::path                        out,
               bool                                         resume = false);
    ~CoupledRun();

    /// @return exit code: 2 for bad input (nothing written), 1 for a failed
    ///   run (what exists is written, the message says where and when), 3
    ///   when interrupted by a signal (checkpoint and records written), 0.
    int
    run();

  private:
    /// Meshes, Omega_0, fibers, the model inflated (or resumed), the limit
    /// cycle; an exit code.
    int
    set_up();

    /// The model at @p state, inflated to its volumes (Sec. 2.3).
    int
    start_model(const solver::circulation::CirculationState &state);

    /// The SIS loop feeding the sinks.
    void
    loop();

    /// Calls @p hook of every sink, in order; the time counts as output.
    void
    feed(void (RunSink::*hook)(RunMoment &), RunMoment &now);

    /// Output frame progress.frame, then the next number.
    void
    output_frame(RunMoment &now);

    /// biomarkers.json, report.md, plots/, coupled_report.json (rank 0).
    void
    write_records();

    /// The message and the exit code of the run's end.
    int
    finish();

    /// Bad input located in the scene: the message, 2.
    int
    bad_input(const solver::core::InputError &error) const;

    void
    say(const std::string &what) const;

    solver::core::Scene                        &scene_;
    const HeartloopParameters                  &parameters_;
    const solver::circulation::CirculationState initial_state_;
    const std::string                           scene_file_;
    const std::vector<std::string>              overrides_; ///< --set, in order
    const std::filesystem::path                 out_;
    const bool                                  resume_;
    const MPI_Comm                              comm_;
    const bool                                  is_root_;
    std::string                                 resolved_scene_;

    std::optional<solver::coupling::CoupledModel> coupled_;
    solver::coupling::Electromechanics           *model_ = nullptr;
    CoupledCheckpoints                            checkpoints_;
    std::optional<std::filesystem::path>          checkpoint_;
    std::optional<CoupledRunRecord>               record_;
    /// The inflations' (V [mL], p [mmHg]) per step: a simulated EDPVR.
    std::array<std::vector<solver::circulation::PressureVolumeSample>, 2>
      edpvr_;

    RunProgress progress_;
    /// A sink, its name in the report and the wall time spent in it [s].
    struct TimedSink
    {
      std::string              name;
      std::unique_ptr<RunSink> sink;
      double                   wall_s = 0;
    };
    std::vector<TimedSink> sinks_;
    const TraceSink       *traces_ = nullptr;
    const VtuSeriesSink   *series_ = nullptr;
    std::string            failure_;
    bool                   stopped_ = false;
  };

  /// CoupledRun(...).run().
  int
  run_coupled(solver::core::Scene                         &scene,
              const HeartloopParameters                   &parameters,
              const solver::circulation::CirculationState &initial_state,
              const std::string                           &scene_file,
              const std::vector<std::string>              &overrides,
              const std::filesystem::path                 &out,
              bool                                         resume = false);
} // namespace app
