// The RDQ18-ANN states at many points (quadrature points of the mechanics
// mesh), their steady-state initialization, the forward Euler step and the
// active tension of the paper (Sec. 2.2.2).
#pragma once

#include "solver/activation/activation_parameters.h"
#include "solver/activation/rdq18_ann.h"

#include <vector>

namespace solver::activation
{
  /**
   * The activation problem (Piersanti et al., CMAME 2022, eq. (Act) and
   * Sec. 2.2.2) at @p n_points points: the states \f$\mathbf s_i\f$ of
   * Rdq18Ann stored as a structure of arrays, advanced explicitly,
   * \f[
   *   \mathbf s_i^{n+1} = \mathbf s_i^n
   *     + \Delta t\, \mathbf f(\mathbf s_i^n, Ca_i^n, SL_i^n),
   * \f]
   * as the paper does (Sec. 2.3: the activation is advanced with an explicit
   * method inside the BDF1 scheme). The active tension is
   * \f[
   *   T_a = T_a^{max}\, P\, [\hat\xi + C_{lrv} (1 - \hat\xi)],
   *   \qquad SL = SL_0 \sqrt{I_{4f}}.
   * \f]
   */
  class ActiveForceModel
  {
  public:
    /**
     * @param[in] network the RDQ18-ANN weights (copied)
     * @param[in] parameters T_a^max, C_lrv, SL_0 (copied)
     * @param[in] n_points the number of points; the states start at
     * Rdq18Ann::initial_state() until initialize() is called
     */
    ActiveForceModel(const Rdq18Ann             &network,
                     const ActivationParameters &parameters,
                     unsigned                    n_points);

    /**
     * Sets every point to the steady state at constant @p calcium [uM] and
     * @p sarcomere_length [um], as the paper initializes the activation:
     * see steady_state().
     */
    void
    initialize(double calcium, double sarcomere_length);

    /**
     * The equilibrium of \f$\dot{\mathbf s} = \mathbf f(\mathbf s, Ca,
     * SL)\f$ reached by forward Euler with \f$\Delta t\f$ = 1 ms (the
     * reference step of CMAME 2020) from Rdq18Ann::initial_state(), until
     * \f$\|\mathbf f\|_2 < 10^{-12}\f$ 1/s. A forward Euler fixed point is an
     * exact zero of \f$\mathbf f\f$.
     *
     * @throws std::runtime_error if 1000 s of model time do not reach it.
     */
    static Rdq18Ann::State
    steady_state(const Rdq18Ann &network,
                 double          calcium,
                 double          sarcomere_length);

    /**
     * One forward Euler step of every point.
     *
     * @param[in] dt the time step [s]
     * @param[in] calcium \f$Ca_i^n\f$ [uM], one per point
     * @param[in] sarcomere_length \f$SL_i^n\f$ [um], one per point
     */
    void
    advance(double                     dt,
            const std::vector<double> &calcium,
            const std::vector<double> &sarcomere_length);

    unsigned
    n_points() const
    {
      return static_cast<unsigned>(s1_.size());
    }

    /// \f$P_i = s_{1,i}\f$ [-].
    double
    permissivity(const unsigned i) const
    {
      return s1_[i];
    }

    /**
     * \f$T_a = T_a^{max} P_i [\hat\xi + C_{lrv}(1 - \hat\xi)]\f$ [Pa]
     * (paper Sec. 2.2.2).
     *
     * @param[in] i the point
     * @param[in] xi_hat \f$\hat\xi \in [0, 1]\f$, the normalized
     * inter-ventricular distance (1: LV, 0: RV)
     */
    double
    active_tension(unsigned i, double xi_hat) const;

    /// \f$SL = SL_0 \sqrt{I_{4f}}\f$ [um], with \f$I_{4f} = F f_0 \cdot F
    /// f_0\f$ [-] (paper Sec. 2.2.2).
    double
    sarcomere_length(double I4f) const;

    /// The values of state component @p component (0: s_1, 1: s_2) at all
    /// points, for checkpoints.
    const std::vector<double> &
    state(unsigned component) const;

    /// Restores component @p component from a checkpoint; @p values must
    /// have n_points() entries.
    void
    set_state(unsigned component, const std::vector<double> &values);

  private:
    Rdq18Ann            network_;
    double              maximum_tension_;
    double              contractility_ratio_;
    double              reference_sarcomere_length_;
    std::vector<double> s1_;
    std::vector<double> s2_;
  };
} // namespace solver::activation
