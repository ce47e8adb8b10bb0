// Between the solver's gathered surfaces and the 3D renderer's plain data:
// boundary ids as tags, nodal fields as point scalars, fibers as glyphs.
#pragma once

#include "render/core/scene3d.h"
#include "solver/core/units.h"
#include "solver/geometry/boundary_surface.h"
#include "solver/io/surface_vtu.h"

#include <filesystem>
#include <string>

namespace app
{
  /// Lengths in the pictures are in mm (the solver's are in m).
  constexpr double picture_scale = solver::core::millimetre_per_metre;

  /// The surface with one tag per triangle: its boundary id, named.
  render::SurfaceMesh
  tagged_surface(const solver::geometry::BoundarySurface &surface);

  /// The surface coloured by point field @p field, with its name and unit.
  render::SurfaceMesh
  scalar_surface(const solver::geometry::BoundarySurface &surface,
                 const std::string                       &field,
                 const std::string                       &label,
                 const std::string                       &unit);

  /// The surface for surface.vtu: boundary ids as cell data, fields as
  /// point data; fields named "<v>_x", "<v>_y", "<v>_z" become vector v.
  solver::io::QuadSurface
  vtu_surface(const solver::geometry::BoundarySurface &surface);

  /// A view of the biventricle: the idealized geometry's long axis is +z
  /// (base up) and the RV lies towards +x.
  render::View3D
  biventricle_view(render::CameraPreset preset,
                   unsigned             width,
                   unsigned             height,
                   const std::string   &title);
} // namespace app
