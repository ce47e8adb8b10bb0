// A coarse idealized biventricle and default fiber parameters for the fiber
// tests: mesh size 8 mm (the scenes default to 5 mm; the tests trade accuracy
// for seconds per case).
#pragma once

#include "solver/fibers/fiber_parameters.h"
#include "solver/geometry/biventricle_mesh.h"
#include "solver/geometry/biventricle_parameters.h"

#include <deal.II/base/parameter_handler.h>
#include <deal.II/distributed/tria.h>

namespace solver::fibers::testing
{
  constexpr double coarse_mesh_size = 8; ///< [mm]

  inline geometry::BiventricleParameters
  coarse_geometry()
  {
    dealii::ParameterHandler prm;
    geometry::BiventricleParameters::declare(prm);
    geometry::BiventricleParameters parameters;
    parameters.parse(prm);
    parameters.mesh_size = coarse_mesh_size;
    return parameters;
  }

  inline void
  create_coarse_mesh(
    dealii::parallel::distributed::Triangulation<3> &triangulation)
  {
    geometry::BiventricleMesh(coarse_geometry()).create(triangulation);
  }

  inline FiberParameters
  default_fiber_parameters(const Method method)
  {
    dealii::ParameterHandler prm;
    FiberParameters::declare(prm);
    FiberParameters parameters;
    parameters.parse(prm);
    parameters.method = method;
    return parameters;
  }
} // namespace solver::fibers::testing
