// A short coupled 3D-0D run (solver/coupling/electromechanics.h) on a coarse
// biventricle: the end-diastolic inflation reaches the circulation's
// volumes, every step meets the volume constraints, the total blood volume
// (0D compartments + 3D cavities) is conserved, the 0D state is the same
// on every rank, and the wall-motion probe measures the reference geometry.
// The same run on a nested EP mesh (coupling/ep refinements = 1): 8 times
// the cells, the calcium transferred to the mechanics points, the same
// constraints met; and with the generalized-alpha mechanics (1 rank).
// Runs on 1 and 2 ranks.
#include "solver/coupling/electromechanics.h"

#include "solver/coupling/coupled_model.h"

#include "solver/analysis/wall_motion.h"

#include "app/scene/heartloop_parameters.h"
#include "solver/activation/rdq18_ann.h"
#include "solver/core/scene.h"
#include "solver/fibers/fiber_generator.h"
#include "solver/geometry/biventricle_mesh.h"
#include "solver/geometry/boundary_ids.h"
#include "tests/geometry/tetrahedral_heart.h"

#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{
  using solver::coupling::Electromechanics;
  using solver::geometry::CavityVolume;

  /// The coarse biventricle's short coupled run (tetrahedra of
  /// @p mesh_size mm), the EP on the mechanics mesh refined
  /// @p ep_refinements times.
  solver::coupling::ModelParameters
  short_run_parameters(const unsigned     ep_refinements,
                       const std::string &mesh_size = "5")
  {
    // A scene file users run: it also holds the app's subsections (plots).
    solver::core::Scene      scene(app::HeartloopParameters::declare);
    app::HeartloopParameters parameters;
    scene.read("scenes/biventricle.prm");
    scene.override_entry("geometry/mesh size=" + mesh_size);
    scene.override_entry("coupling/ep refinements=" +
                         std::to_string(ep_refinements));
    scene.override_entry("coupling/substeps=10");
    scene.override_entry("coupling/inflation steps=1");
    scene.override_entry("electrophysiology/time step=0.1");
    // End-diastolic volumes a little above the mesh's (here stress-free)
    // cavities, LV 119 mL and RV 119 mL (docs/geometry.md).
    scene.override_entry("circulation/initial state/V_LV=128");
    scene.override_entry("circulation/initial state/V_RV=128");
    parameters.parse(scene);
    return parameters;
  }

  TEST(WallMotion, ShorteningAndBothDefinitionsOfTheWallThickening)
  {
    // L 80 -> 64 mm, T 10 -> 15 mm: LFS 20 %, WT 5/15 as the paper prints
    // it and 5/10 clinically.
    std::vector<solver::analysis::WallSample> samples(3);
    samples[0].apico_basal_length = 80;
    samples[0].wall_thickness     = 10;
    samples[1].apico_basal_length = 70;
    samples[1].wall_thickness     = 12;
    samples[2].apico_basal_length = 64;
    samples[2].wall_thickness     = 15;
    const auto change =
      solver::analysis::shortening_and_thickening(samples, 0, 2);
    EXPECT_DOUBLE_EQ(change.lfs_percent, 20);
    EXPECT_DOUBLE_EQ(change.wt_paper_percent, 100.0 / 3);
    EXPECT_DOUBLE_EQ(change.wt_clinical_percent, 50);
    EXPECT_THROW(solver::analysis::shortening_and_thickening(samples, 0, 3),
                 std::out_of_range);
  }

  TEST(Electromechanics, ShortCoupledRunMeetsConstraintsAndConservesBlood)
  {
    const solver::coupling::ModelParameters parameters =
      short_run_parameters(0);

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
    // z = -c_endo below the base z = h; on the mid-ventricular slice
    // z_m = (h - c_endo) / 2 the LV ellipsoids are r_epi(z_m) - r_endo(z_m)
    // apart (a polyhedral surface of 5 mm tetrahedra: within 1 mm).
    const auto  &geometry = parameters.geometry;
    const double z_m =
      (geometry.base_height - geometry.lv_endocardium.radius_z) / 2;
    const auto radius_at = [z_m](const solver::geometry::Ellipsoid &e) {
      return e.radius_x * std::sqrt(1 - std::pow(z_m / e.radius_z, 2));
    };
    const solver::analysis::WallMotion wall(model.mechanics());
    const solver::analysis::WallSample reference = wall.measure();
    EXPECT_NEAR(reference.apico_basal_length,
                geometry.base_height + geometry.lv_endocardium.radius_z,
                1);
    EXPECT_NEAR(reference.wall_thickness,
                radius_at(geometry.lv_epicardium) -
                  radius_at(geometry.lv_endocardium),
                1);
    // Its two ends: the flat base at z = h (to round-off), the apex at
    // -c_endo (a vertex of the tetrahedra's surface: within 1 mm).
    EXPECT_NEAR(reference.base_height, geometry.base_height, 1e-9);
    EXPECT_NEAR(reference.apex_height, -geometry.lv_endocardium.radius_z, 1);
    EXPECT_DOUBLE_EQ(reference.apico_basal_length,
                     reference.base_height - reference.apex_height);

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

  /// End-diastolic volumes 10 % above the unloaded cavities of @p mesh,
  /// into @p initial [mL].
  void
  set_volumes_above_rest(
    solver::circulation::CirculationState                 &initial,
    const dealii::parallel::distributed::Triangulation<3> &mesh)
  {
    namespace id = solver::geometry::boundary_id;
    const std::set<dealii::types::boundary_id> lv{id::lv_endocardium};
    const std::set<dealii::types::boundary_id> rv{id::rv_endocardium_free_wall,
                                                  id::rv_endocardium_septum};
    using solver::circulation::CirculationState;
    initial[CirculationState::V_LV] =
      1.1e6 * CavityVolume(lv, CavityVolume::lid_from_base(mesh, lv, id::base))
                .reference(mesh);
    initial[CirculationState::V_RV] =
      1.1e6 * CavityVolume(rv, CavityVolume::lid_from_base(mesh, rv, id::base))
                .reference(mesh);
  }

  /// @p n coupled steps of @p model: each converges, meets the volume
  /// constraints and conserves the blood.
  void
  expect_steps_meet_constraints(Electromechanics &model, const unsigned n)
  {
    const double blood = model.total_blood_volume();
    for (unsigned k = 0; k < n; ++k)
      {
        const auto report = model.step();
        EXPECT_TRUE(report.newton.converged);
        EXPECT_LE(report.volume_errors.back(), 1e-7);
        EXPECT_NEAR(model.total_blood_volume(), blood, 1e-6 * blood);
      }
  }

  /// The coupled model of @p parameters, its volumes 10 % above the mesh's
  /// cavities, inflated; then three steps meet the constraints.
  void
  inflate_and_expect_steps_meet_constraints(
    solver::coupling::ModelParameters parameters)
  {
    solver::coupling::CoupledModel coupled(parameters, MPI_COMM_WORLD);
    coupled.refine_and_generate_fibers();
    auto &initial = parameters.circulation.initial_state;
    set_volumes_above_rest(initial, coupled.mechanics_mesh());
    Electromechanics &model = coupled.start(initial);
    model.inflate_to_end_diastole();
    expect_steps_meet_constraints(model, 3);
  }

  // The same short run with the generalized-alpha scheme for the mechanics
  // (mechanics/time scheme): the constraints are met and blood conserved.
  TEST(Electromechanics, GeneralizedAlphaShortRunMeetsConstraints)
  {
    solver::coupling::ModelParameters parameters =
      short_run_parameters(0, "10");
    parameters.mechanics.time_scheme =
      solver::mechanics::TimeScheme::generalized_alpha;
    inflate_and_expect_steps_meet_constraints(parameters);
  }

  // A heart of the users' kind: the idealized tetrahedra moved by a smooth
  // random field (tests/geometry/tetrahedral_heart.h), untagged, tagged
  // automatically; the coupled steps meet the constraints and conserve blood.
  TEST(Electromechanics, PerturbedTetrahedralHeartRunsCoupledSteps)
  {
    solver::coupling::ModelParameters parameters =
      short_run_parameters(0, "10");
    solver::io::TetrahedralGrid grid =
      tetrahedral_heart::idealized_tetrahedra(10);
    tetrahedral_heart::perturb(grid);
    auto &geometry     = parameters.geometry;
    geometry.source    = solver::geometry::BiventricleParameters::Source::file;
    geometry.mesh_file = tetrahedral_heart::written(grid, "perturbed.vtu");
    geometry.surface_tags =
      solver::geometry::BiventricleParameters::Tags::automatic;
    inflate_and_expect_steps_meet_constraints(parameters);
  }

  /// The smallest and largest owned entry of @p v over all ranks.
  std::array<double, 2>
  range_of(const dealii::TrilinosWrappers::MPI::Vector &v)
  {
    double low = std::numeric_limits<double>::max(), high = -low;
    for (const auto i : v.locally_owned_elements())
      {
        low  = std::min(low, v[i]);
        high = std::max(high, v[i]);
      }
    return {{dealii::Utilities::MPI::min(low, MPI_COMM_WORLD),
             dealii::Utilities::MPI::max(high, MPI_COMM_WORLD)}};
  }

  TEST(Electromechanics, NestedEpMeshShortRunMeetsConstraints)
  {
    // The nested EP mesh has 8 times the cells: a coarser mechanics mesh
    // (10 mm, the LV wall's thickness) keeps the test short.
    solver::coupling::ModelParameters parameters =
      short_run_parameters(1, "10");
    ASSERT_EQ(parameters.coupling.ep_refinements, 1u);

    // As heartloop run builds them (CoupledModel): the EP mesh is the
    // mechanics mesh refined (nested), with fibers of its own.
    const MPI_Comm                 comm = MPI_COMM_WORLD;
    solver::coupling::CoupledModel coupled(parameters, comm);
    coupled.refine_and_generate_fibers();
    const auto &mechanics_mesh = coupled.mechanics_mesh();
    const auto &ep_mesh        = coupled.ep_mesh();
    using solver::circulation::CirculationState;
    CirculationState &initial = parameters.circulation.initial_state;
    set_volumes_above_rest(initial, mechanics_mesh);
    Electromechanics &model = coupled.start(initial);

    // The EP runs on the fine mesh: 8 times the cells of the mechanics.
    const auto &ep_tria =
      model.electrophysiology().dof_handler().get_triangulation();
    EXPECT_EQ(&ep_tria,
              &static_cast<const dealii::Triangulation<3> &>(ep_mesh));
    EXPECT_EQ(ep_tria.n_global_active_cells(),
              8 * mechanics_mesh.n_global_active_cells());

    // At rest every EP node holds the same calcium: the transfer gives it
    // at every mechanics quadrature point [mM -> uM].
    const std::array<double, 2> resting =
      range_of(model.electrophysiology().calcium());
    EXPECT_EQ(resting[0], resting[1]);
    EXPECT_GT(resting[0], 0);
    // (The mean of ~10^5 equal numbers: its sum's round-off.)
    EXPECT_NEAR(model.mean_calcium(),
                1e3 * resting[0],
                1e-10 * 1e3 * resting[0]);

    model.inflate_to_end_diastole();
    const std::array<double, 2> v0 = model.volumes_mL();
    EXPECT_NEAR(v0[0],
                model.circulation_state()[CirculationState::V_LV],
                1e-6 * v0[0]);
    EXPECT_NEAR(v0[1],
                model.circulation_state()[CirculationState::V_RV],
                1e-6 * v0[1]);
    const double blood = model.total_blood_volume();

    for (unsigned n = 0; n < 2; ++n)
      {
        const auto report = model.step();
        EXPECT_TRUE(report.newton.converged);
        ASSERT_FALSE(report.volume_errors.empty());
        EXPECT_LE(report.volume_errors.back(),
                  parameters.coupling.saddle_point.volume_tolerance);
        // The 3D cavities hold the 0D model's volumes (the constraints).
        const std::array<double, 2> v = model.volumes_mL();
        const auto                 &c = model.circulation_state();
        for (const double x : v)
          EXPECT_TRUE(std::isfinite(x));
        const double tolerance =
          parameters.coupling.saddle_point.volume_tolerance;
        EXPECT_NEAR(v[0],
                    c[CirculationState::V_LV],
                    tolerance * c[CirculationState::V_LV]);
        EXPECT_NEAR(v[1],
                    c[CirculationState::V_RV],
                    tolerance * c[CirculationState::V_RV]);
        for (const double p : model.pressures_mmHg())
          {
            EXPECT_TRUE(std::isfinite(p));
            EXPECT_GT(p, 0);
          }
        EXPECT_NEAR(model.total_blood_volume(), blood, 1e-6 * blood);
        // Q1 interpolation of the fine calcium: between its nodal extremes.
        const std::array<double, 2> calcium =
          range_of(model.electrophysiology().calcium());
        EXPECT_GE(model.mean_calcium(), 1e3 * calcium[0] * (1 - 1e-12));
        EXPECT_LE(model.mean_calcium(), 1e3 * calcium[1] * (1 + 1e-12));
      }
    EXPECT_NEAR(model.time(), 2e-3, 1e-12);
    for (const double value : model.circulation_state().values)
      EXPECT_EQ(dealii::Utilities::MPI::max(value, comm),
                dealii::Utilities::MPI::min(value, comm));
  }
} // namespace
