// L2 projection of grad d and its interpolation at the EP nodes.
#include "solver/coupling/deformation_recovery.h"

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/lac/trilinos_solver.h>


namespace solver::coupling
{
  DeformationRecovery::DeformationRecovery(
    const dealii::DoFHandler<3> &mechanics,
    const dealii::Mapping<3>    &mapping,
    const dealii::DoFHandler<3> &ep)
      : mechanics_(mechanics)
      , mapping_(mapping)
      , ep_(ep)
      , scalar_fe_(1)
      , scalar_dofs_(mechanics.get_triangulation())
  {
    scalar_dofs_.distribute_dofs(scalar_fe_);
    const MPI_Comm          comm  = mechanics.get_communicator();
    const dealii::IndexSet &owned = scalar_dofs_.locally_owned_dofs();
    dealii::DoFTools::extract_locally_relevant_dofs(scalar_dofs_, relevant_);
    const dealii::IndexSet &relevant = relevant_;

    // The consistent Q1 mass matrix (no constraints: no hanging nodes).
    dealii::DynamicSparsityPattern pattern(relevant);
    dealii::DoFTools::make_sparsity_pattern(scalar_dofs_, pattern);
    dealii::SparsityTools::distribute_sparsity_pattern(pattern,
                                                       owned,
                                                       comm,
                                                       relevant);
    mass_.reinit(owned, owned, pattern, comm);
    const unsigned             degree = mechanics.get_fe().degree;
    dealii::FEValues<3>        values(mapping,
                               scalar_fe_,
                               dealii::QGauss<3>(degree + 1),
                               dealii::update_values |
                                 dealii::update_JxW_values);
    const unsigned             n = scalar_fe_.n_dofs_per_cell();
    dealii::FullMatrix<double> cell_mass(n, n);
    std::vector<dealii::types::global_dof_index> dofs(n);
    for (const auto &cell : scalar_dofs_.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          values.reinit(cell);
          cell_mass = 0;
          for (unsigned q = 0; q < values.n_quadrature_points; ++q)
            for (unsigned i = 0; i < n; ++i)
              for (unsigned j = 0; j < n; ++j)
                cell_mass(i, j) += values.shape_value(i, q) *
                                   values.shape_value(j, q) * values.JxW(q);
          cell->get_dof_indices(dofs);
          mass_.add(dofs, cell_mass);
        }
    mass_.compress(dealii::VectorOperation::add);

    // The EP nodes this rank owns, where G is interpolated. Many lie on
    // vertices, edges or faces of the mechanics mesh, where locating them
    // is ambiguous (and slow); each is moved by 1e-6 of the way to the
    // centre of an EP cell around it, inside one mechanics cell. G is
    // continuous, so the value changes by O(1e-6 h |grad G|).
    const dealii::IndexSet       &ep_owned = ep.locally_owned_dofs();
    std::vector<bool>             seen(ep_owned.n_elements(), false);
    std::vector<dealii::Point<3>> points;
    for (const auto &cell : ep.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          const dealii::Point<3> centre = cell->center();
          for (const unsigned v : cell->vertex_indices())
            {
              const auto dof = cell->vertex_dof_index(v, 0);
              if (!ep_owned.is_element(dof) ||
                  seen[ep_owned.index_within_set(dof)])
                continue;
              seen[ep_owned.index_within_set(dof)] = true;
              ep_nodes_.push_back(dof);
              points.push_back(cell->vertex(v) +
                               1e-6 * (centre - cell->vertex(v)));
            }
        }
    to_ep_nodes_ = std::make_unique<PointTransfer>(scalar_dofs_, points);

    dealii::IndexSet ep_relevant;
    dealii::DoFTools::extract_locally_relevant_dofs(ep, ep_relevant);
    // One Epetra map for the nine (one of its own costs 30-70 bytes per
    // relevant dof).
    ep_gradient_[0].reinit(ep_owned, ep_relevant, ep.get_communicator());
    for (unsigned i = 1; i < ep_gradient_.size(); ++i)
      ep_gradient_[i].reinit(ep_gradient_[0]);
    ep_owned_.reinit(ep_owned, ep.get_communicator());
    for (const auto dof : ep_nodes_)
      ep_node_positions_.push_back(ep_owned.index_within_set(dof));
    to_ep_ghosts_ =
      std::make_unique<numerics::GhostImport>(ep_owned_, ep_gradient_[0]);
    mechanics_owned_.reinit(owned, comm);
    for (Vector &component : projected_)
      component.reinit(owned, relevant, comm);
    to_mechanics_ghosts_ =
      std::make_unique<numerics::GhostImport>(mechanics_owned_, projected_[0]);
    // M is fixed: its sparse LU once, nine triangular solves per update.
    mass_solver_ = std::make_unique<dealii::TrilinosWrappers::SolverDirect>(
      direct_control_,
      dealii::TrilinosWrappers::SolverDirect::AdditionalData(false,
                                                             "Amesos_Klu"));
    mass_solver_->initialize(mass_);
  }

