#include "solver/mechanics/nodal_fields.h"

#include "solver/fibers/fiber_field.h"

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>

#include <cmath>

namespace solver::mechanics
{
  void
  NodalFields::add_fiber_directions(const MechanicsSolver         &solver,
                                    const fibers::FiberField      &fibers,
                                    std::map<std::string, Vector> &sums) const
  {
    const dealii::IndexSet &owned = dof_handler_.locally_owned_dofs();
    dealii::IndexSet        relevant;
    dealii::DoFTools::extract_locally_relevant_dofs(dof_handler_, relevant);
    const MPI_Comm comm     = dof_handler_.get_communicator();
    const char    *names[4] = {"f_x", "f_y", "f_z", "helix_angle"};
    for (const char *name : names)
      sums[name].reinit(owned, relevant, comm, true);
    Vector weights;
    weights.reinit(owned, relevant, comm, true);

    // F at the cell's vertices: the trapezoidal rule's points are the
    // vertices, in deal.II's vertex order.
    dealii::FEValues<3>               fe_values(solver.mapping(),
                                  solver.dof_handler().get_fe(),
                                  dealii::QTrapezoid<3>(),
                                  dealii::update_gradients);
    std::vector<dealii::Tensor<2, 3>> gradients(fe_values.n_quadrature_points);
    const dealii::FEValuesExtractors::Vector displacement(0);
    const dealii::Tensor<1, 3>               long_axis({0.0, 0.0, 1.0});
    auto scalar_cell = dof_handler_.begin_active();
    auto fiber_cell  = fibers.dof_handler->begin_active();
    for (const auto &cell : solver.dof_handler().active_cell_iterators())
      {
        if (cell->is_locally_owned())
          {
            fe_values.reinit(cell);
            fe_values[displacement].get_function_gradients(
              solver.displacement(), gradients);
            const double volume = cell->measure();
            for (const unsigned v : cell->vertex_indices())
              {
                const auto fiber_dof = fiber_cell->vertex_dof_index(v, 0);
                const dealii::Tensor<1, 3> f0 =
                  fibers::FiberField::at(fibers.f0, fiber_dof);
                const dealii::Tensor<1, 3> t =
                  fibers::FiberField::at(fibers.transmural, fiber_dof);
                dealii::Tensor<1, 3> f = f0 + gradients[v] * f0; // F f0
                f /= std::max(f.norm(), 1e-12);
                const auto node = scalar_cell->vertex_dof_index(v, 0);
                for (unsigned c = 0; c < 3; ++c)
                  sums[names[c]](node) += volume * f[c];
                sums["helix_angle"](node) +=
                  volume * 180 / M_PI * fibers::helix_angle(f0, t, long_axis);
                weights(node) += volume;
              }
          }
        ++scalar_cell;
        ++fiber_cell;
      }
    weights.compress(dealii::VectorOperation::add);
    for (const char *name : names)
      {
        Vector &sum = sums[name];
        sum.compress(dealii::VectorOperation::add);
        for (const auto i : owned)
          sum(i) /= weights(i) > 0 ? weights(i) : 1.0;
        sum.compress(dealii::VectorOperation::insert);
      }
  }

  NodalFields::NodalFields(const MechanicsSolver    &solver,
                           const fibers::FiberField *fibers)
      : dof_handler_(solver.dof_handler().get_triangulation())
  {
    dof_handler_.distribute_dofs(dealii::FE_Q<3>(1));
    const MPI_Comm comm =
      solver.dof_handler().get_triangulation().get_communicator();
    const dealii::IndexSet &owned = dof_handler_.locally_owned_dofs();
    dealii::IndexSet        relevant;
    dealii::DoFTools::extract_locally_relevant_dofs(dof_handler_, relevant);

    const MechanicsSolver::CellFields cells = solver.cell_fields();
    const std::map<std::string, const dealii::Vector<float> *> averaged{
      {"J", &cells.jacobian},
      {"T_a", &cells.active_tension},
      {"S_ff", &cells.s_ff},
      {"S_ss", &cells.s_ss},
      {"S_nn", &cells.s_nn}};

    std::map<std::string, Vector> sums;
    for (const char *name : {"d_x", "d_y", "d_z", "|d|"})
      sums[name].reinit(owned, comm);
    for (const auto &entry : averaged)
      sums[entry.first].reinit(owned, relevant, comm, true);
    Vector weights;
    weights.reinit(owned, relevant, comm, true);

    // Displacement: the vertex dofs of the vector element, component c at
    // vertex v is vertex_dof_index(v, c). Averages: volume-weighted sums.
    const MechanicsSolver::Vector &u           = solver.displacement();
    auto                           scalar_cell = dof_handler_.begin_active();
    for (const auto &cell : solver.dof_handler().active_cell_iterators())
      {
        if (cell->is_locally_owned())
          {
            const double volume = cell->measure();
            for (const unsigned v : cell->vertex_indices())
              {
                const auto node = scalar_cell->vertex_dof_index(v, 0);
                for (const auto &[name, values] : averaged)
                  sums[name](node) +=
                    volume * (*values)[cell->active_cell_index()];
                weights(node) += volume;
                if (owned.is_element(node))
                  {
                    double magnitude = 0;
                    for (unsigned c = 0; c < 3; ++c)
                      {
                        const double value = u[cell->vertex_dof_index(v, c)];
                        sums[c == 0   ? "d_x"
                             : c == 1 ? "d_y"
                                      : "d_z"](node) = value;
                        magnitude += value * value;
                      }
                    sums["|d|"](node) = std::sqrt(magnitude);
                  }
              }
          }
        ++scalar_cell;
      }
    for (const char *name : {"d_x", "d_y", "d_z", "|d|"})
      sums[name].compress(dealii::VectorOperation::insert);
    weights.compress(dealii::VectorOperation::add);
    for (auto &entry : averaged)
      {
        Vector &sum = sums[entry.first];
        sum.compress(dealii::VectorOperation::add);
        for (const auto i : owned)
          sum(i) /= weights(i) > 0 ? weights(i) : 1.0;
        sum.compress(dealii::VectorOperation::insert);
      }
    if (fibers)
      add_fiber_directions(solver, *fibers, sums);
    for (auto &[name, values] : sums)
      {
        fields_[name].reinit(owned, relevant, comm);
        fields_[name] = values;
      }
  }
} // namespace solver::mechanics
