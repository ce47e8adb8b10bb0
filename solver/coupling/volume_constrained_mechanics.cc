// Newton on (d, p_LV, p_RV) with the Schur-complement reduction of the
// paper's Appendix C.
#include "solver/coupling/volume_constrained_mechanics.h"

#include "solver/core/units.h"
#include "solver/numerics/newton_solver.h"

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

  /// Newton's method on (d, p_LV, p_RV) for one step; the iterate is the
  /// ghosted displacement and the multipliers pressures_.
  class VolumeConstrainedMechanics::NewtonStep : public numerics::NewtonProblem
  {
  public:
    NewtonStep(VolumeConstrainedMechanics &problem,
               const double                time_step,
               const VolumeLaw            &law,
               ConstrainedStepReport      &result,
               const Vector               &start)
        : problem_(problem)
        , mechanics_(problem.mechanics_)
        , time_step_(time_step)
        , law_(law)
        , result_(result)
        , iterate_(start)
        , current_(mechanics_.dof_handler().locally_owned_dofs(),
                   mechanics_.dof_handler().get_communicator())
        , candidate_(current_)
    {
      current_ = iterate_;
      update_targets();
    }

    /// The ghosted iterate.
    const Vector &
    iterate() const
    {
      return iterate_;
    }

    /// Assembles r_d, its tangent and the volume constraints at the iterate.
    bool
    linearize(NewtonReport &report) override
    {
      dealii::Timer assembly;
      mechanics_.set_pressures(problem_.pressures_[0], problem_.pressures_[1]);
      if (!mechanics_.assemble_system(iterate_, true))
        return false;
      for (unsigned k = 0; k < 2; ++k)
        if (problem_.cavities_[k])
          volume_residual_[k] =
            problem_.cavities_[k]->displaced_with_gradient(
              mechanics_.dof_handler(), iterate_, gradients_[k]) -
            target_volumes_[k];
      report.assembly_time += assembly.wall_time();
      return true;
    }

    /// (delta d, delta p_LV, delta p_RV) by the Schur complement.
    unsigned
    solve_for_direction(NewtonReport &report) override
    {
      // The three solves share the preconditioner of the first. The
      // responses w_k = K^{-1} P_k of a later iteration start from the last
      // iteration's (K and P_k change little within a step); the first
      // iteration of a step starts from zero, so that a run resumed from a
      // checkpoint repeats the uninterrupted one exactly.
      Vector rhs(mechanics_.residual());
      rhs *= -1;
      unsigned n_linear = mechanics_.solve_tangent(rhs, increment_, report);
      std::array<Vector, 2> &w = responses_;
      for (unsigned k = 0; k < 2; ++k)
        if (problem_.cavities_[k])
          n_linear += mechanics_.solve_tangent(mechanics_.pressure_load(k),
                                               w[k],
                                               report,
                                               /*from_guess=*/true);

      // The Schur complement: sum_k (g_j . w_k) dp_k = g_j . v + V_j -
      // target_j.
      // With pressure-dependent targets, + D_jk (class documentation).
      const auto &g       = gradients_;
      const auto &D       = target_derivative_;
      const bool  lv      = problem_.cavities_[0].has_value();
      const bool  rv      = problem_.cavities_[1].has_value();
      pressure_increment_ = {{0, 0}};
      if (lv && rv)
        {
          const double a00    = g[0] * w[0] + D[0][0];
          const double a01    = g[0] * w[1] + D[0][1];
          const double a10    = g[1] * w[0] + D[1][0];
          const double a11    = g[1] * w[1] + D[1][1];
          const double b0     = g[0] * increment_ + volume_residual_[0];
          const double b1     = g[1] * increment_ + volume_residual_[1];
          const double det    = a00 * a11 - a01 * a10;
          pressure_increment_ = {
            {(b0 * a11 - a01 * b1) / det, (a00 * b1 - a10 * b0) / det}};
        }
      else
        for (unsigned k = 0; k < 2; ++k)
          if (problem_.cavities_[k])
            pressure_increment_[k] = (g[k] * increment_ + volume_residual_[k]) /
                                     (g[k] * w[k] + D[k][k]);
      for (unsigned k = 0; k < 2; ++k)
        if (problem_.cavities_[k])
          increment_.add(-pressure_increment_[k], w[k]);
      return n_linear;
    }

    const Vector &
    displacement_increment() const
    {
      return increment_;
    }

    const std::array<double, 2> &
    pressure_increment() const
    {
      return pressure_increment_;
    }

    /// Halving keeps J > 0 only (the paper's plain Newton): any admissible
    /// trial passes.
    bool
    evaluate_trial(const double alpha, NewtonReport &report) override
    {
      candidate_ = current_;
      candidate_.add(alpha, increment_);
      mechanics_.set_pressures(problem_.pressures_[0] +
                                 alpha * pressure_increment_[0],
                               problem_.pressures_[1] +
                                 alpha * pressure_increment_[1]);
      iterate_ = candidate_;
      dealii::Timer assembly;
      const bool    admissible = mechanics_.assemble_system(iterate_, false);
      report.assembly_time += assembly.wall_time();
      return admissible;
    }

    void
    accept_trial(const double alpha) override
    {
      const double tolerance = problem_.parameters_.increment_tolerance;
      small_increment_ =
        alpha * increment_.l2_norm() <= tolerance * candidate_.l2_norm();
      for (unsigned k = 0; k < 2; ++k)
        {
          const double dp = alpha * pressure_increment_[k];
          problem_.pressures_[k] += dp;
          small_increment_ =
            small_increment_ &&
            std::abs(dp) <=
              tolerance * std::max(std::abs(problem_.pressures_[k]), mmHg);
        }
      current_ = candidate_;
      update_targets();
    }

    double
    residual_norm() const override
    {
      return mechanics_.residual().l2_norm();
    }

    /// Keeps the volumes of the iterate in result.volumes and its volume
    /// error in result.volume_errors.
    bool
    converged(const NewtonReport &report) override
    {
      double error = 0;
      for (unsigned k = 0; k < 2; ++k)
        if (problem_.cavities_[k])
          {
            result_.volumes[k] =
              problem_.cavities_[k]->displaced(mechanics_.dof_handler(),
                                               iterate_);
            error = std::max(error,
                             std::abs(result_.volumes[k] - target_volumes_[k]) /
                               std::abs(target_volumes_[k]));
          }
      result_.volume_errors.push_back(error);
      if (report.iterations == 0)
        return false;

      const double      r = report.residual_norms.back();
      static const bool verbose =
        std::getenv("HEARTLOOP_NEWTON_LOG") != nullptr;
      if (verbose && dealii::Utilities::MPI::this_mpi_process(
                       mechanics_.dof_handler().get_communicator()) == 0)
        std::fprintf(stderr,
                     "  coupled newton %u: |r_d| %.3e, volume error %.2e, "
                     "p %.4g %.4g mmHg, step %.3g, %u GMRES\n",
                     report.iterations,
                     r,
                     error,
                     problem_.pressures_[0] / mmHg,
                     problem_.pressures_[1] / mmHg,
                     report.step_lengths.back(),
                     report.linear_iterations.back());
      const mechanics::NewtonParameters &newton =
        mechanics_.parameters().newton;
      return (small_increment_ || r <= newton.absolute_tolerance ||
              r <= newton.residual_tolerance * report.residual_norms.front()) &&
             error <= problem_.parameters_.volume_tolerance;
    }

    /// Restores the multipliers of the step's start.
    std::string
    failure(const std::string &why, const NewtonReport &report) override
    {
      mechanics_.set_pressures(result_.pressures[0], result_.pressures[1]);
      std::ostringstream message;
      message << "coupling: volume-constrained Newton " << why
              << " at t = " << mechanics_.time() + time_step_ << " s after "
              << report.iterations << " iterations (residual "
              << (report.residual_norms.empty() ? 0
                                                : report.residual_norms.back())
              << " N, volume error "
              << (result_.volume_errors.empty() ? 0
                                                : result_.volume_errors.back())
              << ")";
      return message.str();
    }

  private:
    /// The targets and their derivative at the current multipliers.
    void
    update_targets()
    {
      target_derivative_ = {};
      target_volumes_    = law_(problem_.pressures_, target_derivative_);
    }

    VolumeConstrainedMechanics &problem_;
    mechanics::MechanicsSolver &mechanics_;
    const double                time_step_;
    const VolumeLaw            &law_;
    std::array<double, 2>       target_volumes_{{0, 0}};
    VolumeDerivative            target_derivative_{};
    ConstrainedStepReport      &result_;
    Vector                      iterate_; ///< ghosted
    Vector                      current_, candidate_, increment_;
    std::array<Vector, 2>       gradients_; ///< dV3D_k/dd at the iterate
    /// w_k = K^{-1} P_k of the last iteration (empty before the first).
    std::array<Vector, 2> responses_;
    std::array<double, 2> volume_residual_{{0, 0}};
    std::array<double, 2> pressure_increment_{{0, 0}};
    bool                  small_increment_ = false;
  };

  std::pair<VolumeConstrainedMechanics::Vector, std::array<double, 2>>
  VolumeConstrainedMechanics::linearized_increment(
    const Vector                &u,
    const std::array<double, 2> &target_volumes,
    NewtonReport                &report)
  {
    ConstrainedStepReport result;
    const VolumeLaw fixed = [&target_volumes](const std::array<double, 2> &,
                                              VolumeDerivative &) {
      return target_volumes;
    };
    NewtonStep step(*this, 0, fixed, result, u);
    if (!step.linearize(report))
      throw NewtonDivergence("coupling: J <= 0 at a Newton iterate of the "
                             "step from t = " +
                               std::to_string(mechanics_.time()) + " s",
                             report);
    report.linear_iterations.push_back(step.solve_for_direction(report));
    return {step.displacement_increment(), step.pressure_increment()};
  }

  ConstrainedStepReport
  VolumeConstrainedMechanics::solve_step(
    const double                 time_step,
    const std::array<double, 2> &target_volumes)
  {
    return solve_step(time_step,
                      [&target_volumes](const std::array<double, 2> &,
                                        VolumeDerivative &) {
                        return target_volumes;
                      });
  }

  ConstrainedStepReport
  VolumeConstrainedMechanics::solve_step(const double     time_step,
                                         const VolumeLaw &law)
  {
    ConstrainedStepReport result;
    mechanics_.begin_step(time_step);
    pressures_       = mechanics_.pressures();
    result.pressures = pressures_; // restored on failure
    // From d^n, the first iterate.
    NewtonStep step(*this, time_step, law, result, mechanics_.displacement());
    result.newton =
      numerics::solve_newton(step,
                             {parameters_.max_iterations, /*max_halvings=*/8});
    mechanics_.accept_step(step.iterate());
    mechanics_.set_pressures(pressures_[0], pressures_[1]);
    result.pressures = pressures_;

    static const bool verbose  = std::getenv("HEARTLOOP_NEWTON_LOG") != nullptr;
    const NewtonReport &report = result.newton;
    if (verbose && dealii::Utilities::MPI::this_mpi_process(
                     mechanics_.dof_handler().get_communicator()) == 0)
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
