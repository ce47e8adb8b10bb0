#include "solver/numerics/cell_scatter.h"

#include <deal.II/base/exceptions.h>
#include <deal.II/lac/trilinos_index_access.h>

#include <Epetra_CrsMatrix.h>
#include <Epetra_FEVector.h>

#include <limits>

namespace solver::numerics
{
  namespace
  {
    using dealii::types::global_dof_index;
    using TrilinosIndex = dealii::TrilinosWrappers::types::int_type;

    /// The values of the owned rows of @p matrix, row after row.
    double *
    matrix_values(dealii::TrilinosWrappers::SparseMatrix &matrix,
                  int                                   *&row_begin)
    {
      int    *columns = nullptr;
      double *values  = nullptr;
      AssertThrow(matrix.trilinos_matrix().ExtractCrsDataPointers(row_begin,
                                                                  columns,
                                                                  values) == 0,
                  dealii::ExcMessage("CellScatter: the matrix's storage is "
                                     "not optimized"));
      return values;
    }
  } // namespace

  CellScatter::CellScatter(const dealii::DoFHandler<3>             &dofs,
                           const dealii::AffineConstraints<double> &constraints,
                           const dealii::TrilinosWrappers::SparseMatrix &matrix)
      : constraints_(constraints)
      , n_dofs_per_cell_(dofs.get_fe().n_dofs_per_cell())
      , slot_(dofs.get_triangulation().n_active_cells(), constrained)
  {
    const Epetra_CrsMatrix &epetra = matrix.trilinos_matrix();
    AssertThrow(epetra.Filled() && epetra.StorageOptimized(),
                dealii::ExcMessage("CellScatter: the matrix must be "
                                   "fill-completed with optimized storage"));
    const Epetra_Map             &rows    = epetra.RowMap();
    const Epetra_Map             &columns = epetra.ColMap();
    const unsigned                n       = n_dofs_per_cell_;
    std::vector<global_dof_index> cell_dofs(n);
    int                           slots = 0;
    for (const auto &cell : dofs.active_cell_iterators())
      {
        if (!cell->is_locally_owned())
          continue;
        cell->get_dof_indices(cell_dofs);
        bool has_constraint = false;
        for (const global_dof_index dof : cell_dofs)
          has_constraint |= constraints.is_constrained(dof);
        if (has_constraint)
          continue;
        slot_[cell->active_cell_index()] = slots++;
        for (unsigned i = 0; i < n; ++i)
          {
            const int row = rows.LID(static_cast<TrilinosIndex>(cell_dofs[i]));
            row_.push_back(row);
            int     n_in_row      = 0;
            int    *row_columns   = nullptr;
            double *unused_values = nullptr;
            if (row >= 0)
              epetra.ExtractMyRowView(row,
                                      n_in_row,
                                      unused_values,
                                      row_columns);
            AssertThrow(n_in_row <= std::numeric_limits<std::uint16_t>::max(),
                        dealii::ExcMessage("CellScatter: a row is too long"));
            for (unsigned j = 0; j < n; ++j)
              {
                int       offset = row >= 0 ? -1 : 0;
                const int column =
                  columns.LID(static_cast<TrilinosIndex>(cell_dofs[j]));
                for (int e = 0; e < n_in_row && offset < 0; ++e)
                  if (row_columns[e] == column)
                    offset = e;
                AssertThrow(offset >= 0,
                            dealii::ExcMessage(
                              "CellScatter: the matrix lacks an entry of a "
                              "cell (not the pattern of its dofs)"));
                offsets_.push_back(static_cast<std::uint16_t>(offset));
              }
          }
      }
  }

  void
  CellScatter::add(
    const CellIterator                                 &cell,
    const dealii::FullMatrix<double>                   &cell_matrix,
    const dealii::Vector<double>                       &cell_vector,
    const std::vector<dealii::types::global_dof_index> &dof_indices,
    dealii::TrilinosWrappers::SparseMatrix             &matrix,
    dealii::TrilinosWrappers::MPI::Vector              &vector) const
  {
    const int slot = slot_[cell->active_cell_index()];
    if (slot == constrained)
      {
        constraints_.distribute_local_to_global(
          cell_matrix, cell_vector, dof_indices, matrix, vector);
        return;
      }
    const unsigned n         = n_dofs_per_cell_;
    int           *row_begin = nullptr;
    double *const  values    = matrix_values(matrix, row_begin);
    double *const  entries   = vector.trilinos_vector()[0];
    const int     *rows      = &row_[n * slot];
    for (unsigned i = 0; i < n; ++i)
      {
        const double *cell_row = &cell_matrix(i, 0);
        if (rows[i] < 0) // another rank's row
          {
            matrix.add(dof_indices[i], n, dof_indices.data(), cell_row, false);
            vector.add(1, &dof_indices[i], cell_vector.data() + i);
            continue;
          }
        double *const              row     = values + row_begin[rows[i]];
        const std::uint16_t *const offsets = &offsets_[n * (n * slot + i)];
        for (unsigned j = 0; j < n; ++j)
          row[offsets[j]] += cell_row[j];
        entries[rows[i]] += cell_vector(i);
      }
  }

  void
  CellScatter::add(
    const CellIterator                                 &cell,
    const dealii::Vector<double>                       &cell_vector,
    const std::vector<dealii::types::global_dof_index> &dof_indices,
    dealii::TrilinosWrappers::MPI::Vector              &vector) const
  {
    const int slot = slot_[cell->active_cell_index()];
    if (slot == constrained)
      {
        constraints_.distribute_local_to_global(cell_vector,
                                                dof_indices,
                                                vector);
        return;
      }
    const unsigned n       = n_dofs_per_cell_;
    double *const  entries = vector.trilinos_vector()[0];
    const int     *rows    = &row_[n * slot];
    for (unsigned i = 0; i < n; ++i)
      if (rows[i] < 0)
        vector.add(1, &dof_indices[i], cell_vector.data() + i);
      else
        entries[rows[i]] += cell_vector(i);
  }
} // namespace solver::numerics