  void
  DeformationRecovery::update(const Vector &displacement)
  {
    const MPI_Comm          comm     = mechanics_.get_communicator();
    const dealii::IndexSet &owned    = scalar_dofs_.locally_owned_dofs();
    const dealii::IndexSet &relevant = relevant_;

    // Right-hand sides b_ij = \int phi grad_j d_i, cell by cell of the
    // shared triangulation.
    std::array<Vector, 9> rhs;
    for (Vector &b : rhs)
      b.reinit(owned, relevant, comm, true);
    const unsigned                    degree = mechanics_.get_fe().degree;
    const dealii::QGauss<3>           quadrature(degree + 1);
    dealii::FEValues<3>               vector_values(mapping_,
                                      mechanics_.get_fe(),
                                      quadrature,
                                      dealii::update_gradients);
    dealii::FEValues<3>               scalar_values(mapping_,
                                      scalar_fe_,
                                      quadrature,
                                      dealii::update_values |
                                        dealii::update_JxW_values);
    const unsigned                    n_q = quadrature.size();
    const unsigned                    n   = scalar_fe_.n_dofs_per_cell();
    std::vector<dealii::Tensor<2, 3>> gradients(n_q);
    std::vector<dealii::types::global_dof_index> dofs(n);
    std::array<dealii::Vector<double>, 9>        cell_rhs;
    for (auto &b : cell_rhs)
      b.reinit(n);
    const dealii::FEValuesExtractors::Vector displacement_part(0);
    auto scalar_cell = scalar_dofs_.begin_active();
    for (const auto &cell : mechanics_.active_cell_iterators())
      {
        if (cell->is_locally_owned())
          {
            vector_values.reinit(cell);
            scalar_values.reinit(scalar_cell);
            vector_values[displacement_part].get_function_gradients(
              displacement, gradients);
            for (auto &b : cell_rhs)
              b = 0;
            for (unsigned q = 0; q < n_q; ++q)
              for (unsigned i = 0; i < n; ++i)
                {
                  const double phi_dx =
                    scalar_values.shape_value(i, q) * scalar_values.JxW(q);
                  for (unsigned c = 0; c < 9; ++c)
                    cell_rhs[c](i) += gradients[q][c / 3][c % 3] * phi_dx;
                }
            scalar_cell->get_dof_indices(dofs);
            for (unsigned c = 0; c < 9; ++c)
              rhs[c].add(dofs, cell_rhs[c]);
          }
        ++scalar_cell;
      }

    // G_ij = M^{-1} b_ij on the mechanics mesh, then at the EP nodes (all
    // nine components in one transfer).
    std::array<const Vector *, 9> fields;
    for (unsigned c = 0; c < 9; ++c)
      {
        rhs[c].compress(dealii::VectorOperation::add);
        mass_solver_->solve(mechanics_owned_, rhs[c]);
        to_mechanics_ghosts_->copy(mechanics_owned_, projected_[c]);
        fields[c] = &projected_[c];
      }
    const std::vector<std::array<double, 9>> at_nodes =
      to_ep_nodes_->values<9>(fields);
    for (unsigned c = 0; c < 9; ++c)
      {
        double *values = ep_owned_.begin();
        for (unsigned k = 0; k < ep_nodes_.size(); ++k)
          values[ep_node_positions_[k]] = at_nodes[k][c];
        to_ep_ghosts_->copy(ep_owned_, ep_gradient_[c]);
      }
  }

  ep::DisplacementGradient
  DeformationRecovery::displacement_gradient() const
  {
    ep::DisplacementGradient G;
    for (unsigned c = 0; c < 9; ++c)
      G[c] = &ep_gradient_[c];
    return G;
  }
} // namespace solver::coupling
