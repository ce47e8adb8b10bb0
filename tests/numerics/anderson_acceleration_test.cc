// Anderson acceleration (solver/numerics/anderson_acceleration.h) on linear
// fixed points x = M x + b: exact in n + 1 steps for an n-dimensional
// problem with depth >= n, fast where the plain iteration crawls, and the
// plain iteration itself at depth 0.
#include "solver/numerics/anderson_acceleration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace
{
  using solver::numerics::AndersonAcceleration;

  /// g(x) = M x + b with M diagonal (eigenvalues @p lambda), b = 1.
  std::vector<double>
  image(const std::vector<double> &lambda, const std::vector<double> &x)
  {
    std::vector<double> g(x.size());
    for (std::size_t i = 0; i < x.size(); ++i)
      g[i] = lambda[i] * x[i] + 1;
    return g;
  }

  double
  error(const std::vector<double> &lambda, const std::vector<double> &x)
  {
    double largest = 0;
    for (std::size_t i = 0; i < x.size(); ++i)
      largest = std::max(largest, std::abs(x[i] - 1 / (1 - lambda[i])));
    return largest;
  }

  /// Steps until the error is below @p tolerance (at most 200).
  unsigned
  steps_to(const std::vector<double> &lambda,
           const unsigned             depth,
           const double               tolerance)
  {
    AndersonAcceleration anderson(depth);
    std::vector<double>  x(lambda.size(), 0.0);
    for (unsigned k = 0; k < 200; ++k)
      {
        if (error(lambda, x) < tolerance)
          return k;
        x = anderson.next(x, image(lambda, x));
      }
    return 200;
  }

  TEST(AndersonAcceleration, DepthZeroIsThePlainIteration)
  {
    const std::vector<double> lambda{0.5, -0.3};
    AndersonAcceleration      anderson(0);
    const std::vector<double> x{2, 3};
    const std::vector<double> g = image(lambda, x);
    EXPECT_EQ(anderson.next(x, g), g);
    const std::vector<double> y = g;
    EXPECT_EQ(anderson.next(y, image(lambda, y)), image(lambda, y));
    EXPECT_EQ(anderson.last_columns(), 0u);
  }

  TEST(AndersonAcceleration, ExactForALinearProblemWithinItsDimension)
  {
    // Three modes, one slow (0.95) and one alternating (-0.9): the plain
    // iteration needs hundreds of steps to 1e-10, depth 3 at most 3 + 1
    // (GMRES-equivalence of Anderson mixing on linear problems).
    const std::vector<double> lambda{0.95, -0.9, 0.2};
    EXPECT_EQ(steps_to(lambda, 0, 1e-10), 200u);
    EXPECT_LE(steps_to(lambda, 3, 1e-10), 5u);
  }

  TEST(AndersonAcceleration, RestartForgetsTheHistory)
  {
    const std::vector<double> lambda{0.95, -0.9};
    AndersonAcceleration      anderson(2);
    std::vector<double>       x{0, 0};
    x = anderson.next(x, image(lambda, x));
    x = anderson.next(x, image(lambda, x));
    EXPECT_EQ(anderson.last_columns(), 1u);
    anderson.restart();
    const std::vector<double> g = image(lambda, x);
    EXPECT_EQ(anderson.next(x, g), g);
    EXPECT_EQ(anderson.last_columns(), 0u);
  }
} // namespace
