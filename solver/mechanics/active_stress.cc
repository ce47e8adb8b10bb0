// Active stress tangent: per direction one rank-one term and one term
// diagonal in the spatial indices, added in place (no allocation).
#include "solver/mechanics/active_stress.h"

#include <deal.II/base/exceptions.h>

namespace solver::mechanics
{
  ActiveStress::ActiveStress(const ActiveStressParameters &parameters)
      : parameters_(parameters)
  {
    Assert(parameters.n_f >= 0 && parameters.n_s >= 0 && parameters.n_n >= 0,
           dealii::ExcMessage("The active tension proportions must be "
                              "non-negative."));
  }

  void
  ActiveStress::first_piola_and_tangent(const dealii::Tensor<2, 3> &F,
                                        const MaterialFrame        &frame,
                                        const double                T_a,
                                        dealii::Tensor<2, 3>       &P,
                                        dealii::Tensor<4, 3>       &A) const
  {
    const bool orthotropic =
      parameters_.form == ActiveStressParameters::Form::orthotropic;
    const std::array<const dealii::Tensor<1, 3> *, 3> axes{
      {&frame.f0, &frame.s0, &frame.n0}};
    const std::array<double, 3> proportions{
      {orthotropic ? parameters_.n_f : 1., parameters_.n_s, parameters_.n_n}};
    const unsigned int n_directions = orthotropic ? 3 : 1;

    // D_lj = sum_x T_a n_x / lambda_x x_l x_j, the coefficient of delta_ik.
    double        D[3][3] = {};
    double *const out     = A.begin_raw();
    // The rank-one terms, collected and added to A after the loop over the
    // directions (a contiguous loop the compiler vectorizes).
    double       v[3][9];
    double       rank_one[3];
    unsigned int n_rank_one = 0;
    for (unsigned int x = 0; x < n_directions; ++x)
      {
        if (proportions[x] == 0)
          continue;
        const dealii::Tensor<1, 3> &x0 = *axes[x];
        double                      g[3];
        for (unsigned int i = 0; i < 3; ++i)
          g[i] = F[i][0] * x0[0] + F[i][1] * x0[1] + F[i][2] * x0[2];

        double scale = T_a * proportions[x]; // T_a n_x / lambda
        if (orthotropic)
          {
            const double lambda_squared =
              g[0] * g[0] + g[1] * g[1] + g[2] * g[2];
            Assert(lambda_squared > 0,
                   dealii::ExcMessage("F maps a frame vector to zero."));
            const double inverse_lambda = 1. / std::sqrt(lambda_squared);
            scale *= inverse_lambda;
            // -T_a n_x / lambda^3 (g (x) x0) (x) (g (x) x0).
            rank_one[n_rank_one] = -scale * inverse_lambda * inverse_lambda;
            for (unsigned int i = 0; i < 3; ++i)
              for (unsigned int j = 0; j < 3; ++j)
                v[n_rank_one][3 * i + j] = g[i] * x0[j];
            ++n_rank_one;
          }
        for (unsigned int i = 0; i < 3; ++i)
          for (unsigned int j = 0; j < 3; ++j)
            {
              P[i][j] += scale * g[i] * x0[j];
              D[i][j] += scale * x0[i] * x0[j];
            }
      }
    for (unsigned int t = 0; t < n_rank_one; ++t)
      for (unsigned int I = 0; I < 9; ++I)
        {
          const double cv = rank_one[t] * v[t][I];
          for (unsigned int K = 0; K < 9; ++K)
            out[9 * I + K] += cv * v[t][K];
        }
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int j = 0; j < 3; ++j)
        for (unsigned int l = 0; l < 3; ++l)
          out[27 * i + 9 * j + 3 * i + l] += D[l][j];
  }
} // namespace solver::mechanics
