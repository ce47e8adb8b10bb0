// The saved states of a coupled run: the outer surfaces of both meshes with
// their fields at each output frame (vtu/mechanics_surface_NNNN.vtu,
// vtu/ep_surface_NNNN.vtu), what heartloop render and replay read back.
#pragma once

#include "app/outputs/saved_state.h"
#include "app/run/run_sink.h"

#include <deal.II/distributed/tria.h>

#include <filesystem>
#include <optional>

namespace app
{
  class SavedStateSink : public RunSink
  {
  public:
    /// @param[in] fibers On the mechanics mesh (F f0 on the surface).
    SavedStateSink(
      std::filesystem::path                                  out,
      const dealii::parallel::distributed::Triangulation<3> &mechanics_mesh,
      const dealii::parallel::distributed::Triangulation<3> &ep_mesh,
      const solver::fibers::FiberField                      &fibers);

    /// Gathers the surfaces on rank 0 and writes them there.
    void
    frame(RunMoment &now) override;

    /// The state of the last frame (rank 0; none elsewhere).
    const std::optional<SavedState> &
    last() const
    {
      return last_;
    }

  private:
    std::filesystem::path                                  out_;
    const dealii::parallel::distributed::Triangulation<3> &mechanics_mesh_;
    const dealii::parallel::distributed::Triangulation<3> &ep_mesh_;
    const solver::fibers::FiberField                      &fibers_;
    std::optional<SavedState>                              last_;
  };
} // namespace app
