// The outputs of a coupled run as sinks: each receives the run's states and
// keeps, writes and checkpoints its own records (traces, VTU series, saved
// states, frames, checkpoints). CoupledRun feeds them.
#pragma once

#include "app/run/coupled_checkpoint.h"
#include "solver/coupling/electromechanics.h"

#include <nlohmann/json.hpp>

#include <chrono>

namespace app
{
  /// What the run itself records: where it is, the set-up's report, the
  /// Newton effort per step and the wall times.
  struct RunProgress
  {
    unsigned step  = 0; ///< SIS steps done
    unsigned frame = 0; ///< number of the next output frame
    /// Wall time of the run before it was resumed [s].
    double previous_wall_s = 0;
    /// Of the wall time, in the sinks (samples, outputs, checkpoints) [s].
    double                                output_wall_s = 0;
    std::chrono::steady_clock::time_point start =
      std::chrono::steady_clock::now();
    /// Omega_0, the inflation, the limit cycle (coupled_report.json).
    nlohmann::ordered_json report;
    /// {t_s, newton, gmres} per step.
    nlohmann::ordered_json steps = nlohmann::ordered_json::array();

    /// The run's wall time so far, resumed parts included [s].
    double
    wall_s() const
    {
      return previous_wall_s + std::chrono::duration<double>(
                                 std::chrono::steady_clock::now() - start)
                                 .count();
    }
  };

  /// The run at one moment, as the sinks see it.
  struct RunMoment
  {
    solver::coupling::Electromechanics &model;
    const RunProgress                  &progress;
    /// The last step of the run: its length reached, or a signal.
    bool last = false;
  };

  /**
   * One output of a coupled run. Per step the run calls sample() on every
   * sink, then frame() when an output frame is due, then step_done(); every
   * call is collective (on all ranks). finish() writes what is left, also
   * after a failure or a signal. save() and restore() carry a sink's
   * records through a checkpoint.
   */
  class RunSink
  {
  public:
    virtual ~RunSink() = default;

    /// At the start (step 0) and after every accepted step.
    virtual void
    sample(RunMoment &)
    {
    }

    /// Every coupling/output interval, at the last step and after a
    /// failure (the state reached), numbered progress.frame.
    virtual void
    frame(RunMoment &)
    {
    }

    /// After every step, once its samples and frame are taken.
    virtual void
    step_done(RunMoment &)
    {
    }

    /// At the end of the run.
    virtual void
    finish(RunMoment &)
    {
    }

    virtual void
    save(CoupledRunRecord &) const
    {
    }

    virtual void
    restore(const CoupledRunRecord &)
    {
    }
  };
} // namespace app
