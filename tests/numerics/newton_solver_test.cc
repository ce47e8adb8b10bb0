// Newton's method with step halving (solver/numerics/newton_solver.h) on
// scalar equations whose roots and Newton iterates are known.
#include "solver/numerics/newton_solver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace
{
  using solver::numerics::NewtonDivergence;
  using solver::numerics::NewtonProblem;
  using solver::numerics::NewtonReport;
  using solver::numerics::solve_newton;

  /// f(x) = 0 on the admissible set {x : admissible(x)}, converged when
  /// |f| <= 1e-12; with @p decrease the line search wants |f| to drop.
  class ScalarProblem : public NewtonProblem
  {
  public:
    ScalarProblem(std::function<double(double)> f,
                  std::function<double(double)> df,
                  const double                  start,
                  std::function<bool(double)>   admissible = {},
                  const bool                    decrease   = false)
        : f_(std::move(f))
        , df_(std::move(df))
        , admissible_(std::move(admissible))
        , decrease_(decrease)
        , x_(start)
    {
    }

    bool
    linearize(NewtonReport &) override
    {
      return evaluate(x_);
    }

    unsigned
    solve_for_direction(NewtonReport &) override
    {
      delta_ = -value_ / df_(x_);
      return 1;
    }

    bool
    evaluate_trial(const double alpha, NewtonReport &) override
    {
      trial_ = x_ + alpha * delta_;
      return evaluate(trial_);
    }

    bool
    sufficient_decrease(double, const double iterate_norm) const override
    {
      return !decrease_ || std::abs(value_) < iterate_norm;
    }

    void
    accept_trial(double) override
    {
      x_ = trial_;
    }

    double
    residual_norm() const override
    {
      return std::abs(value_);
    }

    bool
    converged(const NewtonReport &report) override
    {
      return report.residual_norms.back() <= 1e-12;
    }

    std::string
    failure(const std::string &why, const NewtonReport &) override
    {
      ++failures;
      return "scalar: Newton " + why;
    }

    double
    x() const
    {
      return x_;
    }

    unsigned failures = 0;

  private:
    bool
    evaluate(const double x)
    {
      if (admissible_ && !admissible_(x))
        return false;
      value_ = f_(x);
      return true;
    }

    std::function<double(double)> f_, df_;
    std::function<bool(double)>   admissible_;
    bool                          decrease_;
    double                        x_, trial_ = 0, delta_ = 0, value_ = 0;
  };

  TEST(NewtonSolver, ConvergesQuadraticallyWithFullSteps)
  {
    ScalarProblem      problem([](double x) { return x * x - 2; },
                          [](double x) { return 2 * x; },
                          1.0);
    const NewtonReport report = solve_newton(problem, {25, 10});
    EXPECT_TRUE(report.converged);
    EXPECT_NEAR(problem.x(), std::sqrt(2.0), 1e-14);
    EXPECT_LE(report.iterations, 6u);
    ASSERT_EQ(report.residual_norms.size(), report.iterations + 1);
    ASSERT_EQ(report.step_lengths.size(), report.iterations);
    for (const double alpha : report.step_lengths)
      EXPECT_EQ(alpha, 1.0);
    EXPECT_EQ(report.linear_iterations,
              std::vector<unsigned>(report.iterations, 1u));
    // For x^2 - 2, f_{k+1} = f_k^2 / (4 x_k^2) exactly, and x_k >= 1.
    const auto &r = report.residual_norms;
    for (std::size_t k = 0; k + 1 < r.size() && r[k] > 1e-7; ++k)
      EXPECT_LE(r[k + 1], 0.25 * r[k] * r[k] * (1 + 1e-12));
  }

  TEST(NewtonSolver, HalvesStepsThatLeaveTheAdmissibleSet)
  {
    // ln x = 0 from x = 3: the full step goes to 3 - 3 ln 3 < 0, half of it
    // to (3 + 3 - 3 ln 3) / 2 = 1.352 > 0.
    ScalarProblem      problem([](double x) { return std::log(x); },
                          [](double x) { return 1 / x; },
                          3.0,
                          [](double x) { return x > 0; });
    const NewtonReport report = solve_newton(problem, {25, 10});
    EXPECT_TRUE(report.converged);
    EXPECT_NEAR(problem.x(), 1.0, 1e-12);
    ASSERT_FALSE(report.step_lengths.empty());
    EXPECT_EQ(report.step_lengths[0], 0.5);
    for (std::size_t k = 1; k < report.step_lengths.size(); ++k)
      EXPECT_EQ(report.step_lengths[k], 1.0);
  }

  TEST(NewtonSolver, StopsAtAConvergedStart)
  {
    ScalarProblem      problem([](double x) { return x - 1; },
                          [](double) { return 1.0; },
                          1.0);
    const NewtonReport report = solve_newton(problem, {25, 10});
    EXPECT_TRUE(report.converged);
    EXPECT_EQ(report.iterations, 0u);
    EXPECT_EQ(report.residual_norms.size(), 1u);
  }

  TEST(NewtonSolver, ReportsWhyItFails)
  {
    // x^2 + 1 has no real root: plain Newton wanders, never converging.
    ScalarProblem wandering([](double x) { return x * x + 1; },
                            [](double x) { return 2 * x; },
                            0.3);
    try
      {
        solve_newton(wandering, {5, 10});
        FAIL() << "no root, yet converged";
      }
    catch (const NewtonDivergence &failure)
      {
        EXPECT_STREQ(failure.what(), "scalar: Newton did not converge");
        EXPECT_EQ(failure.report.iterations, 5u);
        EXPECT_FALSE(failure.report.converged);
        EXPECT_EQ(wandering.failures, 1u);
      }

    // With a decrease test: from x = 1e-3 the direction is about -500, and
    // each of the 3 step lengths allowed (1, 1/2, 1/4) raises |f|.
    ScalarProblem stuck([](double x) { return x * x + 1; },
                        [](double x) { return 2 * x; },
                        1e-3,
                        {},
                        /*decrease=*/true);
    EXPECT_THROW(solve_newton(stuck, {25, 3}), NewtonDivergence);

    // A start outside the admissible set.
    ScalarProblem outside([](double x) { return std::log(x); },
                          [](double x) { return 1 / x; },
                          -1.0,
                          [](double x) { return x > 0; });
    try
      {
        solve_newton(outside, {25, 10});
        FAIL() << "started outside the admissible set, yet converged";
      }
    catch (const NewtonDivergence &failure)
      {
        EXPECT_STREQ(failure.what(),
                     "scalar: Newton started from a state with J <= 0");
        EXPECT_EQ(failure.report.iterations, 0u);
      }
  }
} // namespace
