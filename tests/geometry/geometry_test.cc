// The biventricular mesh and the cavity volume: boundary ids, mesh quality,
// the surface-integral volume against analytic values, its invariance under
// a rigid in-plane translation, its s^3 scaling under a dilation, and the
// refusal of user meshes without tags, not closed, or with inverted cells.
#include "solver/core/input_error.h"
#include "solver/geometry/biventricle_mesh.h"
#include "solver/geometry/boundary_ids.h"
#include "solver/geometry/cavity_volume.h"
#include "solver/geometry/mesh_quality.h"

#include <deal.II/base/function.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/manifold_lib.h>
#include <deal.II/numerics/vector_tools.h>

#include <gmsh.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>

using namespace solver::geometry;
using dealii::Point;
using dealii::Tensor;
using Triangulation = dealii::parallel::distributed::Triangulation<3>;

namespace
{
  constexpr double pi = 3.14159265358979323846;

  BiventricleParameters
  parameters_with(const std::map<std::string, std::string> &values)
  {
    dealii::ParameterHandler prm;
    BiventricleParameters::declare(prm);
    prm.enter_subsection("geometry");
    for (const auto &[entry, value] : values)
      prm.set(entry, value);
    prm.leave_subsection();
    BiventricleParameters p;
    p.parse(prm);
    return p;
  }

  const std::set<dealii::types::boundary_id> lv_endocardium = {
    boundary_id::lv_endocardium};
  const std::set<dealii::types::boundary_id> rv_endocardium =
    {boundary_id::rv_endocardium_free_wall, boundary_id::rv_endocardium_septum};

  /// A displacement field given by a function, on Q1 vector elements.
  struct DisplacedMesh
  {
    dealii::DoFHandler<3>                 dof_handler;
    dealii::TrilinosWrappers::MPI::Vector displacement;

    DisplacedMesh(const Triangulation       &triangulation,
                  const dealii::Function<3> &d)
        : dof_handler(triangulation)
    {
      dof_handler.distribute_dofs(dealii::FESystem<3>(dealii::FE_Q<3>(1), 3));
      dealii::IndexSet relevant;
      dealii::DoFTools::extract_locally_relevant_dofs(dof_handler, relevant);
      dealii::TrilinosWrappers::MPI::Vector owned(
        dof_handler.locally_owned_dofs(), MPI_COMM_WORLD);
      dealii::VectorTools::interpolate(dof_handler, d, owned);
      displacement.reinit(dof_handler.locally_owned_dofs(),
                          relevant,
                          MPI_COMM_WORLD);
      displacement = owned;
    }
  };

  /// Half of a spherical shell, x >= 0, its inner sphere the "LV
  /// endocardium" and its flat side the base; refined on the sphere.
  void
  make_hemispherical_shell(Triangulation &triangulation,
                           const double   inner,
                           const double   outer,
                           const unsigned refinements)
  {
    dealii::GridGenerator::half_hyper_shell(triangulation,
                                            Point<3>(),
                                            inner,
                                            outer);
    triangulation.set_all_manifold_ids(0);
    triangulation.set_manifold(0, dealii::SphericalManifold<3>(Point<3>()));
    triangulation.refine_global(refinements);
    for (const auto &cell : triangulation.active_cell_iterators())
      for (const auto &face : cell->face_iterators())
        if (face->at_boundary())
          face->set_boundary_id(std::abs(face->center()[0]) < 1e-12 * outer
                                  ? boundary_id::base
                                : face->center().norm() < 0.5 * (inner + outer)
                                  ? boundary_id::lv_endocardium
                                  : boundary_id::epicardium);
  }

  std::filesystem::path
  scratch_file(const std::string &name)
  {
    const auto folder = std::filesystem::temp_directory_path() /
                        ("heartloop_geometry_" + std::to_string(::getpid()));
    std::filesystem::create_directories(folder);
    return folder / name;
  }

