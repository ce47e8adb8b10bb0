// Every module's parameters of a heartloop scene, declared into one
// ParameterHandler (deal.II step-44's AllParameters).
#pragma once

#include "app/ep_parameters.h"
#include "app/mechanics_run_parameters.h"
#include "solver/activation/activation_parameters.h"
#include "solver/activation/calcium_transient.h"
#include "solver/circulation/circulation_parameters.h"
#include "solver/core/scene.h"
#include "solver/core/time_parameters.h"
#include "solver/coupling/coupling_parameters.h"
#include "solver/ep/monodomain_parameters.h"
#include "solver/fibers/fiber_parameters.h"
#include "solver/geometry/biventricle_parameters.h"
#include "solver/mechanics/mechanics_parameters.h"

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

  struct HeartloopParameters
  {
    solver::core::TimeParameters               time;
    solver::circulation::CirculationParameters circulation;
    PlotParameters                             plots;
    solver::geometry::BiventricleParameters    geometry;
    solver::fibers::FiberParameters            fibers;
    solver::ep::MonodomainParameters           electrophysiology;
    EpRunParameters                            ep_run;
    solver::mechanics::MechanicsParameters     mechanics;
    solver::activation::ActivationParameters   activation;
    solver::activation::CalciumTransient       calcium_transient;
    MechanicsRunParameters                     mechanics_run;
    solver::coupling::CouplingParameters       coupling;

    static void
    declare(dealii::ParameterHandler &prm);

    /// Parses all modules through the scene, so that errors are located.
    void
    parse(const solver::core::Scene &scene);
  };
} // namespace app
