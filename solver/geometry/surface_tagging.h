// The boundary ids of a tetrahedral mesh's boundary triangles (paper
// Fig. 1a: epicardium, LV and RV endocardium, RV septum, base): from the
// file's tags, or found from the shape alone (docs/geometry.md).
#pragma once

#include "solver/geometry/biventricle_parameters.h"
#include "solver/geometry/tetrahedral_mesh.h"

#include <string>
#include <vector>

namespace solver::geometry
{
  /// Boundary ids (boundary_ids.h), one per boundary triangle, and what
  /// the automatic tagging measured to decide them.
  struct SurfaceTags
  {
    std::vector<unsigned> ids;
    std::string           source; ///< "automatic", "physical groups", ...
    /// Automatic only: the median wall thickness behind each endocardium
    /// (distance to the epicardium) [mm], LV first, and the surface patches
    /// the boundary was split into at its creases.
    std::array<double, 2> wall_thickness{{0, 0}};
    unsigned              n_patches = 0;

    template <class Archive>
    void
    serialize(Archive &archive, const unsigned)
    {
      archive &ids &source &wall_thickness &n_patches;
    }
  };

  /**
   * The surfaces found from the shape (points in mm):
   * 1. the boundary is cut into patches at creases (normals more than 50
   *    degrees apart); the base is the largest near-planar patch (every
   *    normal within 15 degrees of the mean), with any patch coplanar with
   *    it;
   * 2. without the base the boundary falls into three connected surfaces:
   *    the largest is the epicardium, the other two the endocardia;
   * 3. the LV is the endocardium with the thicker wall (median distance to
   *    the epicardium), or with the larger cavity if @p lv_cavity is
   *    "larger volume";
   * 4. the RV septum is the part of the RV endocardium, between its creases
   *    (30 degrees), nearer the LV endocardium than the epicardium.
   * Throws core::InputError on "geometry/surface tags" if no planar base or
   * not exactly two cavities are found.
   */
  SurfaceTags
  tag_automatically(const TetrahedralMesh   &mesh,
                    const BoundaryTriangles &boundary,
                    const std::string       &lv_cavity);

  /**
   * The boundary ids from the file: its physical groups (by name, the
   * "... group" entries) or a cell or point array (its values, the same
   * entries as integers; a point array tags a triangle with the value of
   * at least two of its vertices, or, where three surfaces meet, the one of
   * lowest boundary id). Throws core::InputError naming the entry
   * for a missing group, array or value (listing what the file has), and
   * for boundary triangles left without a tag.
   */
  SurfaceTags
  tag_from_file(const TetrahedralMesh       &mesh,
                const BoundaryTriangles     &boundary,
                const BiventricleParameters &parameters);
} // namespace solver::geometry
