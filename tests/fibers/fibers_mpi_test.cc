// Rank independence: the fiber field on all ranks of MPI_COMM_WORLD (run
// with mpirun -np 2) equals the one each rank computes alone on
// MPI_COMM_SELF, compared through coordinate-weighted nodal sums. Its
// ghosted vectors share one Epetra map.
#include "solver/fibers/fiber_generator.h"
#include "solver/fibers/laplace_solver.h"
#include "tests/fibers/coarse_mesh.h"

#include <deal.II/base/mpi.h>

#include <gtest/gtest.h>

#include <iostream>

namespace solver::fibers
{
  namespace
  {
    struct Checksums
    {
      std::array<double, 7> values; ///< f0, s0, n0, phi, psi, xi_hat, phi_fast
      unsigned long         n_nodes;
    };

    /// Sums over the owned nodes of w(x) |v| (sign-free for directions) with
    /// a weight w that varies over the mesh, so that a permutation of the
    /// dofs leaves them unchanged but a changed nodal value does not.
    Checksums
    checksums(const FiberField &field, const MPI_Comm communicator)
    {
      const LaplaceSolver nodes(*field.dof_handler, 1e-10, 1);
      Checksums           sums{{{0, 0, 0, 0, 0, 0, 0}}, 0};
      for (const auto dof : field.dof_handler->locally_owned_dofs())
        {
          const auto  &x = nodes.support_points().at(dof);
          const double w = 1 + 7 * x[0] - 5 * x[1] + 11 * x[2];
          for (unsigned d = 0; d < 3; ++d)
            {
              sums.values[0] += w * std::abs(field.f0[d][dof]) * (d + 1);
              sums.values[1] += w * std::abs(field.s0[d][dof]) * (d + 1);
              sums.values[2] += w * std::abs(field.n0[d][dof]) * (d + 1);
            }
          sums.values[3] += w * field.phi[dof];
          sums.values[4] += w * field.psi[dof];
          sums.values[5] += w * field.xi_hat[dof];
          sums.values[6] += w * field.phi_fast[dof];
          ++sums.n_nodes;
        }
      for (double &value : sums.values)
        value = dealii::Utilities::MPI::sum(value, communicator);
      sums.n_nodes = dealii::Utilities::MPI::sum(sums.n_nodes, communicator);
      return sums;
    }

    Checksums
    generate(
      const dealii::parallel::distributed::Triangulation<3> &triangulation,
      const Method                                           method)
    {
      FiberParameters parameters  = testing::default_fiber_parameters(method);
      parameters.solver_tolerance = 1e-12;
      const FiberField field =
        FiberGenerator(triangulation, parameters).generate();
      return checksums(field, triangulation.get_communicator());
    }
  } // namespace

  TEST(FibersRankIndependence, SameFieldOnAllRanksAsOnOne)
  {
    // One mesh per communicator, shared by the three methods.
    dealii::parallel::distributed::Triangulation<3> distributed_mesh(
      MPI_COMM_WORLD);
    dealii::parallel::distributed::Triangulation<3> own_mesh(MPI_COMM_SELF);
    testing::create_coarse_mesh(distributed_mesh);
    testing::create_coarse_mesh(own_mesh);
    for (const Method method : {Method::rrbm, Method::brbm, Method::drbm})
      {
        SCOPED_TRACE(std::string(method_name(method)));
        const Checksums distributed = generate(distributed_mesh, method);
        const Checksums alone       = generate(own_mesh, method);
        std::cout << method_name(method) << ": "
                  << dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD)
                  << " ranks, " << distributed.n_nodes << " nodes\n";
        EXPECT_EQ(distributed.n_nodes, alone.n_nodes);
        for (unsigned i = 0; i < distributed.values.size(); ++i)
          EXPECT_NEAR(distributed.values[i],
                      alone.values[i],
                      1e-8 * std::abs(alone.values[i]))
            << "checksum " << i;
      }
  }

  TEST(FibersRankIndependence, EveryGhostedVectorSharesOneMap)
  {
    dealii::parallel::distributed::Triangulation<3> mesh(MPI_COMM_WORLD);
    testing::create_coarse_mesh(mesh);
    const FiberField field =
      FiberGenerator(mesh, testing::default_fiber_parameters(Method::drbm))
        .generate();
    const auto *layout = field.f0[0].trilinos_vector().Map().DataPtr();
    std::vector<const FiberField::Vector *> vectors{&field.phi,
                                                    &field.psi,
                                                    &field.xi_hat,
                                                    &field.phi_fast};
    for (unsigned d = 0; d < 3; ++d)
      for (const auto *direction :
           {&field.f0[d], &field.s0[d], &field.n0[d], &field.transmural[d]})
        vectors.push_back(direction);
    for (const FiberField::Vector *vector : vectors)
      {
        EXPECT_EQ(vector->trilinos_vector().Map().DataPtr(), layout);
        EXPECT_EQ(vector->size(), field.dof_handler->n_dofs());
      }
  }
} // namespace solver::fibers
