// D-RBM (Doste et al. 2019, Int J Numer Meth Biomed Eng, as revised by
// Piersanti 2021; paper Sec. 2.1, docs/fibers.md) on a geometry without valve
// rings.
#pragma once

#include "solver/fibers/rule_based_method.h"

namespace solver::fibers
{
  /**
   * The inter-ventricular field xi (1 on Gamma_endo^LV, -2 on
   * Gamma_endo^RV, 0 on Gamma_epi) splits the myocardium (LV where xi > 0,
   * about 2/3 of the septum) and is the transmural distance of each
   * ventricle:
   * - LV: \f$d=1-\xi\f$, \f$\hat e_T=-\nabla\xi/|\cdot|\f$;
   * - RV: \f$d=1+\xi/2\f$, \f$\hat e_T=\nabla\xi/|\cdot|\f$
   * (0 on the endocardium, 1 on the epicardium and on the septal surface
   * xi = 0, where the fibers of the two ventricles meet discontinuously).
   * Angles are linear in d (paper Sec. 4.4: D-RBM and R-RBM interpolate
   * linearly, only B-RBM uses bislerp).
   *
   * Apico-basal direction: Doste blends ring potentials,
   * \f$\hat e_L\propto w\nabla\psi_{MV}+(1-w)\nabla\psi_{AV}\f$ in the LV
   * (TV, PV in the RV). The idealized biventricle has one flat base and no
   * outflow tracts, so w = 1 (no outflow-tract angles), and the ring of each
   * ventricle is its part of the base: psi_lv_base is 1 on the basal faces
   * with mean xi > 0, psi_rv_base on the others, both 0 at
   * the apex vertex.
   */
  class DosteMethod : public RuleBasedMethod
  {
  public:
    explicit DosteMethod(const FiberParameters &parameters);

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
