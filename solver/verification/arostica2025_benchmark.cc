// One step of the Arostica 2025 benchmark: set-up from the paper's values,
// the time loop, the probes at p0 and p1, the cavity volume.
#include "solver/verification/arostica2025_benchmark.h"

#include "solver/core/input_error.h"
#include "solver/geometry/cavity_volume.h"
#include "solver/mechanics/mechanics_solver.h"
#include "solver/verification/arostica2025_problem.h"
#include "solver/verification/bestel_inputs.h"
#include "solver/verification/land2015_problems.h"

#include <deal.II/base/timer.h>
#include <deal.II/distributed/tria.h>

#include <cmath>

namespace solver::verification::arostica2025
{
  Step
  step(const std::string &name)
  {
    mechanics::HolzapfelOgdenParameters material =
      mechanics::HolzapfelOgdenParameters::defaults();
    const auto blinded = [&](const double a,
                             const double a_f,
                             const double a_fs,
                             const double a_s,
                             const double sigma0) {
      material.a    = a;
      material.a_f  = a_f;
      material.a_fs = a_fs;
      material.a_s  = a_s;
      return Step{name, true, true, material, sigma0};
    };
    if (name == "0A")
      return {name, true, false, material, 150e3};
    if (name == "0B")
      return {name, false, true, material, 150e3};
    if (name == "1")
      return {name, true, true, material, 150e3};
    if (name == "2A")
      return blinded(177, 55416, 648, 7443, 200e3);
    if (name == "2B")
      return blinded(295, 92360, 1080, 12405, 100e3);
    if (name == "2C")
      return blinded(19, 6157, 72, 827, 200e3);
    throw core::InputError("--steps",
                           "unknown step '" + name +
                             "' (0A, 0B, 1, 2A, 2B or 2C)");
  }

  mechanics::MechanicsParameters
  mechanics_parameters(const Step &step, const Options &options)
  {
    mechanics::MechanicsParameters p =
      mechanics::MechanicsParameters::defaults();
    p.degree          = options.degree;
    p.mapping_degree  = options.mapping_degree;
    p.quasi_static    = false;
    p.density         = 1000;
    p.passive_law     = mechanics::PassiveLaw::holzapfel_ogden;
    p.holzapfel_ogden = step.material;
    p.viscosity       = 100;
    // S_act = tau f0 (x) f0.
    p.active_stress.form =
      mechanics::ActiveStressParameters::Form::second_piola_fiber;
    // Normal springs and dashpots on the epicardium, none tangential.
    p.pericardium  = {1e8, 0, 5e3, 0};
    p.base         = {mechanics::BaseConditionParameters::Distribution::none,
                      mechanics::BaseConditionParameters::Linearization::exact};
    p.base_springs = {1e5, 5e3};
    p.time_scheme  = mechanics::TimeScheme::generalized_alpha;
    p.generalized_alpha = numerics::GeneralizedAlpha::chung_hulbert(0.2, 0.4);
    p.newton.direct_solver = true; // kappa = 1e6 Pa against a = 59 Pa
    return p;
  }

  Traces
  run(const Step                        &step,
      const Options                     &options,
      const MPI_Comm                     comm,
      const std::function<void(double)> &progress)
  {
    dealii::Timer                                   timer;
    dealii::parallel::distributed::Triangulation<3> tria(comm);
    create_ellipsoid(tria, options.refinement);
    const mechanics::MechanicsBoundaries boundaries{
      {}, {epicardium}, {endocardium}, {}, {base}};
    mechanics::MechanicsSolver solver(mechanics_parameters(step, options),
                                      tria,
                                      boundaries);
    solver.set_material_frames(material_frame);
    const geometry::CavityVolume cavity({endocardium},
                                        cavity_lid(),
                                        solver.mapping());

    ActivationParameters activation;
    activation.sigma0            = step.sigma0;
    const double             end = options.end_time;
    const TabulatedTransient tau = active_stress_transient(activation, end);
    const TabulatedTransient pressure =
      pressure_transient(PressureParameters(), end);
    const auto loads_at = [&](const double t) {
      const double p = step.pressure ? pressure(t) : 0.;
      solver.set_pressures(p, 0);
      const double T = step.activation ? tau(t) : 0.;
      for (double &value : solver.active_tension())
        value = T;
    };

    Traces traces;
    traces.n_dofs  = solver.dof_handler().n_dofs();
    traces.n_cells = tria.n_global_active_cells();
    const land2015::ProbeOptions probe{1e-3};
    const auto                   record = [&](const double t) {
      const auto &d = solver.displacement();
      traces.time.push_back(t);
      traces.u0.push_back(
        land2015::deformed_position(
          solver.dof_handler(), d, p0(), solver.mapping(), probe) -
        p0());
      traces.u1.push_back(
        land2015::deformed_position(
          solver.dof_handler(), d, p1(), solver.mapping(), probe) -
        p1());
      traces.volume.push_back(cavity.displaced(solver.dof_handler(), d));
      traces.pressure.push_back(step.pressure ? pressure(std::min(t, end))
                                              : 0.);
      traces.active_stress.push_back(step.activation ? tau(std::min(t, end))
                                                     : 0.);
    };

    loads_at(0);
    solver.initialize_acceleration();
    record(0);
    const double   dt      = options.time_step;
    const unsigned n_steps = static_cast<unsigned>(std::lround(end / dt));
    const unsigned every   = std::max(
      1u, static_cast<unsigned>(std::lround(options.output_interval / dt)));
    const double alpha_f = solver.parameters().generalized_alpha.alpha_f;
    for (unsigned n = 0; n < n_steps; ++n)
      {
        const double t_next = (n + 1) * dt;
        loads_at(t_next - alpha_f * dt);
        traces.newton_iterations += solver.solve_step(dt).iterations;
        if ((n + 1) % every == 0)
          record(t_next);
        if (progress)
          progress(t_next);
      }
    traces.wall_time = timer.wall_time();
    return traces;
  }
} // namespace solver::verification::arostica2025
