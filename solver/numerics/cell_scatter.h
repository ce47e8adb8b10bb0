// Adding cell matrices and vectors into the distributed system, with the
// positions of the entries found once instead of at every assembly.
#pragma once

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <cstdint>
#include <vector>

namespace solver::numerics
{
  /**
   * What AffineConstraints::distribute_local_to_global() does for the
   * locally owned cells of @p dofs, in the same order of additions (so with
   * the same result, bit for bit), without its per-entry global-index
   * searches: for each owned row of each cell the position of every column
   * in the row's values is found once, at construction.
   *
   * Why: a mechanics tangent assembly spent about a third of its time in
   * Epetra's index searches (docs/performance.md, issue 19).
   *
   * A cell with a constrained dof goes through the constraints as before;
   * a row owned by another rank goes through SparseMatrix::add() and its
   * compress(), as before. The matrix must keep the sparsity pattern it had
   * at construction (fill-completed, storage optimized), and the vectors the
   * owned index set of its rows.
   */
  class CellScatter
  {
  public:
    using CellIterator =
      dealii::TriaActiveIterator<dealii::DoFCellAccessor<3, 3, false>>;

    CellScatter(const dealii::DoFHandler<3>                  &dofs,
                const dealii::AffineConstraints<double>      &constraints,
                const dealii::TrilinosWrappers::SparseMatrix &matrix);

    /// Adds @p cell_matrix into @p matrix and @p cell_vector into @p vector;
    /// @p dof_indices are the dofs of the locally owned @p cell.
    void
    add(const CellIterator                                 &cell,
        const dealii::FullMatrix<double>                   &cell_matrix,
        const dealii::Vector<double>                       &cell_vector,
        const std::vector<dealii::types::global_dof_index> &dof_indices,
        dealii::TrilinosWrappers::SparseMatrix             &matrix,
        dealii::TrilinosWrappers::MPI::Vector              &vector) const;

    /// Adds @p cell_vector into @p vector.
    void
    add(const CellIterator                                 &cell,
        const dealii::Vector<double>                       &cell_vector,
        const std::vector<dealii::types::global_dof_index> &dof_indices,
        dealii::TrilinosWrappers::MPI::Vector              &vector) const;

  private:
    static constexpr int constrained = -1;

    const dealii::AffineConstraints<double> &constraints_;
    unsigned                                 n_dofs_per_cell_;
    /// Per active cell index: its slot below, or `constrained` (and for
    /// cells not owned).
    std::vector<int> slot_;
    /// Per slot and cell dof: its local row, -1 where not owned.
    std::vector<int> row_;
    /// Per slot and entry (i, j): the position of column j in row i's
    /// values (owned rows only).
    std::vector<std::uint16_t> offsets_;
  };
} // namespace solver::numerics
