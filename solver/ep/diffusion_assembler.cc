// Fast assembly of the monodomain matrices on owned rows (see the header).
#include "solver/ep/diffusion_assembler.h"

#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/tensor.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/lac/trilinos_index_access.h>

#include <Epetra_CrsMatrix.h>
#include <Epetra_Map.h>
#include <Epetra_MultiVector.h>

#include <cmath>
#include <limits>

namespace solver::ep
{
  namespace
  {
    using dealii::Tensor;
    using dealii::types::global_dof_index;
    using TrilinosIndex = dealii::TrilinosWrappers::types::int_type;

    constexpr unsigned     n_vertices = 8, n_points = 8, n_entries = 64;
    constexpr std::uint8_t not_in_row =
      std::numeric_limits<std::uint8_t>::max();

    /// The Q1 shape functions and their reference gradients at the 2x2x2
    /// Gauss points; vertex v at (v & 1, v >> 1 & 1, v >> 2 & 1), point q
    /// likewise (x fastest, as QGauss<3>).
    struct ReferenceCell
    {
      double value[n_points][n_vertices];
      double gradient[n_points][n_vertices][3];

      ReferenceCell()
      {
        const double g[2] = {0.5 - 0.5 / std::sqrt(3.0),
                             0.5 + 0.5 / std::sqrt(3.0)};
        for (unsigned q = 0; q < n_points; ++q)
          for (unsigned v = 0; v < n_vertices; ++v)
            {
              double factor[3], derivative[3];
              for (unsigned d = 0; d < 3; ++d)
                {
                  const double xi = g[q >> d & 1];
                  const bool   up = v >> d & 1;
                  factor[d]       = up ? xi : 1 - xi;
                  derivative[d]   = up ? 1 : -1;
                }
              value[q][v]       = factor[0] * factor[1] * factor[2];
              gradient[q][v][0] = derivative[0] * factor[1] * factor[2];
              gradient[q][v][1] = factor[0] * derivative[1] * factor[2];
              gradient[q][v][2] = factor[0] * factor[1] * derivative[2];
            }
      }
    };

    const ReferenceCell &
    reference_cell()
    {
      static const ReferenceCell cell;
      return cell;
    }

    constexpr double gauss_weight = 0.125;

    /// Row @p row's values in @p matrix (owned rows, fill-completed).
    double *
    row_values(const dealii::TrilinosWrappers::SparseMatrix &matrix,
               const int                                     row)
    {
      int     n_entries_in_row = 0;
      double *values           = nullptr;
      matrix.trilinos_matrix().ExtractMyRowView(row, n_entries_in_row, values);
      return values;
    }
  } // namespace

