// Scene parameters of the closed-loop circulation, subsection "circulation".
#pragma once

#include "solver/circulation/chamber_elastance.h"
#include "solver/circulation/circulation_state.h"
#include "solver/circulation/valve.h"

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace solver::circulation
{
  /// Resistance, capacitance and inductance of one RLC compartment.
  struct CompartmentParameters
  {
    double resistance;  ///< R [mmHg s/mL]
    double capacitance; ///< C [mL/mmHg]
    double inductance;  ///< L [mmHg s^2/mL]
  };

  /**
   * Parameters of the closed-loop circulation. The defaults are the paper's
   * Table A.2 (Piersanti et al. 2022); the 0D ventricles, which the paper
   * replaces by the 3D model, default to the parameter table of Regazzoni
   * et al. 2022, J Comput Phys.
   */
  struct CirculationParameters
  {
    ChamberParameters left_atrium;
    ChamberParameters right_atrium;
    ChamberParameters left_ventricle;  ///< used by the 0D ventricle only
    ChamberParameters right_ventricle; ///< used by the 0D ventricle only

    CompartmentParameters systemic_arterial;
    CompartmentParameters systemic_venous;
    CompartmentParameters pulmonary_arterial;
    CompartmentParameters pulmonary_venous;

    ValveParameters valves;

    /// Initial state from the scene entries, replaced by the content of
    /// initial_state_file when that is not empty.
    CirculationState initial_state;
    std::string      initial_state_file;
    /// Replace the initial state by the start of a beat of the 0D model's
    /// own limit cycle (settle_circulation() in limit_cycle.h).
    bool start_at_limit_cycle = false;

    static void
    declare(dealii::ParameterHandler &prm);

    /// Reads the subsection; throws core::InputError on inconsistent values.
    void
    parse(dealii::ParameterHandler &prm);
  };
} // namespace solver::circulation
