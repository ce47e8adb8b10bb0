// The fixed point of the stress-free reference configuration.
#include "solver/coupling/reference_configuration.h"

#include "solver/core/input_error.h"
#include "solver/core/units.h"
#include "solver/fibers/fiber_generator.h"
#include "solver/mechanics/mechanics_solver.h"
#include "solver/numerics/anderson_acceleration.h"

#include <deal.II/base/mpi.h>

#include <memory>
#include <sstream>
#include <stdexcept>

namespace solver::coupling
{
  namespace
  {
    using dealii::Point;
    using Mesh = dealii::parallel::distributed::Triangulation<3>;

    /// d at every vertex of the mesh [m], the same on all ranks (each rank
    /// fills the vertices of its own cells; the field is continuous).
    std::vector<dealii::Tensor<1, 3>>
    vertex_displacements(const mechanics::MechanicsSolver &solver,
                         const unsigned                    n_vertices)
    {
      std::vector<double> sum(4 * n_vertices, 0.0);
      const auto         &d = solver.displacement();
      for (const auto &cell : solver.dof_handler().active_cell_iterators())
        if (cell->is_locally_owned())
          for (const unsigned v : cell->vertex_indices())
            {
              const unsigned i = cell->vertex_index(v);
              for (unsigned c = 0; c < 3; ++c)
                sum[4 * i + c] += d[cell->vertex_dof_index(v, c)];
              sum[4 * i + 3] += 1;
            }
      dealii::Utilities::MPI::sum(
        sum, solver.dof_handler().get_triangulation().get_communicator(), sum);
      std::vector<dealii::Tensor<1, 3>> result(n_vertices);
      for (unsigned i = 0; i < n_vertices; ++i)
        if (sum[4 * i + 3] > 0)
          for (unsigned c = 0; c < 3; ++c)
            result[i][c] = sum[4 * i + c] / sum[4 * i + 3];
      return result;
    }
  } // namespace

  ReferenceConfiguration::ReferenceConfiguration(
    const ReferenceConfigurationParameters &parameters,
    const mechanics::MechanicsParameters   &mechanics,
    const fibers::FiberParameters          &fibers,
    std::function<double(double)>           residual_tension)
      : parameters_(parameters)
      , mechanics_(mechanics)
      , fibers_(fibers)
      , residual_tension_(std::move(residual_tension))
  {
    mechanics_.quasi_static = true;
  }

  std::vector<ReferenceIteration>
  ReferenceConfiguration::recover(Mesh &mesh) const
  {
    if (mesh.n_global_levels() != 1)
      throw std::logic_error("ReferenceConfiguration: the mesh must not be "
                             "refined (its vertices are the geometry)");
    const std::vector<Point<3>>         imaged = mesh.get_vertices();
    std::vector<Point<3>>               current(imaged);
    std::vector<ReferenceIteration>     iterations;
    numerics::AndersonAcceleration      anderson(parameters_.anderson_depth);
    std::unique_ptr<fibers::FiberField> fiber_field;
    try
      {
        for (unsigned k = 0; k < parameters_.max_iterations; ++k)
          {
            // The static problem (7) on the mesh x_k with its own fibers,
            // frozen once the mismatch is below 10 tolerances: the rules'
            // discrete choices (bislerp axis flips) make the fibers, and so
            // g, jump at the 0.01 mm scale (docs/coupling.md).
            const bool freeze =
              !iterations.empty() &&
              iterations.back().mismatch <= 10 * parameters_.tolerance;
            if (!fiber_field || !freeze)
              fiber_field = std::make_unique<fibers::FiberField>(
                fibers::FiberGenerator(mesh, fibers_).generate());
            mechanics::MechanicsSolver solver(
              mechanics_, mesh, mechanics::MechanicsBoundaries::biventricle());
            solver.set_material_frames(*fiber_field);
            for (unsigned q = 0; q < solver.n_quadrature_points(); ++q)
              solver.active_tension()[q] =
                residual_tension_(solver.quadrature_xi_hat()[q]);
            unsigned newton = 0;
            for (const auto &step :
                 solver.ramp_pressures(parameters_.lv_pressure,
                                       parameters_.rv_pressure,
                                       parameters_.load_steps))
              newton += step.iterations;

            // r_k = x_k + d_k - X; the plain step is x_{k+1} = x_k - r_k
            // = X - d_k =: g(x_k), accelerated (Anderson) unless the
            // mismatch grew, which restarts the acceleration.
            const auto          d = vertex_displacements(solver, imaged.size());
            double              mismatch = 0;
            std::vector<double> x(3 * imaged.size()), g(3 * imaged.size());
            for (std::size_t i = 0; i < imaged.size(); ++i)
              {
                const dealii::Tensor<1, 3> r = current[i] + d[i] - imaged[i];
                mismatch                     = std::max(mismatch, r.norm());
                for (unsigned c = 0; c < 3; ++c)
                  {
                    x[3 * i + c] = current[i][c];
                    g[3 * i + c] = current[i][c] - r[c];
                  }
              }
            iterations.push_back({mismatch, newton});
            if (mismatch <= parameters_.tolerance)
              return iterations;
            if (iterations.size() > 1 &&
                mismatch > iterations[iterations.size() - 2].mismatch)
              anderson.restart();
            const std::vector<double> next = anderson.next(x, g);
            for (std::size_t i = 0; i < imaged.size(); ++i)
              for (unsigned c = 0; c < 3; ++c)
                current[i][c] = next[3 * i + c];
            move_vertices(mesh, current);
          }
      }
    catch (...)
      {
        move_vertices(mesh, imaged);
        throw;
      }
    move_vertices(mesh, imaged);
    std::ostringstream message;
    message << "the stress-free reference configuration did not converge in "
            << parameters_.max_iterations << " iterations (vertex mismatch "
            << core::millimetre_per_metre * iterations.back().mismatch
            << " mm, tolerance "
            << core::millimetre_per_metre * parameters_.tolerance << " mm)";
    throw std::runtime_error(message.str());
  }

  void
  ReferenceConfiguration::move_vertices(Mesh                        &mesh,
                                        const std::vector<Point<3>> &positions)
  {
    if (positions.size() != mesh.n_vertices())
      throw std::logic_error("ReferenceConfiguration::move_vertices: the "
                             "mesh has another vertex numbering");
    // Every rank holds all coarse cells (artificial ones included).
    for (const auto &cell : mesh.cell_iterators_on_level(0))
      for (const unsigned v : cell->vertex_indices())
        cell->vertex(v) = positions[cell->vertex_index(v)];
  }
} // namespace solver::coupling
