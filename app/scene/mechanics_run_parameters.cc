#include "app/scene/mechanics_run_parameters.h"

#include "solver/core/input_error.h"

#include <string>

namespace app
{
  void
  MechanicsRunParameters::declare(dealii::ParameterHandler &prm)
  {
    using namespace dealii::Patterns;
    prm.enter_subsection("mechanics run");
    prm.declare_entry("mode",
                      "inflation",
                      Selection("inflation|contraction"),
                      "inflation: quasi-static ramp of the LV and RV pressures "
                      "(the EDPVR); contraction: the same inflation, then one "
                      "twitch driven by the prescribed calcium transient at "
                      "fixed cavity pressures");
    prm.declare_entry("lv pressure",
                      "15",
                      Double(),
                      "[mmHg] LV pressure at the end of the ramp (and during "
                      "the twitch)");
    prm.declare_entry("rv pressure",
                      "5",
                      Double(),
                      "[mmHg] RV pressure at the end of the ramp (and during "
                      "the twitch)");
    prm.declare_entry("load steps",
                      "10",
                      Integer(),
                      "pressure increments of the ramp (points of the EDPVR)");
    prm.declare_entry("duration", "0.5", Double(), "[s] length of the twitch");
    prm.declare_entry("time step",
                      "0.001",
                      Double(),
                      "[s] Delta t of the activation and the mechanics");
    prm.declare_entry("output interval",
                      "0.02",
                      Double(),
                      "[s] between saved twitch states (VTU, PNG)");
    prm.declare_entry("frames",
                      "true",
                      Bool(),
                      "PNG frames of displacement and S_ff, S_ss, S_nn");
    prm.leave_subsection();
  }

  void
  MechanicsRunParameters::parse(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("mechanics run");
    mode = prm.get("mode") == "inflation" ? Mode::inflation : Mode::contraction;
    lv_pressure     = prm.get_double("lv pressure");
    rv_pressure     = prm.get_double("rv pressure");
    const long n    = prm.get_integer("load steps");
    duration        = prm.get_double("duration");
    time_step       = prm.get_double("time step");
    output_interval = prm.get_double("output interval");
    frames          = prm.get_bool("frames");
    prm.leave_subsection();
    using solver::core::InputError;
    if (lv_pressure < 0)
      throw InputError("mechanics run/lv pressure", "must be >= 0");
    if (rv_pressure < 0)
      throw InputError("mechanics run/rv pressure", "must be >= 0");
    if (n < 1)
      throw InputError("mechanics run/load steps", "must be at least 1");
    load_steps = static_cast<unsigned>(n);
    if (!(duration > 0))
      throw InputError("mechanics run/duration", "must be positive");
    if (!(time_step > 0))
      throw InputError("mechanics run/time step", "must be positive");
    if (output_interval < time_step * (1 - 1e-9))
      throw InputError("mechanics run/output interval",
                       "must be at least the time step");
  }
} // namespace app
