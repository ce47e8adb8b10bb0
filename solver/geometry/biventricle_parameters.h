// Scene parameters of the biventricular geometry, subsection "geometry":
// the idealized biventricle of two truncated ellipsoids, or a user's mesh.
#pragma once

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/tensor.h>

#include <array>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

namespace solver::geometry
{
  /// Semi-axes of an ellipsoid centred on the long (z) axis offset by
  /// centre_x [mm]; the apex points to -z.
  struct Ellipsoid
  {
    double centre_x; ///< [mm]
    double radius_x; ///< [mm]
    double radius_y; ///< [mm]
    double radius_z; ///< [mm] long axis
  };

  struct BiventricleParameters
  {
    enum class Source
    {
      idealized,
      file
    };

    Source source;

    /// Where a file's boundary ids come from (docs/geometry.md).
    enum class Tags
    {
      physical_groups, ///< named physical groups of the .msh
      array,           ///< a cell or point array of a .vtu/.vtk (tag_array)
      automatic        ///< from the shape (tetrahedral meshes only)
    };

    Ellipsoid lv_epicardium;
    Ellipsoid lv_endocardium;
    Ellipsoid rv_epicardium;
    Ellipsoid rv_endocardium;
    double    base_height; ///< z of the basal plane [mm]
    double   mesh_size; ///< target tetrahedron size before hex subdivision [mm]
    unsigned n_global_refinements;

    std::string mesh_file;
    double      mesh_file_scale; ///< factor from file units to mm
    std::string epicardium_group;
    std::string lv_endocardium_group;
    std::string rv_endocardium_group;
    std::string
      rv_septum_group; ///< optional; empty: RV endocardium is all free wall
    std::string base_group;
    Tags        surface_tags;
    std::string tag_array; ///< name of the array of Tags::array
    /// "thicker wall" or "larger volume": which cavity the automatic tags
    /// take for the LV.
    std::string lv_cavity;

    /// Lids of the cavities for the volume integral (paper Sec. 2.2.4;
    /// docs/geometry.md):
    /// point b [mm] and normal h; unset: from the base (CavityVolume::
    /// lid_from_base).
    std::optional<std::array<double, 6>> lv_lid, rv_lid;

    /// The surfaces a file tags, as (scene entry, its group name or value,
    /// boundary id); without the RV septum if its entry is empty.
    std::vector<std::tuple<std::string, std::string, unsigned>>
    surface_groups() const;

    static void
    declare(dealii::ParameterHandler &prm);

    void
    parse(dealii::ParameterHandler &prm);
  };
} // namespace solver::geometry
