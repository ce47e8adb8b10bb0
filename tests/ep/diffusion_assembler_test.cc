// DiffusionAssembler against the straightforward assembly it replaced
// (FEValues, SparseMatrix::add with global indices, compress): the same M_J
// and K + f M_J to round-off, on a curved mesh with varying fibers, a partial
// fast layer and a non-affine F; on 1 and 2 ranks.
#include "solver/ep/diffusion_assembler.h"
#include "solver/ep/fast_layer.h"
#include "solver/ep/monodomain_solver.h"

#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparsity_tools.h>

#include <gtest/gtest.h>

#include <cmath>
#include <map>

using namespace solver::ep;
using dealii::Point;
using dealii::Tensor;
using Matrix = dealii::TrilinosWrappers::SparseMatrix;
using Vector = dealii::TrilinosWrappers::MPI::Vector;

namespace
{
  constexpr double length = 2e-3; // m

  /// Fills @p field at every relevant dof from @p value(x).
  template <typename Function>
  void
  fill(Vector                                                    &field,
       const std::map<dealii::types::global_dof_index, Point<3>> &nodes,
       const dealii::IndexSet                                    &owned,
       const Function                                            &value)
  {
    Vector owned_values(owned, field.get_mpi_communicator());
    for (const auto dof : owned)
      owned_values[dof] = value(nodes.at(dof));
    owned_values.compress(dealii::VectorOperation::insert);
    field = owned_values;
  }

  /// A curved box with fibers rotating through the wall, a fast layer over
  /// part of it, and a smooth non-affine displacement gradient.
  struct Problem
  {
    Problem()
        : triangulation(MPI_COMM_WORLD)
    {
      dealii::GridGenerator::subdivided_hyper_cube(triangulation, 4, 0, length);
      dealii::GridTools::transform(
        [](const Point<3> &p) {
          return Point<3>(p[0] + 0.1 * length * std::sin(p[1] / length * 3),
                          p[1] + 0.08 * length * std::cos(p[2] / length * 2),
                          p[2] + 0.05 * length * p[0] * p[1] / length / length);
        },
        triangulation);
      fibers = make_uniform_fiber_field(triangulation,
                                        Tensor<1, 3>({1, 0, 0}),
                                        Tensor<1, 3>({0, 1, 0}),
                                        Tensor<1, 3>({0, 0, 1}));
      const dealii::DoFHandler<3> &dofs  = *fibers.dof_handler;
      const dealii::IndexSet       owned = dofs.locally_owned_dofs();
      std::map<dealii::types::global_dof_index, Point<3>> nodes;
      dealii::DoFTools::map_dofs_to_support_points(
        dealii::StaticMappingQ1<3>::mapping, dofs, nodes);
      // f0 rotates about z with x (unnormalized on purpose: the assembly
      // renormalizes), s0 about x with z, n0 their cross product.
      const auto angle = [](const Point<3> &p) { return 2 * p[0] / length; };
      for (unsigned d = 0; d < 3; ++d)
        {
          fill(fibers.f0[d], nodes, owned, [&](const Point<3> &p) {
            const Tensor<1, 3> f({std::cos(angle(p)), std::sin(angle(p)), 0.2});
            return 1.3 * f[d];
          });
          fill(fibers.s0[d], nodes, owned, [&](const Point<3> &p) {
            const Tensor<1, 3> s(
              {-std::sin(angle(p)), std::cos(angle(p)), 0.1});
            return s[d];
          });
          fill(fibers.n0[d], nodes, owned, [&](const Point<3> &p) {
            const Tensor<1, 3> n({0.1 * p[2] / length, 0.2, 1});
            return n[d];
          });
        }
      fill(fibers.phi_fast, nodes, owned, [](const Point<3> &p) {
        return p[0] / length - 0.3; // <= 0.01 on a slice: theta in (0, 1)
      });
      for (unsigned c = 0; c < 9; ++c)
        {
          G[c].reinit(fibers.phi);
          fill(G[c], nodes, owned, [c](const Point<3> &p) {
            const double x = p[0] / length, y = p[1] / length,
                         z = p[2] / length;
            return 0.1 * std::sin(3 * x + c) * (1 + y * z) +
                   (c % 4 == 0 ? 0.2 * x * y : 0.0);
          });
          pointers[c] = &G[c];
        }

      dealii::IndexSet relevant;
      dealii::DoFTools::extract_locally_relevant_dofs(dofs, relevant);
      dealii::DynamicSparsityPattern pattern(relevant);
      dealii::DoFTools::make_sparsity_pattern(dofs, pattern);
      dealii::SparsityTools::distribute_sparsity_pattern(pattern,
                                                         owned,
                                                         MPI_COMM_WORLD,
                                                         relevant);
      for (Matrix *matrix :
           {&mass, &system, &reference_mass, &reference_stiffness})
        matrix->reinit(owned, owned, pattern, MPI_COMM_WORLD);
    }

