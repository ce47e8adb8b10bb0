// The coarsest Niederer slab (dx 0.5 mm, dt 0.05 ms) on all ranks of
// MPI_COMM_WORLD against the same run on each rank alone (MPI_COMM_SELF):
// the activation times agree within one time step. The ghosted fields share
// the fibers' Epetra map and hold the owners' values at the ghosts.
#include "solver/ep/monodomain_solver.h"
#include "solver/verification/niederer_benchmark.h"

#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/grid/grid_generator.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace solver::ep;
using namespace solver::verification;

TEST(NiedererParallel, SameActivationTimesOnOneAndAllRanks)
{
  // Arrange, act.
  constexpr double     dt   = 0.05;
  const NiedererResult all  = run_niederer(0.5, dt, 200, MPI_COMM_WORLD);
  const NiedererResult self = run_niederer(0.5, dt, 200, MPI_COMM_SELF);

  // Assert.
  ASSERT_GT(dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD), 1u)
    << "run with mpirun -np 2";
  EXPECT_EQ(all.n_nodes, self.n_nodes);
  for (unsigned p = 0; p < 9; ++p)
    {
      ASSERT_TRUE(std::isfinite(all.point_activation_times[p]));
      EXPECT_NEAR(all.point_activation_times[p],
                  self.point_activation_times[p],
                  dt)
        << "P" << p + 1;
    }
  ASSERT_EQ(all.diagonal_activation_times.size(),
            self.diagonal_activation_times.size());
  for (unsigned k = 0; k < all.diagonal_activation_times.size(); ++k)
    EXPECT_NEAR(all.diagonal_activation_times[k],
                self.diagonal_activation_times[k],
                dt)
      << "diagonal sample " << k;
}

TEST(MonodomainParallel, GhostedFieldsShareTheFibersMapAndHoldTheOwnersValues)
{
  // Arrange: a slab stimulated at one corner, 3 ms.
  ASSERT_GT(dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD), 1u)
    << "run with mpirun -np 2";
  dealii::parallel::distributed::Triangulation<3> mesh(MPI_COMM_WORLD);
  dealii::GridGenerator::subdivided_hyper_rectangle(
    mesh, {8, 4, 4}, dealii::Point<3>(), dealii::Point<3>(4e-3, 2e-3, 2e-3));
  const dealii::Tensor<1, 3> e_x({1, 0, 0}), e_y({0, 1, 0}), e_z({0, 0, 1});
  const auto       fibers = make_uniform_fiber_field(mesh, e_x, e_y, e_z);
  MonodomainSolver solver(niederer_parameters(0.05), fibers);

  // Act.
  for (unsigned n = 0; n < 60; ++n)
    solver.step();

  // (potential() and the others are collective: called once, in order.)
  const MonodomainSolver::Vector &potential  = solver.potential();
  const MonodomainSolver::Vector &calcium    = solver.calcium();
  const MonodomainSolver::Vector &activation = solver.activation_time();

  // Assert: one map for all (its data shared, not copied) ...
  const auto *layout = fibers.f0[0].trilinos_vector().Map().DataPtr();
  for (const MonodomainSolver::Vector *field : {&potential,
                                                &calcium,
                                                &activation,
                                                &fibers.f0[1],
                                                &fibers.phi,
                                                &fibers.phi_fast})
    EXPECT_EQ(field->trilinos_vector().Map().DataPtr(), layout);
  // ... and at every ghost the value a vector with a map of its own gets.
  const dealii::IndexSet &owned = fibers.dof_handler->locally_owned_dofs();
  dealii::IndexSet        relevant;
  dealii::DoFTools::extract_locally_relevant_dofs(*fibers.dof_handler,
                                                  relevant);
  for (const MonodomainSolver::Vector *field : {&potential, &calcium})
    {
      MonodomainSolver::Vector owned_copy(owned, MPI_COMM_WORLD);
      for (const auto dof : owned)
        owned_copy[dof] = (*field)[dof];
      owned_copy.compress(dealii::VectorOperation::insert);
      MonodomainSolver::Vector own_map(owned, relevant, MPI_COMM_WORLD);
      own_map              = owned_copy;
      unsigned n_different = 0;
      for (const auto dof : relevant)
        n_different += (*field)[dof] != own_map[dof];
      EXPECT_EQ(n_different, 0u);
    }
  // Not a trivial field: the stimulated corner has depolarized (u > 0 mV).
  double highest = -1e300;
  for (const auto dof : owned)
    highest = std::max(highest, potential[dof]);
  EXPECT_GT(dealii::Utilities::MPI::max(highest, MPI_COMM_WORLD), 0.0);
  const double n_ghosts = potential.trilinos_vector().Map().NumMyElements() -
                          static_cast<double>(owned.n_elements());
  EXPECT_GT(dealii::Utilities::MPI::max(n_ghosts, MPI_COMM_WORLD), 0.0)
    << "no ghosts";
}
