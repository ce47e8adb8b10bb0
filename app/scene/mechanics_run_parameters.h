// Subsection "mechanics run": what `heartloop mechanics` simulates and
// writes, besides the model entries of "mechanics", "activation" and
// "calcium transient".
#pragma once

#include <deal.II/base/parameter_handler.h>

namespace app
{
  struct MechanicsRunParameters
  {
    enum class Mode
    {
      inflation,  ///< quasi-static ramp of both cavity pressures (EDPVR)
      contraction ///< inflation, then one prescribed-calcium twitch at
                  ///< fixed cavity pressures
    };
    Mode     mode;
    double   lv_pressure;     ///< [mmHg] end of the ramp / during the twitch
    double   rv_pressure;     ///< [mmHg]
    unsigned load_steps;      ///< pressure increments of the ramp
    double   duration;        ///< [s] of the twitch
    double   time_step;       ///< [s] Delta t of activation and mechanics
    double   output_interval; ///< [s] between saved twitch states
    bool     frames;          ///< PNG frames of every saved state

    static void
    declare(dealii::ParameterHandler &prm);
    /// Throws core::InputError naming the entry for a negative pressure,
    /// no load steps, a non-positive duration or time step, or an output
    /// interval shorter than the time step.
    void
    parse(dealii::ParameterHandler &prm);
  };
} // namespace app
