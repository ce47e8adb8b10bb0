// Assembly and AMG-preconditioned CG for the rule-based Laplace problems.
#include "solver/fibers/laplace_solver.h"

#include "solver/numerics/amg.h"

#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/vector.h>

#include <limits>
#include <map>

namespace solver::fibers
{
  using dealii::types::global_dof_index;

  namespace
  {
    /// The 2-point Gauss rule integrates the Q1 stiffness and lumped mass
    /// exactly on parallelepipeds.
    constexpr unsigned n_quadrature_points_1d = 2;
  } // namespace

  LaplaceSolver::LaplaceSolver(const dealii::DoFHandler<3> &dof_handler,
                               const double                 tolerance,
                               const unsigned               max_iterations)
      : dof_handler_(&dof_handler)
      , tolerance_(tolerance)
      , max_iterations_(max_iterations)
      , communicator_(dof_handler.get_communicator())
      , locally_owned_(dof_handler.locally_owned_dofs())
  {
    Assert(dof_handler.get_fe().n_dofs_per_vertex() == 1 &&
             dof_handler.get_fe().n_dofs_per_cell() == 8,
           dealii::ExcMessage("LaplaceSolver needs scalar Q1 dofs"));
    dealii::DoFTools::extract_locally_relevant_dofs(dof_handler,
                                                    locally_relevant_);
    ghosted_layout_.reinit(locally_owned_, locally_relevant_, communicator_);
    dealii::DoFTools::map_dofs_to_support_points(dealii::MappingQ1<3>(),
                                                 dof_handler,
                                                 support_points_);

    lumped_mass_.reinit(locally_owned_, communicator_);
    dealii::FEValues<3> fe_values(dof_handler.get_fe(),
                                  dealii::QGauss<3>(n_quadrature_points_1d),
                                  dealii::update_values |
                                    dealii::update_JxW_values);
    const unsigned n_dofs_per_cell = dof_handler.get_fe().n_dofs_per_cell();
    std::vector<global_dof_index> dofs(n_dofs_per_cell);
    dealii::Vector<double>        cell_mass(n_dofs_per_cell);
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fe_values.reinit(cell);
          cell_mass = 0;
          for (const unsigned q : fe_values.quadrature_point_indices())
            for (unsigned i = 0; i < n_dofs_per_cell; ++i)
              cell_mass[i] += fe_values.shape_value(i, q) * fe_values.JxW(q);
          cell->get_dof_indices(dofs);
          lumped_mass_.add(dofs, cell_mass);
        }
    lumped_mass_.compress(dealii::VectorOperation::add);
  }

  dealii::IndexSet
  LaplaceSolver::boundary_dofs(const std::set<dealii::types::boundary_id> &ids,
                               const FaceFilter &filter) const
  {
    dealii::IndexSet              result(dof_handler_->n_dofs());
    std::vector<global_dof_index> face_dofs(
      dof_handler_->get_fe().n_dofs_per_face());
    for (const auto &cell : dof_handler_->active_cell_iterators())
      if (!cell->is_artificial())
        for (const auto &face : cell->face_iterators())
          if (face->at_boundary() && ids.count(face->boundary_id()) > 0 &&
              (!filter || filter(face)))
            {
              face->get_dof_indices(face_dofs);
              for (const global_dof_index dof : face_dofs)
                result.add_index(dof);
            }
    result.compress();
    return result;
  }

  dealii::Point<3>
  LaplaceSolver::lowest_vertex() const
  {
    // Lexicographic minimum over (z, x, y), reduced one coordinate at a time
    // so that every rank picks the same vertex.
    constexpr double infinity = std::numeric_limits<double>::infinity();
    dealii::Point<3> lowest(infinity, infinity, infinity);
    for (const auto &[dof, point] : support_points_)
      if (point[2] < lowest[2] ||
          (point[2] == lowest[2] &&
           (point[0] < lowest[0] ||
            (point[0] == lowest[0] && point[1] < lowest[1]))))
        lowest = point;

    const double z = dealii::Utilities::MPI::min(lowest[2], communicator_);
    const double x =
      dealii::Utilities::MPI::min(lowest[2] == z ? lowest[0] : infinity,
                                  communicator_);
    const double y = dealii::Utilities::MPI::min(
      lowest[2] == z && lowest[0] == x ? lowest[1] : infinity, communicator_);
    return dealii::Point<3>(x, y, z);
  }

  dealii::IndexSet
  LaplaceSolver::dofs_at(const dealii::Point<3> &point) const
  {
    // Vertices are distinct doubles; the tolerance only absorbs round-off.
    constexpr double same_point = 1e-12;
    dealii::IndexSet result(dof_handler_->n_dofs());
    for (const auto &[dof, support_point] : support_points_)
      if (support_point.distance(point) <= same_point)
        result.add_index(dof);
    result.compress();
    return result;
  }

  LaplaceSolver::Solution
  LaplaceSolver::solve(const std::vector<Dirichlet> &conditions) const
  {
    // The owner of a dof sees every cell around it, so it decides whether
    // the dof is held and at which value; ghosts learn it by import. This
    // keeps the constraints identical on all ranks sharing a dof.
    std::map<global_dof_index, double> owned_values;
    for (const Dirichlet &condition : conditions)
      for (const global_dof_index dof : condition.dofs)
        if (locally_owned_.is_element(dof))
          owned_values.emplace(dof, condition.value);
    Vector held(locally_owned_, communicator_);
    Vector value(locally_owned_, communicator_);
    for (const auto &[dof, dirichlet_value] : owned_values)
      {
        held[dof]  = 1;
        value[dof] = dirichlet_value;
      }
    held.compress(dealii::VectorOperation::insert);
    value.compress(dealii::VectorOperation::insert);
    Vector held_ghosted  = ghosted_vector();
    Vector value_ghosted = ghosted_vector();
    held_ghosted         = held;
    value_ghosted        = value;

    dealii::AffineConstraints<double> constraints(locally_relevant_);
    for (const global_dof_index dof : locally_relevant_)
      if (held_ghosted[dof] != 0)
        {
          constraints.add_line(dof);
          constraints.set_inhomogeneity(dof, value_ghosted[dof]);
        }
    constraints.close();

    dealii::DynamicSparsityPattern pattern(locally_relevant_);
    dealii::DoFTools::make_sparsity_pattern(*dof_handler_,
                                            pattern,
                                            constraints,
                                            false);
    dealii::SparsityTools::distribute_sparsity_pattern(pattern,
                                                       locally_owned_,
                                                       communicator_,
                                                       locally_relevant_);
    dealii::TrilinosWrappers::SparseMatrix matrix;
    matrix.reinit(locally_owned_, locally_owned_, pattern, communicator_);
    Vector rhs(locally_owned_, communicator_);

    dealii::FEValues<3> fe_values(dof_handler_->get_fe(),
                                  dealii::QGauss<3>(n_quadrature_points_1d),
                                  dealii::update_gradients |
                                    dealii::update_JxW_values);
    const unsigned n_dofs_per_cell = dof_handler_->get_fe().n_dofs_per_cell();
    dealii::FullMatrix<double>    cell_matrix(n_dofs_per_cell, n_dofs_per_cell);
    dealii::Vector<double>        cell_rhs(n_dofs_per_cell);
    std::vector<global_dof_index> dofs(n_dofs_per_cell);
    for (const auto &cell : dof_handler_->active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fe_values.reinit(cell);
          cell_matrix = 0;
          for (const unsigned q : fe_values.quadrature_point_indices())
            for (unsigned i = 0; i < n_dofs_per_cell; ++i)
              for (unsigned j = 0; j < n_dofs_per_cell; ++j)
                cell_matrix(i, j) += fe_values.shape_grad(i, q) *
                                     fe_values.shape_grad(j, q) *
                                     fe_values.JxW(q);
          cell->get_dof_indices(dofs);
          // The zero cell rhs picks up -A g from the inhomogeneities g.
          constraints.distribute_local_to_global(
            cell_matrix, cell_rhs, dofs, matrix, rhs);
        }
    matrix.compress(dealii::VectorOperation::add);
    rhs.compress(dealii::VectorOperation::add);

    dealii::TrilinosWrappers::PreconditionAMG amg;
    amg.initialize(matrix, numerics::elliptic_amg_data(2, false));

    Vector                solution(locally_owned_, communicator_);
    dealii::SolverControl control(max_iterations_, tolerance_ * rhs.l2_norm());
    dealii::SolverCG<Vector> cg(control);
    cg.solve(matrix, solution, rhs, amg);
    constraints.distribute(solution);

    Solution result{ghosted_vector(), control.last_step()};
    result.values = solution;
    return result;
  }

  LaplaceSolver::Vector
  LaplaceSolver::ghosted_vector() const
  {
    // deal.II's reinit from a vector copies its Epetra map, and Epetra's
    // maps share their data (reference counted).
    Vector vector;
    vector.reinit(ghosted_layout_);
    return vector;
  }

  LaplaceSolver::NodalProjection
  LaplaceSolver::project_to_nodes(const Vector &ghosted_solution) const
  {
    Vector                average(locally_owned_, communicator_);
    std::array<Vector, 3> gradient;
    for (Vector &component : gradient)
      component.reinit(locally_owned_, communicator_);

    dealii::FEValues<3> fe_values(dof_handler_->get_fe(),
                                  dealii::QGauss<3>(n_quadrature_points_1d),
                                  dealii::update_values |
                                    dealii::update_gradients |
                                    dealii::update_JxW_values);
    const unsigned n_dofs_per_cell = dof_handler_->get_fe().n_dofs_per_cell();
    const unsigned n_quadrature_points = fe_values.n_quadrature_points;
    std::vector<double>                   values(n_quadrature_points);
    std::vector<dealii::Tensor<1, 3>>     gradients(n_quadrature_points);
    dealii::Vector<double>                cell_average(n_dofs_per_cell);
    std::array<dealii::Vector<double>, 3> cell_gradient;
    for (auto &component : cell_gradient)
      component.reinit(n_dofs_per_cell);
    std::vector<global_dof_index> dofs(n_dofs_per_cell);

    for (const auto &cell : dof_handler_->active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fe_values.reinit(cell);
          fe_values.get_function_values(ghosted_solution, values);
          fe_values.get_function_gradients(ghosted_solution, gradients);
          cell_average = 0;
          for (auto &component : cell_gradient)
            component = 0;
          for (unsigned q = 0; q < n_quadrature_points; ++q)
            for (unsigned i = 0; i < n_dofs_per_cell; ++i)
              {
                const double weight =
                  fe_values.shape_value(i, q) * fe_values.JxW(q);
                cell_average[i] += weight * values[q];
                for (unsigned d = 0; d < 3; ++d)
                  cell_gradient[d][i] += weight * gradients[q][d];
              }
          cell->get_dof_indices(dofs);
          average.add(dofs, cell_average);
          for (unsigned d = 0; d < 3; ++d)
            gradient[d].add(dofs, cell_gradient[d]);
        }

    NodalProjection result;
    const auto      finish = [&](Vector &owned) {
      owned.compress(dealii::VectorOperation::add);
      for (const global_dof_index dof : locally_owned_)
        owned[dof] /= lumped_mass_[dof];
      owned.compress(dealii::VectorOperation::insert);
      Vector ghosted = ghosted_vector();
      ghosted        = owned;
      return ghosted;
    };
    result.average = finish(average);
    for (unsigned d = 0; d < 3; ++d)
      result.gradient[d] = finish(gradient[d]);
    return result;
  }
} // namespace solver::fibers