  DiffusionAssembler::DiffusionAssembler(
    const dealii::DoFHandler<3>                  &dofs,
    const fibers::FiberField                     &fibers,
    const FastLayer                              &fast_layer,
    const std::array<double, 3>                  &sigma_myocardium,
    const std::array<double, 3>                  &sigma_fast,
    const dealii::TrilinosWrappers::SparseMatrix &pattern)
      : communicator_(dofs.get_communicator())
      , sigma_myocardium_(sigma_myocardium)
      , sigma_fast_(sigma_fast)
  {
    AssertThrow(dofs.get_fe().n_dofs_per_cell() == n_vertices &&
                  dofs.get_fe().n_components() == 1,
                dealii::ExcMessage("DiffusionAssembler needs scalar Q1"));
    dealii::DoFTools::extract_locally_relevant_dofs(dofs, relevant_);
    relevant_.fill_index_vector(relevant_indices_);
    const unsigned n_relevant = relevant_.n_elements();
    nodes_.assign(12 * n_relevant, 0.0);
    row_.assign(n_relevant, -1);

    const Epetra_CrsMatrix &matrix = pattern.trilinos_matrix();
    const Epetra_Map       &rows   = matrix.RowMap();
    const Epetra_Map       &cols   = matrix.ColMap();
    const std::array<const std::array<fibers::FiberField::Vector, 3> *, 3>
      directions{{&fibers.f0, &fibers.s0, &fibers.n0}};
    for (unsigned r = 0; r < n_relevant; ++r)
      {
        const global_dof_index dof = relevant_indices_[r];
        row_[r]                    = rows.LID(static_cast<TrilinosIndex>(dof));
        for (unsigned k = 0; k < 3; ++k)
          for (unsigned d = 0; d < 3; ++d)
            nodes_[12 * r + 3 + 3 * k + d] = (*directions[k])[d][dof];
      }

    std::vector<global_dof_index> cell_dofs(n_vertices);
    for (const auto &cell : dofs.active_cell_iterators())
      {
        if (cell->is_artificial())
          continue;
        cell->get_dof_indices(cell_dofs);
        std::array<std::uint32_t, n_vertices> local;
        bool                                  has_owned_row = false;
        for (unsigned v = 0; v < n_vertices; ++v)
          {
            local[v] = relevant_.index_within_set(cell_dofs[v]);
            for (unsigned d = 0; d < 3; ++d)
              nodes_[12 * local[v] + d] = cell->vertex(v)[d];
            has_owned_row |= row_[local[v]] >= 0;
          }
        if (!has_owned_row) // a ghost cell touching only others' rows
          continue;
        for (unsigned i = 0; i < n_vertices; ++i)
          {
            const int row      = row_[local[i]];
            int       n_in_row = 0;
            int      *columns  = nullptr;
            double   *values   = nullptr;
            if (row >= 0)
              matrix.ExtractMyRowView(row, n_in_row, values, columns);
            for (unsigned j = 0; j < n_vertices; ++j)
              {
                std::uint8_t offset = not_in_row;
                const int    column =
                  cols.LID(static_cast<TrilinosIndex>(cell_dofs[j]));
                for (int e = 0; e < n_in_row; ++e)
                  if (columns[e] == column)
                    offset = static_cast<std::uint8_t>(e);
                AssertThrow(row < 0 || (offset != not_in_row && n_in_row < 255),
                            dealii::ExcMessage(
                              "DiffusionAssembler: the matrix lacks an entry "
                              "of a cell (not the pattern of its dofs)"));
                offsets_.push_back(offset);
              }
          }
        cell_dofs_.insert(cell_dofs_.end(), local.begin(), local.end());
        theta_.push_back(fast_layer.fraction(cell->active_cell_index()));
      }
  }

  std::vector<double>
  DiffusionAssembler::relevant_values(
    const dealii::TrilinosWrappers::MPI::Vector &field) const
  {
    const unsigned            n_relevant = relevant_.n_elements();
    std::vector<double>       values(n_relevant);
    const Epetra_MultiVector &local = field.trilinos_vector();
    const Epetra_BlockMap    &map   = local.Map();
    // A vector ghosted on this relevant set stores it in order: copy.
    bool in_order = map.NumMyElements() == static_cast<int>(n_relevant);
    for (unsigned r = 0; in_order && r < n_relevant; ++r)
      in_order = static_cast<global_dof_index>(
                   dealii::TrilinosWrappers::global_index(map, r)) ==
                 relevant_indices_[r];
    for (unsigned r = 0; r < n_relevant; ++r)
      values[r] = in_order ? local[0][r] : field[relevant_indices_[r]];
    return values;
  }

