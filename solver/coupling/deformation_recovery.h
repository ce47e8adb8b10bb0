// The displacement gradient of the mechanics mesh recovered on the nested
// electrophysiology mesh, for the mechano-electric feedback of the monodomain
// (paper Sec. 3.1 and eq. (2): J F^{-1} D F^{-T}; Salvador et al. 2020).
#pragma once

#include "solver/coupling/point_transfer.h"
#include "solver/ep/monodomain_solver.h"
#include "solver/numerics/ghost_import.h"

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/trilinos_solver.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <array>
#include <memory>

namespace solver::coupling
{
  /**
   * grad d is discontinuous across the cells of the mechanics mesh; its L2
   * projection G onto the (continuous) Q1 space of that mesh,
   *   M G_ij = \int phi grad_j d_i,
   * is interpolated at the nodes of the EP mesh, where F = I + G, J = det F
   * follow at any quadrature point. Exact for linear displacements (G is
   * then constant, in every space involved).
   */
  class DeformationRecovery
  {
  public:
    using Vector = dealii::TrilinosWrappers::MPI::Vector;

    /// @param[in] mechanics The displacement's (vector-valued) DoFHandler.
    /// @param[in] mapping The mechanics mapping.
    /// @param[in] ep The EP mesh's scalar Q1 DoFHandler.
    /// All not owned; they must outlive this object.
    DeformationRecovery(const dealii::DoFHandler<3> &mechanics,
                        const dealii::Mapping<3>    &mapping,
                        const dealii::DoFHandler<3> &ep);

    /// Recovers G from @p displacement (ghosted, on the mechanics mesh).
    void
    update(const Vector &displacement);

    /// F = I + G at the quadrature points of an EP cell (reads this object:
    /// it must outlive the function's use).
    /// G at the EP nodes, for MonodomainSolver::set_deformation (refers to
    /// this object's vectors, renewed by update()).
    ep::DisplacementGradient
    displacement_gradient() const;

    /// The recovered component G_ij on the EP mesh (ghosted).
    const Vector &
    gradient_component(unsigned i, unsigned j) const
    {
      return ep_gradient_[3 * i + j];
    }

  private:
    const dealii::DoFHandler<3> &mechanics_;
    const dealii::Mapping<3>    &mapping_;
    const dealii::DoFHandler<3> &ep_;
    dealii::FE_Q<3>              scalar_fe_;
    dealii::DoFHandler<3>        scalar_dofs_; // Q1 on the mechanics mesh
    dealii::IndexSet             relevant_;
    dealii::TrilinosWrappers::SparseMatrix                  mass_;
    dealii::SolverControl                                   direct_control_;
    std::unique_ptr<dealii::TrilinosWrappers::SolverDirect> mass_solver_;
    std::unique_ptr<PointTransfer>                          to_ep_nodes_;
    std::vector<dealii::types::global_dof_index> ep_nodes_; // owned, in order
    std::vector<unsigned int> ep_node_positions_; // of ep_nodes_ in the owned
    std::array<Vector, 9>     ep_gradient_;
    // Work vectors of fixed layouts and their ghost imports.
    Vector                                 mechanics_owned_, ep_owned_;
    std::array<Vector, 9>                  projected_; // G_ij, mechanics mesh
    std::unique_ptr<numerics::GhostImport> to_mechanics_ghosts_;
    std::unique_ptr<numerics::GhostImport> to_ep_ghosts_;
  };
} // namespace solver::coupling
