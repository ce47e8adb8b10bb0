// The Niederer slab: mesh, uniform fibers, the run, and the activation
// times sampled at points by Q1 interpolation across ranks.
#include "solver/verification/niederer_benchmark.h"

#include "solver/core/units.h"
#include "solver/ep/monodomain_solver.h"

#include <deal.II/base/bounding_box.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_generator.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace solver::verification
{
  using ep::make_uniform_fiber_field;
  using ep::MonodomainParameters;
  using ep::MonodomainSolver;
  using ep::Stimulus;

  namespace
  {
    using core::metre_per_millimetre;
    const std::array<double, 3> slab_size_mm{{20, 7, 3}};

    /**
     * Values of the ghosted Q1 field @p field at @p points [m], the same on
     * every rank: each point is evaluated by the lowest rank owning a cell
     * around it; NaN if a vertex of that cell has a negative value (an
     * activation time not reached) or if no cell contains the point.
     */
    std::vector<double>
    evaluate_at_points(const dealii::DoFHandler<3>         &dof_handler,
                       const MonodomainSolver::Vector      &field,
                       const std::vector<dealii::Point<3>> &points)
    {
      const MPI_Comm communicator = dof_handler.get_communicator();
      const unsigned rank =
        dealii::Utilities::MPI::this_mpi_process(communicator);
      const unsigned n_ranks =
        dealii::Utilities::MPI::n_mpi_processes(communicator);
      const double nan = std::numeric_limits<double>::quiet_NaN();

      std::vector<unsigned>      found(points.size(), n_ranks);
      std::vector<double>        values(points.size(), 0.0);
      const dealii::MappingQ1<3> mapping;
      const auto                &fe = dof_handler.get_fe();
      std::vector<dealii::types::global_dof_index> dofs(fe.n_dofs_per_cell());
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            const dealii::BoundingBox<3> box = cell->bounding_box();
            for (unsigned p = 0; p < points.size(); ++p)
              if (found[p] == n_ranks && box.point_inside(points[p], 1e-10))
                {
                  dealii::Point<3> unit =
                    mapping.transform_real_to_unit_cell(cell, points[p]);
                  for (unsigned d = 0; d < 3; ++d)
                    unit[d] = std::clamp(unit[d], 0.0, 1.0);
                  cell->get_dof_indices(dofs);
                  double value = 0;
                  for (unsigned i = 0; i < dofs.size(); ++i)
                    {
                      const double nodal = field[dofs[i]];
                      value +=
                        nodal < 0 ? nan : nodal * fe.shape_value(i, unit);
                    }
                  found[p]  = rank;
                  values[p] = value;
                }
          }
      std::vector<unsigned> owner(points.size());
      dealii::Utilities::MPI::min(found, communicator, owner);
      for (unsigned p = 0; p < points.size(); ++p)
        if (owner[p] != rank)
          values[p] = 0;
      std::vector<double> result(points.size());
      dealii::Utilities::MPI::sum(values, communicator, result);
      for (unsigned p = 0; p < points.size(); ++p)
        if (owner[p] == n_ranks)
          result[p] = nan;
      return result;
    }
  } // namespace

  const std::array<dealii::Point<3>, 9> &
  niederer_points()
  {
    static const std::array<dealii::Point<3>, 9> points{{{0, 0, 0},
                                                         {0, 7, 0},
                                                         {20, 0, 0},
                                                         {20, 7, 0},
                                                         {0, 0, 3},
                                                         {0, 7, 3},
                                                         {20, 0, 3},
                                                         {20, 7, 3},
                                                         {10, 3.5, 1.5}}};
    return points;
  }

  MonodomainParameters
  niederer_parameters(const double dt_ms)
  {
    MonodomainParameters parameters = MonodomainParameters::defaults();
    parameters.ionic_model          = MonodomainParameters::IonicModel::ttp06;
    parameters.myocardium           = {1.3342, 0.17606, 0.17606}; // [mS/cm]
    parameters.fast_layer           = parameters.myocardium;
    parameters.surface_to_volume    = 1400;
    parameters.membrane_capacitance = 1;
    parameters.time_step            = dt_ms;
    parameters.output_interval      = dt_ms;
    parameters.activation_threshold = 0;
    parameters.protocol             = MonodomainParameters::Protocol::spheres;

    Stimulus corner;
    corner.shape        = Stimulus::Shape::box;
    corner.centre       = dealii::Point<3>(0.75, 0.75, 0.75);
    corner.radius       = 0.75;
    corner.lower_corner = dealii::Point<3>(0, 0, 0);
    corner.upper_corner = dealii::Point<3>(1.5, 1.5, 1.5);
    corner.amplitude    = 50000; // [uA/cm^3]
    corner.onset        = 0;
    corner.duration     = 2;
    corner.entry        = "niederer/stimulus";
    parameters.stimuli  = {corner};
    return parameters;
  }

  NiedererResult
  run_niederer(const double                             dx_mm,
               const double                             dt_ms,
               const double                             end_time_ms,
               const MPI_Comm                           communicator,
               const std::optional<ep::Conductivities> &conductivities)
  {
    if (!(dx_mm > 0 && dx_mm <= 1.5) || !(dt_ms > 0) || !(end_time_ms > 0))
      throw std::invalid_argument(
        "run_niederer: needs 0 < dx <= 1.5 mm, dt > 0 and end time > 0");
    const auto start = std::chrono::steady_clock::now();

    // The coarsest cells that still divide every edge, refined to dx: few
    // p4est trees.
    std::array<unsigned, 3> n_cells;
    for (unsigned d = 0; d < 3; ++d)
      n_cells[d] = std::max(1L, std::lround(slab_size_mm[d] / dx_mm));
    unsigned n_refinements = 0;
    while (n_cells[0] % 2 == 0 && n_cells[1] % 2 == 0 && n_cells[2] % 2 == 0)
      {
        for (unsigned &n : n_cells)
          n /= 2;
        ++n_refinements;
      }
    dealii::parallel::distributed::Triangulation<3> triangulation(communicator);
    dealii::GridGenerator::subdivided_hyper_rectangle(
      triangulation,
      std::vector<unsigned>(n_cells.begin(), n_cells.end()),
      dealii::Point<3>(0, 0, 0),
      dealii::Point<3>(slab_size_mm[0], slab_size_mm[1], slab_size_mm[2]) *
        metre_per_millimetre);
    triangulation.refine_global(n_refinements);

    dealii::Tensor<1, 3> e_x, e_y, e_z;
    e_x[0] = e_y[1] = e_z[2] = 1;
    const fibers::FiberField fibers =
      make_uniform_fiber_field(triangulation, e_x, e_y, e_z);
    ep::MonodomainParameters parameters = niederer_parameters(dt_ms);
    if (conductivities)
      parameters.myocardium = parameters.fast_layer = *conductivities;
    MonodomainSolver solver(parameters, fibers);
    const double     setup_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
        .count();

    const auto n_steps_max =
      static_cast<unsigned>(std::ceil(end_time_ms / dt_ms - 1e-9));
    while (solver.n_steps() < n_steps_max && solver.n_inactive_nodes() > 0)
      solver.step();

    NiedererResult result;
    result.dx             = dx_mm;
    result.dt             = dt_ms;
    result.conductivities = parameters.myocardium;
    result.calibrated     = conductivities.has_value();

    std::vector<dealii::Point<3>> samples;
    for (const dealii::Point<3> &point : niederer_points())
      samples.push_back(point * metre_per_millimetre);
    const dealii::Point<3> &p1 = niederer_points()[0];
    const dealii::Point<3> &p8 = niederer_points()[7];
    for (unsigned k = 0; k < n_niederer_diagonal_samples; ++k)
      {
        const double           s = k / double(n_niederer_diagonal_samples - 1);
        const dealii::Point<3> point = p1 + s * (p8 - p1);
        samples.push_back(point * metre_per_millimetre);
        result.diagonal_distance.push_back(s * p1.distance(p8));
      }
    const std::vector<double> times =
      evaluate_at_points(solver.dof_handler(),
                         solver.activation_time(),
                         samples);
    std::copy(times.begin(),
              times.begin() + 9,
              result.point_activation_times.begin());
    result.diagonal_activation_times.assign(times.begin() + 9, times.end());

    result.n_nodes               = solver.dof_handler().n_dofs();
    result.n_steps               = solver.n_steps();
    result.simulated_time        = solver.time();
    result.average_cg_iterations = solver.average_n_iterations();
    result.setup_time            = setup_time;
    result.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
        .count();
    // Every rank reports rank 0's clock.
    result.wall_time =
      dealii::Utilities::MPI::broadcast(communicator, result.wall_time, 0);
    result.setup_time =
      dealii::Utilities::MPI::broadcast(communicator, result.setup_time, 0);
    return result;
  }
} // namespace solver::verification