  /// A 10 mm box meshed in hexahedra by gmsh, its six sides in the named
  /// physical groups (an empty name leaves a side in no group).
  std::string
  write_box_mesh(const std::string                &name,
                 const std::array<std::string, 6> &side_groups)
  {
    const auto file = scratch_file(name).string();
    gmsh::initialize();
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::model::add("box");
    gmsh::model::occ::addBox(0, 0, 0, 10, 10, 10);
    gmsh::model::occ::synchronize();
    std::map<std::string, std::vector<int>> groups;
    for (int side = 0; side < 6; ++side)
      if (!side_groups[side].empty())
        groups[side_groups[side]].push_back(side + 1);
    for (const auto &[group, surfaces] : groups)
      gmsh::model::setPhysicalName(2,
                                   gmsh::model::addPhysicalGroup(2, surfaces),
                                   group);
    gmsh::model::setPhysicalName(3,
                                 gmsh::model::addPhysicalGroup(3, {1}),
                                 "myocardium");
    gmsh::option::setNumber("Mesh.MeshSizeMax", 5);
    gmsh::option::setNumber("Mesh.SubdivisionAlgorithm", 2);
    gmsh::model::mesh::generate(3);
    gmsh::write(file);
    gmsh::finalize();
    return file;
  }

  BiventricleParameters
  file_parameters(const std::string &file)
  {
    return parameters_with({{"source", "file"}, {"mesh file", file}});
  }

  std::string
  error_of(const BiventricleParameters &p)
  {
    Triangulation triangulation(MPI_COMM_WORLD);
    try
      {
        BiventricleMesh(p).create(triangulation);
      }
    catch (const solver::core::InputError &error)
      {
        return error.entry() + ": " + error.message();
      }
    return "";
  }
} // namespace

/// The default idealized biventricle (5 mm), built once for the tests that
/// only read it.
class IdealizedMesh : public ::testing::Test
{
protected:
  static void
  SetUpTestSuite()
  {
    mesh = std::make_unique<Triangulation>(MPI_COMM_WORLD);
    BiventricleMesh(parameters_with({})).create(*mesh);
  }
  static void
  TearDownTestSuite()
  {
    mesh.reset(); // before MPI is finalized
  }
  static std::unique_ptr<Triangulation> mesh;
};
std::unique_ptr<Triangulation> IdealizedMesh::mesh;

TEST_F(IdealizedMesh, HasEveryBoundaryIdAndNoInvertedCell)
{
  const Triangulation &triangulation = *mesh;

  std::map<dealii::types::boundary_id, double> area;
  for (const auto &cell : triangulation.active_cell_iterators())
    if (cell->is_locally_owned())
      for (const auto &face : cell->face_iterators())
        if (face->at_boundary())
          area[face->boundary_id()] += face->measure();
  for (dealii::types::boundary_id id = 0; id < boundary_id::n_ids; ++id)
    EXPECT_GT(dealii::Utilities::MPI::sum(area[id], MPI_COMM_WORLD), 1e-4)
      << boundary_name(id);
  EXPECT_EQ(area.size() <= boundary_id::n_ids, true);

  // Every face lies on the surface its id names (within a chord's depth).
  const BiventricleParameters p = parameters_with({});
  const auto level              = [](const Ellipsoid &e, const Point<3> &x) {
    return std::sqrt(std::pow((x[0] - e.centre_x) / e.radius_x, 2) +
                     std::pow(x[1] / e.radius_y, 2) +
                     std::pow(x[2] / e.radius_z, 2));
  };
  unsigned n_misplaced = 0;
  for (const auto &cell : triangulation.active_cell_iterators())
    if (cell->is_locally_owned())
      for (const auto &face : cell->face_iterators())
        if (face->at_boundary() && face->boundary_id() != boundary_id::base)
          {
            const Point<3> x(1e3 * face->center());
            const auto     id = face->boundary_id();
            const double   on = id == boundary_id::lv_endocardium
                                  ? level(p.lv_endocardium, x)
                                : id == boundary_id::rv_endocardium_free_wall
                                  ? level(p.rv_endocardium, x)
                                : id == boundary_id::rv_endocardium_septum
                                  ? level(p.lv_epicardium, x)
                                  : std::min(level(p.lv_epicardium, x),
                                           level(p.rv_epicardium, x));
            n_misplaced += std::abs(on - 1) > 0.03;
            // Only LV endocardium lies on the LV cavity's ellipsoid (the RV
            // ellipsoids cross it inside the cavity, where nothing is left).
            n_misplaced += id != boundary_id::lv_endocardium &&
                           level(p.lv_endocardium, x) < 1.05;
          }
  EXPECT_EQ(n_misplaced, 0u);

  const MeshQuality quality = MeshQuality::measure(triangulation);
  EXPECT_GT(quality.min_scaled_jacobian, 0.0);
  EXPECT_LT(quality.max_aspect_ratio, 20.0);
  // Myocardium between 120 and 220 mL (126 to 231 g): an adult's LV and RV
  // together (docs/geometry.md).
  EXPECT_GT(quality.myocardial_volume, 120e-6);
  EXPECT_LT(quality.myocardial_volume, 220e-6);
}

