// GhostImport (solver/numerics/ghost_import.h) against deal.II's assignment
// of an owned vector to a ghosted one: the same owned and ghost values, call
// after call with the one import. Runs on 1 and 2 ranks (on 2, half the
// ghosts come from the other rank).
#include "solver/numerics/ghost_import.h"

#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/grid/grid_generator.h>

#include <gtest/gtest.h>

#include <cmath>

namespace
{
  using solver::numerics::GhostImport;
  using Vector = dealii::TrilinosWrappers::MPI::Vector;

  TEST(GhostImport, EqualsDealIIsAssignmentCallAfterCall)
  {
    dealii::parallel::distributed::Triangulation<3> tria(MPI_COMM_WORLD);
    dealii::GridGenerator::subdivided_hyper_cube(tria, 6);
    const dealii::FE_Q<3> fe(1);
    dealii::DoFHandler<3> dofs(tria);
    dofs.distribute_dofs(fe);
    const dealii::IndexSet &owned = dofs.locally_owned_dofs();
    dealii::IndexSet        relevant;
    dealii::DoFTools::extract_locally_relevant_dofs(dofs, relevant);
    if (dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) > 1)
      {
        ASSERT_GT(relevant.n_elements(), owned.n_elements());
      }

    Vector            source(owned, MPI_COMM_WORLD);
    Vector            fast(owned, relevant, MPI_COMM_WORLD);
    Vector            reference(owned, relevant, MPI_COMM_WORLD);
    const GhostImport import(source, fast);
    for (unsigned round = 0; round < 3; ++round)
      {
        for (const auto i : owned)
          source[i] = std::sin(0.1 * i + round) + round;
        source.compress(dealii::VectorOperation::insert);
        import.copy(source, fast);
        reference = source;
        for (const auto i : relevant)
          ASSERT_EQ(fast(i), reference(i))
            << "round " << round << ", dof " << i;
      }
  }
} // namespace
