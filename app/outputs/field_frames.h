// Frames of the 3D fields (potential, calcium, displacement, stresses),
// shared by the ep, mechanics, run, render and replay commands.
#pragma once

#include "app/scene/heartloop_parameters.h"
#include "render/backends/surface_renderer.h"
#include "solver/ep/monodomain_solver.h"
#include "solver/fibers/fiber_field.h"
#include "solver/geometry/boundary_surface.h"
#include "solver/mechanics/mechanics_solver.h"

#include <deal.II/distributed/tria.h>

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace app
{
  /**
   * How frames of a saved state are drawn. A run draws with run_style();
   * heartloop render and replay draw the saved surfaces with the same
   * functions, so the run's style gives the run's pixels.
   */
  struct FrameStyle
  {
    unsigned             width  = 1000; ///< [px]
    unsigned             height = 800;  ///< [px]
    render::CameraPreset camera = render::CameraPreset::anterior;
    /// A custom camera (replay's orbit); used when camera is custom.
    render::Camera custom_camera;
    /// Cut at mid height; look from the base unless the camera is custom.
    bool slice = false;
    /// Drawn at this many times the size and filtered down (View3D).
    unsigned supersampling = 2;
    /// Replaces the field's own colormap (sequential for magnitudes,
    /// diverging for stresses).
    std::optional<render::ColormapKind> colormap;
    /// Replaces the field's own colour range (in the frame's unit).
    std::optional<std::array<float, 2>> range;
  };

  /// The style of the frames a run writes: its plots/width and height.
  FrameStyle
  run_style(const HeartloopParameters &parameters);

  /// The fields of frames on the EP surface and on the mechanics surface
  /// (the file name prefixes of images/NAME_NNNN.png).
  const std::vector<std::string> &
  ep_frame_fields();
  const std::vector<std::string> &
  mechanics_frame_fields();

  /// The outer surface of the EP mesh with V and Ca_i [mM], on rank 0.
  /// Collective.
  solver::geometry::BoundarySurface
  gather_ep_surface(
    const dealii::parallel::distributed::Triangulation<3> &triangulation,
    const solver::ep::MonodomainSolver                    &solver);

  /// The outer surface of the mechanics mesh with the NodalFields (d, |d|,
  /// J, T_a, S_ff, S_ss, S_nn; with @p fibers F f0 and the helix angle), on
  /// rank 0. Collective.
  solver::geometry::BoundarySurface
  gather_mechanics_surface(
    const dealii::parallel::distributed::Triangulation<3> &triangulation,
    const solver::mechanics::MechanicsSolver              &solver,
    const solver::fibers::FiberField                      *fibers);

  /// The colour range frame @p field draws by itself, in the frame's unit:
  /// fixed for potential (mV), calcium (uM) and the fibers' helix angle
  /// (deg); the data range of |d| (mm); symmetric about 0 for the stresses
  /// (kPa). A field still constant gets a unit range. @p surface is the EP
  /// surface for ep_frame_fields(), the mechanics surface otherwise.
  std::array<float, 2>
  own_colour_range(const solver::geometry::BoundarySurface &surface,
                   const std::string                       &field);

  /// Frame @p field (of ep_frame_fields()) of an EP surface at @p time_ms.
  render::Image
  render_ep_frame(const solver::geometry::BoundarySurface &surface,
                  const std::string                       &field,
                  double                                   time_ms,
                  const FrameStyle                        &style,
                  render::SurfaceRenderer                 &renderer);

  /// Frame @p field (of mechanics_frame_fields()) of a mechanics surface:
  /// |d| on the warped surface, S_ff, S_ss, S_nn [kPa], or the current
  /// fiber direction F f0 on the warped epicardium coloured by the helix
  /// angle of f0; the title ends in @p when.
  render::Image
  render_mechanics_frame(const solver::geometry::BoundarySurface &surface,
                         const std::string                       &field,
                         const std::string                       &when,
                         const FrameStyle                        &style,
                         render::SurfaceRenderer                 &renderer);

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

  /// displacement_TAG.png, S_ff, S_ss, S_nn and, with @p fibers, fibers_TAG.png
  /// of the mechanics state; titles end in @p when. Collective like
  /// write_ep_frames().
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
