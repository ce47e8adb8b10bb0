// The closed-loop 0D circulation: right-hand side, RK4 step, invariants
// (Piersanti et al. 2022, Sec. 2.2.4; Regazzoni et al. 2022, J Comput Phys;
// docs/circulation.md).
#pragma once

#include "solver/circulation/chamber_elastance.h"
#include "solver/circulation/circulation_parameters.h"
#include "solver/circulation/circulation_state.h"
#include "solver/circulation/valve.h"
#include "solver/circulation/ventricle_model.h"

namespace solver::circulation
{
  /// Pressures of the four chambers [mmHg].
  struct ChamberPressures
  {
    double p_LA, p_LV, p_RA, p_RV;
  };

  /// Flows through the four valves [mL/s], positive forward.
  struct ValveFlows
  {
    double Q_MV, Q_AV, Q_TV, Q_PV;
  };

  /**
   * The 12-ODE closed-loop circulation \f$ \dot c = D(t, c) \f$:
   * \f[
   * \begin{aligned}
   *  \dot V_{LA} &= Q^{PUL}_{VEN} - Q_{MV}, &
   *  \dot V_{LV} &= Q_{MV} - Q_{AV}, \\
   *  \dot V_{RA} &= Q^{SYS}_{VEN} - Q_{TV}, &
   *  \dot V_{RV} &= Q_{TV} - Q_{PV}, \\
   *  C^{SYS}_{AR}\dot p^{SYS}_{AR} &= Q_{AV} - Q^{SYS}_{AR}, &
   *  C^{SYS}_{VEN}\dot p^{SYS}_{VEN} &= Q^{SYS}_{AR} - Q^{SYS}_{VEN}, \\
   *  C^{PUL}_{AR}\dot p^{PUL}_{AR} &= Q_{PV} - Q^{PUL}_{AR}, &
   *  C^{PUL}_{VEN}\dot p^{PUL}_{VEN} &= Q^{PUL}_{AR} - Q^{PUL}_{VEN}, \\
   *  L^{SYS}_{AR}\dot Q^{SYS}_{AR} &= -R^{SYS}_{AR}Q^{SYS}_{AR}
   *      - (p^{SYS}_{VEN} - p^{SYS}_{AR}), &
   *  L^{SYS}_{VEN}\dot Q^{SYS}_{VEN} &= -R^{SYS}_{VEN}Q^{SYS}_{VEN}
   *      - (p_{RA} - p^{SYS}_{VEN}), \\
   *  L^{PUL}_{AR}\dot Q^{PUL}_{AR} &= -R^{PUL}_{AR}Q^{PUL}_{AR}
   *      - (p^{PUL}_{VEN} - p^{PUL}_{AR}), &
   *  L^{PUL}_{VEN}\dot Q^{PUL}_{VEN} &= -R^{PUL}_{VEN}Q^{PUL}_{VEN}
   *      - (p_{LA} - p^{PUL}_{VEN}),
   * \end{aligned}
   * \f]
   * atria as time-varying elastances, valves as non-ideal diodes and the
   * ventricular pressures from two VentricleModel objects.
   */
  class ClosedLoopCirculation
  {
  public:
    /// @param[in] left_ventricle, right_ventricle Not owned; must outlive
    ///   this object.
    /// @param[in] heartbeat_period T_hb [s]
    ClosedLoopCirculation(const CirculationParameters &parameters,
                          double                       heartbeat_period,
                          const VentricleModel        &left_ventricle,
                          const VentricleModel        &right_ventricle);

    ChamberPressures
    chamber_pressures(double t, const CirculationState &c) const;

    ValveFlows
    valve_flows(const ChamberPressures &p, const CirculationState &c) const;

    /// The right-hand side D(t, c).
    CirculationState
    rate(double t, const CirculationState &c) const;

    /// One classical fourth-order Runge-Kutta step of size @p dt [s] from
    /// time @p t (the paper's scheme for the circulation, Sec. 3.1).
    void
    advance(double t, double dt, CirculationState &c) const;

    /**
     * Total stressed blood volume [mL], conserved by the ODEs:
     * \f$ V_{LA}+V_{LV}+V_{RA}+V_{RV}+C^{SYS}_{AR}p^{SYS}_{AR}
     * +C^{SYS}_{VEN}p^{SYS}_{VEN}+C^{PUL}_{AR}p^{PUL}_{AR}
     * +C^{PUL}_{VEN}p^{PUL}_{VEN} \f$.
     */
    double
    total_blood_volume(const CirculationState &c) const;

  private:
    CirculationParameters parameters_;
    ChamberElastance      left_atrium_;
    ChamberElastance      right_atrium_;
    const VentricleModel &left_ventricle_;
    const VentricleModel &right_ventricle_;
    Valve                 valve_;
  };
} // namespace solver::circulation
