// A user's tetrahedral heart (docs/geometry.md, "A tetrahedral mesh of your
// own"): the idealized biventricle written as tetrahedra without tags,
// rotated and in metres, is tagged automatically into the same surfaces,
// cavities and fibers (up to the rotation) as the idealized mesh itself;
// physical groups and arrays tag it too; every bad input is refused with
// the entry and the count.
#include "solver/core/input_error.h"
#include "solver/fibers/fiber_generator.h"
#include "solver/geometry/biventricle_mesh.h"
#include "solver/geometry/boundary_ids.h"
#include "solver/geometry/cavity_volume.h"
#include "solver/geometry/surface_tagging.h"
#include "solver/io/tetrahedral_grid.h"
#include "tests/geometry/tetrahedral_heart.h"

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/mapping_q1.h>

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
using Triangulation = dealii::parallel::distributed::Triangulation<3>;

namespace
{
  using namespace tetrahedral_heart;

  const std::set<dealii::types::boundary_id> lv_endocardium = {
    boundary_id::lv_endocardium};
  const std::set<dealii::types::boundary_id> rv_endocardium =
    {boundary_id::rv_endocardium_free_wall, boundary_id::rv_endocardium_septum};

  std::array<double, boundary_id::n_ids>
  areas(const Triangulation &triangulation)
  {
    std::array<double, boundary_id::n_ids> area{};
    for (const auto &cell : triangulation.active_cell_iterators())
      if (cell->is_locally_owned())
        for (const auto &face : cell->face_iterators())
          if (face->at_boundary())
            area[face->boundary_id()] += face->measure();
    for (double &a : area)
      a = dealii::Utilities::MPI::sum(a, MPI_COMM_WORLD);
    return area;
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

TEST(TetrahedralImport, RotatedIdealizedMeshInMetresIsTaggedAsTheIdealized)
{
  Triangulation idealized(MPI_COMM_WORLD);
  BiventricleMesh(parameters_with({})).create(idealized);

  solver::io::TetrahedralGrid grid = idealized_tetrahedra();
  transform(grid, rotation(), 1e-3);
  const std::string file = written(grid, "rotated_metres.vtu");

  Triangulation imported(MPI_COMM_WORLD);
  const auto    report =
    BiventricleMesh(parameters_with({{"source", "file"},
                                     {"mesh file", file},
                                     {"mesh file scale", "1000"},
                                     {"surface tags", "automatic"}}))
      .create(imported);
  ASSERT_TRUE(report.has_value());
  EXPECT_EQ(imported.n_global_active_cells(),
            idealized.n_global_active_cells());
  const auto expected = areas(idealized), found = areas(imported);
  for (unsigned id = 0; id < boundary_id::n_ids; ++id)
    EXPECT_NEAR(found[id], expected[id], 1e-10 * expected[id])
      << boundary_name(id);
  // The cavities, by the solver's own volume integral and by the import's.
  for (unsigned ventricle = 0; ventricle < 2; ++ventricle)
    {
      const auto &endocardium =
        ventricle == 0 ? lv_endocardium : rv_endocardium;
      const auto volume = [&](const Triangulation &mesh) {
        return CavityVolume(endocardium,
                            CavityVolume::lid_from_base(mesh,
                                                        endocardium,
                                                        boundary_id::base))
          .reference(mesh);
      };
      const double reference = volume(idealized);
      EXPECT_NEAR(volume(imported), reference, 1e-10 * reference);
      EXPECT_NEAR(report->cavity_volume[ventricle] * 1e-6,
                  reference,
                  1e-10 * reference);
    }
  // The LV wall (10 mm, 6 at the apex) is the thicker; the base is flat and
  // 86 mm above the apex (base at z = 10, LV epicardial apex at -76 mm).
  EXPECT_GT(report->tags.wall_thickness[0],
            1.5 * report->tags.wall_thickness[1]);
  EXPECT_LT(report->frame.base_flatness, 1e-9);
  EXPECT_NEAR(report->frame.long_axis_length, 86, 1e-9);
}

TEST(TetrahedralImport, MissingFileIsNamed)
{
  EXPECT_NE(error_of(parameters_with({{"source", "file"},
                                      {"mesh file", "/no/such/heart.vtu"},
                                      {"surface tags", "automatic"}}))
              .find("geometry/mesh file: '/no/such/heart.vtu' not found"),
            std::string::npos);
}

namespace
{
  /// Position [m], phi, psi, xi_hat and f0 at every dof of @p field,
  /// gathered on every rank.
  std::vector<std::array<double, 9>>
  gathered_field(const solver::fibers::FiberField &field)
  {
    std::map<dealii::types::global_dof_index, Point<3>> position;
    dealii::DoFTools::map_dofs_to_support_points(dealii::MappingQ1<3>(),
                                                 *field.dof_handler,
                                                 position);
    std::vector<std::array<double, 9>> mine;
    for (const auto dof : field.dof_handler->locally_owned_dofs())
      {
        const auto &x = position.at(dof);
        const auto  f = solver::fibers::FiberField::at(field.f0, dof);
        mine.push_back({{x[0],
                         x[1],
                         x[2],
                         field.phi[dof],
                         field.psi[dof],
                         field.xi_hat[dof],
                         f[0],
                         f[1],
                         f[2]}});
      }
    std::vector<std::array<double, 9>> all;
    for (const auto &part :
         dealii::Utilities::MPI::all_gather(MPI_COMM_WORLD, mine))
      all.insert(all.end(), part.begin(), part.end());
    return all;
  }

  std::array<long, 3>
  key_of(const double x, const double y, const double z)
  {
    return {{std::lround(x * 1e7), std::lround(y * 1e7), std::lround(z * 1e7)}};
  }
} // namespace

TEST(TetrahedralImport, FibersOfTheRotatedMeshAreTheIdealizedOnesRotated)
{
  solver::fibers::FiberParameters fiber_parameters;
  {
    dealii::ParameterHandler prm;
    solver::fibers::FiberParameters::declare(prm);
    fiber_parameters.parse(prm);
  }
  Triangulation idealized(MPI_COMM_WORLD), imported(MPI_COMM_WORLD);
  BiventricleMesh(parameters_with({})).create(idealized);
  solver::io::TetrahedralGrid grid = idealized_tetrahedra();
  const Matrix                r    = rotation();
  transform(grid, r, 1e-3);
  const auto report =
    BiventricleMesh(
      parameters_with({{"source", "file"},
                       {"mesh file", written(grid, "rotated_metres.vtu")},
                       {"mesh file scale", "1000"},
                       {"surface tags", "automatic"}}))
      .create(imported);
  ASSERT_TRUE(report.has_value());
  const HeartFrame &frame = report->frame;

  for (const auto method : {solver::fibers::Method::rrbm,
                            solver::fibers::Method::brbm,
                            solver::fibers::Method::drbm})
    {
      fiber_parameters.method = method;
      const auto expected     = gathered_field(
        solver::fibers::FiberGenerator(idealized, fiber_parameters).generate());
      const auto found = gathered_field(
        solver::fibers::FiberGenerator(imported, fiber_parameters).generate());
      std::map<std::array<long, 3>, const std::array<double, 9> *> at;
      for (const auto &value : expected)
        at[key_of(value[0], value[1], value[2])] = &value;
      // The map of an idealized point X to the imported mesh: x = F(R X)
      // (mm), F the heart frame; its inverse X = R^T F^-1(x).
      double max_potential = 0, max_fiber = 0;
      for (const auto &value : found)
        {
          std::array<double, 3> y{}, in_file{};
          for (unsigned i = 0; i < 3; ++i)
            for (unsigned j = 0; j < 3; ++j)
              y[i] += frame.rotation[j][i] * value[j] * 1e3;
          for (unsigned i = 0; i < 3; ++i)
            y[i] += frame.origin[i];
          for (unsigned i = 0; i < 3; ++i)
            for (unsigned j = 0; j < 3; ++j)
              in_file[i] += r[j][i] * y[j] * 1e-3;
          const auto match =
            at.find(key_of(in_file[0], in_file[1], in_file[2]));
          ASSERT_NE(match, at.end());
          const auto &e = *match->second;
          for (unsigned k = 3; k < 6; ++k)
            max_potential = std::max(max_potential, std::abs(value[k] - e[k]));
          // A f_idealized, A = frame rotation times R.
          std::array<double, 3> rotated{}, turned{};
          for (unsigned i = 0; i < 3; ++i)
            for (unsigned j = 0; j < 3; ++j)
              rotated[i] += r[i][j] * e[6 + j];
          for (unsigned i = 0; i < 3; ++i)
            for (unsigned j = 0; j < 3; ++j)
              turned[i] += frame.rotation[i][j] * rotated[j];
          const double cosine =
            turned[0] * value[6] + turned[1] * value[7] + turned[2] * value[8];
          max_fiber = std::max(max_fiber, 1 - std::abs(cosine));
        }
      // The Laplace solves stop at their tolerance: the potentials of the
      // two numberings agree to 1e-10 (measured), the fibers to 4e-11.
      EXPECT_LT(max_potential, 1e-8) << method_name(method);
      EXPECT_LT(max_fiber, 1e-8) << method_name(method);
    }
}

namespace
{
  /// The areas of the mesh of @p file imported with @p extra entries.
  std::array<double, boundary_id::n_ids>
  imported_areas(const std::string                        &file,
                 const std::map<std::string, std::string> &extra = {
                   {"surface tags", "automatic"}})
  {
    std::map<std::string, std::string> values = {{"source", "file"},
                                                 {"mesh file", file}};
    values.insert(extra.begin(), extra.end());
    Triangulation imported(MPI_COMM_WORLD);
    BiventricleMesh(parameters_with(values)).create(imported);
    return areas(imported);
  }

  const std::array<double, boundary_id::n_ids> &
  idealized_areas()
  {
    static const auto expected = [] {
      Triangulation idealized(MPI_COMM_WORLD);
      BiventricleMesh(parameters_with({})).create(idealized);
      return areas(idealized);
    }();
    return expected;
  }

  void
  expect_areas_of_the_idealized(
    const std::array<double, boundary_id::n_ids> &found,
    const std::string                            &what)
  {
    const auto &expected = idealized_areas();
    for (unsigned id = 0; id < boundary_id::n_ids; ++id)
      EXPECT_NEAR(found[id], expected[id], 1e-10 * expected[id])
        << what << ": " << boundary_name(id);
  }

  /// The idealized tetrahedra with the automatic tags as triangles: their
  /// boundary ids.
  std::vector<int>
  add_tagged_triangles(solver::io::TetrahedralGrid &grid)
  {
    TetrahedralMesh mesh;
    mesh.points     = grid.points;
    mesh.tetrahedra = grid.tetrahedra;
    orient_tetrahedra(mesh);
    const BoundaryTriangles boundary = find_boundary(mesh);
    const SurfaceTags tags = tag_automatically(mesh, boundary, "thicker wall");
    std::vector<int>  ids;
    for (std::size_t t = 0; t < boundary.vertices.size(); ++t)
      {
        grid.triangles.insert(grid.triangles.end(),
                              boundary.vertices[t].begin(),
                              boundary.vertices[t].end());
        ids.push_back(tags.ids[t]);
      }
    return ids;
  }

  const std::map<std::string, std::string> tags_as_values = {
    {"epicardium group", "10"},
    {"lv endocardium group", "11"},
    {"rv endocardium group", "12"},
    {"rv septum group", "13"},
    {"base group", "14"}};
} // namespace

TEST(TetrahedralImport, EveryFormatIsTaggedAsTheIdealized)
{
  // Rotated and in metres, as the .vtu of the first test.
  solver::io::TetrahedralGrid grid = idealized_tetrahedra();
  transform(grid, rotation(), 1e-3);
  const std::map<std::string, std::string> in_metres = {
    {"surface tags", "automatic"}, {"mesh file scale", "1000"}};
  expect_areas_of_the_idealized(imported_areas(written(grid, "rotated.vtk"),
                                               in_metres),
                                "legacy .vtk");
  const std::string msh22 = written_msh22(grid, {}, {}, "rotated22.msh");
  expect_areas_of_the_idealized(imported_areas(msh22, in_metres), "msh 2.2");
  // The same mesh written by gmsh in its format 4.1.
  const std::string msh41 = scratch_file("rotated41.msh");
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    {
      gmsh::initialize();
      gmsh::option::setNumber("General.Terminal", 0);
      gmsh::open(msh22);
      gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
      gmsh::write(msh41);
      gmsh::finalize();
    }
  MPI_Barrier(MPI_COMM_WORLD);
  expect_areas_of_the_idealized(imported_areas(msh41, in_metres), "msh 4.1");

  // A mirrored mesh: every tetrahedron left-handed, turned as a whole.
  solver::io::TetrahedralGrid mirrored = idealized_tetrahedra();
  for (std::size_t i = 0; i < mirrored.points.size(); i += 3)
    mirrored.points[i + 1] *= -1;
  Triangulation mirrored_mesh(MPI_COMM_WORLD);
  const auto    report =
    BiventricleMesh(
      parameters_with({{"source", "file"},
                       {"mesh file", written(mirrored, "mirrored.vtu")},
                       {"surface tags", "automatic"}}))
      .create(mirrored_mesh);
  ASSERT_TRUE(report.has_value());
  EXPECT_EQ(report->n_reoriented, mirrored.tetrahedra.size() / 4);
  expect_areas_of_the_idealized(areas(mirrored_mesh), "mirrored");

  // Quadratic tetrahedra (gmsh type 11): their vertices are used.
  solver::io::TetrahedralGrid quadratic = idealized_tetrahedra();
  const std::size_t           n_points  = quadratic.points.size() / 3;
  const std::string           file      = scratch_file("quadratic.msh");
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    {
      std::ofstream out(file);
      out.precision(17);
      const std::size_t n_tets = quadratic.tetrahedra.size() / 4;
      out << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n"
          << n_points + 6 * n_tets << '\n';
      for (std::size_t i = 0; i < n_points; ++i)
        out << i + 1 << ' ' << quadratic.points[3 * i] << ' '
            << quadratic.points[3 * i + 1] << ' ' << quadratic.points[3 * i + 2]
            << '\n';
      // A midpoint node per tetrahedron edge (not shared: unused anyway).
      const unsigned edges[6][2] = {
        {0, 1}, {1, 2}, {2, 0}, {3, 0}, {3, 2}, {3, 1}};
      for (std::size_t t = 0; t < n_tets; ++t)
        for (const auto &e : edges)
          {
            out << n_points + 6 * t + (&e - edges) + 1;
            for (unsigned d = 0; d < 3; ++d)
              out << ' '
                  << (quadratic
                        .points[3 * quadratic.tetrahedra[4 * t + e[0]] + d] +
                      quadratic
                        .points[3 * quadratic.tetrahedra[4 * t + e[1]] + d]) /
                       2;
            out << '\n';
          }
      out << "$EndNodes\n$Elements\n" << n_tets << '\n';
      for (std::size_t t = 0; t < n_tets; ++t)
        {
          out << t + 1 << " 11 2 1 1";
          for (unsigned v = 0; v < 4; ++v)
            out << ' ' << quadratic.tetrahedra[4 * t + v] + 1;
          for (unsigned k = 0; k < 6; ++k)
            out << ' ' << n_points + 6 * t + k + 1;
          out << '\n';
        }
      out << "$EndElements\n";
    }
  MPI_Barrier(MPI_COMM_WORLD);
  Triangulation quadratic_mesh(MPI_COMM_WORLD);
  const auto    quadratic_report =
    BiventricleMesh(parameters_with({{"source", "file"},
                                     {"mesh file", file},
                                     {"surface tags", "automatic"}}))
      .create(quadratic_mesh);
  ASSERT_TRUE(quadratic_report.has_value());
  EXPECT_EQ(quadratic_report->n_quadratic, quadratic.tetrahedra.size() / 4);
  expect_areas_of_the_idealized(areas(quadratic_mesh), "quadratic");
}

// The non-ellipsoidal heart of the coupled test (a smooth random field):
// tagged automatically, its surfaces near the idealized ones, a septum found.
TEST(TetrahedralImport, PerturbedHeartIsTagged)
{
  solver::io::TetrahedralGrid grid = idealized_tetrahedra();
  perturb(grid);
  Triangulation perturbed(MPI_COMM_WORLD);
  const auto    report =
    BiventricleMesh(
      parameters_with({{"source", "file"},
                       {"mesh file", written(grid, "perturbed.vtu")},
                       {"surface tags", "automatic"}}))
      .create(perturbed);
  ASSERT_TRUE(report.has_value());
  const auto found = areas(perturbed);
  for (unsigned id = 0; id < boundary_id::n_ids; ++id)
    EXPECT_NEAR(found[id], idealized_areas()[id], 0.1 * idealized_areas()[id])
      << boundary_name(id);
  EXPECT_GT(report->tags.wall_thickness[0],
            1.5 * report->tags.wall_thickness[1]);
  EXPECT_LT(report->frame.base_flatness, 1e-9);
}

TEST(TetrahedralImport, TagsFromPhysicalGroupsAndArrays)
{
  solver::io::TetrahedralGrid grid = idealized_tetrahedra();
  const std::vector<int>      ids  = add_tagged_triangles(grid);

  std::map<int, std::string> names;
  for (unsigned id = 0; id < boundary_id::n_ids; ++id)
    names[id + 1] = "surface " + std::to_string(id);
  std::vector<int> groups;
  for (const int id : ids)
    groups.push_back(id + 1);
  expect_areas_of_the_idealized(
    imported_areas(written_msh22(grid, groups, names, "groups.msh"),
                   {{"epicardium group", "surface 0"},
                    {"lv endocardium group", "surface 1"},
                    {"rv endocardium group", "surface 2"},
                    {"rv septum group", "surface 3"},
                    {"base group", "surface 4"}}),
    "physical groups");

  solver::io::TetrahedralGrid on_cells = grid;
  for (const int id : ids)
    on_cells.triangle_data["surface"].push_back(10 + id);
  auto values            = tags_as_values;
  values["surface tags"] = "array";
  values["tag array"]    = "surface";
  expect_areas_of_the_idealized(
    imported_areas(written(on_cells, "cell_array.vtu"), values), "cell array");

  // A point array: each boundary point the id of a triangle it is on
  // (septum and base last, so a triangle's points agree on its own id).
  solver::io::TetrahedralGrid on_points = grid;
  on_points.triangles.clear();
  std::vector<double> point_value(grid.points.size() / 3, -1);
  for (const int wanted : {int(boundary_id::epicardium),
                           int(boundary_id::lv_endocardium),
                           int(boundary_id::rv_endocardium_free_wall),
                           int(boundary_id::rv_endocardium_septum),
                           int(boundary_id::base)})
    for (std::size_t t = 0; t < ids.size(); ++t)
      if (ids[t] == wanted)
        for (unsigned k = 0; k < 3; ++k)
          point_value[grid.triangles[3 * t + k]] = 10 + wanted;
  on_points.point_data["surface"] = point_value;
  Triangulation tagged(MPI_COMM_WORLD);
  auto          point_values = values;
  point_values["source"]     = "file";
  point_values["mesh file"]  = written(on_points, "point_array.vtu");
  const auto report =
    BiventricleMesh(parameters_with(point_values)).create(tagged);
  ASSERT_TRUE(report.has_value());
  EXPECT_EQ(report->tags.source, "point array 'surface'");
  // Point tags are coarser than triangles' at the surfaces' borders: a
  // triangle there takes the surface of two of its points, and the base,
  // written last, has the rims. Every triangle is tagged (the total area is
  // the idealized one), the walls are within 15 % of the idealized ones and
  // the base is larger.
  const auto found = areas(tagged);
  double     total = 0, expected_total = 0;
  for (unsigned id = 0; id < boundary_id::n_ids; ++id)
    {
      total += found[id], expected_total += idealized_areas()[id];
      EXPECT_NEAR(report->area[id] * 1e-6, found[id], 1e-10 * found[id]);
    }
  EXPECT_NEAR(total, expected_total, 1e-10 * expected_total);
  for (const unsigned id : {boundary_id::epicardium,
                            boundary_id::lv_endocardium,
                            boundary_id::rv_endocardium_free_wall})
    EXPECT_NEAR(found[id], idealized_areas()[id], 0.15 * idealized_areas()[id])
      << boundary_name(id);
  EXPECT_GT(found[boundary_id::base], idealized_areas()[boundary_id::base]);
}

namespace
{
  std::string
  file_error(const std::string                        &file,
             const std::map<std::string, std::string> &extra = {
               {"surface tags", "automatic"}})
  {
    std::map<std::string, std::string> values = {{"source", "file"},
                                                 {"mesh file", file}};
    values.insert(extra.begin(), extra.end());
    return error_of(parameters_with(values));
  }

  /// @p text is in @p error.
  ::testing::AssertionResult
  says(const std::string &error, const std::string &text)
  {
    if (error.find(text) != std::string::npos)
      return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure()
           << "'" << error << "' does not say '" << text << "'";
  }
} // namespace

TEST(TetrahedralImport, BadFilesAreRefusedWithTheEntryAndTheFirstCase)
{
  const bool root =
    dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  const auto empty = scratch_file("empty.vtu");
  if (root)
    std::ofstream(empty).close();
  const auto garbled = scratch_file("garbled.vtu");
  if (root)
    std::ofstream(garbled) << "<VTKFile> not really";
  MPI_Barrier(MPI_COMM_WORLD);
  EXPECT_TRUE(says(file_error(empty), "geometry/mesh file: "));
  EXPECT_TRUE(says(file_error(empty), "the file is empty"));
  EXPECT_TRUE(says(file_error(garbled), "not a readable unstructured grid"));

  const solver::io::TetrahedralGrid ideal = idealized_tetrahedra();
  {
    solver::io::TetrahedralGrid surface_only = ideal;
    add_tagged_triangles(surface_only);
    surface_only.tetrahedra.clear();
    EXPECT_TRUE(says(file_error(written(surface_only, "no_tets.vtu")),
                     "geometry/mesh file: '" +
                       scratch_file("no_tets.vtu").string() +
                       "': the file has no tetrahedra"));
  }
  {
    solver::io::TetrahedralGrid inverted = ideal;
    std::swap(inverted.tetrahedra[4 * 5 + 1], inverted.tetrahedra[4 * 5 + 2]);
    EXPECT_TRUE(says(file_error(written(inverted, "inverted.vtu")),
                     "1 inverted tetrahedra, oriented against the other " +
                       std::to_string(ideal.tetrahedra.size() / 4 - 1) +
                       " (the first is cell 5)"));
  }
  {
    solver::io::TetrahedralGrid flat = ideal;
    flat.tetrahedra[4 * 3 + 3]       = flat.tetrahedra[4 * 3];
    EXPECT_TRUE(says(file_error(written(flat, "degenerate.vtu")),
                     "1 degenerate (zero-volume) tetrahedra (the first is "
                     "cell 3)"));
  }
  {
    solver::io::TetrahedralGrid doubled = ideal;
    doubled.tetrahedra.insert(doubled.tetrahedra.end(),
                              ideal.tetrahedra.begin(),
                              ideal.tetrahedra.begin() + 4);
    EXPECT_TRUE(says(file_error(written(doubled, "doubled.vtu")),
                     "faces have their two tetrahedra on the same side (the "
                     "first is cell 0's face of point"));
  }
  {
    // Three tetrahedra on one face: two of them on the same side of it.
    solver::io::TetrahedralGrid three;
    three.points = {
      0, 0, 0, 60, 0, 0, 0, 60, 0, 0, 0, 60, 0, 0, -60, 10, 10, -90};
    three.tetrahedra = {0, 1, 2, 3, 0, 2, 1, 4, 0, 2, 1, 5};
    EXPECT_TRUE(says(file_error(written(three, "three.vtu")),
                     "a non-manifold mesh: faces shared by more than two "
                     "tetrahedra (the first joins point 0, point 1, point 2)"));
  }
  {
    // Two tetrahedra that share one edge and nothing else.
    solver::io::TetrahedralGrid pair;
    pair.points = {0, 0, 0, 0, 0, 50, 50, 0, 0, 0, 50, 0, -50, 0, 0, 0, -50, 0};
    pair.tetrahedra = {0, 2, 3, 1, 0, 4, 5, 1};
    EXPECT_TRUE(says(file_error(written(pair, "edge.vtu")),
                     "an open or non-manifold boundary"));
  }
  {
    // A solid box, 100 mm: a planar base, but no cavity behind it.
    const std::string box = scratch_file("box.msh");
    if (root)
      {
        gmsh::initialize();
        gmsh::option::setNumber("General.Terminal", 0);
        gmsh::model::add("box");
        gmsh::model::occ::addBox(0, 0, 0, 100, 100, 120);
        gmsh::model::occ::synchronize();
        gmsh::option::setNumber("Mesh.MeshSizeMax", 30);
        gmsh::model::mesh::generate(3);
        gmsh::option::setNumber("Mesh.SaveAll", 1);
        gmsh::write(box);
        gmsh::finalize();
      }
    MPI_Barrier(MPI_COMM_WORLD);
    EXPECT_TRUE(says(file_error(box),
                     "geometry/surface tags: '" + box +
                       "': a cavity cannot be found: without the base"));
    EXPECT_TRUE(says(file_error(box), "is 1 connected surface(s)"));
  }
  {
    solver::io::TetrahedralGrid tagged = ideal;
    for (const int id : add_tagged_triangles(tagged))
      tagged.triangle_data["surface"].push_back(10 + id);
    const std::string file   = written(tagged, "tagged.vtu");
    auto              values = tags_as_values;
    values["surface tags"]   = "array";
    values["tag array"]      = "labels";
    EXPECT_TRUE(says(file_error(file, values),
                     "geometry/tag array: the file has no cell or point array "
                     "'labels' (it has 'surface' (cells))"));
    values["tag array"]  = "surface";
    values["base group"] = "99";
    EXPECT_TRUE(says(file_error(file, values),
                     "geometry/base group: '" + file +
                       "': array 'surface' has no value 99 (it has 10, 11, 12, "
                       "13, 14)"));
    EXPECT_TRUE(says(
      file_error(written_msh22(tagged,
                               std::vector<int>(tagged.triangles.size() / 3, 7),
                               {{7, "all"}},
                               "one_group.msh"),
                 {{"surface tags", "physical groups"}}),
      "': the mesh has no physical group 'epicardium' of triangles (it has "
      "'all')"));
  }
  {
    // The epicardium and the LV endocardium swapped: the "LV endocardium"
    // faces away from the heart and closes no cavity.
    solver::io::TetrahedralGrid swapped = ideal;
    std::vector<int>            groups;
    for (const int id : add_tagged_triangles(swapped))
      groups.push_back(id + 1);
    std::map<int, std::string> names;
    for (unsigned id = 0; id < boundary_id::n_ids; ++id)
      names[id + 1] = "surface " + std::to_string(id);
    EXPECT_TRUE(says(
      file_error(written_msh22(swapped, groups, names, "swapped.msh"),
                 {{"surface tags", "physical groups"},
                  {"epicardium group", "surface 1"},
                  {"lv endocardium group", "surface 0"},
                  {"rv endocardium group", "surface 2"},
                  {"rv septum group", "surface 3"},
                  {"base group", "surface 4"}}),
      "geometry/lv endocardium group: '" +
        scratch_file("swapped.msh").string() +
        "': the LV endocardium closes no cavity with the base (it encloses "
        "-"));
  }
  {
    solver::io::TetrahedralGrid metres = ideal;
    transform(metres, rotation(), 1e-3);
    EXPECT_TRUE(says(file_error(written(metres, "metres.vtu")),
                     "': the heart is 0.086 mm from "
                     "base to apex at 1 mm per file unit; a heart is 50 to "
                     "150 mm long: set 'mesh file scale' to 1000 (a mesh in "
                     "metres)"));
  }
}
