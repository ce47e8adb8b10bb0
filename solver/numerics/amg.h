// Algebraic multigrid (Trilinos ML) as every solver of heartloop sets it up:
// the Laplace problems of the fibers, the monodomain, the elasticity of the
// mechanics with its rigid-body modes.
#pragma once

#include <deal.II/base/point.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>

#include <memory>

class Epetra_MultiVector;

namespace solver::numerics
{
  /// Smoothed aggregation for an elliptic operator (aggregation threshold
  /// 0.02) with @p smoother_sweeps sweeps.
  dealii::TrilinosWrappers::PreconditionAMG::AdditionalData
  elliptic_amg_data(unsigned smoother_sweeps, bool higher_order_elements);

  /**
   * Sets up @p amg for the displacement tangent @p matrix of a vector-valued
   * FE on @p dof_handler, with the six rigid-body modes as near-null space:
   * the three translations and the infinitesimal rotations about @p centre,
   * at the support points mapped by @p mapping. @p modes keeps them alive
   * while ML refers to them.
   */
  void
  initialize_elasticity_amg(
    dealii::TrilinosWrappers::PreconditionAMG                &amg,
    const dealii::TrilinosWrappers::SparseMatrix             &matrix,
    dealii::TrilinosWrappers::PreconditionAMG::AdditionalData data,
    const dealii::DoFHandler<3>                              &dof_handler,
    const dealii::Mapping<3>                                 &mapping,
    const dealii::Point<3>                                   &centre,
    std::unique_ptr<Epetra_MultiVector>                      &modes);
} // namespace solver::numerics