TEST(BiventricleMesh, BasalPlaneIsFlatAndEndocardiaReachIt)
{
  Triangulation triangulation(MPI_COMM_WORLD);
  BiventricleMesh(parameters_with({{"mesh size", "5"}, {"base height", "5"}}))
    .create(triangulation);
  for (const auto &cell : triangulation.active_cell_iterators())
    if (cell->is_locally_owned())
      for (const auto &face : cell->face_iterators())
        if (face->at_boundary() && face->boundary_id() == boundary_id::base)
          {
            for (unsigned v = 0; v < 4; ++v)
              EXPECT_NEAR(face->vertex(v)[2], 5e-3, 1e-12);
          }
  const CavityLid lv = CavityVolume::lid_from_base(triangulation,
                                                   lv_endocardium,
                                                   boundary_id::base);
  const CavityLid rv = CavityVolume::lid_from_base(triangulation,
                                                   rv_endocardium,
                                                   boundary_id::base);
  EXPECT_NEAR(std::abs(lv.normal[2]), 1.0, 1e-12);
  EXPECT_NEAR(lv.point[2], 5e-3, 1e-12);
  EXPECT_NEAR(rv.point[2], 5e-3, 1e-12);
  EXPECT_GT(rv.point[0], lv.point[0]); // the RV is offset towards +x
}

TEST(CavityVolume, HemisphereConvergesAtSecondOrder)
{
  const double        inner = 0.025, outer = 0.035;
  const double        exact = 2.0 / 3.0 * pi * inner * inner * inner;
  const CavityLid     lid{Point<3>(), Tensor<1, 3>({1.0, 0.0, 0.0})};
  std::vector<double> errors;
  for (unsigned refinements = 1; refinements <= 4; ++refinements)
    {
      Triangulation triangulation(MPI_COMM_WORLD);
      make_hemispherical_shell(triangulation, inner, outer, refinements);
      const double volume =
        CavityVolume(lv_endocardium, lid).reference(triangulation);
      errors.push_back(std::abs(volume - exact) / exact);
      EXPECT_LT(volume, exact); // the Q1 surface is inscribed in the sphere
    }
  for (unsigned k = 1; k < errors.size(); ++k)
    EXPECT_NEAR(errors[k - 1] / errors[k], 4.0, 0.4) << "refinement " << k + 1;
  EXPECT_LT(errors.back(), 5e-3);
}

TEST(CavityVolume, LidFromBaseGivesTheSameHemisphereVolume)
{
  Triangulation triangulation(MPI_COMM_WORLD);
  make_hemispherical_shell(triangulation, 0.025, 0.035, 2);
  const CavityLid given{Point<3>(), Tensor<1, 3>({1.0, 0.0, 0.0})};
  const CavityLid found = CavityVolume::lid_from_base(triangulation,
                                                      lv_endocardium,
                                                      boundary_id::base);
  EXPECT_NEAR(std::abs(found.normal[0]), 1.0, 1e-12);
  EXPECT_NEAR(found.point[0], 0.0, 1e-12);
  EXPECT_NEAR(CavityVolume(lv_endocardium, found).reference(triangulation),
              CavityVolume(lv_endocardium, given).reference(triangulation),
              1e-15);
}

TEST(CavityVolume, GivenLidOverridesTheBase)
{
  Triangulation triangulation(MPI_COMM_WORLD);
  make_hemispherical_shell(triangulation, 0.025, 0.035, 2);
  // b in mm, h not normalized: the same plane x = 0 as the base.
  const CavityLid given =
    CavityVolume::lid_or_from_base(std::array<double, 6>{{0, 3, -2, -2, 0, 0}},
                                   triangulation,
                                   lv_endocardium,
                                   boundary_id::base);
  EXPECT_NEAR(given.point[1], 3e-3, 1e-15);
  EXPECT_NEAR(given.normal[0], -1.0, 1e-15);
  const CavityLid automatic = CavityVolume::lid_or_from_base(std::nullopt,
                                                             triangulation,
                                                             lv_endocardium,
                                                             boundary_id::base);
  EXPECT_NEAR(CavityVolume(lv_endocardium, given).reference(triangulation),
              CavityVolume(lv_endocardium, automatic).reference(triangulation),
              1e-15);
}

