// The coarsest Niederer slab (dx 0.5 mm, dt 0.05 ms) on all ranks of
// MPI_COMM_WORLD against the same run on each rank alone (MPI_COMM_SELF):
// the activation times agree within one time step.
#include "solver/verification/niederer_benchmark.h"

#include <deal.II/base/mpi.h>

#include <gtest/gtest.h>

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
