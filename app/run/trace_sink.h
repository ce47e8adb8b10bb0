// The coupled run's traces: the 0D state with the cavity pressures (the
// Lagrange multipliers, paper Sec. 3.2) and the wall's motion, every step.
#pragma once

#include "app/outputs/wall_outputs.h"
#include "app/run/run_sink.h"
#include "solver/analysis/wall_motion.h"

#include <filesystem>

namespace app
{
  /// Samples every step; writes traces.csv, wall_traces.csv and
  /// final_state.json at the end (rank 0).
  class TraceSink : public RunSink
  {
  public:
    TraceSink(const solver::coupling::Electromechanics &model,
              std::filesystem::path                     out);

    void
    sample(RunMoment &now) override;

    void
    finish(RunMoment &now) override;

    void
    save(CoupledRunRecord &record) const override;

    void
    restore(const CoupledRunRecord &record) override;

    const solver::circulation::CirculationTrace &
    trace() const
    {
      return trace_;
    }

    const WallTrace &
    wall() const
    {
      return wall_;
    }

  private:
    std::filesystem::path                 out_;
    solver::analysis::WallMotion          wall_motion_;
    solver::circulation::CirculationTrace trace_;
    WallTrace                             wall_;
  };
} // namespace app
