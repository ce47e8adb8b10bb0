// The stress-free reference configuration (paper Sec. 2.3): with no load
// the imaged mesh is its own Omega_0; with the paper's residual pressures
// the fixed point converges, Omega_0 holds less blood than the imaged
// geometry, and an independent inflation of Omega_0 (a fresh solver and
// fibers) lands on the imaged vertices. Runs on 1 and 2 ranks.
#include "solver/coupling/reference_configuration.h"

#include "app/scene/heartloop_parameters.h"
#include "solver/core/scene.h"
#include "solver/fibers/fiber_generator.h"
#include "solver/geometry/biventricle_mesh.h"
#include "solver/geometry/boundary_ids.h"
#include "solver/geometry/cavity_volume.h"
#include "solver/mechanics/mechanics_solver.h"

#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>

#include <gtest/gtest.h>

#include <cstdio>

namespace
{
  using solver::coupling::ReferenceConfiguration;
  using Mesh   = dealii::parallel::distributed::Triangulation<3>;
  namespace id = solver::geometry::boundary_id;

  solver::coupling::ModelParameters
  coarse_parameters()
  {
    // A scene file users run: it also holds the app's subsections (plots).
    solver::core::Scene      scene(app::HeartloopParameters::declare);
    app::HeartloopParameters parameters;
    scene.read("scenes/demo.prm");
    parameters.parse(scene);
    return parameters;
  }

  double
  lv_volume(const Mesh &mesh)
  {
    const std::set<dealii::types::boundary_id> lv{id::lv_endocardium};
    return solver::geometry::CavityVolume(
             lv,
             solver::geometry::CavityVolume::lid_from_base(mesh, lv, id::base))
      .reference(mesh);
  }

  TEST(ReferenceConfiguration, WithoutLoadTheImagedMeshIsStressFree)
  {
    auto parameters       = coarse_parameters();
    auto reference        = parameters.coupling.reference_configuration;
    reference.lv_pressure = reference.rv_pressure = 0;
    Mesh mesh(MPI_COMM_WORLD);
    solver::geometry::BiventricleMesh(parameters.geometry).create(mesh);
    const std::vector<dealii::Point<3>> imaged = mesh.get_vertices();
    const auto iterations = ReferenceConfiguration(reference,
                                                   parameters.mechanics,
                                                   parameters.fibers,
                                                   [](double) { return 0.0; })
                              .recover(mesh);
    ASSERT_EQ(iterations.size(), 1u);
    EXPECT_LT(iterations[0].mismatch, 1e-12);
    for (std::size_t i = 0; i < imaged.size(); ++i)
      EXPECT_EQ(mesh.get_vertices()[i], imaged[i]);
  }

  TEST(ReferenceConfiguration, InflatedReferenceLandsOnTheImagedMesh)
  {
    const auto parameters = coarse_parameters();
    const auto reference  = parameters.coupling.reference_configuration;
    // A residual tension of 1 kPa along the fibers, LV and RV alike.
    const auto tension = [](double) { return 1e3; };
    Mesh       mesh(MPI_COMM_WORLD);
    solver::geometry::BiventricleMesh(parameters.geometry).create(mesh);
    const std::vector<dealii::Point<3>> imaged        = mesh.get_vertices();
    const double                        imaged_volume = lv_volume(mesh);
    const auto iterations = ReferenceConfiguration(reference,
                                                   parameters.mechanics,
                                                   parameters.fibers,
                                                   tension)
                              .recover(mesh);
    for (const auto &it : iterations)
      if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
        std::printf("reference: mismatch %.3e mm, %u Newton\n",
                    1e3 * it.mismatch,
                    it.newton_iterations);
    ASSERT_GE(iterations.size(), 2u);
    EXPECT_LE(iterations.back().mismatch, reference.tolerance);
    // A contraction: each iteration at most half the last mismatch.
    for (std::size_t k = 1; k < iterations.size(); ++k)
      EXPECT_LT(iterations[k].mismatch, 0.5 * iterations[k - 1].mismatch)
        << "iteration " << k;
    // The unloaded LV is smaller than the imaged one (600 Pa inflate it).
    EXPECT_LT(lv_volume(mesh), imaged_volume);

    // Independent check: fresh fibers on Omega_0, a fresh solver, one load
    // step more than the fixed point used.
    const auto fibers =
      solver::fibers::FiberGenerator(mesh, parameters.fibers).generate();
    auto mechanics         = parameters.mechanics;
    mechanics.quasi_static = true;
    solver::mechanics::MechanicsSolver solver(
      mechanics, mesh, solver::mechanics::MechanicsBoundaries::biventricle());
    solver.set_material_frames(fibers);
    for (double &t : solver.active_tension())
      t = tension(0);
    solver.ramp_pressures(reference.lv_pressure,
                          reference.rv_pressure,
                          reference.load_steps + 1);
    const auto &d     = solver.displacement();
    double      worst = 0;
    for (const auto &cell : solver.dof_handler().active_cell_iterators())
      if (cell->is_locally_owned())
        for (const unsigned v : cell->vertex_indices())
          {
            dealii::Tensor<1, 3> gap =
              cell->vertex(v) - imaged[cell->vertex_index(v)];
            for (unsigned c = 0; c < 3; ++c)
              gap[c] += d[cell->vertex_dof_index(v, c)];
            worst = std::max(worst, gap.norm());
          }
    worst = dealii::Utilities::MPI::max(worst, MPI_COMM_WORLD);
    // The fixed point's tolerance plus the Newton tolerance of the solves.
    EXPECT_LT(worst, 2 * reference.tolerance);
  }

  /// The default tolerance, 0.01 mm, on two meshes (tetrahedra of 10 and
  /// 9 mm). The plain fixed point with fibers regenerated at every iterate
  /// stagnated at 0.01-0.02 mm (docs/coupling.md); with Anderson mixing and
  /// the fibers frozen below 10 tolerances it converges. Two ranks only
  /// (electromechanics.two_ranks): 14 fixed-point iterations take 2.7 min
  /// on one.
  TEST(ReferenceConfiguration, ReachesTheDefaultToleranceAtTwoResolutions)
  {
    if (dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) < 2)
      GTEST_SKIP() << "runs in electromechanics.two_ranks";
    for (const double mesh_size : {10.0, 9.0})
      {
        auto parameters               = coarse_parameters();
        parameters.geometry.mesh_size = mesh_size;
        auto reference      = parameters.coupling.reference_configuration;
        reference.tolerance = 1e-5; // 0.01 mm, the default
        Mesh mesh(MPI_COMM_WORLD);
        solver::geometry::BiventricleMesh(parameters.geometry).create(mesh);
        const auto iterations =
          ReferenceConfiguration(reference,
                                 parameters.mechanics,
                                 parameters.fibers,
                                 [](double) { return 1e3; })
            .recover(mesh);
        if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
          std::printf("mesh %.0f mm: %zu iterations to %.2e mm\n",
                      mesh_size,
                      iterations.size(),
                      1e3 * iterations.back().mismatch);
        EXPECT_LE(iterations.back().mismatch, reference.tolerance);
        EXPECT_LE(iterations.size(), 12u);
      }
  }
} // namespace
