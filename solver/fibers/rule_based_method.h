// The interface of the Laplace-Dirichlet rule-based methods (paper Sec. 2.1;
// Piersanti et al. 2021, CMAME): which potentials a method needs and the
// local frame it builds from them at one node; a factory keyed by the scene
// label.
#pragma once

#include "solver/fibers/fiber_parameters.h"
#include "solver/fibers/frame_rotation.h"

#include <deal.II/base/tensor.h>

#include <algorithm>

#include <memory>
#include <string_view>
#include <vector>

namespace solver::fibers
{
  /**
   * The Laplace potentials (paper eq. (1)); boundary values as in Bayer et
   * al. 2012, Doste et al. 2019 and Rossi et al. 2014 (docs/fibers.md), base
   * with natural conditions unless stated.
   */
  enum class Potential
  {
    phi_epi,     ///< 1 on Gamma_epi, 0 on Gamma_endo^LV and Gamma_endo^RV
    phi_lv,      ///< 1 on Gamma_endo^LV, 0 on Gamma_endo^RV and Gamma_epi
    phi_rv,      ///< 1 on Gamma_endo^RV, 0 on Gamma_endo^LV and Gamma_epi
    xi,          ///< 1 on Gamma_endo^LV, -2 on Gamma_endo^RV, 0 on Gamma_epi
    psi,         ///< 1 on Gamma_base, 0 at the apex vertex
    psi_lv_base, ///< 1 on the LV part of Gamma_base (xi > 0), 0 at the apex
    psi_rv_base, ///< 1 on the RV part of Gamma_base (xi <= 0), 0 at the apex
    xi_hat       ///< 1 on Gamma_endo^LV, 0 on Gamma_endo^RV, no flux elsewhere
  };

  /// Name of a potential, as in LaplaceStatistics and docs.
  std::string_view
  potential_name(Potential potential);

  /**
   * The potentials at one node: Laplace nodal values and lumped-L2-projected
   * gradients (LaplaceSolver::project_to_nodes). Only those of
   * RuleBasedMethod::required_potentials() are filled.
   */
  struct NodalPotentials
  {
    double               phi_epi = 0, phi_lv = 0, phi_rv = 0, xi = 0;
    dealii::Tensor<1, 3> grad_phi_epi, grad_phi_lv, grad_phi_rv, grad_xi;
    dealii::Tensor<1, 3> grad_psi, grad_psi_lv_base, grad_psi_rv_base;

    /// Lumped projection of xi, the nodal mean of xi over the node's cells:
    /// equal to xi up to O(h^2) inside the wall, and of the sign of the
    /// adjacent wall on the epicardium, where xi = 0.
    double xi_average = 0;

    /// The node lies in the LV (xi > 0, paper Sec. 2.1: "positive values of
    /// xi identify the LV"), decided by xi_average so that epicardial nodes
    /// are labelled too.
    bool
    in_lv() const
    {
      return xi_average >= 0;
    }

    /// The transmural distance within the node's ventricle from xi: 1 - xi
    /// in the LV, 1 + xi / 2 in the RV, in [0, 1]: 0 on its endocardium, 1
    /// on the epicardium and on the septal surface xi = 0 where the two
    /// ventricles meet (D-RBM's d; also the fast layer's phi_fast).
    double
    ventricular_transmural_distance() const
    {
      return std::clamp(in_lv() ? 1 - xi : 1 + xi / 2, 0.0, 1.0);
    }
  };

  /**
   * A rule-based method: builds at each node the frame [f0, ., s0] (column 0
   * the fiber, column 2 the sheet; see fiber_field.h) from the potentials.
   */
  class RuleBasedMethod
  {
  public:
    virtual ~RuleBasedMethod() = default;

    /// The potentials frame() reads, besides phi_epi, psi and xi, which the
    /// generator always solves for the outputs.
    virtual std::vector<Potential>
    required_potentials() const = 0;

    /// The rotated frame: column 0 is f0, column 2 is s0.
    virtual Frame
    frame(const NodalPotentials &potentials) const = 0;

    /// The transmural coordinate d in [0, 1] (0 endocardium, 1 epicardium)
    /// the angles are interpolated with; FiberField::phi.
    virtual double
    transmural_coordinate(const NodalPotentials &potentials) const = 0;

    /// The method selected by @p parameters.method.
    static std::unique_ptr<RuleBasedMethod>
    create(const FiberParameters &parameters);
  };

  /// \f$\theta(d)=\theta_{endo}(1-d)+\theta_{epi}d\f$ in radians from
  /// degrees (paper Sec. 2.1 with d measured from the endocardium).
  double
  interpolate_angle(double endo_degrees, double epi_degrees, double d);
} // namespace solver::fibers
