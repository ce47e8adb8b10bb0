// Anderson acceleration of a fixed-point iteration x = g(x) (Walker & Ni
// 2011, SIAM J Numer Anal 49:1715): the stress-free reference
// configuration's fixed point on the mesh vertices (paper Sec. 2.3).
#pragma once

#include <cstddef>
#include <deque>
#include <vector>

namespace solver::numerics
{
  /**
   * Type-II Anderson mixing of depth m with unit damping. Given x_k and
   * g_k = g(x_k), with f_k = g_k - x_k and the last m differences
   * dF_j = f_{j+1} - f_j, dG_j = g_{j+1} - g_j,
   * \f[ \gamma = \arg\min_\gamma \| f_k - dF\,\gamma \|_2, \qquad
   *     x_{k+1} = g_k - dG\,\gamma. \f]
   * With m = 0 (or no history yet) this is the plain iteration
   * x_{k+1} = g_k. The least-squares problem is solved by modified
   * Gram-Schmidt; a difference nearly dependent on the newer ones (its
   * remaining norm below 1e-10 of its own) is dropped. Every input is the
   * same on every MPI rank (the vertices of the coarse mesh), so every rank
   * computes the same step without communication.
   */
  class AndersonAcceleration
  {
  public:
    explicit AndersonAcceleration(unsigned depth);

    /// x_{k+1} from the current iterate @p x and its image @p g = g(x).
    std::vector<double>
    next(const std::vector<double> &x, const std::vector<double> &g);

    /// Forgets the history: the next step is a plain one.
    void
    restart();

    /// Differences used by the last step (0: a plain step).
    unsigned
    last_columns() const
    {
      return last_columns_;
    }

  private:
    unsigned                        depth_;
    std::vector<double>             previous_f_, previous_g_;
    std::deque<std::vector<double>> dF_, dG_; ///< newest at the back
    unsigned                        last_columns_ = 0;
  };
} // namespace solver::numerics
