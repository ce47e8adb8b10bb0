// Small vector algebra on plain arrays for the tetrahedral import: the
// boundary triangles' area vectors, shared by the tagging, the heart frame
// and the import's report.
#pragma once

#include "solver/geometry/tetrahedral_mesh.h"

#include <array>

namespace solver::geometry::vector3
{
  using Vector3 = std::array<double, 3>;

  inline double
  dot(const Vector3 &a, const Vector3 &b)
  {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  }

  inline Vector3
  minus(const Vector3 &a, const Vector3 &b)
  {
    return {{a[0] - b[0], a[1] - b[1], a[2] - b[2]}};
  }

  /// (x1 - x0) x (x2 - x0) of triangle @p tri: twice its area vector, along
  /// its normal by the right-hand rule (outwards for BoundaryTriangles).
  inline Vector3
  twice_area_vector(const TetrahedralMesh         &mesh,
                    const std::array<unsigned, 3> &tri)
  {
    const Vector3 x0 = mesh.point(tri[0]);
    const Vector3 u  = minus(mesh.point(tri[1]), x0);
    const Vector3 v  = minus(mesh.point(tri[2]), x0);
    return {{u[1] * v[2] - u[2] * v[1],
             u[2] * v[0] - u[0] * v[2],
             u[0] * v[1] - u[1] * v[0]}};
  }
} // namespace solver::geometry::vector3
