// Scene parameters of the fiber generation, subsection "fibers": the
// rule-based method and its helix and sheetlet angles (paper Sec. 2.1, 4.2).
#pragma once

#include <deal.II/base/parameter_handler.h>

#include <string>
#include <string_view>

namespace solver::fibers
{
  /// The Laplace-Dirichlet rule-based methods of paper Sec. 2.1
  /// (Piersanti et al. 2021, CMAME; docs/fibers.md).
  enum class Method
  {
    rrbm, ///< Rossi et al. 2014: one transmural field, linear angles
    brbm, ///< Bayer et al. 2012: per-ventricle fields blended with bislerp
    drbm  ///< Doste et al. 2019 as in Piersanti 2021: xi-based, linear angles
  };

  /// The scene label of @p method: "rrbm", "brbm" or "drbm".
  std::string_view
  method_name(Method method);

  /// The method labelled @p name; throws core::InputError naming the entry
  /// "fibers/method" for an unknown label.
  Method
  method_from_name(const std::string &name);

  /// Helix angle alpha and sheetlet angle beta of one ventricle on its
  /// epicardium and endocardium, in degrees; paper Sec. 2.1:
  /// \f$\theta(d)=\theta_{epi}(1-d)+\theta_{endo}d\f$.
  struct VentricleAngles
  {
    double alpha_epi;  ///< [deg]
    double alpha_endo; ///< [deg]
    double beta_epi;   ///< [deg]
    double beta_endo;  ///< [deg]
  };

  struct FiberParameters
  {
    Method method;
    VentricleAngles
      lv; ///< defaults: paper Sec. 4.2, alpha -60/+60, beta +20/-20
    VentricleAngles rv; ///< defaults: paper Sec. 4.2, alpha -25/+90, beta +20/0
    double          solver_tolerance; ///< CG relative residual [-]
    unsigned        max_iterations;   ///< CG iteration limit [-]

    static void
    declare(dealii::ParameterHandler &prm);

    /// Throws core::InputError for an unknown method.
    void
    parse(dealii::ParameterHandler &prm);
  };
} // namespace solver::fibers
