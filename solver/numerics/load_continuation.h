// Load continuation with step halving: the end-diastolic inflation (paper
// Sec. 2.3), the pressure ramps of the mechanics and the Land 2015 loads.
#pragma once

#include "solver/numerics/newton_report.h"

#include <algorithm>
#include <functional>

namespace solver::numerics
{
  /**
   * Takes a load fraction from 0 to 1 in @p n_steps equal steps. A step
   * whose solve throws NewtonDivergence is halved and tried again from the
   * last accepted fraction, at most @p max_halvings times over the whole
   * continuation; the next failure propagates.
   */
  class LoadContinuation
  {
  public:
    explicit LoadContinuation(const unsigned n_steps,
                              const unsigned max_halvings = 6)
        : step_(1.0 / std::max(1u, n_steps))
        , max_halvings_(max_halvings)
    {
    }

    /// @p solve(next) solves at load fraction next (and may throw
    /// NewtonDivergence); @p retreat(fraction), if given, is called before
    /// a halved step is tried, with the last accepted fraction.
    void
    run(const std::function<void(double)> &solve,
        const std::function<void(double)> &retreat = {})
    {
      while (fraction_ < 1 - 1e-12)
        {
          const double next = std::min(1.0, fraction_ + step_);
          try
            {
              solve(next);
            }
          catch (const NewtonDivergence &)
            {
              if (++halvings_ > max_halvings_)
                throw;
              step_ *= 0.5;
              if (retreat)
                retreat(fraction_);
              continue;
            }
          fraction_ = next;
        }
    }

    /// The last accepted load fraction.
    double
    fraction() const
    {
      return fraction_;
    }

  private:
    double         fraction_ = 0;
    double         step_;
    unsigned       halvings_ = 0;
    const unsigned max_halvings_;
  };
} // namespace solver::numerics
