// D-RBM frame at one node.
#include "solver/fibers/doste_method.h"

#include <algorithm>

namespace solver::fibers
{
  DosteMethod::DosteMethod(const FiberParameters &parameters)
      : lv_(parameters.lv)
      , rv_(parameters.rv)
  {
  }

  std::vector<Potential>
  DosteMethod::required_potentials() const
  {
    return {Potential::psi_lv_base, Potential::psi_rv_base};
  }

  double
  DosteMethod::transmural_coordinate(const NodalPotentials &p) const
  {
    return p.ventricular_transmural_distance();
  }

  Frame
  DosteMethod::frame(const NodalPotentials &p) const
  {
    const bool             lv     = p.in_lv();
    const VentricleAngles &angles = lv ? lv_ : rv_;
    const double           d      = transmural_coordinate(p);
    const Frame            frame =
      local_frame(lv ? p.grad_psi_lv_base : p.grad_psi_rv_base,
                  lv ? -p.grad_xi : p.grad_xi);
    return orient(frame,
                  interpolate_angle(angles.alpha_endo, angles.alpha_epi, d),
                  interpolate_angle(angles.beta_endo, angles.beta_epi, d));
  }
} // namespace solver::fibers
