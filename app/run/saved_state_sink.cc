// The saved states of a coupled run.
#include "app/run/saved_state_sink.h"

#include "solver/core/units.h"

#include <deal.II/base/mpi.h>

namespace app
{
  SavedStateSink::SavedStateSink(
    std::filesystem::path                                  out,
    const dealii::parallel::distributed::Triangulation<3> &mechanics_mesh,
    const dealii::parallel::distributed::Triangulation<3> &ep_mesh,
    const solver::fibers::FiberField                      &fibers)
      : out_(std::move(out))
      , mechanics_mesh_(mechanics_mesh)
      , ep_mesh_(ep_mesh)
      , fibers_(fibers)
  {
  }

  void
  SavedStateSink::frame(RunMoment &now)
  {
    auto mechanics_surface = gather_mechanics_surface(mechanics_mesh_,
                                                      now.model.mechanics(),
                                                      &fibers_);
    auto ep_surface =
      gather_ep_surface(ep_mesh_, now.model.electrophysiology());
    if (dealii::Utilities::MPI::this_mpi_process(
          mechanics_mesh_.get_communicator()) != 0)
      return;
    last_ = SavedState{now.progress.frame,
                       now.model.time(),
                       solver::core::second_per_millisecond *
                         now.model.electrophysiology().time(),
                       std::move(mechanics_surface),
                       std::move(ep_surface)};
    last_->write(out_);
  }
} // namespace app
