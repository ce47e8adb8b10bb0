// The recovery of grad d on the nested EP mesh (solver/coupling): for a
// linear displacement d = A X + b the L2 projection is exact (A is constant)
// and so is its interpolation at the EP nodes, on 1 and 2 ranks; a quadratic
// displacement converges under refinement of the mechanics mesh.
#include "solver/coupling/deformation_recovery.h"

#include <deal.II/base/function.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/numerics/vector_tools_interpolate.h>

#include <gtest/gtest.h>

#include <cmath>

namespace
{
  using dealii::Point;
  using dealii::Tensor;
  using solver::coupling::DeformationRecovery;
  using Triangulation = dealii::parallel::distributed::Triangulation<3>;
  using Vector        = DeformationRecovery::Vector;

  const Tensor<2, 3>
    A({{0.10, -0.03, 0.02}, {0.05, 0.20, -0.04}, {-0.01, 0.07, -0.15}});

  /// d = A X + (1, 2, 3) mm, or d_i = X_i^2 / L (grad d = 2 diag(X) / L).
  class Displacement : public dealii::Function<3>
  {
  public:
    explicit Displacement(bool quadratic)
        : dealii::Function<3>(3)
        , quadratic_(quadratic)
    {
    }
    double
    value(const Point<3> &x, unsigned c) const override
    {
      if (quadratic_)
        return x[c] * x[c] / 0.01;
      return (A * x)[c] + 1e-3 * (c + 1);
    }

  private:
    bool quadratic_;
  };

  struct Meshes
  {
    Triangulation         mechanics_tria{MPI_COMM_WORLD};
    Triangulation         ep_tria{MPI_COMM_WORLD};
    dealii::FESystem<3>   vector_fe{dealii::FE_Q<3>(1), 3};
    dealii::FE_Q<3>       scalar_fe{1};
    dealii::DoFHandler<3> mechanics_dofs, ep_dofs;
    dealii::MappingQ<3>   mapping{1};
    Vector                displacement;

    Meshes(unsigned mechanics_refinements, bool quadratic)
    {
      // A 10 x 6 x 4 mm box, its cells slanted so that nothing is aligned.
      for (Triangulation *tria : {&mechanics_tria, &ep_tria})
        {
          dealii::GridGenerator::subdivided_hyper_rectangle(
            *tria, {5, 3, 2}, Point<3>(0, 0, 0), Point<3>(0.01, 0.006, 0.004));
          dealii::GridTools::transform(
            [](const Point<3> &p) {
              return Point<3>(p[0] + 0.2 * p[1], p[1] + 0.1 * p[2], p[2]);
            },
            *tria);
        }
      mechanics_tria.refine_global(mechanics_refinements);
      ep_tria.refine_global(mechanics_refinements + 2);
      mechanics_dofs.reinit(mechanics_tria);
      mechanics_dofs.distribute_dofs(vector_fe);
      ep_dofs.reinit(ep_tria);
      ep_dofs.distribute_dofs(scalar_fe);
      dealii::IndexSet relevant;
      dealii::DoFTools::extract_locally_relevant_dofs(mechanics_dofs, relevant);
      Vector owned(mechanics_dofs.locally_owned_dofs(), MPI_COMM_WORLD);
      dealii::VectorTools::interpolate(mapping,
                                       mechanics_dofs,
                                       Displacement(quadratic),
                                       owned);
      displacement.reinit(mechanics_dofs.locally_owned_dofs(),
                          relevant,
                          MPI_COMM_WORLD);
      displacement = owned;
    }
  };

  TEST(DeformationRecovery, ExactForALinearDisplacement)
  {
    Meshes              meshes(0, false);
    DeformationRecovery recovery(meshes.mechanics_dofs,
                                 meshes.mapping,
                                 meshes.ep_dofs);
    recovery.update(meshes.displacement);

    double node_error = 0;
    for (unsigned i = 0; i < 3; ++i)
      for (unsigned j = 0; j < 3; ++j)
        for (const auto dof : meshes.ep_dofs.locally_owned_dofs())
          node_error =
            std::max(node_error,
                     std::abs(recovery.gradient_component(i, j)[dof] -
                              A[i][j]));
    EXPECT_LT(dealii::Utilities::MPI::max(node_error, MPI_COMM_WORLD), 1e-9);

    // F = I + A at the quadrature points of the EP cells.
    // (the Q1 interpolant of the nodal G the EP assembly uses)
    dealii::FEValues<3>                    values(meshes.scalar_fe,
                               dealii::QGauss<3>(2),
                               dealii::update_values);
    const solver::ep::DisplacementGradient G = recovery.displacement_gradient();
    std::vector<double> component(values.n_quadrature_points);
    double              error = 0;
    for (const auto &cell : meshes.ep_dofs.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          values.reinit(cell);
          for (unsigned c = 0; c < 9; ++c)
            {
              values.get_function_values(*G[c], component);
              for (const double g : component)
                error = std::max(error, std::abs(g - A[c / 3][c % 3]));
            }
        }
    EXPECT_LT(dealii::Utilities::MPI::max(error, MPI_COMM_WORLD), 1e-9);
  }

  TEST(DeformationRecovery, ConvergesForAQuadraticDisplacement)
  {
    // grad d = 2 diag(X) / L: the projection error at the EP nodes falls
    // with the mechanics mesh (O(h^2) inside, O(h) at the boundary).
    std::vector<double> errors;
    for (unsigned r = 0; r < 2; ++r)
      {
        Meshes              meshes(r, true);
        DeformationRecovery recovery(meshes.mechanics_dofs,
                                     meshes.mapping,
                                     meshes.ep_dofs);
        recovery.update(meshes.displacement);
        std::map<dealii::types::global_dof_index, Point<3>> support;
        dealii::DoFTools::map_dofs_to_support_points(meshes.mapping,
                                                     meshes.ep_dofs,
                                                     support);
        double error = 0;
        for (const auto dof : meshes.ep_dofs.locally_owned_dofs())
          for (unsigned i = 0; i < 3; ++i)
            error = std::max(error,
                             std::abs(recovery.gradient_component(i, i)[dof] -
                                      2 * support.at(dof)[i] / 0.01));
        errors.push_back(dealii::Utilities::MPI::max(error, MPI_COMM_WORLD));
      }
    EXPECT_LT(errors[1], 0.6 * errors[0]);
  }
} // namespace