TEST(CavityVolume, IdealizedLvCavityApproachesTheHalfEllipsoid)
{
  // LV cavity: the default LV endocardial ellipsoid (a, a, c) below the
  // basal plane z = h, less nothing: pi a^2 (h + c - (h^3 + c^3) / (3 c^2)).
  const BiventricleParameters defaults = parameters_with({});
  const double                a = 1e-3 * defaults.lv_endocardium.radius_x;
  const double                c = 1e-3 * defaults.lv_endocardium.radius_z;
  const double                h = 1e-3 * defaults.base_height;
  const double                exact =
    pi * a * a * (h + c - (h * h * h + c * c * c) / (3 * c * c));
  std::vector<double> errors;
  for (const char *size : {"5", "3.5"})
    {
      Triangulation triangulation(MPI_COMM_WORLD);
      BiventricleMesh(parameters_with({{"mesh size", size}}))
        .create(triangulation);
      const CavityLid lid = CavityVolume::lid_from_base(triangulation,
                                                        lv_endocardium,
                                                        boundary_id::base);
      errors.push_back(
        std::abs(CavityVolume(lv_endocardium, lid).reference(triangulation) -
                 exact) /
        exact);
    }
  // Hexahedra from split tetrahedra with straight midpoints: the surface is
  // the tetrahedral mesh's polyhedron, second order in h (5 / 3.5 = 1.43).
  EXPECT_GT(errors[0] / errors[1], 1.6);
  EXPECT_LT(errors[1], 0.02);
}

TEST_F(IdealizedMesh, CavityUnchangedByTranslationInTheBasalPlane)
{
  const Triangulation &triangulation = *mesh;
  for (const auto &endocardium : {lv_endocardium, rv_endocardium})
    {
      const CavityLid     lid = CavityVolume::lid_from_base(triangulation,
                                                        endocardium,
                                                        boundary_id::base);
      const CavityVolume  cavity(endocardium, lid);
      const double        reference = cavity.reference(triangulation);
      const DisplacedMesh moved(triangulation,
                                dealii::Functions::ConstantFunction<3>(
                                  std::vector<double>{4e-3, -7e-3, 0.0}));
      EXPECT_NEAR(cavity.displaced(moved.dof_handler, moved.displacement),
                  reference,
                  1e-12 * reference);
    }
}

TEST_F(IdealizedMesh, CavityDilationAboutTheLidScalesByTheCube)
{
  // d = (s - 1)(X - b) is linear, so Q1 represents it exactly: V -> s^3 V.
  const Triangulation &triangulation = *mesh;
  const CavityLid      lid = CavityVolume::lid_from_base(triangulation,
                                                    lv_endocardium,
                                                    boundary_id::base);
  const CavityVolume   cavity(lv_endocardium, lid);
  const double         s = 1.1;
  class Dilation : public dealii::Function<3>
  {
  public:
    Dilation(const Point<3> &b, const double s)
        : dealii::Function<3>(3)
        , b_(b)
        , s_(s)
    {
    }
    double
    value(const Point<3> &x, const unsigned component) const override
    {
      return (s_ - 1) * (x[component] - b_[component]);
    }

  private:
    Point<3> b_;
    double   s_;
  };
  const DisplacedMesh dilated(triangulation, Dilation(lid.point, s));
  const double        reference = cavity.reference(triangulation);
  EXPECT_NEAR(cavity.displaced(dilated.dof_handler, dilated.displacement),
              s * s * s * reference,
              1e-12 * reference);
}

TEST(MeshQuality, UnitCubeIsPerfect)
{
  Triangulation triangulation(MPI_COMM_WORLD);
  dealii::GridGenerator::hyper_cube(triangulation);
  triangulation.refine_global(1);
  const MeshQuality q = MeshQuality::measure(triangulation);
  EXPECT_EQ(q.n_cells, 8u);
  EXPECT_NEAR(q.min_scaled_jacobian, 1.0, 1e-14);
  EXPECT_NEAR(q.max_aspect_ratio, 1.0, 1e-14);
  EXPECT_NEAR(q.myocardial_volume, 1.0, 1e-14);
}

