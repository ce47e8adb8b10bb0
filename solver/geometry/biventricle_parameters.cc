// Declaration and parsing of the "geometry" subsection. Defaults: an adult-
// sized idealized biventricle (docs/geometry.md gives its volumes).
#include "solver/geometry/biventricle_parameters.h"

#include "solver/core/input_error.h"
#include "solver/geometry/boundary_ids.h"

#include <sstream>

namespace solver::geometry
{
  namespace
  {
    using dealii::ParameterHandler;
    using namespace dealii::Patterns;

    void
    declare_ellipsoid(ParameterHandler  &prm,
                      const std::string &name,
                      const Ellipsoid   &defaults,
                      const std::string &what)
    {
      const auto number = [](const double v) {
        std::ostringstream out;
        out << v;
        return out.str();
      };
      prm.enter_subsection(name);
      prm.declare_entry("centre x",
                        number(defaults.centre_x),
                        Double(-500, 500),
                        "[mm] x of the centre of the " + what);
      prm.declare_entry("radius x",
                        number(defaults.radius_x),
                        Double(1, 500),
                        "[mm] semi-axis along x (towards the RV)");
      prm.declare_entry("radius y",
                        number(defaults.radius_y),
                        Double(1, 500),
                        "[mm] semi-axis along y (antero-posterior)");
      prm.declare_entry("radius z",
                        number(defaults.radius_z),
                        Double(1, 500),
                        "[mm] semi-axis along the long axis z (apex at -z)");
      prm.leave_subsection();
    }

    Ellipsoid
    parse_ellipsoid(ParameterHandler &prm, const std::string &name)
    {
      prm.enter_subsection(name);
      const Ellipsoid e{prm.get_double("centre x"),
                        prm.get_double("radius x"),
                        prm.get_double("radius y"),
                        prm.get_double("radius z")};
      prm.leave_subsection();
      return e;
    }

    bool
    encloses(const Ellipsoid &outer, const Ellipsoid &inner)
    {
      return outer.centre_x - outer.radius_x <
               inner.centre_x - inner.radius_x &&
             outer.centre_x + outer.radius_x >
               inner.centre_x + inner.radius_x &&
             outer.radius_y > inner.radius_y && outer.radius_z > inner.radius_z;
    }

    std::optional<std::array<double, 6>>
    parse_lid(const std::string &text, const std::string &entry)
    {
      if (text == "auto")
        return std::nullopt;
      std::array<double, 6> lid{};
      std::istringstream    in(text);
      for (unsigned k = 0; k < 6; ++k)
        {
          in >> lid[k];
          if (!in)
            throw core::InputError(
              entry, "expected 'auto' or six numbers 'bx, by, bz, hx, hy, hz'");
          if (k < 5)
            {
              in >> std::ws;
              if (in.peek() == ',')
                in.get();
            }
        }
      std::string rest;
      if (in >> rest)
        throw core::InputError(
          entry, "expected 'auto' or six numbers 'bx, by, bz, hx, hy, hz'");
      if (lid[3] * lid[3] + lid[4] * lid[4] + lid[5] * lid[5] < 1e-24)
        throw core::InputError(entry, "the normal h must not be zero");
      return lid;
    }
  } // namespace

  std::vector<std::tuple<std::string, std::string, unsigned>>
  BiventricleParameters::surface_groups() const
  {
    std::vector<std::tuple<std::string, std::string, unsigned>> groups = {
      {"geometry/epicardium group", epicardium_group, boundary_id::epicardium},
      {"geometry/lv endocardium group",
       lv_endocardium_group,
       boundary_id::lv_endocardium},
      {"geometry/rv endocardium group",
       rv_endocardium_group,
       boundary_id::rv_endocardium_free_wall}};
    if (!rv_septum_group.empty())
      groups.emplace_back("geometry/rv septum group",
                          rv_septum_group,
                          boundary_id::rv_endocardium_septum);
    groups.emplace_back("geometry/base group", base_group, boundary_id::base);
    return groups;
  }

