// A prescribed intracellular calcium transient, a difference of two
// exponentials scaled so that its peak is c_max; drives the activation
// without the ionic model (tests, mechanics-only scenes).
#pragma once

#include <deal.II/base/parameter_handler.h>

namespace solver::activation
{
  /**
   * \f[
   *   Ca(t) = \begin{cases} c_0 & t < t_0 \\
   *     c_0 + \dfrac{c_{max} - c_0}{\beta}
   *       \left(e^{-(t-t_0)/\tau_1} - e^{-(t-t_0)/\tau_2}\right) & t \ge t_0
   *   \end{cases}
   * \f]
   * the demo transient of the RDQ18 reference code (GitHub
   * FrancescoRegazzoni/cardiac-activation-ann).
   * \f$\beta\f$ is the value of \f$e^{-t/\tau_1} - e^{-t/\tau_2}\f$ at its
   * only extremum \f$t^* = \frac{\tau_1\tau_2}{\tau_2-\tau_1}
   * \ln(\tau_2/\tau_1)\f$, so the peak is exactly \f$c_{max}\f$ at \f$t_0 +
   * t^*\f$. With \f$\tau_1 < \tau_2\f$ (rise time \f$\tau_1\f$, decay
   * \f$\tau_2\f$) the difference and \f$\beta\f$ are both negative, with
   * \f$\tau_1 > \tau_2\f$ both positive: the ratio is positive either way
   * and the transient rises from \f$c_0\f$. \f$\tau_1 \ne \tau_2\f$ is
   * required.
   */
  struct CalciumTransient
  {
    double c0   = 0.1;  ///< resting calcium [uM]
    double cmax = 1.1;  ///< peak calcium [uM]
    double tau1 = 0.02; ///< first time constant [s]
    double tau2 = 0.05; ///< second time constant [s]
    double t0   = 0.01; ///< onset [s]

    /// \f$Ca(t)\f$ [uM] at time @p t [s].
    double
    operator()(double t) const;

    /// \f$t^*\f$, the peak's delay after \f$t_0\f$ [s].
    double
    peak_delay() const;

    /// Subsection "calcium transient" with the entries c0, cmax, tau1, tau2
    /// and t0; the defaults are the ones above.
    static void
    declare(dealii::ParameterHandler &prm);

    /// Throws core::InputError naming the entry ("calcium transient/tau2")
    /// for a negative c0, cmax below c0, a non-positive time constant or
    /// tau1 = tau2.
    void
    parse(dealii::ParameterHandler &prm);
  };
} // namespace solver::activation
