// B-RBM (Bayer et al. 2012, Ann Biomed Eng; paper Sec. 2.1) with the
// ventricle-specific angles of Piersanti 2021; docs/fibers.md.
#pragma once

#include "solver/fibers/rule_based_method.h"

namespace solver::fibers
{
  /**
   * Bayer's algorithm (Bayer et al. 2012) with LV/RV angles:
   * - \f$d=\phi_{RV}/(\phi_{LV}+\phi_{RV})\f$ (0.5 where the sum vanishes),
   * - septal angles \f$\alpha_s=\alpha_{endo}^{LV}(1-d)-\alpha_{endo}^{RV}d\f$,
   *   the same for beta (the minus sign undoes the reversed transmural axis
   *   of \f$Q_{RV}\f$ on the RV side),
   * - wall angles \f$\alpha_w=\alpha_{endo}^i(1-\phi_{epi})+\alpha_{epi}^i
   *   \phi_{epi}\f$, i = LV or RV by the sign of xi,
   * - \f$Q_{LV}=\mathrm{orient}(\mathrm{frame}(\nabla\psi,-\nabla\phi_{LV}),
   *   \alpha_s,\beta_s)\f$,
   *   \f$Q_{RV}=\mathrm{orient}(\mathrm{frame}(\nabla\psi,\nabla\phi_{RV}),
   *   \alpha_s,\beta_s)\f$,
   *   \f$Q_{epi}=\mathrm{orient}(\mathrm{frame}(\nabla\psi,\nabla\phi_{epi}),
   *   \alpha_w,\beta_w)\f$,
   * - \f$Q=\mathrm{bislerp}(\mathrm{bislerp}(Q_{LV},Q_{RV},d),Q_{epi},
   *   \phi_{epi})\f$.
   * The frames keep the transmural axis exact (local_frame) where Bayer
   * keeps the apico-basal one.
   */
  class BayerMethod : public RuleBasedMethod
  {
  public:
    explicit BayerMethod(const FiberParameters &parameters);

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
