// The parameters of the 3D-0D model, every physics module's subsection of a
// scene (deal.II step-44's AllParameters): what a CoupledModel needs.
#pragma once

#include "solver/activation/activation_parameters.h"
#include "solver/activation/calcium_transient.h"
#include "solver/circulation/circulation_parameters.h"
#include "solver/core/scene.h"
#include "solver/core/time_parameters.h"
#include "solver/coupling/coupling_parameters.h"
#include "solver/ep/ep_run_parameters.h"
#include "solver/ep/monodomain_parameters.h"
#include "solver/fibers/fiber_parameters.h"
#include "solver/geometry/biventricle_parameters.h"
#include "solver/mechanics/mechanics_parameters.h"

#include <deal.II/base/parameter_handler.h>

namespace solver::coupling
{
  struct ModelParameters
  {
    core::TimeParameters               time;
    circulation::CirculationParameters circulation;
    geometry::BiventricleParameters    geometry;
    fibers::FiberParameters            fibers;
    ep::MonodomainParameters           electrophysiology;
    ep::EpRunParameters                ep_run; ///< prepacing of the cells
    mechanics::MechanicsParameters     mechanics;
    activation::ActivationParameters   activation;
    activation::CalciumTransient       calcium_transient;
    CouplingParameters                 coupling;

    static void
    declare(dealii::ParameterHandler &prm);

    /// Parses all modules through the scene, so that errors are located.
    void
    parse(const core::Scene &scene);
  };
} // namespace solver::coupling
