// The biventricular hexahedral mesh on a parallel::distributed::Triangulation:
// generated with gmsh (two truncated ellipsoids, paper Fig. 1a) or read
// from a user's .msh, with the boundary ids of boundary_ids.h.
#pragma once

#include "solver/geometry/biventricle_parameters.h"
#include "solver/geometry/tetrahedral_import.h"

#include <deal.II/distributed/tria.h>

#include <optional>

namespace solver::geometry
{
  /**
   * Builds the coarse mesh on rank 0 (gmsh: OpenCASCADE booleans
   * (LV_epi U RV_epi) - LV_endo - (RV_endo - LV_epi), cut at the basal
   * plane, tetrahedra split into hexahedra), broadcasts it and creates the
   * distributed triangulation on every rank. Coordinates are in metres.
   *
   * Boundary ids: for the idealized geometry each boundary face is assigned
   * to the ellipsoid (or plane) it lies on, by geometry; for a file, by the
   * physical groups named in the parameters. Throws core::InputError for a
   * file without the needed groups, with inverted cells or with boundary
   * faces in no group (not a closed, tagged volume).
   *
   * A file of tetrahedra (.msh without hexahedra, .vtu, .vtk) is imported
   * by import_tetrahedral_mesh(): tagged, moved into heartloop's frame and
   * split into hexahedra.
   *
   * @return what the import found, on every rank; nothing for the
   *   idealized geometry and a hexahedral file.
   */
  class BiventricleMesh
  {
  public:
    explicit BiventricleMesh(const BiventricleParameters &parameters);

    std::optional<ImportReport>
    create(
      dealii::parallel::distributed::Triangulation<3> &triangulation) const;

  private:
    BiventricleParameters parameters_;
  };

  /**
   * The idealized biventricle of @p parameters in the tetrahedra gmsh makes
   * before splitting them (BiventricleMesh splits them into the hexahedra
   * of the same points), without tags, in mm, as .vtu or legacy .vtk by the
   * extension of @p file: a sample of a user's mesh. On one process.
   */
  void
  write_idealized_tetrahedra(const BiventricleParameters &parameters,
                             const std::string           &file);
} // namespace solver::geometry