    DiffusionAssembler
    assembler(const FastLayer &layer) const
    {
      return DiffusionAssembler(
        *fibers.dof_handler, fibers, layer, sigma_myo, sigma_fast, mass);
    }

    /// The assembly MonodomainSolver had until 2026-12-24.
    void
    assemble_reference(const FastLayer &layer, const bool deformed)
    {
      const dealii::DoFHandler<3> &dofs = *fibers.dof_handler;
      dealii::FEValues<3>          values(dofs.get_fe(),
                                 dealii::QGauss<3>(2),
                                 dealii::update_values |
                                   dealii::update_gradients |
                                   dealii::update_JxW_values);
      const unsigned               n_q = values.n_quadrature_points;
      std::vector<double>          component(n_q);
      dealii::FullMatrix<double>   cell_mass(8, 8), cell_stiffness(8, 8);
      std::vector<dealii::types::global_dof_index>       cell_dofs(8);
      const std::array<const std::array<Vector, 3> *, 3> fields{
        {&fibers.f0, &fibers.s0, &fibers.n0}};
      for (const auto &cell : dofs.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            values.reinit(cell);
            std::vector<std::array<Tensor<1, 3>, 3>> a(n_q);
            std::vector<Tensor<2, 3>>                F(n_q,
                                        dealii::unit_symmetric_tensor<3>());
            for (unsigned k = 0; k < 3; ++k)
              for (unsigned d = 0; d < 3; ++d)
                {
                  values.get_function_values((*fields[k])[d], component);
                  for (unsigned q = 0; q < n_q; ++q)
                    a[q][k][d] = component[q];
                }
            if (deformed)
              for (unsigned c = 0; c < 9; ++c)
                {
                  values.get_function_values(G[c], component);
                  for (unsigned q = 0; q < n_q; ++q)
                    F[q][c / 3][c % 3] += component[q];
                }
            const double theta = layer.fraction(cell->active_cell_index());
            cell_mass          = 0;
            cell_stiffness     = 0;
            for (unsigned q = 0; q < n_q; ++q)
              {
                Tensor<2, 3> D;
                for (unsigned k = 0; k < 3; ++k)
                  {
                    const double sigma =
                      sigma_myo[k] + theta * (sigma_fast[k] - sigma_myo[k]);
                    const Tensor<1, 3> Fa = F[q] * (a[q][k] / a[q][k].norm());
                    D += sigma / (Fa * Fa) * dealii::outer_product(Fa, Fa);
                  }
                const double       J    = dealii::determinant(F[q]);
                const Tensor<2, 3> Finv = dealii::invert(F[q]);
                const Tensor<2, 3> D_reference =
                  J * Finv * D * dealii::transpose(Finv);
                for (unsigned i = 0; i < 8; ++i)
                  for (unsigned j = 0; j < 8; ++j)
                    {
                      cell_mass(i, j) += J * values.shape_value(i, q) *
                                         values.shape_value(j, q) *
                                         values.JxW(q);
                      cell_stiffness(i, j) +=
                        D_reference * values.shape_grad(i, q) *
                        values.shape_grad(j, q) * values.JxW(q);
                    }
              }
            cell->get_dof_indices(cell_dofs);
            reference_mass.add(cell_dofs, cell_mass);
            reference_stiffness.add(cell_dofs, cell_stiffness);
          }
      reference_mass.compress(dealii::VectorOperation::add);
      reference_stiffness.compress(dealii::VectorOperation::add);
    }

