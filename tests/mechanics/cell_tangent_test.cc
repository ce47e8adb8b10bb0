// CellTangent (solver/mechanics/cell_tangent.h) against the entries of its
// definition, K_(I,a)(J,b) = sum_q grad N_I . A[a][.][b][.] grad N_J dx +
// c N_I N_J delta_ab, summed directly, for Q1, Q2 and Q3 (the run-time
// node count).
#include "solver/mechanics/cell_tangent.h"

#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>

#include <gtest/gtest.h>

#include <cmath>

namespace
{
  using solver::mechanics::CellTangent;

  /// A tangent with the major symmetry A_ijkl = A_klij, not the minor ones.
  dealii::Tensor<4, 3>
  symmetric_tangent(const double seed)
  {
    dealii::Tensor<4, 3> A;
    for (unsigned I = 0; I < 9; ++I)
      for (unsigned K = I; K < 9; ++K)
        {
          const double value = std::sin(seed + 1.3 * I + 0.7 * K * K);
          A[I / 3][I % 3][K / 3][K % 3] = value;
          A[K / 3][K % 3][I / 3][I % 3] = value;
        }
    return A;
  }

  class CellTangentTest : public ::testing::TestWithParam<unsigned>
  {
  };

  TEST_P(CellTangentTest, EqualsTheDefinitionEntryByEntry)
  {
    const dealii::FESystem<3> fe(dealii::FE_Q<3>(GetParam()), 3);
    CellTangent               tangent(fe);
    const unsigned            n = tangent.n_nodes();
    ASSERT_EQ(3 * n, fe.n_dofs_per_cell());
    dealii::FullMatrix<double> expected(3 * n, 3 * n);
    std::vector<double>        gradients(3 * n), values(n);
    for (unsigned q = 0; q < 3; ++q)
      {
        const dealii::Tensor<4, 3> A = symmetric_tangent(q);
        for (unsigned i = 0; i < gradients.size(); ++i)
          gradients[i] = std::cos(0.1 * q + 0.37 * i);
        for (unsigned I = 0; I < n; ++I)
          values[I] = std::sin(q + 0.5 * I);
        const double dx = 0.1 + q, c = 2.5 - q;
        tangent.add_stress(A, gradients.data(), dx);
        tangent.add_mass(values.data(), c);
        for (unsigned I = 0; I < n; ++I)
          for (unsigned a = 0; a < 3; ++a)
            for (unsigned J = 0; J < n; ++J)
              for (unsigned b = 0; b < 3; ++b)
                {
                  double entry = a == b ? c * values[I] * values[J] : 0.0;
                  for (unsigned m = 0; m < 3; ++m)
                    for (unsigned l = 0; l < 3; ++l)
                      entry += dx * gradients[m * n + I] * A[a][m][b][l] *
                               gradients[l * n + J];
                  expected(tangent.dof(I, a), tangent.dof(J, b)) += entry;
                }
      }
    dealii::FullMatrix<double> matrix(3 * n, 3 * n);
    matrix(0, 0) = 1; // add_to adds
    expected(0, 0) += 1;
    tangent.add_to(matrix);
    double error = 0, scale = 0;
    for (unsigned i = 0; i < 3 * n; ++i)
      for (unsigned j = 0; j < 3 * n; ++j)
        {
          error = std::max(error, std::abs(matrix(i, j) - expected(i, j)));
          scale = std::max(scale, std::abs(expected(i, j)));
        }
    EXPECT_LT(error, 1e-13 * scale) << "degree " << GetParam();

    // The dof map covers every dof once, with its component.
    std::vector<bool> seen(3 * n, false);
    for (unsigned I = 0; I < n; ++I)
      for (unsigned a = 0; a < 3; ++a)
        {
          EXPECT_EQ(fe.system_to_component_index(tangent.dof(I, a)).first, a);
          seen[tangent.dof(I, a)] = true;
        }
    EXPECT_EQ(std::count(seen.begin(), seen.end(), true), 3 * n);

    tangent.reset();
    matrix = 0;
    tangent.add_to(matrix);
    EXPECT_EQ(matrix.frobenius_norm(), 0.0);
  }

  INSTANTIATE_TEST_SUITE_P(Degrees,
                           CellTangentTest,
                           ::testing::Values(1u, 2u, 3u));
} // namespace
