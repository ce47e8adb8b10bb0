// R-RBM (Rossi et al. 2014; paper Sec. 2.1, docs/fibers.md) with the
// ventricle-specific angles of Piersanti 2021.
#pragma once

#include "solver/fibers/rule_based_method.h"

namespace solver::fibers
{
  /**
   * One transmural field phi_epi (0 on both endocardia, 1 on the
   * epicardium) and psi: \f$\hat e_T=\nabla\phi_{epi}/|\cdot|\f$, \f$\hat
   * e_L\f$ from \f$\nabla\psi\f$ (local_frame), rotated by
   * \f$\alpha_i(\phi_{epi}),\beta_i(\phi_{epi})\f$ with linear angles and
   * i = LV or RV by the sign of xi (NodalPotentials::in_lv). No bislerp: the
   * septal fibers jump where \f$\nabla\phi_{epi}\f$ reverses (mid-septum)
   * and where xi changes sign.
   */
  class RossiMethod : public RuleBasedMethod
  {
  public:
    explicit RossiMethod(const FiberParameters &parameters);

    std::vector<Potential>
    required_potentials() const override;

    Frame
    frame(const NodalPotentials &potentials) const override;

    double
    transmural_coordinate(const NodalPotentials &potentials) const override;

  private:
    VentricleAngles lv_;
    VentricleAngles rv_;
  };
} // namespace solver::fibers
