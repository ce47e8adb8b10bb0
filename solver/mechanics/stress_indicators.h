// The axial stress indicators S_ff, S_ss, S_nn of paper Sec. 4.3 (the
// unnumbered display after the LFS/WT table, after regazzoni2020numerical).
#pragma once

#include "solver/mechanics/material_frame.h"

#include <deal.II/base/tensor.h>

#include <array>

namespace solver::mechanics
{
  /**
   * The axial stresses along the deformed fiber, sheet and sheet-normal
   * directions (paper Sec. 4.3, "Cross-fibers active contraction"):
   * \f[ S_{aa} = (P\,a_0)\cdot\frac{F a_0}{|F a_0|},\qquad
   *     a\in\{f,s,n\}, \f]
   * the traction on a reference surface normal to \f$a_0\f$, projected on
   * the current direction of \f$a_0\f$ (force per reference area). It is
   * neither the Cauchy stress \f$\sigma\hat a\cdot\hat a\f$ nor
   * \f$Sa_0\cdot a_0\f$; for \f$F=\mathrm{diag}(\lambda_i)\f$ and the frame
   * along the axes it is the diagonal of P.
   *
   * @param[in] P_total first Piola-Kirchhoff stress, passive plus active
   *   [Pa]
   * @param[in] F deformation gradient, \f$Fa_0\ne0\f$
   * @return {S_ff, S_ss, S_nn} [Pa]
   */
  std::array<double, 3>
  stress_indicators(const dealii::Tensor<2, 3> &P_total,
                    const dealii::Tensor<2, 3> &F,
                    const MaterialFrame        &frame);
} // namespace solver::mechanics
