// Land et al. 2015 benchmark runs: parameters, load ramp with step halving,
// probes of the final state.
#include "solver/verification/land2015_benchmark.h"

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>

#include "solver/core/input_error.h"
#include "solver/mechanics/mechanics_solver.h"
#include "solver/numerics/load_continuation.h"
#include "solver/verification/land2015_problems.h"

#include <deal.II/distributed/tria.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

namespace solver::verification::land2015
{
  using mechanics::ActiveStressParameters;
  using mechanics::BaseConditionParameters;
  using mechanics::GuccioneParameters;
  using mechanics::MechanicsBoundaries;
  using mechanics::MechanicsSolver;
  using mechanics::NewtonDivergence;
  using mechanics::NewtonReport;

  namespace
  {
    void
    check_problem(const unsigned problem)
    {
      if (problem < 1 || problem > 3)
        throw core::InputError("land2015/problem",
                               "must be 1, 2 or 3, got " +
                                 std::to_string(problem));
    }

    /// Points on each output line.
    constexpr unsigned n_line_points = 41;
  } // namespace

  double
  land2015_stiffness(const unsigned problem)
  {
    check_problem(problem);
    return problem == 2 ? 10e3 : 2e3;
  }

  double
  land2015_pressure(const unsigned problem)
  {
    check_problem(problem);
    const double pressures[] = {4, 10e3, 15e3};
    return pressures[problem - 1];
  }

  double
  land2015_active_tension(const unsigned problem)
  {
    check_problem(problem);
    return problem == 3 ? 60e3 : 0;
  }

  MechanicsParameters
  land2015_parameters(const unsigned problem,
                      const double   bulk_modulus,
                      const unsigned degree)
  {
    check_problem(problem);
    if (degree < 1 || degree > 2)
      throw core::InputError("land2015/degree",
                             "must be 1 or 2, got " + std::to_string(degree));
    if (!(bulk_modulus > 0))
      throw core::InputError("land2015/bulk modulus",
                             "must be positive, got " +
                               std::to_string(bulk_modulus));

    MechanicsParameters parameters = MechanicsParameters::defaults();
    parameters.degree              = degree;
    parameters.quasi_static        = true;

    // Benchmark (C, b_f, b_t, b_fs) to our (a, b_ij), docs/mechanics.md.
    const bool   isotropic = problem == 2;
    const double b_f = isotropic ? 1 : 8, b_t = isotropic ? 1 : 2,
                 b_fs            = isotropic ? 1 : 4;
    GuccioneParameters &material = parameters.material;
    material.a                   = land2015_stiffness(problem);
    material.bulk_modulus        = bulk_modulus;
    material.b_ff                = b_f;
    material.b_ss                = b_t;
    material.b_nn                = b_t;
    material.b_sn                = b_t;
    material.b_fs                = b_fs;
    material.b_fn                = b_fs;
    material.bulk_modulus        = bulk_modulus;
    parameters.active_stress.form =
      ActiveStressParameters::Form::second_piola_fiber;
    parameters.base.distribution = BaseConditionParameters::Distribution::none;
    // Small, nearly incompressible problems: a sparse LU preconditions
    // GMRES (AMG needs hundreds of iterations on Q2 with kappa = 1000 C).
    parameters.newton.direct_solver = true;
    return parameters;
  }

