// Declaration and parsing of the model's subsections.
#include "solver/coupling/model_parameters.h"

namespace solver::coupling
{
  void
  ModelParameters::declare(dealii::ParameterHandler &prm)
  {
    core::TimeParameters::declare(prm);
    circulation::CirculationParameters::declare(prm);
    geometry::BiventricleParameters::declare(prm);
    fibers::FiberParameters::declare(prm);
    ep::MonodomainParameters::declare(prm);
    ep::EpRunParameters::declare(prm);
    mechanics::MechanicsParameters::declare(prm);
    activation::ActivationParameters::declare(prm);
    activation::CalciumTransient::declare(prm);
    CouplingParameters::declare(prm);
  }

  void
  ModelParameters::parse(const core::Scene &scene)
  {
    const auto parse = [&scene](auto &subsection) {
      scene.parse([&subsection](dealii::ParameterHandler &prm) {
        subsection.parse(prm);
      });
    };
    parse(time);
    parse(circulation);
    parse(geometry);
    parse(fibers);
    parse(electrophysiology);
    parse(ep_run);
    parse(mechanics);
    parse(activation);
    parse(calcium_transient);
    parse(coupling);
  }
} // namespace solver::coupling
