// Meshes -> Omega_0 -> fibers -> Electromechanics -> inflation.
#include "solver/coupling/coupled_model.h"

#include "solver/activation/active_force_model.h"
#include "solver/core/input_error.h"
#include "solver/core/memory.h"
#include "solver/core/units.h"
#include "solver/fibers/fiber_generator.h"
#include "solver/geometry/biventricle_mesh.h"
#include "solver/geometry/boundary_ids.h"
#include "solver/geometry/cavity_volume.h"

#include <chrono>
#include <set>

namespace solver::coupling
{
  namespace
  {
    using geometry::CavityVolume;
    namespace id = geometry::boundary_id;
  } // namespace

  CoupledModel::CoupledModel(const ModelParameters &parameters,
                             const MPI_Comm         comm)
      : parameters_(parameters)
      , mechanics_mesh_(comm)
      , ep_mesh_(comm)
  {
    geometry::BiventricleMesh(parameters.geometry).create(mechanics_mesh_);
    if (parameters.coupling.ep_refinements > 0)
      geometry::BiventricleMesh(parameters.geometry).create(ep_mesh_);
    core::log_memory("meshes", comm);
    network_ = activation::Rdq18Ann::load(parameters.activation.weights_folder);
    if (parameters.coupling.reference_configuration.recover &&
        mechanics_mesh_.n_global_levels() > 1)
      throw core::InputError(
        "coupling/reference configuration/recover",
        "needs geometry/global refinements = 0 (Omega_0 moves the "
        "vertices of the coarse mesh); refine with coupling/ep "
        "refinements or a smaller geometry/mesh size");
  }

  CoupledModel::~CoupledModel() = default;

  std::pair<double, double>
  CoupledModel::residual_tension() const
  {
    const double calcium =
      cells_ ? core::micromolar_per_millimolar * (*cells_)[ep::Ttp06State::Ca_i]
             : parameters_.activation.initial_calcium;
    const double resting_permissivity = activation::Rdq18Ann::permissivity(
      activation::ActiveForceModel::steady_state(*network_, calcium, 2.2));
    return {parameters_.coupling.reference_configuration.residual_tension *
              resting_permissivity,
            resting_permissivity};
  }

  ReferenceRecovery
  CoupledModel::recover_reference_configuration()
  {
    const auto &reference       = parameters_.coupling.reference_configuration;
    const auto [scale, resting] = residual_tension();
    const double ratio          = reference.residual_contractility_ratio;
    // T~_a [xi_hat + C_r (1 - xi_hat)] (paper Sec. 2.2.3).
    const auto tension = [scale = scale, ratio](const double xi_hat) {
      return scale * (xi_hat + ratio * (1 - xi_hat));
    };
    // The LV cavity of the mesh as it is now (its lid follows the base).
    const auto lv_volume = [this]() {
      const std::set<dealii::types::boundary_id> lv{id::lv_endocardium};
      return CavityVolume(
               lv, CavityVolume::lid_from_base(mechanics_mesh_, lv, id::base))
        .reference(mechanics_mesh_);
    };
    ReferenceRecovery result;
    result.resting_permissivity = resting;
    result.residual_tension     = scale;
    result.imaged_lv_volume     = lv_volume();
    const auto started          = std::chrono::steady_clock::now();
    result.iterations           = ReferenceConfiguration(reference,
                                               parameters_.mechanics,
                                               parameters_.fibers,
                                               tension)
                          .recover(mechanics_mesh_);
    result.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started)
        .count();
    result.reference_lv_volume = lv_volume();
    if (parameters_.coupling.ep_refinements > 0)
      ReferenceConfiguration::move_vertices(ep_mesh_,
                                            mechanics_mesh_.get_vertices());
    return result;
  }

  void
  CoupledModel::move_to_reference(const std::vector<dealii::Point<3>> &vertices)
  {
    ReferenceConfiguration::move_vertices(mechanics_mesh_, vertices);
    if (parameters_.coupling.ep_refinements > 0)
      ReferenceConfiguration::move_vertices(ep_mesh_, vertices);
  }

  void
  CoupledModel::refine_and_generate_fibers()
  {
    const ModelParameters &p    = parameters_;
    const MPI_Comm         comm = mechanics_mesh_.get_communicator();
    core::log_memory("before the EP mesh is refined", comm);
    if (p.coupling.ep_refinements > 0)
      ep_mesh_.refine_global(p.coupling.ep_refinements);
    core::log_memory("EP mesh refined", comm);
    fibers_.emplace(
      fibers::FiberGenerator(mechanics_mesh_, p.fibers).generate());
    if (p.coupling.ep_refinements > 0)
      fine_fibers_.emplace(
        fibers::FiberGenerator(ep_mesh_, p.fibers).generate());
    core::log_memory("fibers on both meshes", comm);
    electrophysiology_ = p.electrophysiology;
    calibration_.reset();
    const ep::ConductionVelocityParameters &cv =
      p.electrophysiology.conduction_velocity;
    if (cv.calibrate)
      {
        calibration_ =
          ep::calibrate_conductivities(p.electrophysiology,
                                       cv.element_size > 0
                                         ? cv.element_size
                                         : ep::mean_edge_length(ep_mesh()),
                                       p.ep_run.cell_cache_folder,
                                       comm);
        electrophysiology_.myocardium = calibration_->myocardium;
        electrophysiology_.fast_layer = calibration_->fast_layer;
      }
    const std::set<dealii::types::boundary_id> lv{id::lv_endocardium};
    const std::set<dealii::types::boundary_id> rv{id::rv_endocardium_free_wall,
                                                  id::rv_endocardium_septum};
    setup_ = std::make_unique<ElectromechanicsSetup>(ElectromechanicsSetup{
      electrophysiology_,
      p.mechanics,
      p.activation,
      *network_,
      p.circulation,
      p.coupling,
      p.time.heartbeat_period,
      *fibers_,
      fine_fibers_ ? *fine_fibers_ : *fibers_,
      CavityVolume(lv,
                   CavityVolume::lid_or_from_base(
                     p.geometry.lv_lid, mechanics_mesh_, lv, id::base)),
      CavityVolume(rv,
                   CavityVolume::lid_or_from_base(
                     p.geometry.rv_lid, mechanics_mesh_, rv, id::base)),
      cells_});
  }

  Electromechanics &
  CoupledModel::start(const circulation::CirculationState &state)
  {
    model_.reset();
    model_ = std::make_unique<Electromechanics>(*setup_, state);
    core::log_memory("Electromechanics built",
                     mechanics_mesh_.get_communicator());
    return *model_;
  }

  Inflation
  CoupledModel::inflate()
  {
    Inflation inflation;
    inflation.steps = model_->inflate_to_end_diastole();
    for (const auto &step : inflation.steps)
      for (unsigned k = 0; k < 2; ++k)
        inflation.edpvr[k].push_back(
          {0,
           core::millilitre_per_cubic_metre * step.volumes[k],
           step.pressures[k] / core::pascal_per_mmhg});
    return inflation;
  }
} // namespace solver::coupling
