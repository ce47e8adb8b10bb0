// Every subsection of a heartloop scene: the model's (ModelParameters)
// and the commands' own (plots, mechanics run).
#pragma once

#include "app/scene/mechanics_run_parameters.h"
#include "solver/core/scene.h"
#include "solver/coupling/model_parameters.h"

#include <deal.II/base/parameter_handler.h>

namespace app
{
  /// Subsection "plots": size and style of the PV-loop and trace plots.
  struct PlotParameters
  {
    enum class TimeWindow
    {
      last_beat,
      all_beats
    };

    bool       enabled;
    unsigned   width;     ///< [px]
    unsigned   height;    ///< [px]
    float      font_size; ///< [px]
    TimeWindow time_window;

    static void
    declare(dealii::ParameterHandler &prm);

    void
    parse(dealii::ParameterHandler &prm);
  };

  /// A scene: the model's parameters and those of the commands' outputs.
  struct HeartloopParameters : solver::coupling::ModelParameters
  {
    PlotParameters         plots;
    MechanicsRunParameters mechanics_run;

    /// Every subsection, in the order `heartloop params` prints them.
    static void
    declare(dealii::ParameterHandler &prm);

    /// Parses all subsections through the scene, so that errors are located.
    void
    parse(const solver::core::Scene &scene);
  };
} // namespace app
