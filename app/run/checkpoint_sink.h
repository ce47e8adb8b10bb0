// Checkpoints of a coupled run (docs/checkpoints.md): every coupling/
// checkpoint interval, at the end and on SIGINT/SIGTERM, the model's state
// with the records of the run and of every sink.
#pragma once

#include "app/run/coupled_checkpoint.h"
#include "app/run/run_sink.h"

#include <deal.II/distributed/tria.h>

#include <string>
#include <vector>

namespace app
{
  class CheckpointSink : public RunSink
  {
  public:
    /// @param[in] every Steps between checkpoints (0: only the last).
    /// @param[in] recorded The sinks whose records a checkpoint holds.
    CheckpointSink(
      const CoupledCheckpoints                              &checkpoints,
      std::string                                            resolved_scene,
      unsigned                                               every,
      unsigned                                               kept,
      const dealii::parallel::distributed::Triangulation<3> &mechanics_mesh,
      std::vector<const RunSink *>                           recorded);

    /// Writes a checkpoint when one is due.
    void
    step_done(RunMoment &now) override;

  private:
    const CoupledCheckpoints                              &checkpoints_;
    std::string                                            resolved_scene_;
    unsigned                                               every_, kept_;
    const dealii::parallel::distributed::Triangulation<3> &mechanics_mesh_;
    std::vector<const RunSink *>                           recorded_;
  };
} // namespace app
