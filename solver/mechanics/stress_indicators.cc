// Axial stress indicators of paper Sec. 4.3.
#include "solver/mechanics/stress_indicators.h"

#include <deal.II/base/exceptions.h>

#include <cmath>

namespace solver::mechanics
{
  std::array<double, 3>
  stress_indicators(const dealii::Tensor<2, 3> &P_total,
                    const dealii::Tensor<2, 3> &F,
                    const MaterialFrame        &frame)
  {
    const std::array<const dealii::Tensor<1, 3> *, 3> axes{
      {&frame.f0, &frame.s0, &frame.n0}};
    std::array<double, 3> indicators;
    for (unsigned int a = 0; a < 3; ++a)
      {
        const dealii::Tensor<1, 3> traction = P_total * (*axes[a]);
        const dealii::Tensor<1, 3> g        = F * (*axes[a]);
        const double               length   = g.norm();
        Assert(length > 0,
               dealii::ExcMessage("F maps a frame vector to zero."));
        indicators[a] = traction * g / length;
      }
    return indicators;
  }
} // namespace solver::mechanics
