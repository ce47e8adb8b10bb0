// Newton's method with step halving, written once for the tissue mechanics
// (paper eq. (8), Sec. 3.2) and the volume-constrained 3D-0D step
// (Appendix C): the problems say how to linearize, solve and test; the
// iteration, the halving and the failure report live here.
#pragma once

#include "solver/numerics/newton_report.h"

#include <string>

namespace solver::numerics
{
  /**
   * A nonlinear problem R(x) = 0 as Newton's method sees it. The problem
   * holds the iterate x, the direction delta of the last linearization and
   * the trial x + alpha delta of the line search.
   */
  class NewtonProblem
  {
  public:
    virtual ~NewtonProblem() = default;

    /// Assembles R and its tangent at the iterate (adding the time to
    /// @p report). False when the iterate is inadmissible (J <= 0).
    virtual bool
    linearize(NewtonReport &report) = 0;

    /// The direction delta of the last linearization; returns the linear
    /// iterations it took.
    /// @throws dealii::SolverControl::NoConvergence
    virtual unsigned
    solve_for_direction(NewtonReport &report) = 0;

    /// Assembles R at the trial x + alpha delta. False when the trial is
    /// inadmissible.
    virtual bool
    evaluate_trial(double alpha, NewtonReport &report) = 0;

    /// The line search's test of an admissible trial at step @p alpha, the
    /// iterate's residual norm being @p iterate_norm: true takes it.
    virtual bool
    sufficient_decrease(const double /*alpha*/,
                        const double /*iterate_norm*/) const
    {
      return true;
    }

    /// Makes the last evaluated trial the iterate.
    virtual void
    accept_trial(double alpha) = 0;

    /// ||R|| of the last assembly.
    virtual double
    residual_norm() const = 0;

    /// Whether the iterate solves the problem; called at the start
    /// (report.iterations == 0) and after each accepted step, with the
    /// report's norms, linear iterations and step lengths so far.
    virtual bool
    converged(const NewtonReport &report) = 0;

    /// Called once when the method fails, before it throws: restores what
    /// the problem must and returns the one-line message saying where and
    /// when, from @p why ("did not converge", ...).
    virtual std::string
    failure(const std::string &why, const NewtonReport &report) = 0;
  };

  struct NewtonSettings
  {
    unsigned max_iterations = 25;
    /// Halvings of a step before the line search gives up.
    unsigned max_halvings = 10;
  };

  /**
   * Newton's method on @p problem from its current iterate: linearize,
   * solve for the direction, halve the step from alpha = 1 until the trial
   * is admissible and passes the problem's sufficient_decrease(), accept,
   * test convergence.
   * @throws NewtonDivergence with the problem's message and the report.
   */
  NewtonReport
  solve_newton(NewtonProblem &problem, const NewtonSettings &settings);
} // namespace solver::numerics
