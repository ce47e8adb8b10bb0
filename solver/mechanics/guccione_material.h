// The passive Guccione law of the myocardium (paper Sec. 2.2.3): strain
// energy, Piola stresses and the consistent tangent at one material point.
#pragma once

#include "solver/mechanics/material_frame.h"
#include "solver/mechanics/material_parameters.h"

#include <deal.II/base/tensor.h>

#include <array>
#include <cmath>

namespace solver::mechanics
{
  /**
   * The orthotropic Guccione law with a volumetric penalty (paper Sec. 2.2.3,
   * Guccione et al. 1991):
   * \f[ \mathcal W(F) = \frac{\kappa}{2}(J-1)\log J + \frac a2\left(e^Q-1
   *     \right),\qquad Q = \sum_{i,j\in\{f,s,n\}} b_{ij}E_{ij}^2, \f]
   * \f$E_{ij}=E\,i_0\cdot j_0\f$, \f$E=\frac12(F^TF-I)\f$, \f$J=\det F\f$,
   * with \f$b\f$ symmetric (\f$b_{fs}\f$ weighs \f$E_{fs}^2+E_{sf}^2\f$).
   * Its derivative \f$P=\partial\mathcal W/\partial F\f$ is the passive
   * term of paper eq. (3).
   *
   * Every method except admissible() requires \f$J>0\f$ (the log and
   * \f$F^{-T}\f$); the caller checks with admissible() where a Newton
   * update may invert an element. Stresses are in Pa, as a and kappa.
   */
  class GuccioneMaterial
  {
  public:
    explicit GuccioneMaterial(const GuccioneParameters &parameters);

    /// Whether @p F is in the domain of the law: \f$\det F>0\f$.
    static bool
    admissible(const dealii::Tensor<2, 3> &F);

    /**
     * The strain energy density \f$\mathcal W(F)\f$ [Pa = J/m^3]. Templated
     * on the number type so that tests can differentiate it automatically;
     * the solver uses the stresses below.
     */
    template <typename Number = double>
    Number
    energy(const dealii::Tensor<2, 3, Number> &F,
           const MaterialFrame                &frame) const;

    /**
     * The second Piola-Kirchhoff stress \f$S=\partial\mathcal W/\partial E\f$
     * [Pa]: in the fiber frame \f$\bar S = a e^Q H\f$,
     * \f$H_{ij}=b_{ij}E_{ij}\f$, plus \f$U'(J)JC^{-1}\f$ with
     * \f$U(J)=\frac\kappa2(J-1)\log J\f$.
     */
    dealii::Tensor<2, 3>
    second_piola(const dealii::Tensor<2, 3> &F,
                 const MaterialFrame        &frame) const;

    /// The first Piola-Kirchhoff stress \f$P=\partial\mathcal W/\partial F
    /// = F S\f$ [Pa] (paper eq. (3), passive term).
    dealii::Tensor<2, 3>
    first_piola(const dealii::Tensor<2, 3> &F,
                const MaterialFrame        &frame) const;

    /**
     * P and its consistent tangent \f$\mathbb A_{ijkl}=\partial P_{ij}/
     * \partial F_{kl}\f$ [Pa], overwriting both (the active stress is added
     * afterwards, ActiveStress::first_piola_and_tangent). \f$\mathbb A\f$
     * has the major symmetry \f$\mathbb A_{ijkl}=\mathbb A_{klij}\f$.
     * Derivation: guccione_material.cc and docs/mechanics.md.
     *
     * @param[out] P  first Piola-Kirchhoff stress [Pa]
     * @param[out] A  tangent, A[i][j][k][l] = dP_ij/dF_kl [Pa]
     */
    void
    first_piola_and_tangent(const dealii::Tensor<2, 3> &F,
                            const MaterialFrame        &frame,
                            dealii::Tensor<2, 3>       &P,
                            dealii::Tensor<4, 3>       &A) const;

    const GuccioneParameters &
    parameters() const
    {
      return parameters_;
    }

  private:
    GuccioneParameters parameters_;
    /// \f$b_{ij}\f$ in the fiber frame, indices 0, 1, 2 = f, s, n.
    std::array<std::array<double, 3>, 3> b_;
  };

  template <typename Number>
  Number
  GuccioneMaterial::energy(const dealii::Tensor<2, 3, Number> &F,
                           const MaterialFrame                &frame) const
  {
    using std::exp;
    using std::log;
    const std::array<const dealii::Tensor<1, 3> *, 3> axes{
      {&frame.f0, &frame.s0, &frame.n0}};
    // g_a = F a0, the deformed frame vectors; E_ab = (g_a . g_b - delta)/2.
    std::array<std::array<Number, 3>, 3> g;
    for (unsigned int a = 0; a < 3; ++a)
      for (unsigned int i = 0; i < 3; ++i)
        {
          g[a][i] = 0.;
          for (unsigned int m = 0; m < 3; ++m)
            g[a][i] += F[i][m] * (*axes[a])[m];
        }
    Number Q = 0.;
    for (unsigned int a = 0; a < 3; ++a)
      for (unsigned int b = 0; b < 3; ++b)
        {
          Number E_ab = (a == b) ? Number(-0.5) : Number(0.);
          for (unsigned int i = 0; i < 3; ++i)
            E_ab += 0.5 * g[a][i] * g[b][i];
          Q += b_[a][b] * E_ab * E_ab;
        }
    const Number J = F[0][0] * (F[1][1] * F[2][2] - F[1][2] * F[2][1]) -
                     F[0][1] * (F[1][0] * F[2][2] - F[1][2] * F[2][0]) +
                     F[0][2] * (F[1][0] * F[2][1] - F[1][1] * F[2][0]);
    return 0.5 * parameters_.bulk_modulus * (J - 1.) * log(J) +
           0.5 * parameters_.a * (exp(Q) - 1.);
  }
} // namespace solver::mechanics
