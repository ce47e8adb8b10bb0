// A user's tetrahedral biventricle made heartloop's hexahedral mesh: checked,
// tagged, turned into heartloop's frame, split (docs/geometry.md).
#pragma once

#include "solver/geometry/biventricle_parameters.h"
#include "solver/geometry/heart_frame.h"
#include "solver/geometry/surface_tagging.h"
#include "solver/geometry/tetrahedral_mesh.h"

#include <array>
#include <string>

namespace solver::geometry
{
  /// What the import found (mesh_report.json's "import").
  struct ImportReport
  {
    std::string           format;
    std::size_t           n_points     = 0;
    std::size_t           n_tetrahedra = 0;
    std::size_t           n_quadratic  = 0; ///< of which the vertices were used
    std::size_t           n_reoriented = 0; ///< left-handed tetrahedra turned
    double                scale        = 1; ///< mm per file unit
    SurfaceTags           tags;             ///< without the ids
    std::array<double, 5> area{};           ///< per boundary id [mm^2]
    std::array<double, 2>
               cavity_volume{}; ///< LV, RV, closed by the base plane [mL]
    HeartFrame frame;

    template <class Archive>
    void
    serialize(Archive &archive, const unsigned)
    {
      archive &format &n_points &n_tetrahedra &n_quadratic &n_reoriented &scale
        &tags &area &cavity_volume &frame;
    }
  };

  struct ImportedMesh
  {
    HexahedralMesh hexahedra; ///< in heartloop's frame [mm]
    ImportReport   report;
  };

  /**
   * Scales @p mesh by BiventricleParameters::mesh_file_scale, checks and
   * orients its tetrahedra, tags its boundary (automatically or from the
   * file, BiventricleParameters::surface_tags), moves it into heartloop's
   * frame (HeartFrame) and splits it into hexahedra. Throws core::InputError
   * naming the entry for every refusal.
   */
  ImportedMesh
  import_tetrahedral_mesh(TetrahedralMesh              mesh,
                          const BiventricleParameters &parameters);
} // namespace solver::geometry
