// CellScatter (solver/numerics/cell_scatter.h) against deal.II's
// AffineConstraints::distribute_local_to_global: the same matrix and vector,
// bit for bit, with and without constrained dofs. Runs on 1 and 2 ranks.
#include "solver/numerics/cell_scatter.h"

#include <deal.II/base/function.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>
#include <deal.II/numerics/vector_tools.h>

#include <gtest/gtest.h>

#include <cmath>

namespace
{
  using solver::numerics::CellScatter;
  using Matrix = dealii::TrilinosWrappers::SparseMatrix;
  using Vector = dealii::TrilinosWrappers::MPI::Vector;

  /// Assembles the same pseudo-random cell matrices and vectors with
  /// CellScatter and with @p constraints; returns the largest differences
  /// of the matrices (applied to a vector) and of the vectors.
  std::pair<double, double>
  differences(const unsigned degree, const bool clamp_a_face)
  {
    dealii::parallel::distributed::Triangulation<3> tria(MPI_COMM_WORLD);
    dealii::GridGenerator::subdivided_hyper_cube(tria, 4, 0.0, 1.0, true);
    const dealii::FESystem<3> fe(dealii::FE_Q<3>(degree), 3);
    dealii::DoFHandler<3>     dofs(tria);
    dofs.distribute_dofs(fe);
    const dealii::IndexSet &owned = dofs.locally_owned_dofs();
    dealii::IndexSet        relevant;
    dealii::DoFTools::extract_locally_relevant_dofs(dofs, relevant);
    dealii::AffineConstraints<double> constraints(relevant);
    if (clamp_a_face)
      dealii::VectorTools::interpolate_boundary_values(
        dealii::MappingQ<3>(1),
        dofs,
        0,
        dealii::Functions::ZeroFunction<3>(3),
        constraints);
    constraints.close();
    dealii::TrilinosWrappers::SparsityPattern pattern(owned,
                                                      owned,
                                                      relevant,
                                                      MPI_COMM_WORLD);
    dealii::DoFTools::make_sparsity_pattern(
      dofs,
      pattern,
      constraints,
      false,
      dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD));
    pattern.compress();
    Matrix fast(pattern), reference(pattern);
    Vector fast_vector(owned, MPI_COMM_WORLD), reference_vector(fast_vector),
      load(fast_vector), reference_load(fast_vector);
    const CellScatter scatter(dofs, constraints, fast);

    const unsigned                               n = fe.n_dofs_per_cell();
    dealii::FullMatrix<double>                   cell_matrix(n, n);
    dealii::Vector<double>                       cell_vector(n);
    std::vector<dealii::types::global_dof_index> cell_dofs(n);
    for (const auto &cell : dofs.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          const double c = cell->active_cell_index();
          for (unsigned i = 0; i < n; ++i)
            {
              cell_vector(i) = std::sin(c + 0.7 * i);
              for (unsigned j = 0; j < n; ++j)
                cell_matrix(i, j) =
                  std::cos(0.1 * c + i + 0.3 * j) + (i == j ? 4 : 0);
            }
          cell->get_dof_indices(cell_dofs);
          scatter.add(
            cell, cell_matrix, cell_vector, cell_dofs, fast, fast_vector);
          constraints.distribute_local_to_global(
            cell_matrix, cell_vector, cell_dofs, reference, reference_vector);
          scatter.add(cell, cell_vector, cell_dofs, load);
          constraints.distribute_local_to_global(cell_vector,
                                                 cell_dofs,
                                                 reference_load);
        }
    for (auto *m : {&fast, &reference})
      m->compress(dealii::VectorOperation::add);
    for (auto *v : {&fast_vector, &reference_vector, &load, &reference_load})
      v->compress(dealii::VectorOperation::add);

    Vector x(fast_vector), y(fast_vector), z(fast_vector);
    for (const auto i : owned)
      x[i] = std::sin(0.37 * i);
    x.compress(dealii::VectorOperation::insert);
    fast.vmult(y, x);
    reference.vmult(z, x);
    y.add(-1, z);
    fast_vector.add(-1, reference_vector);
    load.add(-1, reference_load);
    EXPECT_GT(z.linfty_norm(), 1) << "the test assembled something";
    return {y.linfty_norm(),
            std::max(fast_vector.linfty_norm(), load.linfty_norm())};
  }

  class CellScatterTest
      : public ::testing::TestWithParam<std::tuple<unsigned, bool>>
  {
  };

  TEST_P(CellScatterTest, AddsWhatDistributeLocalToGlobalAddsBitForBit)
  {
    const auto [degree, clamp]  = GetParam();
    const auto [matrix, vector] = differences(degree, clamp);
    EXPECT_EQ(matrix, 0.0) << "degree " << degree << " clamped " << clamp;
    EXPECT_EQ(vector, 0.0) << "degree " << degree << " clamped " << clamp;
  }

  INSTANTIATE_TEST_SUITE_P(DegreesAndConstraints,
                           CellScatterTest,
                           ::testing::Combine(::testing::Values(1u, 2u),
                                              ::testing::Bool()));
} // namespace
