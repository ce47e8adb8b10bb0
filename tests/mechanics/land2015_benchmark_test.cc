// Land et al. 2015 Problem 1 (beam) on a coarse Q1 mesh: a regression band on
// the tip deflection, physical sanity, the same result on 1 and 2 ranks, and
// the scenes scenes/land2015_problem{1,2,3}.prm against land2015_parameters().
#include "solver/core/scene.h"
#include "solver/verification/land2015_benchmark.h"
#include "solver/verification/land2015_problems.h"

#include <deal.II/base/mpi.h>

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace solver::mechanics;
using namespace solver::verification::land2015;

namespace
{
  /**
   * The coarse case of the tests: r = 0 (10 cells), Q2, kappa = 1000 C (the
   * benchmark's near-incompressibility), 10 load steps, GMRES with the
   * sparse LU preconditioner (land2015_parameters).
   */
  Land2015Case
  coarse_beam()
  {
    Land2015Case c;
    c.problem      = 1;
    c.refinement   = 0;
    c.degree       = 2;
    c.bulk_modulus = 1000 * land2015_stiffness(1);
    c.load_steps   = 10;
    return c;
  }
} // namespace

TEST(Land2015Benchmark, BeamTipDeflectionStaysInItsRegressionBand)
{
  // On several ranks SameTipOnAllRanksAsOnOne covers this case (and time).
  if (dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) > 1)
    GTEST_SKIP() << "covered by SameTipOnAllRanksAsOnOne";

  // Arrange, act.
  const Land2015Result result = run_land2015(coarse_beam(), MPI_COMM_WORLD);

  // Assert: converged, one tip, the line ends at the tip.
  ASSERT_TRUE(result.converged) << result.failure;
  ASSERT_EQ(result.probes.deformed.size(), 1u);
  const dealii::Point<3> tip = result.probes.deformed[0];
  ASSERT_EQ(result.lines.size(), 1u);
  EXPECT_LT(result.lines[0].deformed.back().distance(tip), 1e-12);
  EXPECT_EQ(result.newton_iterations.size(), result.load_fractions.size());
  EXPECT_DOUBLE_EQ(result.load_fractions.back(), 1.0);

  // Physical sanity: the pressure on z = 0 lifts the tip by a few mm and
  // the beam, bending, gets shorter in x.
  EXPECT_GT(tip[2], 3e-3);
  EXPECT_LT(tip[2], 5e-3);
  EXPECT_LT(tip[0], 10e-3);

  // Regression band: +-1 % of the value measured on 2026-12-13 (1 rank,
  // `heartloop land2015 --problems 1 --refinements 0 --degrees 2`):
  // z_tip = 3.8642 mm (x_tip = 9.2926 mm).
  constexpr double measured_tip_z = 3.86424777588979e-3;
  EXPECT_NEAR(tip[2], measured_tip_z, 0.01 * measured_tip_z);
}

TEST(Land2015Benchmark, SameTipOnAllRanksAsOnOne)
{
  if (dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) < 2)
    GTEST_SKIP() << "run with mpirun -np 2";

  // Arrange, act.
  const Land2015Result all  = run_land2015(coarse_beam(), MPI_COMM_WORLD);
  const Land2015Result self = run_land2015(coarse_beam(), MPI_COMM_SELF);

  // Assert.
  ASSERT_TRUE(all.converged) << all.failure;
  ASSERT_TRUE(self.converged) << self.failure;
  EXPECT_EQ(all.n_dofs, self.n_dofs);
  const dealii::Point<3> a = all.probes.deformed[0],
                         b = self.probes.deformed[0];
  for (unsigned d = 0; d < 3; ++d)
    EXPECT_NEAR(a[d], b[d], 1e-8 * b.norm()) << "component " << d;
}

TEST(Land2015Benchmark, ScenesMatchTheParametersOfTheCommand)
{
  for (unsigned problem = 1; problem <= 3; ++problem)
    {
      // Arrange: the scene, read with the mechanics subsection only.
      solver::core::Scene scene(MechanicsParameters::declare);
      scene.read("scenes/land2015_problem" + std::to_string(problem) + ".prm");
      MechanicsParameters from_scene;
      scene.parse(
        [&](dealii::ParameterHandler &prm) { from_scene.parse(prm); });

      // Act.
      const MechanicsParameters expected =
        land2015_parameters(problem, from_scene.material.bulk_modulus, 2);

      // Assert.
      SCOPED_TRACE("problem " + std::to_string(problem));
      EXPECT_EQ(from_scene.degree, expected.degree);
      EXPECT_EQ(from_scene.quasi_static, expected.quasi_static);
      EXPECT_EQ(from_scene.base.distribution, expected.base.distribution);
      EXPECT_EQ(from_scene.active_stress.form, expected.active_stress.form);
      EXPECT_EQ(from_scene.newton.direct_solver, expected.newton.direct_solver);
      EXPECT_DOUBLE_EQ(from_scene.material.bulk_modulus,
                       1e3 * land2015_stiffness(problem));
      const GuccioneParameters &s = from_scene.material, &e = expected.material;
      EXPECT_DOUBLE_EQ(s.a, e.a);
      EXPECT_DOUBLE_EQ(s.b_ff, e.b_ff);
      EXPECT_DOUBLE_EQ(s.b_ss, e.b_ss);
      EXPECT_DOUBLE_EQ(s.b_nn, e.b_nn);
      EXPECT_DOUBLE_EQ(s.b_sn, e.b_sn);
      EXPECT_DOUBLE_EQ(s.b_fs, e.b_fs);
      EXPECT_DOUBLE_EQ(s.b_fn, e.b_fn);
    }
}