  Land2015Result
  run_land2015(const Land2015Case &benchmark_case,
               const MPI_Comm      communicator,
               const std::string  &vtu_file)
  {
    const auto          start = std::chrono::steady_clock::now();
    MechanicsParameters parameters =
      land2015_parameters(benchmark_case.problem,
                          benchmark_case.bulk_modulus,
                          benchmark_case.degree);
    const bool beam = benchmark_case.problem == 1;
    if (!beam && benchmark_case.refinement < 1)
      throw core::InputError("land2015/refinements",
                             "the ellipsoid needs refinement >= 1 (the apex "
                             "is a mesh vertex from r = 1 on)");
    if (benchmark_case.load_steps < 1)
      throw core::InputError("land2015/load steps", "must be at least 1");

    Land2015Result result;
    result.benchmark_case = benchmark_case;

    // 1. Mesh and boundary conditions.
    dealii::parallel::distributed::Triangulation<3> triangulation(communicator);
    MechanicsBoundaries                             boundaries;
    if (beam)
      {
        create_beam(triangulation, benchmark_case.refinement);
        boundaries.clamped        = {beam_clamped};
        boundaries.lv_endocardium = {beam_pressure};
      }
    else
      {
        create_ellipsoid(triangulation, benchmark_case.refinement);
        boundaries.clamped        = {ellipsoid_base};
        boundaries.lv_endocardium = {ellipsoid_endocardium};
      }
    result.n_cells = triangulation.n_global_active_cells();

    // 2. Solver and fibers. The sparse LU is for small problems; above
    //    max_direct_dofs its fill-in costs more than AMG's iterations.
    {
      dealii::DoFHandler<3> counter(triangulation);
      counter.distribute_dofs(
        dealii::FESystem<3>(dealii::FE_Q<3>(benchmark_case.degree), 3));
      parameters.newton.direct_solver = counter.n_dofs() <= max_direct_dofs;
    }
    MechanicsSolver solver(parameters, triangulation, boundaries);
    solver.set_material_frames(beam ? beam_material_frame
                                    : ellipsoid_material_frame);
    result.n_dofs = solver.dof_handler().n_dofs();

    // 3. Load ramp: p and T_a grow together; a failed step is retried at
    //    half the size, from the last accepted state (which the solver
    //    keeps on failure).
    const double pressure = land2015_pressure(benchmark_case.problem);
    const double active_tension =
      land2015_active_tension(benchmark_case.problem);
    const auto apply_load = [&](const double fraction) {
      solver.set_pressures(fraction * pressure, 0);
      std::fill(solver.active_tension().begin(),
                solver.active_tension().end(),
                fraction * active_tension);
    };
    numerics::LoadContinuation continuation(benchmark_case.load_steps);
    try
      {
        continuation.run(
          [&](const double next) {
            apply_load(next);
            NewtonReport report;
            try
              {
                report = solver.solve_static();
              }
            catch (const NewtonDivergence &)
              {
                ++result.n_rejected_steps;
                throw;
              }
            result.load_fractions.push_back(next);
            result.newton_iterations.push_back(report.iterations);
            result.total_newton_iterations += report.iterations;
            result.max_newton_iterations =
              std::max(result.max_newton_iterations, report.iterations);
          },
          apply_load);
        result.converged = true;
      }
    catch (const NewtonDivergence &failure)
      {
        result.failure = "load fraction " +
                         std::to_string(continuation.fraction()) +
                         " reached; " + failure.what();
      }

    // 4. Probes of the final state.
    const auto probe = [&](ProbeLine &line, const ProbeOptions &options) {
      if (result.converged)
        line.deformed = deformed_line(solver.dof_handler(),
                                      solver.displacement(),
                                      solver.mapping(),
                                      line.reference,
                                      options);
    };
    result.epicardial_probe_tolerance =
      beam ? 0
           : 1.5e-3 *
               std::pow(4.0, std::max(0.0, 2.0 - benchmark_case.refinement));
    // Both ellipsoid surfaces are curved: a point of the exact surface can lie
    // just outside the (multi)linear mesh, on either side of the wall.
    const ProbeOptions inside{}, surface{result.epicardial_probe_tolerance};
    if (beam)
      {
        result.probes.name      = "tip";
        result.probes.reference = {beam_tip()};
        probe(result.probes, inside);
        result.lines.push_back(
          {"deflection line", beam_deflection_line(n_line_points), {}});
        probe(result.lines.back(), inside);
      }
    else
      {
        result.probes.name      = "endocardial apex, epicardial apex";
        result.probes.reference = {endocardial_apex(), epicardial_apex()};
        probe(result.probes, surface);
        result.lines.push_back(
          {"endocardium", ellipsoid_line(0, n_line_points), {}});
        probe(result.lines.back(), surface);
        result.lines.push_back(
          {"epicardium", ellipsoid_line(1, n_line_points), {}});
        probe(result.lines.back(), surface);
      }
    if (!vtu_file.empty())
      solver.write_vtu(vtu_file);

    result.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
        .count();
    result.wall_time =
      dealii::Utilities::MPI::max(result.wall_time, communicator);
    return result;
  }
} // namespace solver::verification::land2015
