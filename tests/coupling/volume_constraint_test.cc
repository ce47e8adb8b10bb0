// The volume constraints of the 3D-0D coupling (solver/coupling): the
// derivative of the cavity volume against central differences, the
// Schur-complement increment against a direct solve of the bordered system,
// and a constrained inflation whose multiplier reproduces its state when
// imposed as a plain pressure. Runs on 1 and 2 ranks (the dense direct solve on
// 1).
#include "solver/coupling/volume_constrained_mechanics.h"
#include "solver/verification/land2015_problems.h"

#include "tests/support/mechanics_box.h"

#include <deal.II/lac/full_matrix.h>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

namespace
{
  using namespace test_support;
  using solver::coupling::VolumeConstrainedMechanics;
  using solver::geometry::CavityLid;
  using solver::geometry::CavityVolume;
  using solver::mechanics::MechanicsBoundaries;
  using solver::mechanics::MechanicsParameters;
  using Vector = MechanicsSolver::Vector;

  /// LV "endocardium" z = 0 (id 4), RV z = L (id 5), base x = 0 (id 0),
  /// springs on y = 0 (id 2). Each "cavity" lies beyond its face, closed by
  /// a tilted plane 3-4 mm away; the open sides make these functionals
  /// rather than true volumes, with the same derivatives to check.
  const MechanicsBoundaries boundaries{{}, {2}, {4}, {5}, {0}};

  std::array<std::optional<CavityVolume>, 2>
  box_cavities()
  {
    const Tensor<1, 3> h_lv({0.1, 0.2, 1.0}), h_rv({0.1, -0.1, 1.0});
    return {
      {CavityVolume({4}, CavityLid{Point<3>(0, 0, -0.003), h_lv / h_lv.norm()}),
       CavityVolume({5},
                    CavityLid{Point<3>(0, 0, 0.014), h_rv / h_rv.norm()})}};
  }

  MechanicsParameters
  parameters()
  {
    MechanicsParameters p          = MechanicsParameters::defaults();
    p.quasi_static                 = true;
    p.pericardium                  = {2e6, 2e5, 2e4, 2e3};
    p.newton.linear_tolerance      = 1e-13;
    p.newton.max_linear_iterations = 2000;
    return p;
  }

  TEST(VolumeConstraint, GradientMatchesCentralDifferences)
  {
    dealii::parallel::distributed::Triangulation<3> tria(MPI_COMM_WORLD);
    make_box(tria, 3, true);
    MechanicsSolver solver(parameters(), tria, boundaries);
    const auto      cavities  = box_cavities();
    const Vector    u         = interpolate_owned(solver, WavyDisplacement());
    Vector          direction = interpolate_owned(solver, CosineField());
    direction *= 1e-4;
    for (const auto &cavity : cavities)
      {
        Vector       gradient;
        const double V = cavity->displaced_with_gradient(solver.dof_handler(),
                                                         ghosted(solver, u),
                                                         gradient);
        EXPECT_GT(V, 0);
        const double h = 1e-5;
        Vector       shifted(u);
        shifted.add(h, direction);
        double fd =
          cavity->displaced(solver.dof_handler(), ghosted(solver, shifted));
        shifted.add(-2 * h, direction);
        fd -= cavity->displaced(solver.dof_handler(), ghosted(solver, shifted));
        fd /= 2 * h;
        const double exact = gradient * direction;
        EXPECT_NEAR(exact, fd, 1e-7 * std::abs(exact));
      }
  }

  /// R is affine in the pressures: dR/dp_k equals a difference quotient.
  TEST(VolumeConstraint, PressureLoadIsTheDerivativeOfTheResidual)
  {
    dealii::parallel::distributed::Triangulation<3> tria(MPI_COMM_WORLD);
    make_box(tria, 2, true);
    MechanicsSolver solver(parameters(), tria, boundaries);
    solver.set_material_frames(tilted_frame,
                               [](const Point<3> &x) { return 100 * x[1]; });
    const Vector u = interpolate(solver, WavyDisplacement());
    for (unsigned k = 0; k < 2; ++k)
      {
        solver.set_pressures(0, 0);
        solver.assemble_system(u, false);
        Vector difference(solver.residual());
        solver.set_pressures(k == 0 ? 1e3 : 0, k == 1 ? 1e3 : 0);
        solver.assemble_system(u, false);
        difference.sadd(-1, solver.residual());
        difference /= 1e3;
        difference.add(-1, solver.pressure_load(k));
        EXPECT_LT(difference.l2_norm(),
                  1e-8 * solver.pressure_load(k).l2_norm());
      }
  }

