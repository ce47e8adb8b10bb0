// Conversions from gathered solver surfaces to renderer and VTU data.
#include "app/outputs/surface_figures.h"

#include "solver/geometry/boundary_ids.h"

#include <set>

namespace app
{
  namespace
  {
    void
    copy_geometry(const solver::geometry::BoundarySurface &surface,
                  render::SurfaceMesh                     &mesh)
    {
      mesh.points.reserve(surface.points.size());
      for (const auto &p : surface.points)
        mesh.points.push_back({{static_cast<float>(picture_scale * p[0]),
                                static_cast<float>(picture_scale * p[1]),
                                static_cast<float>(picture_scale * p[2])}});
    }
  } // namespace

  render::SurfaceMesh
  tagged_surface(const solver::geometry::BoundarySurface &surface)
  {
    render::SurfaceMesh mesh;
    copy_geometry(surface, mesh);
    for (std::size_t q = 0; q < surface.quads.size(); ++q)
      mesh.add_quad(surface.quads[q], surface.ids[q]);
    for (const auto id :
         std::set<dealii::types::boundary_id>(surface.ids.begin(),
                                              surface.ids.end()))
      mesh.tag_names[id] = std::string(solver::geometry::boundary_name(id));
    return mesh;
  }

  render::SurfaceMesh
  scalar_surface(const solver::geometry::BoundarySurface &surface,
                 const std::string                       &field,
                 const std::string                       &label,
                 const std::string                       &unit)
  {
    render::SurfaceMesh mesh;
    copy_geometry(surface, mesh);
    for (const auto &quad : surface.quads)
      mesh.add_quad(quad);
    render::PointScalarField scalar{label, unit, {}};
    for (const double value : surface.point_fields.at(field))
      scalar.values.push_back(static_cast<float>(value));
    mesh.scalar = std::move(scalar);
    return mesh;
  }

  solver::io::QuadSurface
  vtu_surface(const solver::geometry::BoundarySurface &surface)
  {
    solver::io::QuadSurface out;
    for (const auto &p : surface.points)
      out.points.push_back({{p[0], p[1], p[2]}});
    out.quads = surface.quads;
    out.cell_data["boundary_id"].assign(surface.ids.begin(), surface.ids.end());
    for (const auto &[name, values] : surface.point_fields)
      {
        const bool is_component =
          name.size() > 2 && name[name.size() - 2] == '_' &&
          std::string("xyz").find(name.back()) != std::string::npos;
        if (!is_component)
          {
            out.point_scalars[name] = values;
            continue;
          }
        const std::string vector = name.substr(0, name.size() - 2);
        auto             &packed = out.point_vectors[vector];
        packed.resize(3 * values.size());
        const unsigned component = static_cast<unsigned>(name.back() - 'x');
        for (std::size_t i = 0; i < values.size(); ++i)
          packed[3 * i + component] = values[i];
      }
    return out;
  }

  render::View3D
  biventricle_view(const render::CameraPreset preset,
                   const unsigned             width,
                   const unsigned             height,
                   const std::string         &title)
  {
    render::View3D view;
    view.width            = width;
    view.height           = height;
    view.camera.preset    = preset;
    view.camera.long_axis = {{0, 0, 1}};
    view.camera.anterior  = {{0, 1, 0}};
    view.title            = title;
    return view;
  }
} // namespace app
