// Frames of the 3D fields (potential, calcium, displacement, stresses) and
// the prepaced cell, shared by the ep, mechanics and run commands.
#pragma once

#include "app/heartloop_parameters.h"
#include "render/scene3d/surface_renderer.h"
#include "solver/ep/monodomain_solver.h"
#include "solver/ep/ttp06_cell.h"
#include "solver/fibers/fiber_field.h"
#include "solver/mechanics/mechanics_solver.h"

#include <deal.II/distributed/tria.h>

#include <filesystem>
#include <string>

namespace app
{
  /// The prepaced cell (paper Sec. 3.3: beats of the heart period at the
  /// single cell), computed or loaded from the cache on rank 0, broadcast.
  solver::ep::Ttp06State
  prepaced_cell(const HeartloopParameters &parameters, MPI_Comm comm);

  /// potential_NNNN.png and calcium_NNNN.png of the EP state into @p folder
  /// (collective: the surface is gathered; rank 0 renders, @p renderer null
  /// elsewhere).
  void
  write_ep_frames(
    const dealii::parallel::distributed::Triangulation<3> &triangulation,
    const solver::ep::MonodomainSolver                    &solver,
    const HeartloopParameters                             &parameters,
    render::SurfaceRenderer                               *renderer,
    const std::filesystem::path                           &folder,
    unsigned                                               frame);

  /// displacement_TAG.png (|d| on the warped surface) and S_ff, S_ss, S_nn
  /// (diverging colormap, kPa) of the mechanics state; with @p fibers also
  /// fibers_TAG.png (the current fiber direction F f0 on the warped
  /// epicardium, coloured by the helix angle of f0); titles end in @p when.
  /// Collective like write_ep_frames().
  void
  write_mechanics_frames(
    const dealii::parallel::distributed::Triangulation<3> &triangulation,
    const solver::mechanics::MechanicsSolver              &solver,
    const HeartloopParameters                             &parameters,
    render::SurfaceRenderer                               *renderer,
    const std::filesystem::path                           &folder,
    const std::string                                     &tag,
    const std::string                                     &when,
    const solver::fibers::FiberField                      *fibers = nullptr);
} // namespace app
