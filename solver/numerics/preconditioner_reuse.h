// When a preconditioner kept across solves is renewed: the monodomain's
// CG (one AMG for many time steps) and the mechanics' GMRES (one AMG or LU
// for the solves of a step, or of many steps).
#pragma once

namespace solver::numerics
{
  /**
   * Counts the linear iterations of the solves with one preconditioner: the
   * first solve after its set-up gives the fresh count; the preconditioner
   * is worn out once a later solve needs more than @p ratio times the fresh
   * count plus @p slack.
   */
  class PreconditionerReuse
  {
  public:
    explicit PreconditionerReuse(const double ratio = 1.5,
                                 const double slack = 0)
        : ratio_(ratio)
        , slack_(slack)
    {
    }

    /// The iterations of a solve; @p fresh: the first one with a new
    /// preconditioner.
    void
    count(const unsigned n_iterations, const bool fresh)
    {
      last_ = n_iterations;
      if (fresh)
        fresh_ = n_iterations;
    }

    /// Forgets the fresh count (a new preconditioner, not yet used).
    void
    forget()
    {
      fresh_ = 0;
    }

    bool
    worn_out() const
    {
      return last_ > ratio_ * fresh_ + slack_;
    }

    /// The iterations of the first solve after the last set-up; 0 before.
    unsigned
    fresh_iterations() const
    {
      return fresh_;
    }

  private:
    double   ratio_, slack_;
    unsigned fresh_ = 0, last_ = 0;
  };
} // namespace solver::numerics
