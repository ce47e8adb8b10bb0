// Frames of the 3D fields shared by the ep, mechanics and run commands.
#include "app/field_frames.h"

#include "app/surface_figures.h"
#include "render/backends/png_file.h"
#include "solver/ep/ttp06_initializer.h"
#include "solver/geometry/boundary_ids.h"
#include "solver/geometry/boundary_surface.h"
#include "solver/mechanics/nodal_fields.h"

#include <deal.II/base/mpi.h>

#include <cstdio>

namespace app
{
  namespace fs = std::filesystem;
  using solver::ep::MonodomainSolver;
  using solver::mechanics::MechanicsSolver;

  /// The prepaced cell (paper Sec. 4: 1000 beats at the heart period),
  /// computed or loaded on rank 0 and broadcast.
  solver::ep::Ttp06State
  prepaced_cell(const HeartloopParameters &parameters, const MPI_Comm comm)
  {
    solver::ep::Ttp06Protocol protocol;
    protocol.dt                  = parameters.electrophysiology.time_step;
    protocol.period              = 1e3 * parameters.time.heartbeat_period;
    protocol.n_beats             = parameters.ep_run.prepacing_beats;
    solver::ep::Ttp06State state = solver::ep::Ttp06State::initial();
    if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
      {
        solver::ep::Ttp06Initializer initializer(solver::ep::Ttp06Parameters(),
                                                 protocol);
        state = initializer.state(parameters.ep_run.cell_cache_folder);
        std::fprintf(
          stderr,
          "cells: %u prepacing beats %s %s\n",
          protocol.n_beats,
          initializer.loaded_from_cache() ? "loaded from"
                                          : "computed, cached in",
          initializer.cache_file(parameters.ep_run.cell_cache_folder).c_str());
      }
    MPI_Bcast(
      state.y.data(), static_cast<int>(state.y.size()), MPI_DOUBLE, 0, comm);
    return state;
  }

  namespace
  {
    /// A point field of the gathered surface scaled by @p factor.
    solver::geometry::BoundarySurface
    scaled(solver::geometry::BoundarySurface surface,
           const std::string                &field,
           const double                      factor)
    {
      for (double &value : surface.point_fields.at(field))
        value *= factor;
      return surface;
    }

  } // namespace

  void
  write_ep_frames(
    const dealii::parallel::distributed::Triangulation<3> &triangulation,
    const MonodomainSolver                                &solver,
    const HeartloopParameters                             &parameters,
    render::SurfaceRenderer                               *renderer,
    const fs::path                                        &folder,
    const unsigned                                         frame)
  {
    const auto surface =
      solver::geometry::BoundarySurface::gather(triangulation,
                                                &solver.dof_handler(),
                                                {{"V", &solver.potential()},
                                                 {"Ca_i", &solver.calcium()}});
    if (renderer == nullptr)
      return;
    char number[16];
    std::snprintf(number, sizeof number, "%04u", frame);
    char title[96];
    std::snprintf(title, sizeof title, "t = %.1f ms", solver.time());
    render::View3D view =
      biventricle_view(render::CameraPreset::anterior,
                       parameters.plots.width,
                       parameters.plots.height,
                       std::string("Transmembrane potential, ") + title);
    view.scalar_min = -90.0f;
    view.scalar_max = 40.0f;
    render::write_png(
      folder / (std::string("potential_") + number + ".png"),
      renderer->render(
        scalar_surface(surface, "V", "Transmembrane potential", "mV"), view));
    view.title      = std::string("Intracellular calcium, ") + title;
    view.scalar_min = 0.0f;
    view.scalar_max = 1.2f;
    render::write_png(
      folder / (std::string("calcium_") + number + ".png"),
      renderer->render(
        scalar_surface(scaled(surface, "Ca_i", 1e3), "Ca_i", "Ca_i", "uM"),
        view));
  }