  void
  DiffusionAssembler::assemble(
    const DisplacementGradient             &G,
    const double                            mass_factor,
    dealii::TrilinosWrappers::SparseMatrix &mass,
    dealii::TrilinosWrappers::SparseMatrix &system) const
  {
    const ReferenceCell &reference = reference_cell();
    const bool           deformed  = G[0] != nullptr;
    // G at the relevant dofs, node by node (9 values each).
    std::vector<double> gradient;
    if (deformed)
      {
        gradient.assign(9 * relevant_.n_elements(), 0.0);
        for (unsigned c = 0; c < 9; ++c)
          {
            const std::vector<double> component = relevant_values(*G[c]);
            for (unsigned r = 0; r < component.size(); ++r)
              gradient[9 * r + c] = component[r];
          }
      }

    mass                         = 0;
    system                       = 0;
    const int             n_rows = mass.trilinos_matrix().NumMyRows();
    std::vector<double *> mass_rows(n_rows), system_rows(n_rows);
    for (int r = 0; r < n_rows; ++r)
      {
        mass_rows[r]   = row_values(mass, r);
        system_rows[r] = row_values(system, r);
      }

    bool           inverted = false;
    const unsigned n_cells  = theta_.size();
    for (unsigned c = 0; c < n_cells; ++c)
      {
        const std::uint32_t  *dofs = &cell_dofs_[n_vertices * c];
        std::array<double, 3> sigma;
        for (unsigned k = 0; k < 3; ++k)
          sigma[k] = sigma_myocardium_[k] +
                     theta_[c] * (sigma_fast_[k] - sigma_myocardium_[k]);

        double cell_mass[n_vertices][n_vertices]      = {};
        double cell_stiffness[n_vertices][n_vertices] = {};
        for (unsigned q = 0; q < n_points; ++q)
          {
            const double(&phi)[n_vertices]     = reference.value[q];
            const double(&dphi)[n_vertices][3] = reference.gradient[q];
            // The trilinear map's Jacobian dx_a/dxi_b and the directions.
            Tensor<2, 3> jacobian, F = dealii::unit_symmetric_tensor<3>();
            std::array<Tensor<1, 3>, 3> a;
            for (unsigned v = 0; v < n_vertices; ++v)
              {
                const double *node = &nodes_[12 * dofs[v]];
                for (unsigned i = 0; i < 3; ++i)
                  for (unsigned j = 0; j < 3; ++j)
                    jacobian[i][j] += node[i] * dphi[v][j];
                for (unsigned k = 0; k < 3; ++k)
                  for (unsigned d = 0; d < 3; ++d)
                    a[k][d] += phi[v] * node[3 + 3 * k + d];
                if (deformed)
                  {
                    const double *g = &gradient[9 * dofs[v]];
                    for (unsigned i = 0; i < 3; ++i)
                      for (unsigned j = 0; j < 3; ++j)
                        F[i][j] += phi[v] * g[3 * i + j];
                  }
              }
            const double JxW = dealii::determinant(jacobian) * gauss_weight;
            const Tensor<2, 3> inverse_jacobian_T =
              dealii::transpose(dealii::invert(jacobian));

            // Paper Sec. 2.2.1: D from the renormalized interpolants of the
            // nodal directions, pushed forward by F, then pulled back.
            Tensor<2, 3> D;
            for (unsigned k = 0; k < 3; ++k)
              {
                const Tensor<1, 3> Fa = F * (a[k] / a[k].norm());
                D += sigma[k] / (Fa * Fa) * dealii::outer_product(Fa, Fa);
              }
            const double J = dealii::determinant(F);
            if (!(J > 0)) // reported on all ranks after the loop
              {
                inverted = true;
                continue;
              }
            const Tensor<2, 3> F_inverse = dealii::invert(F);
            const Tensor<2, 3> D_reference =
              J * F_inverse * D * dealii::transpose(F_inverse);

            std::array<Tensor<1, 3>, n_vertices> grad, flux;
            for (unsigned v = 0; v < n_vertices; ++v)
              {
                Tensor<1, 3> reference_gradient;
                for (unsigned d = 0; d < 3; ++d)
                  reference_gradient[d] = dphi[v][d];
                grad[v] = inverse_jacobian_T * reference_gradient;
                flux[v] = D_reference * grad[v];
              }
            // Both matrices are symmetric: the upper triangle, mirrored
            // below.
            const double JJxW = J * JxW;
            for (unsigned i = 0; i < n_vertices; ++i)
              for (unsigned j = i; j < n_vertices; ++j)
                {
                  cell_mass[i][j] += JJxW * phi[i] * phi[j];
                  cell_stiffness[i][j] += JxW * (flux[i] * grad[j]);
                }
          }
        for (unsigned i = 0; i < n_vertices; ++i)
          for (unsigned j = 0; j < i; ++j)
            {
              cell_mass[i][j]      = cell_mass[j][i];
              cell_stiffness[i][j] = cell_stiffness[j][i];
            }

        const std::uint8_t *offsets = &offsets_[n_entries * c];
        for (unsigned i = 0; i < n_vertices; ++i)
          {
            const int row = row_[dofs[i]];
            if (row < 0)
              continue;
            double *m = mass_rows[row], *s = system_rows[row];
            for (unsigned j = 0; j < n_vertices; ++j)
              {
                const unsigned e = offsets[n_vertices * i + j];
                m[e] += cell_mass[i][j];
                s[e] += cell_stiffness[i][j] + mass_factor * cell_mass[i][j];
              }
          }
      }
    AssertThrow(dealii::Utilities::MPI::max(inverted ? 1 : 0, communicator_) ==
                  0,
                dealii::ExcMessage("deformation gradient with det F <= 0 on "
                                   "the electrophysiology mesh"));
  }
} // namespace solver::ep
