// The SIS time loop of the 3D-0D model.
#include "solver/coupling/electromechanics.h"

#include "solver/core/memory.h"
#include "solver/core/units.h"
#include "solver/io/binary_archive.h"
#include "solver/numerics/load_continuation.h"

#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace solver::coupling
{
  namespace
  {
    constexpr double mmHg       = core::pascal_per_mmhg;
    constexpr double millilitre = core::cubic_metre_per_millilitre;
    /// Above this end-diastolic pressure an inflation target is declared
    /// unreachable [mmHg].
    constexpr double max_diastolic_pressure_mmHg = 50;
  } // namespace

  Electromechanics::Electromechanics(
    const ElectromechanicsSetup         &setup,
    const circulation::CirculationState &initial)
      : coupling_(setup.coupling)
      , time_step_(setup.coupling.time_step(setup.electrophysiology.time_step))
      , reference_sl_(setup.activation.reference_sarcomere_length)
      , state_(initial)
  {
    const auto &mechanics_tria =
      dynamic_cast<const dealii::parallel::distributed::Triangulation<3> &>(
        setup.mechanics_fibers.dof_handler->get_triangulation());
    mechanics_ = std::make_unique<mechanics::MechanicsSolver>(
      setup.mechanics,
      mechanics_tria,
      mechanics::MechanicsBoundaries::biventricle());
    mechanics_->set_material_frames(setup.mechanics_fibers);
    core::log_memory("  mechanics solver", communicator());

    // Every heartbeat is paced (the stimuli repeat with T_hb).
    ep::MonodomainParameters ep_parameters = setup.electrophysiology;
    ep_parameters.pacing_period =
      core::millisecond_per_second * setup.heartbeat_period;
    ep_ =
      std::make_unique<ep::MonodomainSolver>(ep_parameters, setup.ep_fibers);
    if (setup.cell_state)
      ep_->set_cell_state(*setup.cell_state);
    core::log_memory("  monodomain solver", communicator());

    const unsigned n_points = mechanics_->n_quadrature_points();
    force_ = std::make_unique<activation::ActiveForceModel>(setup.network,
                                                            setup.activation,
                                                            n_points);
    // Paper Sec. 3.3: the force model at steady state for the resting
    // calcium and SL = 2.2 um.
    calcium_transfer_ =
      std::make_unique<PointTransfer>(ep_->dof_handler(),
                                      mechanics_->quadrature_points());
    calcium_       = calcium_transfer_->values(ep_->calcium());
    double resting = 0;
    for (double &c : calcium_)
      resting += (c *= core::micromolar_per_millimolar);
    resting =
      dealii::Utilities::MPI::sum(resting, communicator()) /
      std::max(1.0,
               dealii::Utilities::MPI::sum(double(n_points), communicator()));
    force_->initialize(resting > 0 ? resting : setup.activation.initial_calcium,
                       2.2);
    sl_.assign(n_points, 2.2);
    core::log_memory("  active force and calcium transfer", communicator());

    constrained_ = std::make_unique<VolumeConstrainedMechanics>(
      *mechanics_,
      std::array<std::optional<geometry::CavityVolume>, 2>{
        {setup.lv_cavity, setup.rv_cavity}},
      setup.coupling.saddle_point);
    circulation_ = std::make_unique<circulation::ClosedLoopCirculation>(
      setup.circulation, setup.heartbeat_period, lv_, rv_);
    core::log_memory("  volume constraints and circulation", communicator());
    if (coupling_.mechano_electric_feedback)
      deformation_ =
        std::make_unique<DeformationRecovery>(mechanics_->dof_handler(),
                                              mechanics_->mapping(),
                                              ep_->dof_handler());
  }

  Electromechanics::~Electromechanics() = default;

  namespace
  {
    /// The inflation passed max_diastolic_pressure_mmHg.
    struct OutOfReach : std::runtime_error
    {
      using std::runtime_error::runtime_error;
    };
  } // namespace

  std::vector<ConstrainedStepReport>
  Electromechanics::inflate_to_end_diastole()
  {
    std::vector<ConstrainedStepReport> reports;
    const std::array<double, 2>        start = constrained_->volumes();
    const std::array<double, 2>        target{
      {state_[circulation::CirculationState::V_LV] * millilitre,
              state_[circulation::CirculationState::V_RV] * millilitre}};
    const bool quasi_static = mechanics_->parameters().quasi_static;
    mechanics_->set_quasi_static(true);
    std::fill(mechanics_->active_tension().begin(),
              mechanics_->active_tension().end(),
              0.0);
    // Volume steps; a step whose Newton solve fails is halved (at most 6
    // times over the inflation), from the last accepted state.
    try
      {
        numerics::LoadContinuation(coupling_.inflation_steps)
          .run([&](const double next) {
            reports.push_back(constrained_->solve_step(
              0,
              {{start[0] + next * (target[0] - start[0]),
                start[1] + next * (target[1] - start[1])}}));
            // Diastolic pressures stay below a few tens of mmHg even in
            // heart failure: a target that needs more is out of this
            // geometry's reach (and Newton would only fail later, slowly).
            const std::array<double, 2> p = pressures_mmHg();
            if (std::max(p[0], p[1]) > max_diastolic_pressure_mmHg)
              {
                std::ostringstream message;
                message << "the inflation passed "
                        << max_diastolic_pressure_mmHg << " mmHg (p_LV " << p[0]
                        << ", p_RV " << p[1] << " mmHg at " << 100 * next
                        << " % of the volume change)";
                throw OutOfReach(message.str());
              }
          });
      }
    catch (const OutOfReach &failure)
      {
        // Not a failed step to halve: the target itself is out of reach.
        mechanics_->set_quasi_static(quasi_static);
        throw mechanics::NewtonDivergence(failure.what(), {});
      }
    catch (...)
      {
        mechanics_->set_quasi_static(quasi_static);
        throw;
      }
    mechanics_->set_quasi_static(quasi_static);
    // The static solves leave d^n = d^{n-1}: the dynamic run starts at rest.
    mechanics_->set_displacement(mechanics_->displacement());
    update_deformation();
    return reports;
  }

  void
  Electromechanics::save(io::BinaryWriter &writer)
  {
    writer.put("coupled/time_s", time_);
    writer.put("coupled/circulation", state_);
    writer.put("coupled/calcium_uM", calcium_);
    writer.put("coupled/sarcomere_length_um", sl_);
    writer.put("coupled/wall_time_split", split_);
    writer.put("activation/s1", force_->state(0));
    writer.put("activation/s2", force_->state(1));
    ep_->save(writer);
    mechanics_->save(writer);
    ep_->renew_preconditioner();
    mechanics_->renew_preconditioner();
  }

  void
  Electromechanics::load(io::BinaryReader &reader)
  {
    const std::size_t n_points = sl_.size();
    reader.get("coupled/time_s", time_);
    reader.get("coupled/circulation", state_);
    reader.get("coupled/calcium_uM", calcium_, n_points);
    reader.get("coupled/sarcomere_length_um", sl_, n_points);
    reader.get("coupled/wall_time_split", split_);
    for (unsigned k = 0; k < 2; ++k)
      {
        std::vector<double> values;
        reader.get(k == 0 ? "activation/s1" : "activation/s2",
                   values,
                   n_points);
        force_->set_state(k, values);
      }
    ep_->load(reader);
    mechanics_->load(reader);
    update_deformation();
  }

  void
  Electromechanics::update_deformation()
  {
    if (!deformation_)
      return;
    deformation_->update(mechanics_->displacement());
    ep_->set_deformation(deformation_->displacement_gradient());
  }

  void
  Electromechanics::update_activation()
  {
    calcium_ = calcium_transfer_->values(ep_->calcium());
    for (double &c : calcium_)
      c *= core::micromolar_per_millimolar;
    const std::vector<double> stretch = mechanics_->fiber_stretch();
    for (unsigned q = 0; q < sl_.size(); ++q)
      sl_[q] = reference_sl_ * stretch[q];
    force_->advance(time_step_, calcium_, sl_);
    std::vector<double>       &tension = mechanics_->active_tension();
    const std::vector<double> &xi_hat  = mechanics_->quadrature_xi_hat();
    for (unsigned q = 0; q < tension.size(); ++q)
      tension[q] = force_->active_tension(q, xi_hat[q]);
  }

  ConstrainedStepReport
  Electromechanics::step()
  {
    dealii::Timer timer;
    // 1. EP: N_sub steps of tau [ms].
    for (unsigned s = 0; s < coupling_.substeps; ++s)
      ep_->step();
    const double largest = ep_->potential().linfty_norm();
    if (!std::isfinite(largest) || largest > 1e3)
      {
        std::ostringstream message;
        message << "electrophysiology diverged: |V| = " << largest
                << " mV at t = " << time_ + time_step_
                << " s; try a smaller electrophysiology/time step";
        throw std::runtime_error(message.str());
      }
    split_.electrophysiology += timer.wall_time();
    timer.restart();

    // 2. Activation at the mechanics quadrature points.
    update_activation();
    split_.activation += timer.wall_time();
    timer.restart();

    // 3-4. Circulation and mechanics with the volume constraints.
    const ConstrainedStepReport report =
      coupling_.circulation_coupling == CirculationCoupling::staggered
        ? staggered_circulation_and_mechanics(timer)
        : monolithic_circulation_and_mechanics();
    split_.mechanics += timer.wall_time();
    timer.restart();

    // 5. Mechano-electric feedback for the next EP steps.
    update_deformation();
    deformation_recovery_time_ += timer.wall_time();
    split_.electrophysiology += timer.wall_time();
    time_ += time_step_;
    return report;
  }

  ConstrainedStepReport
  Electromechanics::staggered_circulation_and_mechanics(dealii::Timer &timer)
  {
    // The paper's SIS scheme (Sec. 3.1): the circulation with p^n, then
    // the 3D at its volumes V^{n+1}.
    const std::array<double, 2> p = pressures_mmHg();
    lv_.set_pressure(p[0]);
    rv_.set_pressure(p[1]);
    circulation_->advance(time_, time_step_, state_);
    split_.circulation += timer.wall_time();
    timer.restart();
    return constrained_->solve_step(
      time_step_,
      {{state_[circulation::CirculationState::V_LV] * millilitre,
        state_[circulation::CirculationState::V_RV] * millilitre}});
  }

  ConstrainedStepReport
  Electromechanics::monolithic_circulation_and_mechanics()
  {
    // V^{n+1}_k = V^0D_k(p^{n+1}): the circulation's RK4 step from c^n
    // with the step's own pressures, evaluated at every Newton iterate;
    // D = dV^0D/dp by forward differences (the 0D step is cheap).
    const circulation::CirculationState start = state_;
    const auto after_step = [&](const std::array<double, 2> &p) {
      circulation::CirculationState c = start;
      lv_.set_pressure(p[0] / mmHg);
      rv_.set_pressure(p[1] / mmHg);
      circulation_->advance(time_, time_step_, c);
      return c;
    };
    const auto volumes = [&](const std::array<double, 2> &p) {
      const circulation::CirculationState c = after_step(p);
      return std::array<double, 2>{
        {c[circulation::CirculationState::V_LV] * millilitre,
         c[circulation::CirculationState::V_RV] * millilitre}};
    };
    const VolumeConstrainedMechanics::VolumeLaw law =
      [&](const std::array<double, 2>                  &p,
          VolumeConstrainedMechanics::VolumeDerivative &derivative) {
        constexpr double            delta = 1e-3 * mmHg;
        const std::array<double, 2> v     = volumes(p);
        for (unsigned k = 0; k < 2; ++k)
          {
            std::array<double, 2> shifted = p;
            shifted[k] += delta;
            const std::array<double, 2> w = volumes(shifted);
            for (unsigned j = 0; j < 2; ++j)
              derivative[j][k] = (w[j] - v[j]) / delta;
          }
        return v;
      };
    const ConstrainedStepReport report =
      constrained_->solve_step(time_step_, law);
    state_ = after_step(report.pressures);
    return report;
  }

  std::array<double, 2>
  Electromechanics::pressures_mmHg() const
  {
    const std::array<double, 2> p = mechanics_->pressures();
    return {{p[0] / mmHg, p[1] / mmHg}};
  }

  circulation::ChamberPressures
  Electromechanics::chamber_pressures() const
  {
    circulation::ChamberPressures p =
      circulation_->chamber_pressures(time_, state_);
    const std::array<double, 2> multipliers = pressures_mmHg();
    p.p_LV                                  = multipliers[0];
    p.p_RV                                  = multipliers[1];
    return p;
  }

  std::array<double, 2>
  Electromechanics::volumes_mL() const
  {
    const std::array<double, 2> v = constrained_->volumes();
    return {{v[0] / millilitre, v[1] / millilitre}};
  }

  double
  Electromechanics::total_blood_volume() const
  {
    circulation::CirculationState with_3d        = state_;
    const std::array<double, 2>   v              = volumes_mL();
    with_3d[circulation::CirculationState::V_LV] = v[0];
    with_3d[circulation::CirculationState::V_RV] = v[1];
    return circulation_->total_blood_volume(with_3d);
  }

  double
  Electromechanics::peak_active_tension() const
  {
    double largest = 0;
    for (const double T : mechanics_->active_tension())
      largest = std::max(largest, T);
    return dealii::Utilities::MPI::max(largest, communicator());
  }

  double
  Electromechanics::mean_calcium() const
  {
    double sum = 0;
    for (const double c : calcium_)
      sum += c;
    return dealii::Utilities::MPI::sum(sum, communicator()) /
           std::max(1.0,
                    dealii::Utilities::MPI::sum(double(calcium_.size()),
                                                communicator()));
  }
} // namespace solver::coupling