  void
  write_mechanics_frames(
    const dealii::parallel::distributed::Triangulation<3> &triangulation,
    const MechanicsSolver                                 &solver,
    const HeartloopParameters                             &parameters,
    render::SurfaceRenderer                               *renderer,
    const fs::path                                        &folder,
    const std::string                                     &tag,
    const std::string                                     &when,
    const solver::fibers::FiberField                      *fibers)
  {
    const solver::mechanics::NodalFields      nodal(solver, fibers);
    std::vector<solver::geometry::NodalField> fields;
    for (const auto &[name, values] : nodal.fields())
      fields.push_back({name, &values});
    solver::geometry::BoundarySurface surface =
      solver::geometry::BoundarySurface::gather(triangulation,
                                                &nodal.dof_handler(),
                                                fields);
    if (renderer == nullptr)
      return;
    for (double &value : surface.point_fields.at("|d|"))
      value *= picture_scale;
    for (const char *stress : {"S_ff", "S_ss", "S_nn", "T_a"})
      for (double &value : surface.point_fields.at(stress))
        value *= 1e-3;
    render::PointVectorField warp{"displacement", {}};
    for (std::size_t i = 0; i < surface.points.size(); ++i)
      warp.values.push_back(
        {{static_cast<float>(picture_scale * surface.point_fields["d_x"][i]),
          static_cast<float>(picture_scale * surface.point_fields["d_y"][i]),
          static_cast<float>(picture_scale * surface.point_fields["d_z"][i])}});

    render::View3D view = biventricle_view(render::CameraPreset::anterior,
                                           parameters.plots.width,
                                           parameters.plots.height,
                                           "");
    const auto     draw = [&](const std::string         &field,
                          const std::string         &label,
                          const std::string         &unit,
                          const render::ColormapKind colormap,
                          const std::string         &file) {
      render::SurfaceMesh mesh = scalar_surface(surface, field, label, unit);
      mesh.warp                = warp;
      view.colormap            = colormap;
      view.title               = label + ", " + when;
      render::write_png(folder / (file + "_" + tag + ".png"),
                        renderer->render(mesh, view));
    };
    draw("|d|",
         "Displacement magnitude (warped)",
         "mm",
         render::ColormapKind::sequential,
         "displacement");
    draw("S_ff", "S_ff", "kPa", render::ColormapKind::diverging, "S_ff");
    draw("S_ss", "S_ss", "kPa", render::ColormapKind::diverging, "S_ss");
    draw("S_nn", "S_nn", "kPa", render::ColormapKind::diverging, "S_nn");
    if (!fibers)
      return;

    // Fibers on the warped epicardium: every k-th node, at x = X + d, along
    // F f0, coloured by the helix angle of f0.
    std::vector<bool> on_epicardium(surface.points.size(), false);
    for (std::size_t q = 0; q < surface.quads.size(); ++q)
      if (surface.ids[q] == solver::geometry::boundary_id::epicardium)
        for (const unsigned v : surface.quads[q])
          on_epicardium[v] = true;
    std::size_t n_epicardial = 0;
    for (const bool on : on_epicardium)
      n_epicardial += on;
    const std::size_t   stride = std::max<std::size_t>(1, n_epicardial / 4000);
    render::FiberGlyphs glyphs;
    for (std::size_t i = 0, k = 0; i < surface.points.size(); ++i)
      if (on_epicardium[i] && k++ % stride == 0)
        {
          const auto &p = surface.points[i];
          const auto &d = warp.values[i];
          glyphs.starts.push_back(
            {{static_cast<float>(picture_scale * p[0]) + d[0],
              static_cast<float>(picture_scale * p[1]) + d[1],
              static_cast<float>(picture_scale * p[2]) + d[2]}});
          glyphs.directions.push_back(
            {{static_cast<float>(surface.point_fields.at("f_x")[i]),
              static_cast<float>(surface.point_fields.at("f_y")[i]),
              static_cast<float>(surface.point_fields.at("f_z")[i])}});
          glyphs.helix_angles.push_back(
            static_cast<float>(surface.point_fields.at("helix_angle")[i]));
        }
    render::SurfaceMesh mesh = tagged_surface(surface);
    mesh.warp                = warp;
    view.colouring           = render::View3D::Colouring::uniform;
    view.title               = "Fibers F f0 (warped epicardium), " + when;
    render::write_png(folder / ("fibers_" + tag + ".png"),
                      renderer->render(mesh, view, &glyphs));
  }

} // namespace app
