// Node-block cell tangent. Built with -O3 -march=native (CMakeLists.txt):
// the loops over J below are what the vector units run.
#include "solver/mechanics/cell_tangent.h"

#include <deal.II/base/exceptions.h>

#include <algorithm>
#include <array>

namespace solver::mechanics
{
  namespace
  {
    constexpr unsigned n_blocks = 6;
    /// The (a, b) of each stored block, a <= b.
    constexpr std::array<std::array<unsigned, 2>, n_blocks> block_components{
      {{{0, 0}}, {{0, 1}}, {{0, 2}}, {{1, 1}}, {{1, 2}}, {{2, 2}}}};
  } // namespace

  CellTangent::CellTangent(const dealii::FiniteElement<3> &fe)
      : n_nodes_(fe.n_dofs_per_cell() / 3)
      , dof_(fe.n_dofs_per_cell())
  {
    AssertThrow(fe.n_components() == 3 && fe.n_dofs_per_cell() % 3 == 0 &&
                  fe.is_primitive(),
                dealii::ExcMessage("CellTangent needs a primitive element "
                                   "of three components"));
    for (unsigned i = 0; i < fe.n_dofs_per_cell(); ++i)
      {
        const auto [component, node] = fe.system_to_component_index(i);
        AssertThrow(node < n_nodes_,
                    dealii::ExcMessage("CellTangent needs three equal "
                                       "scalar components"));
        dof_[3 * node + component] = i;
      }
    blocks_.assign((n_blocks + 1) * n_nodes_ * n_nodes_, 0.0);
    T_.assign(3 * n_nodes_, 0.0);
  }

  void
  CellTangent::reset()
  {
    std::fill(blocks_.begin(), blocks_.end(), 0.0);
    has_mass_ = false;
  }

  namespace
  {
    /// The six blocks for @p n = N nodes (N = 0: n known at run time only);
    /// @p work: work space of 3 n for N = 0. Restrict: nothing aliases, so the
    /// J loops vectorize without checks.
    template <unsigned N>
    void
    add_stress_blocks(const unsigned n_nodes,
                      const double *__restrict A,
                      const double *__restrict gradients,
                      const double dx,
                      double *__restrict T,
                      double *__restrict blocks)
    {
      const unsigned n            = N > 0 ? N : n_nodes;
      const double *__restrict g0 = gradients;
      const double *__restrict g1 = gradients + n;
      const double *__restrict g2 = gradients + 2 * n;
      // T[m][J] = sum_l A[a][m][b][l] dN_J/dx_l, then
      // K_ab[I][J] += sum_m dx dN_I/dx_m T[m][J].
      for (unsigned p = 0; p < n_blocks; ++p)
        {
          const unsigned a = block_components[p][0];
          const unsigned b = block_components[p][1];
          for (unsigned m = 0; m < 3; ++m)
            {
              // A[a][m][b][l] = A[27 a + 9 m + 3 b + l] (Tensor<4,3> raw).
              const double *row = A + 27 * a + 9 * m + 3 * b;
              const double  c0 = row[0], c1 = row[1], c2 = row[2];
              for (unsigned J = 0; J < n; ++J)
                T[m * n + J] = c0 * g0[J] + c1 * g1[J] + c2 * g2[J];
            }
          double *__restrict block = blocks + p * n * n;
          for (unsigned I = 0; I < n; ++I)
            {
              const double w0 = dx * g0[I], w1 = dx * g1[I], w2 = dx * g2[I];
              for (unsigned J = 0; J < n; ++J)
                block[I * n + J] +=
                  w0 * T[J] + w1 * T[n + J] + w2 * T[2 * n + J];
            }
        }
    }
  } // namespace

  void
  CellTangent::add_stress(const dealii::Tensor<4, 3> &A,
                          const double               *gradients,
                          const double                dx)
  {
    switch (n_nodes_)
      {
        case 8: // Q1
          add_stress_blocks<8>(
            8, A.begin_raw(), gradients, dx, T_.data(), blocks_.data());
          break;
        case 27: // Q2
          add_stress_blocks<27>(
            27, A.begin_raw(), gradients, dx, T_.data(), blocks_.data());
          break;
        default:
          add_stress_blocks<0>(
            n_nodes_, A.begin_raw(), gradients, dx, T_.data(), blocks_.data());
      }
  }

  void
  CellTangent::add_mass(const double *values, const double c)
  {
    const unsigned n    = n_nodes_;
    double *const  mass = blocks_.data() + n_blocks * n * n;
    for (unsigned I = 0; I < n; ++I)
      {
        const double  w   = c * values[I];
        double *const row = mass + I * n;
        for (unsigned J = 0; J < n; ++J)
          row[J] += w * values[J];
      }
    has_mass_ = true;
  }

  void
  CellTangent::add_to(dealii::FullMatrix<double> &matrix) const
  {
    // Row by row, so that the writes of a row are close together: block
    // (a, b) of the full tangent is K_ab for a <= b, else K_ba transposed.
    const unsigned      n = n_nodes_;
    const double *const mass =
      has_mass_ ? blocks_.data() + n_blocks * n * n : nullptr;
    constexpr unsigned block_of[3][3] = {{0, 1, 2}, {1, 3, 4}, {2, 4, 5}};
    for (unsigned a = 0; a < 3; ++a)
      for (unsigned I = 0; I < n; ++I)
        {
          double *const row = &matrix(dof(I, a), 0);
          for (unsigned b = 0; b < 3; ++b)
            {
              const double *block = blocks_.data() + block_of[a][b] * n * n;
              if (a <= b)
                for (unsigned J = 0; J < n; ++J)
                  row[dof(J, b)] += block[I * n + J];
              else
                for (unsigned J = 0; J < n; ++J)
                  row[dof(J, b)] += block[J * n + I];
            }
          if (mass)
            for (unsigned J = 0; J < n; ++J)
              row[dof(J, a)] += mass[I * n + J];
        }
  }
} // namespace solver::mechanics