  /// The Schur increment of one Newton iteration solves the bordered system:
  /// checked by its residual (any number of ranks) and, on one rank, against
  /// Gauss-Jordan elimination of the assembled dense bordered matrix.
  TEST(VolumeConstraint, SchurComplementSolvesTheBorderedSystem)
  {
    dealii::parallel::distributed::Triangulation<3> tria(MPI_COMM_WORLD);
    make_box(tria, 2, true);
    MechanicsSolver solver(parameters(), tria, boundaries);
    solver.set_material_frames(tilted_frame,
                               [](const Point<3> &x) { return 100 * x[1]; });
    for (double &T : solver.active_tension())
      T = 3e4;
    solver.set_pressures(2e3, 7e2);
    const auto            cavities = box_cavities();
    const Vector          u        = interpolate(solver, WavyDisplacement());
    std::array<double, 2> targets;
    for (unsigned k = 0; k < 2; ++k)
      targets[k] = cavities[k]->displaced(solver.dof_handler(), u) *
                   (k == 0 ? 1.01 : 0.98);
    VolumeConstrainedMechanics      constrained(solver, cavities);
    solver::mechanics::NewtonReport report;
    solver.begin_step(1);
    const auto [dd, dp] = constrained.linearized_increment(u, targets, report);

    // Residual of the bordered equations.
    solver.assemble_system(u, false);
    Vector r_d(solver.residual());
    Vector K_dd = solver.tangent_times(u, dd);
    K_dd.add(dp[0], solver.pressure_load(0), dp[1], solver.pressure_load(1));
    K_dd += r_d;
    EXPECT_LT(K_dd.l2_norm(), 1e-9 * r_d.l2_norm());
    for (unsigned k = 0; k < 2; ++k)
      {
        Vector       g;
        const double V =
          cavities[k]->displaced_with_gradient(solver.dof_handler(), u, g);
        EXPECT_NEAR(g * dd, targets[k] - V, 1e-9 * std::abs(targets[k] - V));
      }

    if (dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) > 1)
      return;
    // The dense bordered matrix: columns K e_j from the tangent operator.
    const unsigned             n = solver.dof_handler().n_dofs();
    dealii::FullMatrix<double> A(n + 2, n + 2);
    dealii::Vector<double>     b(n + 2);
    Vector                     e(r_d);
    for (unsigned j = 0; j < n; ++j)
      {
        e                   = 0;
        e(j)                = 1;
        const Vector column = solver.tangent_times(u, e);
        for (unsigned i = 0; i < n; ++i)
          A(i, j) = column(i);
      }
    solver.assemble_system(u, false);
    for (unsigned k = 0; k < 2; ++k)
      {
        Vector       g;
        const double V =
          cavities[k]->displaced_with_gradient(solver.dof_handler(), u, g);
        for (unsigned i = 0; i < n; ++i)
          {
            A(i, n + k) = solver.pressure_load(k)(i);
            A(n + k, i) = g(i);
          }
        b(n + k) = targets[k] - V;
      }
    for (unsigned i = 0; i < n; ++i)
      b(i) = -solver.residual()(i);
    A.gauss_jordan();
    dealii::Vector<double> x(n + 2);
    A.vmult(x, b);
    double error = 0, norm = 0;
    for (unsigned i = 0; i < n; ++i)
      {
        error = std::max(error, std::abs(x(i) - dd(i)));
        norm  = std::max(norm, std::abs(x(i)));
      }
    EXPECT_LT(error, 1e-8 * norm);
    for (unsigned k = 0; k < 2; ++k)
      EXPECT_NEAR(dp[k], x(n + k), 1e-8 * std::abs(x(n + k)));
  }

  namespace land = solver::verification::land2015;

  /// The truncated ellipsoid of Land et al. 2015 (r = 1) as an LV alone:
  /// pericardial springs, the energy-consistent base, the cavity closed by
  /// the plane z = 5 mm.
  struct LandVentricle
  {
    LandVentricle()
    {
      land::create_ellipsoid(tria, 1);
    }

    /// A fresh solver on the mesh, with the benchmark's fibers.
    std::unique_ptr<MechanicsSolver>
    make_solver() const
    {
      auto solver =
        std::make_unique<MechanicsSolver>(mechanics, tria, boundaries);
      solver->set_material_frames(land::ellipsoid_material_frame);
      return solver;
    }

    dealii::parallel::distributed::Triangulation<3> tria{MPI_COMM_WORLD};
    MechanicsParameters                             mechanics = [] {
      MechanicsParameters p = parameters();
      p.pericardium         = {2e5, 2e4, 2e4, 2e3};
      p.newton.linear_tolerance = 1e-10;
      return p;
    }();
    const MechanicsBoundaries                        boundaries{{},
                                         {land::ellipsoid_epicardium},
                                         {land::ellipsoid_endocardium},
                                         {},
                                         {land::ellipsoid_base}};
    const std::array<std::optional<CavityVolume>, 2> cavities{
      {CavityVolume({land::ellipsoid_endocardium},
                    CavityLid{Point<3>(0, 0, 0.005), Tensor<1, 3>({0, 0, 1})}),
       std::nullopt}};
  };

  /// Newton on (d, p) for an LV alone (the 1x1 reduction): the truncated
  /// ellipsoid of Land et al. 2015 (r = 1) with pericardial springs and the
  /// energy-consistent base, inflated by 10 % of its volume. The volume is
  /// met, the multiplier is positive, and imposed as a plain pressure on the
  /// same start it gives back the same displacement.
  TEST(VolumeConstraint, MultiplierReproducesTheConstrainedState)
  {
    const LandVentricle lv;
    const auto         &cavities  = lv.cavities;
    const auto          owned     = lv.make_solver();
    MechanicsSolver    &solver    = *owned;
    const double        reference = cavities[0]->reference(lv.tria);
    EXPECT_GT(reference, 1e-6); // about 1.3 mL between apex and lid
    VolumeConstrainedMechanics constrained(solver, cavities);
    const auto report = constrained.solve_step(1, {{1.1 * reference, 0}});
    ASSERT_TRUE(report.newton.converged);
    EXPECT_LE(report.newton.iterations, 10u);
    EXPECT_NEAR(report.volumes[0], 1.1 * reference, 1e-8 * reference);
    EXPECT_GT(report.pressures[0], 100.0); // inflating needs a pressure
    EXPECT_EQ(report.pressures[1], 0.0);

    const auto       plain_owned = lv.make_solver();
    MechanicsSolver &plain       = *plain_owned;
    plain.set_pressures(report.pressures[0], 0);
    plain.solve_static();
    Vector difference(solver.dof_handler().locally_owned_dofs(),
                      MPI_COMM_WORLD);
    Vector constrained_state(difference);
    constrained_state = solver.displacement();
    difference        = plain.displacement();
    difference.add(-1, constrained_state);
    EXPECT_LT(difference.l2_norm(), 1e-6 * constrained_state.l2_norm());
  }

  /// Targets that depend on the pressure (the monolithic 3D-0D coupling):
  /// the same ellipsoid ejecting into a resistance, V(p) = V_a - C (p - p_a)
  /// with C = Delta t / R, C about twice the cavity's compliance (the gain
  /// of an ejection at Delta t = 5 ms). Newton meets V3D = V(p) at its own
  /// final p, as fast as with a fixed target, and that p imposed as the
  /// fixed target V(p) gives back the same state. The staggered iteration
  /// p_{k+1} = p3D(V(p_k)) on the same law alternates around p with a
  /// growing amplitude: the sawtooth.
  TEST(VolumeConstraint, PressureDependentTargetIsMetAtItsOwnPressure)
  {
    const LandVentricle lv;
    const auto         &cavities  = lv.cavities;
    const double        reference = cavities[0]->reference(lv.tria);
    // The cavity's compliance near the 10 % inflation: about 1e-9 m^3/Pa.
    const double V_a = 1.1 * reference, p_a = 0, C = 2e-9;
    const VolumeConstrainedMechanics::VolumeLaw law =
      [&](const std::array<double, 2>                  &pressures,
          VolumeConstrainedMechanics::VolumeDerivative &derivative) {
        derivative[0][0] = -C;
        return std::array<double, 2>{{V_a - C * (pressures[0] - p_a), 0}};
      };

    const auto                 owned  = lv.make_solver();
    MechanicsSolver           &solver = *owned;
    VolumeConstrainedMechanics constrained(solver, cavities);
    const auto                 report = constrained.solve_step(1, law);
    ASSERT_TRUE(report.newton.converged);
    EXPECT_LE(report.newton.iterations, 10u);
    const double p_final = report.pressures[0];
    EXPECT_GT(p_final, p_a);
    EXPECT_NEAR(report.volumes[0], V_a - C * (p_final - p_a), 1e-8 * reference);
    // The pressure moved the target by more than a tenth of the inflation.
    EXPECT_GT(V_a - report.volumes[0], 0.1 * (V_a - reference));

    const auto                 fixed_owned = lv.make_solver();
    MechanicsSolver           &fixed       = *fixed_owned;
    VolumeConstrainedMechanics fixed_target(fixed, cavities);
    const auto                 check =
      fixed_target.solve_step(1, {{V_a - C * (p_final - p_a), 0}});
    ASSERT_TRUE(check.newton.converged);
    EXPECT_NEAR(check.pressures[0], p_final, 1e-6 * p_final);

    // Staggered, from 10 % below p.
    std::vector<double> errors{-0.1 * p_final};
    for (unsigned k = 0; k < 3; ++k)
      {
        const double p_k = p_final + errors.back();
        const auto   next =
          fixed_target.solve_step(1, {{V_a - C * (p_k - p_a), 0}});
        ASSERT_TRUE(next.newton.converged);
        errors.push_back(next.pressures[0] - p_final);
      }
    for (unsigned k = 1; k < errors.size(); ++k)
      {
        EXPECT_LT(errors[k] * errors[k - 1], 0) << "alternates, step " << k;
        EXPECT_GT(std::abs(errors[k]), std::abs(errors[k - 1])) << "grows";
      }
  }
} // namespace