TEST(MeshFile, TaggedBoxIsImportedWithItsBoundaryIds)
{
  const std::string file = write_box_mesh("tagged.msh",
                                          {{"epicardium",
                                            "lv endocardium",
                                            "rv endocardium",
                                            "epicardium",
                                            "epicardium",
                                            "base"}});
  Triangulation     triangulation(MPI_COMM_WORLD);
  BiventricleMesh(file_parameters(file)).create(triangulation);
  std::map<dealii::types::boundary_id, double> area;
  for (const auto &cell : triangulation.active_cell_iterators())
    if (cell->is_locally_owned())
      for (const auto &face : cell->face_iterators())
        if (face->at_boundary())
          {
            area[face->boundary_id()] += face->measure();
            if (face->boundary_id() == boundary_id::lv_endocardium)
              {
                EXPECT_NEAR(face->center()[0],
                            10e-3,
                            1e-12); // side 2 is x = 10 mm
              }
          }
  const auto total = [&](const dealii::types::boundary_id id) {
    return dealii::Utilities::MPI::sum(area[id], MPI_COMM_WORLD);
  };
  EXPECT_NEAR(total(boundary_id::epicardium), 3e-4, 1e-12);
  EXPECT_NEAR(total(boundary_id::lv_endocardium), 1e-4, 1e-12);
  EXPECT_NEAR(total(boundary_id::rv_endocardium_free_wall), 1e-4, 1e-12);
  EXPECT_NEAR(total(boundary_id::base), 1e-4, 1e-12);
  EXPECT_NEAR(MeshQuality::measure(triangulation).myocardial_volume,
              1e-6,
              1e-15);
}

TEST(MeshFile, MissingGroupIsNamed)
{
  const std::string file  = write_box_mesh("no_base.msh",
                                          {{"epicardium",
                                             "lv endocardium",
                                             "rv endocardium",
                                             "epicardium",
                                             "epicardium",
                                             "epi"}});
  const std::string error = error_of(file_parameters(file));
  EXPECT_NE(
    error.find(
      "geometry/base group: the mesh has no physical surface group 'base'"),
    std::string::npos)
    << error;
}

TEST(MeshFile, UntaggedSideMeansNotClosed)
{
  const std::string file  = write_box_mesh("open.msh",
                                          {{"epicardium",
                                             "lv endocardium",
                                             "rv endocardium",
                                             "epicardium",
                                             "",
                                             "base"}});
  const std::string error = error_of(file_parameters(file));
  EXPECT_NE(error.find("boundary faces are in no named physical group"),
            std::string::npos)
    << error;
}

TEST(MeshFile, InvertedHexahedronIsRefused)
{
  // One unit hexahedron in gmsh order with top and bottom swapped: J < 0.
  const auto    file = scratch_file("inverted.msh");
  std::ofstream out(file);
  out << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n"
         "$PhysicalNames\n4\n2 1 \"epicardium\"\n2 2 \"lv endocardium\"\n2 3 "
         "\"rv endocardium\"\n2 4 \"base\"\n"
         "$EndPhysicalNames\n"
         "$Nodes\n8\n1 0 0 1\n2 1 0 1\n3 1 1 1\n4 0 1 1\n5 0 0 0\n6 1 0 0\n7 1 "
         "1 0\n8 0 1 0\n$EndNodes\n"
         "$Elements\n5\n1 5 2 9 1 1 2 3 4 5 6 7 8\n2 3 2 1 1 1 4 8 5\n3 3 2 2 "
         "2 2 3 7 6\n"
         "4 3 2 3 3 1 2 6 5\n5 3 2 4 4 1 2 3 4\n$EndElements\n";
  out.close();
  const std::string error = error_of(file_parameters(file.string()));
  EXPECT_NE(error.find(
              "1 inverted or tangled hexahedra (the first is hexahedron 1)"),
            std::string::npos)
    << error;
}

TEST(MeshFile, MissingFileIsNamed)
{
  const std::string error = error_of(file_parameters("/no/such/mesh.msh"));
  EXPECT_NE(error.find("geometry/mesh file: '/no/such/mesh.msh' not found"),
            std::string::npos)
    << error;
}
