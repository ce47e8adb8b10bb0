// The active stress of the myocardium (paper eq. (3)): the tension T_a of the
// activation model turned into a first Piola-Kirchhoff stress and its
// consistent tangent, at one material point.
#pragma once

#include "solver/mechanics/material_frame.h"
#include "solver/mechanics/material_parameters.h"

#include <deal.II/base/tensor.h>

#include <array>
#include <cmath>

namespace solver::mechanics
{
  /**
   * The active part of the first Piola-Kirchhoff stress, in one of two
   * forms (ActiveStressParameters::Form):
   * - orthotropic, paper eq. (3):
   *   \f[ P_{act} = T_a\sum_{x\in\{f,s,n\}} n_x\frac{Fx_0\otimes x_0}
   *       {\sqrt{I_{4x}}},\qquad I_{4x}=Fx_0\cdot Fx_0, \f]
   *   with tangent (\f$g=Fx_0\f$, \f$\lambda=|g|\f$)
   *   \f[ \frac{\partial P_{ij}}{\partial F_{kl}} = T_a\sum_x n_x\Big[
   *       \delta_{ik}\frac{x_lx_j}{\lambda}-\frac{g_ix_jg_kx_l}{\lambda^3}
   *       \Big]; \f]
   * - second_piola_fiber (Land et al. 2015 benchmark):
   *   \f$S_{act}=T_af_0\otimes f_0\f$, \f$P_{act}=T_aFf_0\otimes f_0\f$,
   *   tangent \f$T_a\delta_{ik}f_lf_j\f$.
   *
   * For a fixed \f$T_a\f$ both derive from a potential, \f$T_a\sum_x
   * n_x\sqrt{I_{4x}}\f$ and \f$T_aI_{4f}/2\f$, so the tangents have the
   * major symmetry. Requires \f$Fx_0\ne0\f$, true for \f$\det F>0\f$.
   * T_a and the stresses are in Pa.
   */
  class ActiveStress
  {
  public:
    explicit ActiveStress(const ActiveStressParameters &parameters);

    /// \f$P_{act}(F)\f$ [Pa] for the tension @p T_a [Pa]. Templated on the
    /// number type of F so that tests can differentiate it automatically.
    template <typename Number = double>
    dealii::Tensor<2, 3, Number>
    first_piola(const dealii::Tensor<2, 3, Number> &F,
                const MaterialFrame                &frame,
                double                              T_a) const;

    /**
     * ADDS \f$P_{act}\f$ to @p P and \f$\partial P_{act}/\partial F\f$ to
     * @p A, so that after GuccioneMaterial::first_piola_and_tangent (which
     * overwrites them) they hold the total stress and tangent of eq. (3).
     *
     * @param[in]     T_a active tension [Pa]
     * @param[in,out] P   first Piola-Kirchhoff stress [Pa]
     * @param[in,out] A   tangent, A[i][j][k][l] = dP_ij/dF_kl [Pa]
     */
    void
    first_piola_and_tangent(const dealii::Tensor<2, 3> &F,
                            const MaterialFrame        &frame,
                            double                      T_a,
                            dealii::Tensor<2, 3>       &P,
                            dealii::Tensor<4, 3>       &A) const;

    const ActiveStressParameters &
    parameters() const
    {
      return parameters_;
    }

  private:
    ActiveStressParameters parameters_;
  };

  template <typename Number>
  dealii::Tensor<2, 3, Number>
  ActiveStress::first_piola(const dealii::Tensor<2, 3, Number> &F,
                            const MaterialFrame                &frame,
                            const double                        T_a) const
  {
    using std::sqrt;
    const bool orthotropic =
      parameters_.form == ActiveStressParameters::Form::orthotropic;
    const std::array<const dealii::Tensor<1, 3> *, 3> axes{
      {&frame.f0, &frame.s0, &frame.n0}};
    const std::array<double, 3> proportions{
      {orthotropic ? parameters_.n_f : 1., parameters_.n_s, parameters_.n_n}};
    const unsigned int n_directions = orthotropic ? 3 : 1;

    dealii::Tensor<2, 3, Number> P;
    for (unsigned int x = 0; x < n_directions; ++x)
      {
        if (proportions[x] == 0)
          continue;
        const dealii::Tensor<1, 3> &x0 = *axes[x];
        std::array<Number, 3>       g;
        for (unsigned int i = 0; i < 3; ++i)
          g[i] = F[i][0] * x0[0] + F[i][1] * x0[1] + F[i][2] * x0[2];
        Number scale = T_a * proportions[x];
        if (orthotropic)
          scale /= sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
        for (unsigned int i = 0; i < 3; ++i)
          for (unsigned int j = 0; j < 3; ++j)
            P[i][j] += scale * g[i] * x0[j];
      }
    return P;
  }
} // namespace solver::mechanics
