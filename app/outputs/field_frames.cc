// Frames of the 3D fields shared by the ep, mechanics and run commands.
#include "app/outputs/field_frames.h"

#include "app/outputs/surface_figures.h"
#include "render/backends/png_file.h"
#include "solver/core/units.h"
#include "solver/geometry/boundary_ids.h"
#include "solver/geometry/boundary_surface.h"
#include "solver/mechanics/nodal_fields.h"

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace app
{
  namespace fs = std::filesystem;
  using solver::core::kilopascal_per_pascal;
  using solver::core::micromolar_per_millimolar;
  using solver::ep::MonodomainSolver;
  using solver::mechanics::MechanicsSolver;

  FrameStyle
  run_style(const HeartloopParameters &parameters)
  {
    FrameStyle style;
    style.width  = parameters.plots.width;
    style.height = parameters.plots.height;
    return style;
  }

  const std::vector<std::string> &
  ep_frame_fields()
  {
    static const std::vector<std::string> fields = {"potential", "calcium"};
    return fields;
  }

  const std::vector<std::string> &
  mechanics_frame_fields()
  {
    static const std::vector<std::string> fields = {
      "displacement", "S_ff", "S_ss", "S_nn", "fibers"};
    return fields;
  }

  solver::geometry::BoundarySurface
  gather_ep_surface(
    const dealii::parallel::distributed::Triangulation<3> &triangulation,
    const MonodomainSolver                                &solver)
  {
    return solver::geometry::BoundarySurface::gather(
      triangulation,
      &solver.dof_handler(),
      {{"V", &solver.potential()}, {"Ca_i", &solver.calcium()}});
  }

  solver::geometry::BoundarySurface
  gather_mechanics_surface(
    const dealii::parallel::distributed::Triangulation<3> &triangulation,
    const MechanicsSolver                                 &solver,
    const solver::fibers::FiberField                      *fibers)
  {
    const solver::mechanics::NodalFields      nodal(solver, fibers);
    std::vector<solver::geometry::NodalField> fields;
    for (const auto &[name, values] : nodal.fields())
      fields.push_back({name, &values});
    return solver::geometry::BoundarySurface::gather(triangulation,
                                                     &nodal.dof_handler(),
                                                     fields);
  }

  namespace
  {
    /// The view of @p style; @p mesh for the slice's plane.
    render::View3D
    styled_view(const FrameStyle          &style,
                const render::SurfaceMesh &mesh,
                const std::string         &title)
    {
      const bool     custom = style.camera == render::CameraPreset::custom;
      render::View3D view =
        biventricle_view(style.slice && !custom ? render::CameraPreset::basal
                                                : style.camera,
                         style.width,
                         style.height,
                         title);
      if (custom)
        view.camera = style.custom_camera;
      view.supersampling = style.supersampling;
      if (style.slice)
        view.clip = render::mid_ventricular_slice(mesh, view.camera);
      return view;
    }

    /// The field's colormap and range unless the style replaces them.
    void
    colour(render::View3D            &view,
           const FrameStyle          &style,
           const render::ColormapKind colormap,
           const std::optional<float> low  = {},
           const std::optional<float> high = {})
    {
      view.colormap   = style.colormap.value_or(colormap);
      view.scalar_min = style.range ? (*style.range)[0] : low;
      view.scalar_max = style.range ? (*style.range)[1] : high;
    }
  } // namespace

  namespace
  {
    constexpr std::array<float, 2> potential_range{{-90.0f, 40.0f}}; // mV
    constexpr std::array<float, 2> calcium_range{{0.0f, 1.2f}};      // uM
  } // namespace

  std::array<float, 2>
  own_colour_range(const solver::geometry::BoundarySurface &surface,
                   const std::string                       &field)
  {
    if (field == "potential")
      return potential_range;
    if (field == "calcium")
      return calcium_range;
    if (field == "fibers")
      {
        const float limit = render::FiberGlyphs().helix_angle_limit;
        return {{-limit, limit}};
      }
    const bool   stress    = field != "displacement";
    const double scale     = stress ? kilopascal_per_pascal : picture_scale;
    const auto  &values    = surface.point_fields.at(stress ? field : "|d|");
    const auto [low, high] = std::minmax_element(values.begin(), values.end());
    if (!stress)
      {
        const float from = static_cast<float>(scale * *low);
        const float to   = static_cast<float>(scale * *high);
        return {{from, to > from ? to : from + 1.0f}};
      }
    // Diverging: symmetric about 0, as the renderer draws it.
    const float bound =
      static_cast<float>(scale * std::max(std::abs(*low), std::abs(*high)));
    return bound > 0 ? std::array<float, 2>{{-bound, bound}}
                     : std::array<float, 2>{{-1.0f, 1.0f}};
  }

  render::Image
  render_ep_frame(const solver::geometry::BoundarySurface &surface,
                  const std::string                       &field,
                  const double                             time_ms,
                  const FrameStyle                        &style,
                  render::SurfaceRenderer                 &renderer)
  {
    char when[48];
    std::snprintf(when, sizeof when, "t = %.1f ms", time_ms);
    if (field == "potential")
      {
        const render::SurfaceMesh mesh =
          scalar_surface(surface, "V", "Transmembrane potential", "mV");
        render::View3D view =
          styled_view(style,
                      mesh,
                      std::string("Transmembrane potential, ") + when);
        colour(view,
               style,
               render::ColormapKind::sequential,
               potential_range[0],
               potential_range[1]);
        return renderer.render(mesh, view);
      }
    if (field != "calcium")
      throw std::invalid_argument("no EP frame of '" + field + "'");
    solver::geometry::BoundarySurface in_uM = surface;
    for (double &value : in_uM.point_fields.at("Ca_i"))
      value *= micromolar_per_millimolar;
    const render::SurfaceMesh mesh =
      scalar_surface(in_uM, "Ca_i", "Ca_i", "uM");
    render::View3D view =
      styled_view(style, mesh, std::string("Intracellular calcium, ") + when);
    colour(view,
           style,
           render::ColormapKind::sequential,
           calcium_range[0],
           calcium_range[1]);
    return renderer.render(mesh, view);
  }

  render::Image
  render_mechanics_frame(const solver::geometry::BoundarySurface &surface,
                         const std::string                       &field,
                         const std::string                       &when,
                         const FrameStyle                        &style,
                         render::SurfaceRenderer                 &renderer)
  {
    const auto              &d_x = surface.point_fields.at("d_x");
    const auto              &d_y = surface.point_fields.at("d_y");
    const auto              &d_z = surface.point_fields.at("d_z");
    render::PointVectorField warp{"displacement", {}};
    for (std::size_t i = 0; i < surface.points.size(); ++i)
      warp.values.push_back({{static_cast<float>(picture_scale * d_x[i]),
                              static_cast<float>(picture_scale * d_y[i]),
                              static_cast<float>(picture_scale * d_z[i])}});
    const auto scalar_frame = [&](const std::string         &name,
                                  const double               factor,
                                  const std::string         &label,
                                  const std::string         &unit,
                                  const render::ColormapKind colormap) {
      solver::geometry::BoundarySurface scaled;
      scaled.points             = surface.points;
      scaled.quads              = surface.quads;
      scaled.point_fields[name] = surface.point_fields.at(name);
      for (double &value : scaled.point_fields[name])
        value *= factor;
      render::SurfaceMesh mesh = scalar_surface(scaled, name, label, unit);
      mesh.warp                = warp;
      render::View3D view      = styled_view(style, mesh, label + ", " + when);
      colour(view, style, colormap);
      return renderer.render(mesh, view);
    };
    if (field == "displacement")
      return scalar_frame("|d|",
                          picture_scale,
                          "Displacement magnitude (warped)",
                          "mm",
                          render::ColormapKind::sequential);
    if (field == "S_ff" || field == "S_ss" || field == "S_nn")
      return scalar_frame(field,
                          kilopascal_per_pascal,
                          field,
                          "kPa",
                          render::ColormapKind::diverging);
    if (field != "fibers")
      throw std::invalid_argument("no mechanics frame of '" + field + "'");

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
    render::View3D view =
      styled_view(style, mesh, "Fibers F f0 (warped epicardium), " + when);
    view.colouring = render::View3D::Colouring::uniform;
    if (style.colormap)
      view.glyph_colormap = *style.colormap;
    return renderer.render(mesh, view, &glyphs);
  }

  void
  write_ep_frames(
    const dealii::parallel::distributed::Triangulation<3> &triangulation,
    const MonodomainSolver                                &solver,
    const HeartloopParameters                             &parameters,
    render::SurfaceRenderer                               *renderer,
    const fs::path                                        &folder,
    const unsigned                                         frame)
  {
    const auto surface = gather_ep_surface(triangulation, solver);
    if (renderer == nullptr)
      return;
    char number[16];
    std::snprintf(number, sizeof number, "%04u", frame);
    for (const std::string &field : ep_frame_fields())
      render::write_png(folder / (field + "_" + number + ".png"),
                        render_ep_frame(surface,
                                        field,
                                        solver.time(),
                                        run_style(parameters),
                                        *renderer));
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
    const auto surface =
      gather_mechanics_surface(triangulation, solver, fibers);
    if (renderer == nullptr)
      return;
    for (const std::string &field : mechanics_frame_fields())
      if (field != "fibers" || fibers)
        render::write_png(folder / (field + "_" + tag + ".png"),
                          render_mechanics_frame(surface,
                                                 field,
                                                 when,
                                                 run_style(parameters),
                                                 *renderer));
  }

} // namespace app
