// The rule-based potentials (paper eq. (1)) on a coarse idealized
// biventricle: Dirichlet values held, discrete maximum principle.
#include "solver/fibers/laplace_solver.h"
#include "solver/geometry/boundary_ids.h"
#include "tests/fibers/coarse_mesh.h"

#include <deal.II/base/mpi.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_q.h>

#include <gtest/gtest.h>

#include <iostream>
#include <limits>

namespace solver::fibers
{
  namespace
  {
    namespace id = geometry::boundary_id;

    struct Case
    {
      const char *name;
      double      lv, rv, epi;  ///< values on the endocardia and epicardium
      bool        apex_to_base; ///< psi: 0 at the apex, 1 on the base instead
    };

    std::string
    case_name(const ::testing::TestParamInfo<Case> &parameter)
    {
      return parameter.param.name;
    }

    class LaplacePotential : public ::testing::TestWithParam<Case>
    {
    };

    /// Within this fraction of the range of the Dirichlet data: Q1 on the
    /// split tetrahedra is not an M-matrix (measured: 1.5e-3 for phi_lv).
    constexpr double overshoot = 5e-3;
  } // namespace

  TEST_P(LaplacePotential, HoldsDirichletValuesAndMaximumPrinciple)
  {
    const Case                                      c = GetParam();
    dealii::parallel::distributed::Triangulation<3> triangulation(
      MPI_COMM_WORLD);
    testing::create_coarse_mesh(triangulation);
    dealii::DoFHandler<3> dof_handler(triangulation);
    dof_handler.distribute_dofs(dealii::FE_Q<3>(1));
    const LaplaceSolver laplace(dof_handler, 1e-10, 1000);

    const auto lv = laplace.boundary_dofs({id::lv_endocardium});
    const auto rv = laplace.boundary_dofs(
      {id::rv_endocardium_free_wall, id::rv_endocardium_septum});
    const auto             epi        = laplace.boundary_dofs({id::epicardium});
    const auto             base       = laplace.boundary_dofs({id::base});
    const dealii::Point<3> apex_point = laplace.lowest_vertex();
    const auto             apex       = laplace.dofs_at(apex_point);
    // The LV epicardial apex of the default geometry: z = -radius z.
    EXPECT_NEAR(apex_point[2],
                -1e-3 * testing::coarse_geometry().lv_epicardium.radius_z,
                0.5e-3);

    std::vector<LaplaceSolver::Dirichlet> conditions;
    if (c.apex_to_base)
      conditions = {{apex, 0}, {base, 1}};
    else
      conditions = {{lv, c.lv}, {rv, c.rv}, {epi, c.epi}};
    const auto solution = laplace.solve(conditions);
    std::cout << c.name << ": " << dof_handler.n_dofs() << " dofs, "
              << solution.n_iterations << " CG iterations\n";
    EXPECT_GT(solution.n_iterations, 0u);
    EXPECT_LT(solution.n_iterations, 200u);

    double low = std::numeric_limits<double>::max(), high = -low;
    for (const auto &condition : conditions)
      {
        low  = std::min(low, condition.value);
        high = std::max(high, condition.value);
      }

    double min_value       = std::numeric_limits<double>::max(),
           max_value       = -min_value;
    double dirichlet_error = 0;
    for (const auto dof : laplace.locally_owned_dofs())
      {
        const double value = solution.values[dof];
        min_value          = std::min(min_value, value);
        max_value          = std::max(max_value, value);
        for (const auto &condition : conditions)
          if (condition.dofs.is_element(dof))
            {
              dirichlet_error =
                std::max(dirichlet_error, std::abs(value - condition.value));
              break;
            }
      }
    min_value = dealii::Utilities::MPI::min(min_value, MPI_COMM_WORLD);
    max_value = dealii::Utilities::MPI::max(max_value, MPI_COMM_WORLD);
    dirichlet_error =
      dealii::Utilities::MPI::max(dirichlet_error, MPI_COMM_WORLD);
    std::cout << c.name << ": range [" << min_value << ", " << max_value
              << "]\n";

    EXPECT_LT(dirichlet_error, 1e-12);
    EXPECT_GE(min_value, low - overshoot * (high - low));
    EXPECT_LE(max_value, high + overshoot * (high - low));
  }

  INSTANTIATE_TEST_SUITE_P(FibersPotentials,
                           LaplacePotential,
                           ::testing::Values(Case{"phi_epi", 0, 0, 1, false},
                                             Case{"phi_lv", 1, 0, 0, false},
                                             Case{"phi_rv", 0, 1, 0, false},
                                             Case{"xi", 1, -2, 0, false},
                                             Case{"psi", 0, 0, 0, true}),
                           case_name);
} // namespace solver::fibers
