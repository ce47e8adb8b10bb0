// The heart's own axes, found from its tagged boundary: heartloop's frame
// (the apex towards -z, the base in the plane z = 0, the RV towards +x), in
// which every module of the model takes a mesh (docs/geometry.md).
#pragma once

#include "solver/geometry/tetrahedral_mesh.h"

#include <array>
#include <vector>

namespace solver::geometry
{
  /**
   * x' = R (x - o) maps a point x of the file (scaled to mm) to heartloop's
   * frame. Rows of R: e_x from the LV's endocardial centroid to the RV's,
   * made normal to the base; e_y = e_z x e_x; e_z the base's outward normal
   * (from the apex towards the atria). o: the LV endocardium's centroid
   * projected onto the basal plane.
   */
  struct HeartFrame
  {
    std::array<std::array<double, 3>, 3> rotation;
    std::array<double, 3>                origin;      ///< o [mm]
    std::array<double, 3>                base_point;  ///< base centroid [mm]
    std::array<double, 3>                base_normal; ///< e_z
    std::array<double, 3>                apex; ///< farthest from the base [mm]
    double long_axis_length;                   ///< apex to the basal plane [mm]
    double
      base_flatness; ///< largest distance of a base vertex from the plane [mm]

    template <class Archive>
    void
    serialize(Archive &archive, const unsigned)
    {
      archive &rotation &origin &base_point &base_normal &apex &long_axis_length
        &base_flatness;
    }

    std::array<double, 3>
    apply(const std::array<double, 3> &x) const;
  };

  /**
   * The frame of a mesh whose boundary triangles carry boundary ids. Checks
   * the size: the apex must lie 50 to 150 mm from the basal plane (a human
   * heart); otherwise throws core::InputError on "geometry/mesh file scale"
   * naming the scale that would fit (@p scale is the one used, for the
   * message). Throws on "geometry/surface tags" for a base, LV or RV
   * endocardium without triangles.
   */
  HeartFrame
  find_heart_frame(const TetrahedralMesh       &mesh,
                   const BoundaryTriangles     &boundary,
                   const std::vector<unsigned> &boundary_ids,
                   double                       scale);
} // namespace solver::geometry
