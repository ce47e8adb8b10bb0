// The local myofiber frame at a material point (paper Sec. 2.1), the input
// of the constitutive laws of solver/mechanics. Needs deal.II tensors only.
#pragma once

#include <deal.II/base/tensor.h>

namespace solver::mechanics
{
  /**
   * Fiber \f$f_0\f$, sheet \f$s_0\f$ and sheet-normal \f$n_0\f$ directions
   * in the reference configuration \f$\Omega_0\f$ (paper Sec. 2.1, 2.2.3).
   * They must be orthonormal: the laws use \f$[f_0, s_0, n_0]\f$ as a
   * rotation to and from the fiber frame and do not normalise.
   */
  struct MaterialFrame
  {
    dealii::Tensor<1, 3> f0; ///< myofiber direction
    dealii::Tensor<1, 3> s0; ///< sheetlet (transmural) direction
    dealii::Tensor<1, 3> n0; ///< sheet-normal direction
  };
} // namespace solver::mechanics
