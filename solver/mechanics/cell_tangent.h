// The volume part of one cell's Newton tangent (paper eq. (8): the stress
// term S(d, T_a) and the BDF1 inertia), accumulated in node blocks so that
// the inner loops run over contiguous node arrays and vectorize.
#pragma once

#include <deal.II/base/tensor.h>
#include <deal.II/fe/fe.h>
#include <deal.II/lac/full_matrix.h>

#include <vector>

namespace solver::mechanics
{
  /**
   * The cell tangent of a vector Lagrange element phi_{(I,a)} = N_I e_a:
   * \f[ K_{(I,a)(J,b)} = \sum_q \nabla N_I\cdot\mathbb A_{a\cdot b\cdot}
   *     \nabla N_J\,dx_q + \sum_q c_q N_I N_J\,\delta_{ab}, \f]
   * stored as the blocks K_ab[I][J], a <= b (the other three follow from
   * the major symmetry A_ijkl = A_klij of a hyperelastic tangent, which the
   * Guccione and active-stress laws have), and one mass block.
   *
   * Why: the same sums over the 24 x 24 entries with deal.II tensors cost
   * about 10 us per Q1 cell, mostly scalar loops with the component of each
   * dof looked up (docs/performance.md, issue 19); here a point costs about
   * 1 600 multiply-adds in loops of length n_nodes.
   */
  class CellTangent
  {
  public:
    /// @p fe: FESystem(FE_Q(p), 3) or any element of three equal scalar
    /// Lagrange components.
    explicit CellTangent(const dealii::FiniteElement<3> &fe);

    unsigned
    n_nodes() const
    {
      return n_nodes_;
    }

    /// Dof of the cell for component @p a of node @p I.
    unsigned
    dof(const unsigned I, const unsigned a) const
    {
      return dof_[3 * I + a];
    }

    /// Sets the tangent to zero.
    void
    reset();

    /**
     * Adds \f$\nabla N_I\cdot\mathbb A_{a\cdot b\cdot}\nabla N_J\,dx\f$.
     * @p gradients holds the scalar shape gradients component-major:
     * gradients[m * n_nodes() + I] = d N_I / d x_m.
     * @p A must have the major symmetry (not checked).
     */
    void
    add_stress(const dealii::Tensor<4, 3> &A,
               const double               *gradients,
               double                      dx);

    /// Adds \f$c\,N_I N_J\delta_{ab}\f$; @p values[I] = N_I.
    void
    add_mass(const double *values, double c);

    /// Adds the whole tangent to @p matrix (indexed by the cell's dofs).
    void
    add_to(dealii::FullMatrix<double> &matrix) const;

  private:
    unsigned              n_nodes_;
    std::vector<unsigned> dof_; ///< dof_[3 I + a]
    /// K_ab for (a, b) = (0,0), (0,1), (0,2), (1,1), (1,2), (2,2), each
    /// n x n row-major; then the mass block.
    std::vector<double> blocks_;
    std::vector<double> T_; ///< work space: A_{a.b.} grad N_J, 3 x n
    bool                has_mass_ = false;
  };
} // namespace solver::mechanics
