// Newton on (d, p_LV, p_RV) with the Schur-complement reduction of the
// paper's Appendix C.
#include "solver/coupling/volume_constrained_mechanics.h"

#include "solver/core/units.h"

#include <deal.II/base/timer.h>
#include <deal.II/lac/solver_control.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace solver::coupling
{
  using mechanics::NewtonDivergence;
  using mechanics::NewtonReport;

  namespace
  {
    constexpr double mmHg = core::pascal_per_mmhg;
  } // namespace

  VolumeConstrainedMechanics::VolumeConstrainedMechanics(
    mechanics::MechanicsSolver                          &mechanics,
    std::array<std::optional<geometry::CavityVolume>, 2> cavities,
    const SaddlePointParameters                         &parameters)
      : mechanics_(mechanics)
      , cavities_(std::move(cavities))
      , parameters_(parameters)
  {
  }

  std::array<double, 2>
  VolumeConstrainedMechanics::volumes() const
  {
    std::array<double, 2> result{{0, 0}};
    for (unsigned k = 0; k < 2; ++k)
      if (cavities_[k])
        result[k] = cavities_[k]->displaced(mechanics_.dof_handler(),
                                            mechanics_.displacement());
    return result;
  }

  std::pair<VolumeConstrainedMechanics::Vector, std::array<double, 2>>
  VolumeConstrainedMechanics::linearized_increment(
    const Vector                &u,
    const std::array<double, 2> &target_volumes,
    NewtonReport                &report)
  {
    dealii::Timer assembly;
    mechanics_.set_pressures(pressures_[0], pressures_[1]);
    if (!mechanics_.assemble_system(u, true))
      throw NewtonDivergence("coupling: J <= 0 at a Newton iterate of the "
                             "step from t = " +
                               std::to_string(mechanics_.time()) + " s",
                             report);
    std::array<Vector, 2> gradients;
    std::array<double, 2> volume_residual{{0, 0}};
    for (unsigned k = 0; k < 2; ++k)
      if (cavities_[k])
        volume_residual[k] =
          cavities_[k]->displaced_with_gradient(mechanics_.dof_handler(),
                                                u,
                                                gradients[k]) -
          target_volumes[k];
    report.assembly_time += assembly.wall_time();

    // The three solves share the preconditioner of the first.
    Vector rhs(mechanics_.residual()), v;
    rhs *= -1;
    unsigned              n_linear = mechanics_.solve_tangent(rhs, v, report);
    std::array<Vector, 2> w;
    for (unsigned k = 0; k < 2; ++k)
      if (cavities_[k])
        n_linear +=
          mechanics_.solve_tangent(mechanics_.pressure_load(k), w[k], report);
    report.linear_iterations.push_back(n_linear);

    // The Schur complement: sum_k (g_j . w_k) dp_k = g_j . v + V_j - target_j.
    std::array<double, 2> dp{{0, 0}};
    const bool            lv = cavities_[0].has_value();
    const bool            rv = cavities_[1].has_value();
    if (lv && rv)
      {
        const double a00 = gradients[0] * w[0], a01 = gradients[0] * w[1];
        const double a10 = gradients[1] * w[0], a11 = gradients[1] * w[1];
        const double b0  = gradients[0] * v + volume_residual[0];
        const double b1  = gradients[1] * v + volume_residual[1];
        const double det = a00 * a11 - a01 * a10;
        dp = {{(b0 * a11 - a01 * b1) / det, (a00 * b1 - a10 * b0) / det}};
      }
    else
      for (unsigned k = 0; k < 2; ++k)
        if (cavities_[k])
          dp[k] =
            (gradients[k] * v + volume_residual[k]) / (gradients[k] * w[k]);
    for (unsigned k = 0; k < 2; ++k)
      if (cavities_[k])
        v.add(-dp[k], w[k]);
    return {v, dp};
  }

  ConstrainedStepReport
  VolumeConstrainedMechanics::solve_step(
    const double                 time_step,
    const std::array<double, 2> &target_volumes)
  {
    dealii::Timer         timer;
    ConstrainedStepReport result;
    NewtonReport         &report = result.newton;
    mechanics_.begin_step(time_step);
    pressures_ = mechanics_.pressures();

    const dealii::IndexSet &owned =
      mechanics_.dof_handler().locally_owned_dofs();
    const MPI_Comm comm = mechanics_.dof_handler().get_communicator();
    Vector         current(owned, comm), candidate(owned, comm);
    Vector         ghosted(mechanics_.displacement()); // d^n, the first iterate
    current = ghosted;

    static const bool verbose = std::getenv("HEARTLOOP_NEWTON_LOG") != nullptr;
    const bool root = dealii::Utilities::MPI::this_mpi_process(comm) == 0;
    const auto fail = [&](const std::string &why) {
      report.wall_time = timer.wall_time();
      mechanics_.set_pressures(result.pressures[0], result.pressures[1]);
      std::ostringstream message;
      message << "coupling: volume-constrained Newton " << why
              << " at t = " << mechanics_.time() + time_step << " s after "
              << report.iterations << " iterations (residual "
              << (report.residual_norms.empty() ? 0
                                                : report.residual_norms.back())
              << " N, volume error "
              << (result.volume_errors.empty() ? 0
                                               : result.volume_errors.back())
              << ")";
      throw NewtonDivergence(message.str(), report);
    };
    result.pressures = pressures_; // restored on failure

    // Also keeps the volumes in result.volumes: those of the last iterate.
    const auto volume_error = [&](const Vector &u) {
      double error = 0;
      for (unsigned k = 0; k < 2; ++k)
        if (cavities_[k])
          {
            result.volumes[k] =
              cavities_[k]->displaced(mechanics_.dof_handler(), u);
            error = std::max(error,
                             std::abs(result.volumes[k] - target_volumes[k]) /
                               std::abs(target_volumes[k]));
          }
      return error;
    };

    double r0 = -1;
    while (report.iterations < parameters_.max_iterations)
      {
        std::pair<Vector, std::array<double, 2>> step;
        try
          {
            step = linearized_increment(ghosted, target_volumes, report);
          }
        catch (const dealii::SolverControl::NoConvergence &)
          {
            fail("stopped: GMRES did not converge");
          }
        catch (const NewtonDivergence &)
          {
            fail("met J <= 0");
          }
        if (r0 < 0)
          {
            r0 = mechanics_.residual().l2_norm();
            report.residual_norms.push_back(r0);
            result.volume_errors.push_back(volume_error(ghosted));
          }
        ++report.iterations;

        // Halve the step only to keep J > 0 (the paper's plain Newton).
        double alpha      = 1;
        bool   admissible = false;
        for (unsigned halving = 0; halving < 8; ++halving, alpha *= 0.5)
          {
            candidate = current;
            candidate.add(alpha, step.first);
            mechanics_.set_pressures(pressures_[0] + alpha * step.second[0],
                                     pressures_[1] + alpha * step.second[1]);
            ghosted = candidate;
            dealii::Timer assembly;
            admissible = mechanics_.assemble_system(ghosted, false);
            report.assembly_time += assembly.wall_time();
            if (admissible)
              break;
          }
        if (!admissible)
          fail("found no step with J > 0");
        report.step_lengths.push_back(alpha);
        bool small_increment =
          alpha * step.first.l2_norm() <=
          parameters_.increment_tolerance * candidate.l2_norm();
        for (unsigned k = 0; k < 2; ++k)
          {
            const double dp = alpha * step.second[k];
            pressures_[k] += dp;
            small_increment =
              small_increment &&
              std::abs(dp) <= parameters_.increment_tolerance *
                                std::max(std::abs(pressures_[k]), mmHg);
          }
        current        = candidate;
        const double r = mechanics_.residual().l2_norm();
        report.residual_norms.push_back(r);
        result.volume_errors.push_back(volume_error(ghosted));
        if (verbose && root)
          std::fprintf(stderr,
                       "  coupled newton %u: |r_d| %.3e, volume error %.2e, "
                       "p %.4g %.4g mmHg, step %.3g, %u GMRES\n",
                       report.iterations,
                       r,
                       result.volume_errors.back(),
                       pressures_[0] / mmHg,
                       pressures_[1] / mmHg,
                       alpha,
                       report.linear_iterations.back());
        const mechanics::NewtonParameters &newton =
          mechanics_.parameters().newton;
        if ((small_increment || r <= newton.absolute_tolerance ||
             r <= newton.residual_tolerance * r0) &&
            result.volume_errors.back() <= parameters_.volume_tolerance)
          {
            report.converged = true;
            break;
          }
      }
    if (!report.converged)
      fail("did not converge");
    mechanics_.accept_step(ghosted);
    mechanics_.set_pressures(pressures_[0], pressures_[1]);
    result.pressures = pressures_;
    report.wall_time = timer.wall_time();
    if (verbose && root)
      std::fprintf(stderr,
                   "  coupled step: %.2f s (assembly %.2f, preconditioner "
                   "%.2f, linear solves %.2f)\n",
                   report.wall_time,
                   report.assembly_time,
                   report.preconditioner_time,
                   report.linear_solve_time);
    return result;
  }
} // namespace solver::coupling