    /// max |fast - reference| over max |reference|, for M_J and the system.
    std::array<double, 2>
    relative_differences(const double factor) const
    {
      double largest_mass = 0, largest_system = 0, mass_error = 0,
             system_error = 0;
      for (auto entry = reference_mass.begin(); entry != reference_mass.end();
           ++entry)
        {
          const auto   i = entry->row(), j = entry->column();
          const double m = entry->value();
          const double s = reference_stiffness.el(i, j) + factor * m;
          largest_mass   = std::max(largest_mass, std::abs(m));
          largest_system = std::max(largest_system, std::abs(s));
          mass_error     = std::max(mass_error, std::abs(mass.el(i, j) - m));
          system_error = std::max(system_error, std::abs(system.el(i, j) - s));
        }
      const auto max = [](const double x) {
        return dealii::Utilities::MPI::max(x, MPI_COMM_WORLD);
      };
      return {{max(mass_error) / max(largest_mass),
               max(system_error) / max(largest_system)}};
    }

    dealii::parallel::distributed::Triangulation<3> triangulation;
    solver::fibers::FiberField                      fibers;
    std::array<Vector, 9>                           G;
    DisplacementGradient                            pointers{};
    Matrix mass, system, reference_mass, reference_stiffness;
    const std::array<double, 3> sigma_myo{{2.0e-8, 0.7e-8, 0.3e-8}};
    const std::array<double, 3> sigma_fast{{6.0e-8, 3.1e-8, 1.2e-8}};
  };
} // namespace

TEST(DiffusionAssembler, SameMatricesAsTheFeValuesAssemblyUndeformed)
{
  // Arrange.
  Problem                  problem;
  const FastLayer          layer(problem.fibers, 0.01);
  const DiffusionAssembler assembler = problem.assembler(layer);
  const double             factor    = 1.5 / 0.05;

  // Act.
  assembler.assemble(DisplacementGradient{},
                     factor,
                     problem.mass,
                     problem.system);
  problem.assemble_reference(layer, false);

  // Assert: round-off only (the sums run in another order).
  const auto [mass, system] = problem.relative_differences(factor);
  EXPECT_LT(mass, 1e-13);
  EXPECT_LT(system, 1e-13);
}

TEST(DiffusionAssembler, SameMatricesAsTheFeValuesAssemblyDeformed)
{
  // Arrange.
  Problem                  problem;
  const FastLayer          layer(problem.fibers, 0.01);
  const DiffusionAssembler assembler = problem.assembler(layer);

  // Act: twice, as every mechanics step does (the matrices are overwritten).
  assembler.assemble(problem.pointers, 7.0, problem.mass, problem.system);
  assembler.assemble(problem.pointers, 20.0, problem.mass, problem.system);
  problem.assemble_reference(layer, true);

  // Assert.
  const auto [mass, system] = problem.relative_differences(20.0);
  EXPECT_LT(mass, 1e-13);
  EXPECT_LT(system, 1e-13);
}

TEST(DiffusionAssembler, InvertedDeformationIsRefusedOnEveryRank)
{
  // Arrange: G = -2 I somewhere (det F = -1 there).
  Problem problem;
  for (unsigned c = 0; c < 9; c += 4)
    {
      Vector owned(problem.fibers.dof_handler->locally_owned_dofs(),
                   MPI_COMM_WORLD);
      owned            = 0;
      const auto first = *owned.locally_owned_elements().begin();
      owned[first]     = -30.0;
      owned.compress(dealii::VectorOperation::insert);
      problem.G[c] = owned;
    }
  const FastLayer          layer(problem.fibers, 0.01);
  const DiffusionAssembler assembler = problem.assembler(layer);

  // Act, assert.
  EXPECT_THROW(
    assembler.assemble(problem.pointers, 1.0, problem.mass, problem.system),
    dealii::ExceptionBase);
}
