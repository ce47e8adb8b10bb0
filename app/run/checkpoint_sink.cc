// Checkpoints of a coupled run.
#include "app/run/checkpoint_sink.h"

#include <deal.II/base/mpi.h>

namespace app
{
  CheckpointSink::CheckpointSink(
    const CoupledCheckpoints                              &checkpoints,
    std::string                                            resolved_scene,
    const unsigned                                         every,
    const unsigned                                         kept,
    const dealii::parallel::distributed::Triangulation<3> &mechanics_mesh,
    std::vector<const RunSink *>                           recorded)
      : checkpoints_(checkpoints)
      , resolved_scene_(std::move(resolved_scene))
      , every_(every)
      , kept_(kept)
      , mechanics_mesh_(mechanics_mesh)
      , recorded_(std::move(recorded))
  {
  }

  void
  CheckpointSink::step_done(RunMoment &now)
  {
    const RunProgress &progress = now.progress;
    if (!now.last && (every_ == 0 || progress.step % every_ != 0))
      return;
    CoupledRunRecord record;
    record.step          = progress.step;
    record.frame         = progress.frame;
    record.wall_s        = progress.wall_s();
    record.output_wall_s = progress.output_wall_s;
    if (dealii::Utilities::MPI::this_mpi_process(
          mechanics_mesh_.get_communicator()) == 0) // only rank 0 writes them
      {
        for (const RunSink *sink : recorded_)
          sink->save(record);
        record.steps           = progress.steps;
        record.report          = progress.report;
        record.coarse_vertices = mechanics_mesh_.get_vertices();
      }
    checkpoints_.write(now.model, record, resolved_scene_, kept_);
  }
} // namespace app
