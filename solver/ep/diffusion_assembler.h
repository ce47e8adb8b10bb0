// The monodomain matrices M_J and K of paper eq. (EP1), assembled fast and
// often: with mechano-electric feedback they change every mechanics step.
#pragma once

#include "solver/ep/fast_layer.h"
#include "solver/fibers/fiber_field.h"

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <array>
#include <cstdint>
#include <vector>

namespace solver::ep
{
  /**
   * The displacement gradient G = F - I as nine nodal Q1 fields on the
   * monodomain solver's dofs, ghosted, row-major (G_ij = components[3i+j]);
   * F at a quadrature point is I plus the Q1 interpolant of G (paper Sec.
   * 3.2: grad d recovered on the EP mesh, coupling/DeformationRecovery).
   * All null: F = I.
   */
  using DisplacementGradient =
    std::array<const dealii::TrilinosWrappers::MPI::Vector *, 9>;

  /**
   * Assembles, for the monodomain solver (paper eq. (EP1), Sec. 3.1),
   * \f[ M_J=\int J\varphi_i\varphi_j, \qquad
   *     S = K+\frac{\alpha}{\tau}M_J, \quad
   *     K=\int\nabla\varphi_i\cdot J\mathbf F^{-1}\mathbf D\mathbf F^{-T}
   *     \nabla\varphi_j/(\chi C_m), \f]
   * with D built from the renormalized Q1 interpolants of the nodal
   * directions pushed forward by F (paper Sec. 2.2.1) and sigma_k blended by
   * the fast layer's volume fraction per cell.
   *
   * Why not FEValues and SparseMatrix::add: with MEF the matrices are
   * rebuilt every mechanics step, and that path spent 8.5 us per cell in
   * global-index lookups, Trilinos vector element access and allocation
   * (docs/performance.md). Here every rank assembles its *owned rows* over
   * its owned and ghost cells (the ghost layer computed twice, no
   * communication), from plain arrays prepared once: the nodes' coordinates
   * and directions, each cell's dofs, and where each of its 64 entries sits
   * in the rows of the matrices (which must have the pattern of
   * DoFTools::make_sparsity_pattern, distributed). The trilinear mapping is
   * that of deal.II's MappingQ1; the 2x2x2 Gauss rule that of QGauss<3>(2).
   */
  class DiffusionAssembler
  {
  public:
    /**
     * @param dofs scalar Q1 on hexahedra, without hanging nodes.
     * @param fibers f0, s0, n0 on @p dofs, ghosted; only read here.
     * @param fast_layer its fraction() on the owned and ghost cells.
     * @param sigma_myocardium, sigma_fast (l, t, n), in the units the
     *   matrices are wanted in (already divided by chi C_m).
     * @param pattern a matrix with the pattern the matrices will have.
     */
    DiffusionAssembler(const dealii::DoFHandler<3> &dofs,
                       const fibers::FiberField    &fibers,
                       const FastLayer             &fast_layer,
                       const std::array<double, 3> &sigma_myocardium,
                       const std::array<double, 3> &sigma_fast,
                       const dealii::TrilinosWrappers::SparseMatrix &pattern);

    /**
     * Overwrites @p mass with M_J and @p system with K + @p mass_factor M_J
     * (both with @p pattern's pattern). Collective only for the check of
     * det F > 0 (throws on every rank when it fails somewhere).
     */
    void
    assemble(const DisplacementGradient             &G,
             double                                  mass_factor,
             dealii::TrilinosWrappers::SparseMatrix &mass,
             dealii::TrilinosWrappers::SparseMatrix &system) const;

  private:
    /// Copies the ghosted @p field's values at the relevant dofs, in order.
    std::vector<double>
    relevant_values(const dealii::TrilinosWrappers::MPI::Vector &field) const;

    dealii::IndexSet                             relevant_;
    std::vector<dealii::types::global_dof_index> relevant_indices_;
    MPI_Comm                                     communicator_;
    std::array<double, 3>                        sigma_myocardium_;
    std::array<double, 3>                        sigma_fast_;

    /// Per relevant dof: coordinates, then f0, s0, n0 (12 values).
    std::vector<double> nodes_;
    /// Per relevant dof: its row in the matrices, -1 if not owned.
    std::vector<int> row_;
    /// Per cell (owned and ghost): its 8 dofs (relevant-local indices).
    std::vector<std::uint32_t> cell_dofs_;
    /// Per cell: the fast layer's fraction theta_K.
    std::vector<double> theta_;
    /// Per cell, entry (i, j): position of column j in row i's values.
    std::vector<std::uint8_t> offsets_;
  };
} // namespace solver::ep
