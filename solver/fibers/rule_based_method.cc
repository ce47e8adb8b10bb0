// Factory of the rule-based methods and the shared angle rule.
#include "solver/fibers/rule_based_method.h"

#include "solver/fibers/bayer_method.h"
#include "solver/fibers/doste_method.h"
#include "solver/fibers/rossi_method.h"

#include <deal.II/base/numbers.h>

#include <algorithm>

namespace solver::fibers
{
  std::string_view
  potential_name(const Potential potential)
  {
    switch (potential)
      {
        case Potential::phi_epi:
          return "phi_epi";
        case Potential::phi_lv:
          return "phi_lv";
        case Potential::phi_rv:
          return "phi_rv";
        case Potential::xi:
          return "xi";
        case Potential::psi:
          return "psi";
        case Potential::psi_lv_base:
          return "psi_lv_base";
        case Potential::psi_rv_base:
          return "psi_rv_base";
        case Potential::xi_hat:
          return "xi_hat";
      }
    return "";
  }

  std::unique_ptr<RuleBasedMethod>
  RuleBasedMethod::create(const FiberParameters &parameters)
  {
    switch (parameters.method)
      {
        case Method::rrbm:
          return std::make_unique<RossiMethod>(parameters);
        case Method::brbm:
          return std::make_unique<BayerMethod>(parameters);
        case Method::drbm:
          return std::make_unique<DosteMethod>(parameters);
      }
    return nullptr;
  }

  double
  interpolate_angle(const double endo_degrees,
                    const double epi_degrees,
                    const double d)
  {
    const double clipped = std::clamp(d, 0.0, 1.0);
    return (endo_degrees * (1 - clipped) + epi_degrees * clipped) *
           dealii::numbers::PI / 180;
  }
} // namespace solver::fibers
