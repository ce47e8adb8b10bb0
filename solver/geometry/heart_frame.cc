// Base plane, apex, LV -> RV direction; the plausibility of the size.
#include "solver/geometry/heart_frame.h"

#include "solver/core/input_error.h"
#include "solver/geometry/boundary_ids.h"
#include "solver/geometry/triangle_geometry.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace solver::geometry
{
  namespace
  {
    using namespace vector3;

    Vector3
    unit(const Vector3 &a)
    {
      const double length = std::sqrt(dot(a, a));
      return {{a[0] / length, a[1] / length, a[2] / length}};
    }

    /// Area-weighted sums over the triangles with boundary id in @p ids:
    /// the area, the area vector and the first moment.
    struct SurfaceSums
    {
      double  area = 0;
      Vector3 normal{{0, 0, 0}};
      Vector3 centroid{{0, 0, 0}};
    };

    SurfaceSums
    sums(const TetrahedralMesh       &mesh,
         const BoundaryTriangles     &boundary,
         const std::vector<unsigned> &boundary_ids,
         const std::vector<unsigned> &ids)
    {
      SurfaceSums s;
      for (std::size_t t = 0; t < boundary.vertices.size(); ++t)
        {
          if (std::find(ids.begin(), ids.end(), boundary_ids[t]) == ids.end())
            continue;
          const auto   &tri = boundary.vertices[t];
          const Vector3 a = mesh.point(tri[0]), b = mesh.point(tri[1]),
                        c     = mesh.point(tri[2]);
          const Vector3 twice = twice_area_vector(mesh, tri);
          const Vector3 n     = {{twice[0] / 2, twice[1] / 2, twice[2] / 2}};
          const double  area  = std::sqrt(dot(n, n));
          s.area += area;
          for (unsigned d = 0; d < 3; ++d)
            {
              s.normal[d] += n[d];
              s.centroid[d] += area * (a[d] + b[d] + c[d]) / 3;
            }
        }
      for (double &x : s.centroid)
        x /= s.area;
      return s;
    }
  } // namespace

  std::array<double, 3>
  HeartFrame::apply(const std::array<double, 3> &x) const
  {
    const Vector3 r = {{x[0] - origin[0], x[1] - origin[1], x[2] - origin[2]}};
    return {{dot(rotation[0], r), dot(rotation[1], r), dot(rotation[2], r)}};
  }

  HeartFrame
  find_heart_frame(const TetrahedralMesh       &mesh,
                   const BoundaryTriangles     &boundary,
                   const std::vector<unsigned> &boundary_ids,
                   const double                 scale)
  {
    const SurfaceSums base =
      sums(mesh, boundary, boundary_ids, {boundary_id::base});
    const SurfaceSums lv =
      sums(mesh, boundary, boundary_ids, {boundary_id::lv_endocardium});
    const SurfaceSums rv = sums(mesh,
                                boundary,
                                boundary_ids,
                                {boundary_id::rv_endocardium_free_wall,
                                 boundary_id::rv_endocardium_septum});
    for (const auto &[surface, name] : {std::pair{&base, "base"},
                                        {&lv, "LV endocardium"},
                                        {&rv, "RV endocardium"}})
      if (!(surface->area > 0))
        throw core::InputError("geometry/surface tags",
                               std::string("the ") + name +
                                 " has no boundary triangles");

    HeartFrame frame;
    frame.base_point  = base.centroid;
    frame.base_normal = unit(base.normal);
    const Vector3 &h  = frame.base_normal;
    // The apex: the point farthest below the basal plane.
    double            depth = -1e300, flatness = 0;
    std::vector<bool> used(mesh.points.size() / 3, false);
    for (const unsigned v : mesh.tetrahedra)
      used[v] = true;
    for (std::size_t i = 0; i < used.size(); ++i)
      {
        if (!used[i]) // a point of no tetrahedron (a landmark, a stray node)
          continue;
        const Vector3 x     = mesh.point(i);
        const double  below = -dot(h,
                                  {{x[0] - base.centroid[0],
                                     x[1] - base.centroid[1],
                                     x[2] - base.centroid[2]}});
        if (below > depth)
          depth = below, frame.apex = x;
      }
    for (std::size_t t = 0; t < boundary.vertices.size(); ++t)
      if (boundary_ids[t] == boundary_id::base)
        for (const unsigned v : boundary.vertices[t])
          {
            const Vector3 x = mesh.point(v);
            flatness        = std::max(flatness,
                                std::abs(dot(h,
                                             {{x[0] - base.centroid[0],
                                                      x[1] - base.centroid[1],
                                                      x[2] - base.centroid[2]}})));
          }
    frame.long_axis_length = depth;
    frame.base_flatness    = flatness;
    if (!(depth >= 50 && depth <= 150))
      {
        // The scale that puts the length at 100 mm, rounded to a power of 10.
        const double fit =
          depth > 0 ? std::pow(10, std::round(std::log10(100 / depth))) : 1;
        std::ostringstream message;
        message.precision(4);
        message << "the heart is " << depth << " mm from base to apex at "
                << scale << " mm per file unit; a heart is 50 to 150 mm long";
        if (depth > 0 && fit != 1 && depth * fit >= 50 && depth * fit <= 150)
          message << ": set 'mesh file scale' to " << scale * fit
                  << (scale * fit == 1000   ? " (a mesh in metres)"
                      : scale * fit == 10   ? " (a mesh in centimetres)"
                      : scale * fit == 1e-3 ? " (a mesh in micrometres)"
                                            : "");
        throw core::InputError("geometry/mesh file scale", message.str());
      }

    Vector3      lv_to_rv = {{rv.centroid[0] - lv.centroid[0],
                              rv.centroid[1] - lv.centroid[1],
                              rv.centroid[2] - lv.centroid[2]}};
    const double along    = dot(lv_to_rv, h);
    for (unsigned d = 0; d < 3; ++d)
      lv_to_rv[d] -= along * h[d];
    if (!(std::sqrt(dot(lv_to_rv, lv_to_rv)) > 1e-6))
      throw core::InputError("geometry/surface tags",
                             "the LV and RV endocardia have the same centre "
                             "seen along the long axis");
    const Vector3 ex  = unit(lv_to_rv);
    const Vector3 ey  = {{h[1] * ex[2] - h[2] * ex[1],
                          h[2] * ex[0] - h[0] * ex[2],
                          h[0] * ex[1] - h[1] * ex[0]}};
    frame.rotation    = {{ex, ey, h}};
    const double lift = dot(h,
                            {{lv.centroid[0] - base.centroid[0],
                              lv.centroid[1] - base.centroid[1],
                              lv.centroid[2] - base.centroid[2]}});
    for (unsigned d = 0; d < 3; ++d)
      frame.origin[d] = lv.centroid[d] - lift * h[d];
    return frame;
  }
} // namespace solver::geometry
