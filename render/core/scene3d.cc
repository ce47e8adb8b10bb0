// Helpers on the plain 3D scene data.
#include "render/core/scene3d.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace render
{
  ClipPlane
  mid_ventricular_slice(const SurfaceMesh &mesh, const Camera &camera)
  {
    if (mesh.points.empty())
      throw std::invalid_argument("mid_ventricular_slice: empty mesh");
    const Point3 &a      = camera.long_axis;
    const float   length = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    if (!(length > 0))
      throw std::invalid_argument("mid_ventricular_slice: zero long axis");
    const Point3 axis{{a[0] / length, a[1] / length, a[2] / length}};

    float lo = std::numeric_limits<float>::max();
    float hi = -std::numeric_limits<float>::max();
    for (const Point3 &p : mesh.points)
      {
        const float h = p[0] * axis[0] + p[1] * axis[1] + p[2] * axis[2];
        lo            = std::min(lo, h);
        hi            = std::max(hi, h);
      }
    const float middle = (lo + hi) / 2;
    ClipPlane   plane;
    plane.point  = {{middle * axis[0], middle * axis[1], middle * axis[2]}};
    plane.normal = {{-axis[0], -axis[1], -axis[2]}};
    return plane;
  }
} // namespace render