  void
  BiventricleParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("geometry");
    prm.declare_entry("source",
                      "idealized",
                      Selection("idealized|file"),
                      "'idealized': two truncated ellipsoids generated with "
                      "gmsh; 'file': the gmsh .msh of 'mesh file'");
    declare_ellipsoid(prm,
                      "lv epicardium",
                      {0, 36, 36, 76},
                      "LV epicardial ellipsoid");
    declare_ellipsoid(prm,
                      "lv endocardium",
                      {0, 26, 26, 70},
                      "LV cavity ellipsoid");
    declare_ellipsoid(prm,
                      "rv epicardium",
                      {22, 50, 40, 70},
                      "RV epicardial ellipsoid (the RV offset)");
    declare_ellipsoid(prm,
                      "rv endocardium",
                      {22, 46, 36, 66},
                      "RV cavity ellipsoid, less the LV");
    prm.declare_entry(
      "base height",
      "10",
      Double(-500, 500),
      "[mm] z of the basal plane that truncates both ventricles");
    prm.declare_entry(
      "mesh size",
      "5",
      Double(0.2, 100),
      "[mm] tetrahedron size; each tetrahedron is split into 4 hexahedra");
    prm.declare_entry("global refinements",
                      "0",
                      Integer(0, 6),
                      "[-] uniform refinements of the hexahedral mesh");
    prm.declare_entry(
      "mesh file",
      "",
      Anything(),
      "the mesh (source = file): a gmsh .msh of hexahedra with physical "
      "surface groups, or of tetrahedra (formats 2.2 and 4.1); or a VTK "
      ".vtu/.vtk unstructured grid of tetrahedra");
    prm.declare_entry(
      "mesh file scale",
      "1",
      Double(1e-9),
      "[mm per file unit] 1 for a mesh in mm, 1000 for one in m");
    prm.declare_entry("epicardium group",
                      "epicardium",
                      Anything(),
                      "physical group name of the epicardium");
    prm.declare_entry("lv endocardium group",
                      "lv endocardium",
                      Anything(),
                      "physical group name of the LV endocardium");
    prm.declare_entry(
      "rv endocardium group",
      "rv endocardium",
      Anything(),
      "physical group name of the RV endocardium (free wall, or all of it)");
    prm.declare_entry(
      "rv septum group",
      "",
      Anything(),
      "physical group name of the RV septal endocardium; empty: none");
    prm.declare_entry("base group",
                      "base",
                      Anything(),
                      "physical group name of the basal plane");
    prm.declare_entry(
      "surface tags",
      "physical groups",
      Selection("physical groups|array|automatic"),
      "where the boundary ids of a file come from: its 'physical groups' "
      "(named by the '... group' entries), a cell or point 'array' (named by "
      "'tag array'; the '... group' entries are its integer values), or "
      "'automatic' (from the shape: the planar base, the cavities; "
      "tetrahedral meshes)");
    prm.declare_entry("tag array",
                      "",
                      Anything(),
                      "name of the cell or point array of surface tags "
                      "(surface tags = array)");
    prm.declare_entry("lv cavity",
                      "thicker wall",
                      Selection("thicker wall|larger volume"),
                      "which endocardium the automatic tags take for the "
                      "LV's: the one with the thicker wall, or the larger "
                      "cavity");
    prm.enter_subsection("cavity lids");
    for (const char *ventricle : {"lv", "rv"})
      prm.declare_entry(
        std::string(ventricle) + " lid",
        "auto",
        Anything(),
        "[mm, -] 'auto' (the plane of the base through the "
        "endocardium's basal ring) or 'bx, by, bz, hx, hy, hz': "
        "a point b of the plane closing the cavity and its "
        "normal h, for the cavity volume");
    prm.leave_subsection();
    prm.leave_subsection();
  }

  void
  BiventricleParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("geometry");
    source = prm.get("source") == "file" ? Source::file : Source::idealized;
    lv_epicardium               = parse_ellipsoid(prm, "lv epicardium");
    lv_endocardium              = parse_ellipsoid(prm, "lv endocardium");
    rv_epicardium               = parse_ellipsoid(prm, "rv epicardium");
    rv_endocardium              = parse_ellipsoid(prm, "rv endocardium");
    base_height                 = prm.get_double("base height");
    mesh_size                   = prm.get_double("mesh size");
    n_global_refinements        = prm.get_integer("global refinements");
    mesh_file                   = prm.get("mesh file");
    mesh_file_scale             = prm.get_double("mesh file scale");
    epicardium_group            = prm.get("epicardium group");
    lv_endocardium_group        = prm.get("lv endocardium group");
    rv_endocardium_group        = prm.get("rv endocardium group");
    rv_septum_group             = prm.get("rv septum group");
    base_group                  = prm.get("base group");
    const std::string tags_text = prm.get("surface tags");
    surface_tags                = tags_text == "array"       ? Tags::array
                                  : tags_text == "automatic" ? Tags::automatic
                                                             : Tags::physical_groups;
    tag_array                   = prm.get("tag array");
    lv_cavity                   = prm.get("lv cavity");
    prm.enter_subsection("cavity lids");
    lv_lid = parse_lid(prm.get("lv lid"), "geometry/cavity lids/lv lid");
    rv_lid = parse_lid(prm.get("rv lid"), "geometry/cavity lids/rv lid");
    prm.leave_subsection();
    prm.leave_subsection();

    if (source == Source::file && mesh_file.empty())
      throw core::InputError("geometry/mesh file",
                             "is required when source = file");
    if (source == Source::file && surface_tags == Tags::array &&
        tag_array.empty())
      throw core::InputError("geometry/tag array",
                             "is required when surface tags = array");
    if (source == Source::idealized)
      {
        if (!encloses(lv_epicardium, lv_endocardium))
          throw core::InputError(
            "geometry/lv endocardium/radius x",
            "the LV cavity must lie inside the LV epicardium");
        if (!encloses(rv_epicardium, rv_endocardium))
          throw core::InputError(
            "geometry/rv endocardium/radius x",
            "the RV cavity must lie inside the RV epicardium");
        if (rv_endocardium.centre_x + rv_endocardium.radius_x <=
            lv_epicardium.centre_x + lv_epicardium.radius_x)
          throw core::InputError(
            "geometry/rv endocardium/radius x",
            "the RV cavity must reach beyond the LV epicardium");
        if (base_height <= -lv_endocardium.radius_z ||
            base_height >= lv_endocardium.radius_z)
          throw core::InputError("geometry/base height",
                                 "the basal plane must cut the LV cavity");
        // Tetrahedra larger than the LV wall leave it without an interior
        // node (and none across the thinner RV wall); 10 mm still meshes
        // with a minimum scaled Jacobian of 0.10 (docs/geometry.md).
        if (mesh_size > lv_epicardium.radius_x - lv_endocardium.radius_x)
          throw core::InputError("geometry/mesh size",
                                 "must be at most the LV wall thickness");
      }
  }
} // namespace solver::geometry
