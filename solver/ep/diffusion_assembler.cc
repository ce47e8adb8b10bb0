// Fast assembly of the monodomain matrices on owned rows (see the header).
#include "solver/ep/diffusion_assembler.h"

#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/lac/trilinos_index_access.h>

#include <Epetra_CrsMatrix.h>
#include <Epetra_Map.h>
#include <Epetra_MultiVector.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace solver::ep
{
  namespace
  {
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

    /// Cells assembled together (8 doubles: one AVX-512 register).
    constexpr unsigned lanes = 8;
    /// Entries of a symmetric 8 x 8 matrix's upper triangle.
    constexpr unsigned n_upper = n_vertices * (n_vertices + 1) / 2;

    /// Position of (i, j) in the upper triangle stored row by row.
    constexpr unsigned
    upper_index(const unsigned i, const unsigned j)
    {
      const unsigned r = i < j ? i : j, c = i < j ? j : i;
      return r * n_vertices - r * (r - 1) / 2 + (c - r);
    }

    static_assert(upper_index(7, 7) == n_upper - 1 && upper_index(1, 0) == 1);

    /// The cofactor matrices C = det(M) M^{-T} of the row-major 3x3
    /// matrices @p M of a batch, and their determinants.
    void
    cofactor(const double (&M)[9][lanes],
             double (&C)[9][lanes],
             double (&det)[lanes])
    {
      for (unsigned l = 0; l < lanes; ++l)
        {
          C[0][l] = M[4][l] * M[8][l] - M[5][l] * M[7][l];
          C[1][l] = M[5][l] * M[6][l] - M[3][l] * M[8][l];
          C[2][l] = M[3][l] * M[7][l] - M[4][l] * M[6][l];
          C[3][l] = M[2][l] * M[7][l] - M[1][l] * M[8][l];
          C[4][l] = M[0][l] * M[8][l] - M[2][l] * M[6][l];
          C[5][l] = M[1][l] * M[6][l] - M[0][l] * M[7][l];
          C[6][l] = M[1][l] * M[5][l] - M[2][l] * M[4][l];
          C[7][l] = M[2][l] * M[3][l] - M[0][l] * M[5][l];
          C[8][l] = M[0][l] * M[4][l] - M[1][l] * M[3][l];
          det[l]  = M[0][l] * C[0][l] + M[1][l] * C[1][l] + M[2][l] * C[2][l];
        }
    }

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

    // Cells in batches of `lanes`, every quantity an array over the batch's
    // cells: the loops over the lanes are what the vector units run (one
    // cell at a time, the 3x3 algebra did not vectorize). The last batch
    // repeats its last cell in the unused lanes, which add nothing.
    bool           inverted = false;
    const unsigned n_cells  = theta_.size();
    for (unsigned first = 0; first < n_cells; first += lanes)
      {
        const unsigned n_used = std::min(lanes, n_cells - first);
        unsigned       cell[lanes];
        for (unsigned l = 0; l < lanes; ++l)
          cell[l] = first + std::min(l, n_used - 1);

        // The vertices' coordinates, directions and G, gathered once.
        alignas(64) double x[n_vertices][3][lanes],
          a_node[n_vertices][9][lanes], g_node[n_vertices][9][lanes];
        alignas(64) double sigma[3][lanes];
        for (unsigned l = 0; l < lanes; ++l)
          {
            const std::uint32_t *dofs = &cell_dofs_[n_vertices * cell[l]];
            for (unsigned v = 0; v < n_vertices; ++v)
              {
                const double *node = &nodes_[12 * dofs[v]];
                for (unsigned i = 0; i < 3; ++i)
                  x[v][i][l] = node[i];
                for (unsigned c = 0; c < 9; ++c)
                  a_node[v][c][l] = node[3 + c];
                for (unsigned c = 0; c < 9; ++c)
                  g_node[v][c][l] = deformed ? gradient[9 * dofs[v] + c] : 0.0;
              }
            for (unsigned k = 0; k < 3; ++k)
              sigma[k][l] =
                sigma_myocardium_[k] +
                theta_[cell[l]] * (sigma_fast_[k] - sigma_myocardium_[k]);
          }

        alignas(64) double cell_mass[n_upper][lanes]      = {};
        alignas(64) double cell_stiffness[n_upper][lanes] = {};
        bool               batch_inverted                 = false;
        for (unsigned q = 0; q < n_points; ++q)
          {
            const double(&phi)[n_vertices]     = reference.value[q];
            const double(&dphi)[n_vertices][3] = reference.gradient[q];
            // The trilinear map's Jacobian dx_i/dxi_j, the directions a_k
            // (component d: a[3k + d]) and F = I + G, interpolated.
            alignas(64) double jacobian[9][lanes] = {}, a[9][lanes] = {},
                               F[9][lanes];
            for (unsigned c = 0; c < 9; ++c)
              for (unsigned l = 0; l < lanes; ++l)
                F[c][l] = c % 4 == 0 ? 1.0 : 0.0;
            for (unsigned v = 0; v < n_vertices; ++v)
              for (unsigned c = 0; c < 9; ++c)
                for (unsigned l = 0; l < lanes; ++l)
                  {
                    jacobian[c][l] += x[v][c / 3][l] * dphi[v][c % 3];
                    a[c][l] += phi[v] * a_node[v][c][l];
                    F[c][l] += phi[v] * g_node[v][c][l];
                  }

            alignas(64) double JxW[lanes], J[lanes], C[9][lanes],
              inverse_jacobian_T[9][lanes], D[9][lanes] = {},
                                            D_reference[9][lanes];
            cofactor(jacobian, inverse_jacobian_T, JxW);
            for (unsigned l = 0; l < lanes; ++l)
              {
                const double inverse = 1.0 / JxW[l];
                for (unsigned c = 0; c < 9; ++c)
                  inverse_jacobian_T[c][l] *= inverse;
                JxW[l] *= gauss_weight;
              }

            // Paper Sec. 2.2.1: D from the nodal directions' interpolants
            // pushed forward by F, D = sum_k sigma_k (F a_k)(F a_k)^T /
            // |F a_k|^2 (the renormalization of a_k cancels), then pulled
            // back: J F^{-1} D F^{-T} = cof(F)^T D cof(F) / J.
            for (unsigned k = 0; k < 3; ++k)
              {
                alignas(64) double Fa[3][lanes], scale[lanes];
                for (unsigned i = 0; i < 3; ++i)
                  for (unsigned l = 0; l < lanes; ++l)
                    Fa[i][l] = F[3 * i][l] * a[3 * k][l] +
                               F[3 * i + 1][l] * a[3 * k + 1][l] +
                               F[3 * i + 2][l] * a[3 * k + 2][l];
                for (unsigned l = 0; l < lanes; ++l)
                  scale[l] =
                    sigma[k][l] / (Fa[0][l] * Fa[0][l] + Fa[1][l] * Fa[1][l] +
                                   Fa[2][l] * Fa[2][l]);
                for (unsigned i = 0; i < 3; ++i)
                  for (unsigned j = 0; j < 3; ++j)
                    for (unsigned l = 0; l < lanes; ++l)
                      D[3 * i + j][l] += scale[l] * Fa[i][l] * Fa[j][l];
              }
            cofactor(F, C, J);
            for (unsigned l = 0; l < n_used; ++l)
              batch_inverted |= !(J[l] > 0);
            // D_reference = C^T (D C) / J, C the cofactor of F.
            alignas(64) double DC[9][lanes];
            for (unsigned i = 0; i < 3; ++i)
              for (unsigned j = 0; j < 3; ++j)
                for (unsigned l = 0; l < lanes; ++l)
                  DC[3 * i + j][l] = D[3 * i][l] * C[j][l] +
                                     D[3 * i + 1][l] * C[3 + j][l] +
                                     D[3 * i + 2][l] * C[6 + j][l];
            for (unsigned i = 0; i < 3; ++i)
              for (unsigned j = 0; j < 3; ++j)
                for (unsigned l = 0; l < lanes; ++l)
                  D_reference[3 * i + j][l] =
                    (C[i][l] * DC[j][l] + C[3 + i][l] * DC[3 + j][l] +
                     C[6 + i][l] * DC[6 + j][l]) /
                    J[l];

            // Physical gradients and fluxes of the shape functions.
            alignas(64) double grad[n_vertices][3][lanes],
              flux[n_vertices][3][lanes];
            for (unsigned v = 0; v < n_vertices; ++v)
              for (unsigned i = 0; i < 3; ++i)
                for (unsigned l = 0; l < lanes; ++l)
                  grad[v][i][l] =
                    inverse_jacobian_T[3 * i][l] * dphi[v][0] +
                    inverse_jacobian_T[3 * i + 1][l] * dphi[v][1] +
                    inverse_jacobian_T[3 * i + 2][l] * dphi[v][2];
            for (unsigned v = 0; v < n_vertices; ++v)
              for (unsigned i = 0; i < 3; ++i)
                for (unsigned l = 0; l < lanes; ++l)
                  flux[v][i][l] = D_reference[3 * i][l] * grad[v][0][l] +
                                  D_reference[3 * i + 1][l] * grad[v][1][l] +
                                  D_reference[3 * i + 2][l] * grad[v][2][l];
            // Both matrices are symmetric: the upper triangle.
            unsigned e = 0;
            for (unsigned i = 0; i < n_vertices; ++i)
              for (unsigned j = i; j < n_vertices; ++j, ++e)
                {
                  const double phi_ij = phi[i] * phi[j];
                  for (unsigned l = 0; l < lanes; ++l)
                    {
                      cell_mass[e][l] += J[l] * JxW[l] * phi_ij;
                      cell_stiffness[e][l] +=
                        JxW[l] * (flux[i][0][l] * grad[j][0][l] +
                                  flux[i][1][l] * grad[j][1][l] +
                                  flux[i][2][l] * grad[j][2][l]);
                    }
                }
          }
        inverted |= batch_inverted;

        for (unsigned l = 0; l < n_used; ++l)
          {
            const std::uint32_t *dofs    = &cell_dofs_[n_vertices * cell[l]];
            const std::uint8_t  *offsets = &offsets_[n_entries * cell[l]];
            for (unsigned i = 0; i < n_vertices; ++i)
              {
                const int row = row_[dofs[i]];
                if (row < 0)
                  continue;
                double *m = mass_rows[row], *s = system_rows[row];
                for (unsigned j = 0; j < n_vertices; ++j)
                  {
                    const unsigned upper   = upper_index(i, j);
                    const unsigned offset  = offsets[n_vertices * i + j];
                    const double   mass_ij = cell_mass[upper][l];
                    m[offset] += mass_ij;
                    s[offset] +=
                      cell_stiffness[upper][l] + mass_factor * mass_ij;
                  }
              }
          }
      }
    AssertThrow(dealii::Utilities::MPI::max(inverted ? 1 : 0, communicator_) ==
                  0,
                dealii::ExcMessage("deformation gradient with det F <= 0 on "
                                   "the electrophysiology mesh"));
  }
} // namespace solver::ep
