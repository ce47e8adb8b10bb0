// A short coupled 3D-0D run (solver/coupling/electromechanics.h) on a coarse
// biventricle: the end-diastolic inflation reaches the circulation's
// volumes, every step meets the volume constraints, the total blood volume
// (0D compartments + 3D cavities) is conserved, the 0D state is the same
// on every rank, and the wall-motion probe measures the reference geometry.
// Runs on 1 and 2 ranks.
#include "solver/coupling/electromechanics.h"

#include "solver/analysis/wall_motion.h"

#include "solver/activation/rdq18_ann.h"
#include "solver/core/scene.h"
#include "solver/coupling/model_parameters.h"
#include "solver/fibers/fiber_generator.h"
#include "solver/geometry/biventricle_mesh.h"
#include "solver/geometry/boundary_ids.h"

#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>

#include <gtest/gtest.h>

#include <cmath>

namespace
{
  using solver::coupling::Electromechanics;
  using solver::geometry::CavityVolume;

  TEST(Electromechanics, ShortCoupledRunMeetsConstraintsAndConservesBlood)
  {
    solver::core::Scene scene(solver::coupling::ModelParameters::declare);
    solver::coupling::ModelParameters parameters;
    scene.read("scenes/biventricle.prm");
    scene.override_entry("geometry/mesh size=5");
    scene.override_entry("coupling/ep refinements=0");
    scene.override_entry("coupling/substeps=10");
    scene.override_entry("coupling/inflation steps=1");
    scene.override_entry("electrophysiology/time step=0.1");
    // Reachable end-diastolic volumes of this geometry (unloaded: LV 71 mL,
    // RV 80 mL).
    scene.override_entry("circulation/initial state/V_LV=80");
    scene.override_entry("circulation/initial state/V_RV=86");
    parameters.parse(scene);

    const MPI_Comm comm = MPI_COMM_WORLD;
    // ep refinements = 0: the EP runs on the mechanics mesh itself.
    dealii::parallel::distributed::Triangulation<3> mechanics_mesh(comm);
    solver::geometry::BiventricleMesh(parameters.geometry)
      .create(mechanics_mesh);
    const auto fibers =
      solver::fibers::FiberGenerator(mechanics_mesh, parameters.fibers)
        .generate();
    const auto &ep_fibers = fibers;
    const auto  network =
      solver::activation::Rdq18Ann::load(parameters.activation.weights_folder);
    namespace id = solver::geometry::boundary_id;
    const std::set<dealii::types::boundary_id> lv{id::lv_endocardium};
    const std::set<dealii::types::boundary_id> rv{id::rv_endocardium_free_wall,
                                                  id::rv_endocardium_septum};
    const solver::coupling::ElectromechanicsSetup setup{
      parameters.electrophysiology,
      parameters.mechanics,
      parameters.activation,
      network,
      parameters.circulation,
      parameters.coupling,
      parameters.time.heartbeat_period,
      fibers,
      ep_fibers,
      CavityVolume(lv,
                   CavityVolume::lid_from_base(mechanics_mesh, lv, id::base)),
      CavityVolume(rv,
                   CavityVolume::lid_from_base(mechanics_mesh, rv, id::base)),
      std::nullopt};
    Electromechanics model(setup, parameters.circulation.initial_state);

    // The wall of the reference configuration: the LV endocardial apex at
    // z = -55 mm below the base z = 0; on the mid-ventricular slice
    // z = -27.5 mm the ellipsoids (25, 25, 55) and (35, 35, 62) are 9.72 mm
    // apart (a polyhedral surface of 5 mm tetrahedra: within 1 mm).
    const solver::analysis::WallMotion wall(model.mechanics());
    const solver::analysis::WallSample reference = wall.measure();
    EXPECT_NEAR(reference.apico_basal_length, 55, 1);
    EXPECT_NEAR(reference.wall_thickness, 9.72, 1);

    const auto inflation = model.inflate_to_end_diastole();
    // Inflation stretches the wall: longer, thinner.
    const solver::analysis::WallSample inflated = wall.measure();
    EXPECT_GT(inflated.apico_basal_length, reference.apico_basal_length);
    EXPECT_LT(inflated.wall_thickness, reference.wall_thickness);
    ASSERT_EQ(inflation.size(), 1u);
    const auto                 &c0 = model.circulation_state();
    const std::array<double, 2> v0 = model.volumes_mL();
    EXPECT_NEAR(v0[0],
                c0[solver::circulation::CirculationState::V_LV],
                1e-6 * v0[0]);
    EXPECT_NEAR(v0[1],
                c0[solver::circulation::CirculationState::V_RV],
                1e-6 * v0[1]);
    const std::array<double, 2> p0 = model.pressures_mmHg();
    EXPECT_GT(p0[0], 0);
    EXPECT_GT(p0[1], 0);
    const double blood = model.total_blood_volume();

    for (unsigned n = 0; n < 2; ++n)
      {
        const auto report = model.step();
        EXPECT_TRUE(report.newton.converged);
        EXPECT_LE(report.volume_errors.back(), 1e-7);
        EXPECT_NEAR(model.total_blood_volume(), blood, 1e-6 * blood);
      }
    EXPECT_NEAR(model.time(), 2e-3, 1e-12);

    // The replicated 0D state agrees on all ranks.
    for (const double value : model.circulation_state().values)
      EXPECT_EQ(dealii::Utilities::MPI::max(value, comm),
                dealii::Utilities::MPI::min(value, comm));
  }
} // namespace
