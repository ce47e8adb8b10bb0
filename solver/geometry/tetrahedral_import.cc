// Scale, check, tag, frame, split; the figures of mesh_report.json.
#include "solver/geometry/tetrahedral_import.h"

#include "solver/core/input_error.h"
#include "solver/geometry/boundary_ids.h"
#include "solver/geometry/triangle_geometry.h"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace solver::geometry
{
  ImportedMesh
  import_tetrahedral_mesh(TetrahedralMesh              mesh,
                          const BiventricleParameters &parameters)
  {
    ImportedMesh  result;
    ImportReport &report = result.report;
    report.format        = mesh.format;
    report.n_points      = mesh.points.size() / 3;
    report.n_tetrahedra  = mesh.n_tetrahedra();
    report.n_quadratic   = mesh.n_quadratic;
    report.scale         = parameters.mesh_file_scale;
    for (double &x : mesh.points)
      x *= parameters.mesh_file_scale;

    report.n_reoriented              = orient_tetrahedra(mesh);
    const BoundaryTriangles boundary = find_boundary(mesh);
    SurfaceTags             tags =
      parameters.surface_tags == BiventricleParameters::Tags::automatic
                    ? tag_automatically(mesh, boundary, parameters.lv_cavity)
                    : tag_from_file(mesh, boundary, parameters);
    report.frame = find_heart_frame(mesh, boundary, tags.ids, report.scale);

    for (std::size_t i = 0; i < mesh.points.size() / 3; ++i)
      {
        const auto x = report.frame.apply(mesh.point(i));
        std::copy(x.begin(), x.end(), &mesh.points[3 * i]);
      }

    // Areas and the cavities closed by the basal plane z = z_b of the new
    // frame: V = -sum A (z_c - z_b) n_z (docs/geometry.md, cavity volume).
    const double base_z = report.frame.apply(report.frame.base_point)[2];
    for (std::size_t t = 0; t < boundary.vertices.size(); ++t)
      {
        const auto &tri = boundary.vertices[t];
        const auto  a = mesh.point(tri[0]), b = mesh.point(tri[1]),
                   c       = mesh.point(tri[2]);
        const auto   twice = vector3::twice_area_vector(mesh, tri);
        const double n[3]  = {twice[0] / 2, twice[1] / 2, twice[2] / 2};
        report.area[tags.ids[t]] +=
          std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        const int ventricle = endocardium_ventricle(tags.ids[t]);
        if (ventricle >= 0)
          report.cavity_volume[ventricle] -=
            ((a[2] + b[2] + c[2]) / 3 - base_z) * n[2] * 1e-3; // mm^3 -> mL
      }

    // An endocardium that faces away from its cavity, or a group that is not
    // the cavity's wall, encloses none with the base's plane: the volume
    // constraints (paper Sec. 2.2.4) would have nothing to hold.
    for (const int ventricle : {0, 1})
      if (!(report.cavity_volume[ventricle] > 0))
        {
          std::ostringstream message;
          message << "the " << (ventricle == 0 ? "LV" : "RV")
                  << " endocardium closes no cavity with the base (it encloses "
                  << std::fixed << std::setprecision(1)
                  << report.cavity_volume[ventricle]
                  << " mL): its triangles must bound the cavity, the base "
                     "close it";
          const bool automatic =
            parameters.surface_tags == BiventricleParameters::Tags::automatic;
          if (ventricle == 1 && !automatic &&
              !parameters.rv_septum_group.empty())
            message << " (the RV's are those of 'rv endocardium group' and "
                       "'rv septum group')";
          throw core::InputError(automatic ? "geometry/surface tags"
                                 : ventricle == 0
                                   ? "geometry/lv endocardium group"
                                   : "geometry/rv endocardium group",
                                 message.str());
        }

    result.hexahedra = split_into_hexahedra(mesh, boundary, tags.ids);
    tags.ids.clear();
    report.tags = std::move(tags);
    return result;
  }
} // namespace solver::geometry
