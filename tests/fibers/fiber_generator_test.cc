// The three rule-based methods on a coarse idealized biventricle:
// orthonormal frames at every node, potentials in range, and the helix
// angle of the paper's defaults on the LV free wall.
#include "solver/fibers/fiber_generator.h"
#include "solver/fibers/laplace_solver.h"
#include "solver/geometry/boundary_ids.h"
#include "tests/fibers/coarse_mesh.h"

#include <deal.II/base/mpi.h>
#include <deal.II/base/numbers.h>

#include <gtest/gtest.h>

#include <iostream>
#include <map>

namespace solver::fibers
{
  namespace
  {
    using dealii::Tensor;
    namespace id = geometry::boundary_id;

    class Methods : public ::testing::TestWithParam<Method>
    {
    };

    std::string
    name_of(const ::testing::TestParamInfo<Method> &parameter)
    {
      return std::string(method_name(parameter.param));
    }

    /// Sum of the outward unit normals of the boundary faces with @p
    /// boundary around each vertex dof (owned dofs see all their faces).
    std::map<dealii::types::global_dof_index, Tensor<1, 3>>
    vertex_normals(const dealii::DoFHandler<3>     &dof_handler,
                   const dealii::types::boundary_id boundary)
    {
      std::map<dealii::types::global_dof_index, Tensor<1, 3>> normals;
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (!cell->is_artificial())
          for (const auto &face : cell->face_iterators())
            if (face->at_boundary() && face->boundary_id() == boundary)
              {
                // Diagonals of the quadrilateral (lexicographic vertices).
                Tensor<1, 3> normal =
                  dealii::cross_product_3d(face->vertex(3) - face->vertex(0),
                                           face->vertex(2) - face->vertex(1));
                if (normal * (face->center() - cell->center()) < 0)
                  normal = -normal;
                normal /= normal.norm();
                for (unsigned v = 0; v < 4; ++v)
                  normals[face->vertex_dof_index(v, 0)] += normal;
              }
      return normals;
    }

    struct AngleError
    {
      double        max = 0, sum = 0;
      unsigned long n = 0;
      void
      add(const double error)
      {
        max = std::max(max, error);
        sum += error;
        ++n;
      }
      void
      reduce()
      {
        max = dealii::Utilities::MPI::max(max, MPI_COMM_WORLD);
        sum = dealii::Utilities::MPI::sum(sum, MPI_COMM_WORLD);
        n   = dealii::Utilities::MPI::sum(n, MPI_COMM_WORLD);
      }
    };
  } // namespace

  TEST_P(Methods, OrthonormalFramesAndPotentialsInRange)
  {
    dealii::parallel::distributed::Triangulation<3> triangulation(
      MPI_COMM_WORLD);
    testing::create_coarse_mesh(triangulation);
    const FiberField field =
      FiberGenerator(triangulation,
                     testing::default_fiber_parameters(GetParam()))
        .generate();
    for (const auto &solve : field.laplace_solves)
      std::cout << solve.name << ": " << solve.n_iterations
                << " CG iterations\n";

    double worst = 0;
    for (const auto dof : field.dof_handler->locally_owned_dofs())
      {
        const Tensor<1, 3> f = FiberField::at(field.f0, dof);
        const Tensor<1, 3> s = FiberField::at(field.s0, dof);
        const Tensor<1, 3> n = FiberField::at(field.n0, dof);
        const Tensor<1, 3> t = FiberField::at(field.transmural, dof);
        for (const double error : {f.norm() - 1,
                                   s.norm() - 1,
                                   n.norm() - 1,
                                   t.norm() - 1,
                                   f * s,
                                   f * n,
                                   s * n,
                                   (dealii::cross_product_3d(f, s) - n).norm()})
          worst = std::max(worst, std::abs(error));
        for (const auto *potential :
             {&field.phi, &field.psi, &field.xi_hat, &field.phi_fast})
          {
            EXPECT_GE((*potential)[dof], -1e-2);
            EXPECT_LE((*potential)[dof], 1 + 1e-2);
          }
      }
    EXPECT_LT(dealii::Utilities::MPI::max(worst, MPI_COMM_WORLD), 1e-10);
  }

  TEST_P(Methods, HelixAngleOnLvFreeWallMatchesPrescribed)
  {
    dealii::parallel::distributed::Triangulation<3> triangulation(
      MPI_COMM_WORLD);
    testing::create_coarse_mesh(triangulation);
    const FiberParameters parameters =
      testing::default_fiber_parameters(GetParam());
    const FiberField field =
      FiberGenerator(triangulation, parameters).generate();
    const auto         &dof_handler = *field.dof_handler;
    const LaplaceSolver nodes(dof_handler, 1e-10, 1000);

    // LV free wall: x < -5 mm (the RV lies at x > 10 mm), 10 mm below the
    // base and 20 mm above the LV cavity apex (z = -55 mm).
    const auto on_free_wall = [](const dealii::Point<3> &x) {
      return x[0] < -5e-3 && x[2] < -10e-3 && x[2] > -35e-3;
    };
    Tensor<1, 3> long_axis;
    long_axis[2]            = 1;
    constexpr double degree = dealii::numbers::PI / 180;

    for (const auto &[boundary, expected, sign] :
         {std::tuple{id::epicardium, parameters.lv.alpha_epi, 1.0},
          std::tuple{id::lv_endocardium, parameters.lv.alpha_endo, -1.0}})
      {
        AngleError error;
        for (const auto &[dof, normal] : vertex_normals(dof_handler, boundary))
          if (field.dof_handler->locally_owned_dofs().is_element(dof) &&
              on_free_wall(nodes.support_points().at(dof)))
            {
              // Outwards from the cavity: the domain's outer normal on the
              // epicardium, its opposite on the endocardium.
              const double alpha = helix_angle(FiberField::at(field.f0, dof),
                                               sign * normal,
                                               long_axis) /
                                   degree;
              error.add(std::abs(alpha - expected));
            }
        error.reduce();
        std::cout << method_name(GetParam()) << " "
                  << geometry::boundary_name(boundary)
                  << ": helix angle error over " << error.n << " nodes: max "
                  << error.max << " deg, mean " << error.sum / error.n
                  << " deg\n";
        ASSERT_GT(error.n, 10u);
        // Measured at 8 mm: max 5.4 deg (R-RBM, B-RBM) and 6.1 deg (D-RBM),
        // mean 1.0-1.9 deg; the nodal gradient is one-sided at the wall.
        EXPECT_LT(error.max, 8.0);
        EXPECT_LT(error.sum / error.n, 3.0);
      }
  }

  /// xi_hat (paper Sec. 2.2.3, Appendix B): 1 on the LV, free wall and base
  /// included, 0 on the RV free wall and base, decreasing across the septum
  /// from the LV to the RV. The same for every method (D-RBM here).
  TEST(FibersXiHat, OneOnTheLvZeroOnTheRvFreeWallMonotoneAcrossTheSeptum)
  {
    dealii::parallel::distributed::Triangulation<3> triangulation(
      MPI_COMM_WORLD);
    testing::create_coarse_mesh(triangulation);
    const FiberField field =
      FiberGenerator(triangulation,
                     testing::default_fiber_parameters(Method::drbm))
        .generate();
    const auto             &dof_handler = *field.dof_handler;
    const LaplaceSolver     nodes(dof_handler, 1e-10, 1000);
    const dealii::IndexSet &owned = dof_handler.locally_owned_dofs();
    const dealii::IndexSet  base  = nodes.boundary_dofs({id::base});
    const auto gradient = nodes.project_to_nodes(field.xi_hat).gradient;

    // Millimetres. The LV epicardium reaches x = -35, the RV's insertions
    // x ~ -5; the RV free wall is all of x > 35 (the LV ends there).
    // The septum at mid height: between the LV endocardium (x ~ 23) and the
    // LV epicardium, which is the RV septal endocardium (x ~ 33).
    struct Range
    {
      double        min = 1, max = 0;
      unsigned long n = 0;
      void
      add(const double v)
      {
        min = std::min(min, v);
        max = std::max(max, v);
        ++n;
      }
      void
      reduce()
      {
        min = dealii::Utilities::MPI::min(min, MPI_COMM_WORLD);
        max = dealii::Utilities::MPI::max(max, MPI_COMM_WORLD);
        n   = dealii::Utilities::MPI::sum(n, MPI_COMM_WORLD);
      }
    };
    Range  lv_wall, lv_base, rv_wall, rv_base;
    double steepest_rise   = -1e300; // of d xi_hat / dx in the septum [1/m]
    unsigned long n_septum = 0;
    for (const auto dof : owned)
      {
        const dealii::Point<3> x     = nodes.support_points().at(dof) / 1e-3;
        const double           value = field.xi_hat[dof];
        if (x[0] < -15)
          (base.is_element(dof) ? lv_base : lv_wall).add(value);
        if (x[0] > 45)
          (base.is_element(dof) ? rv_base : rv_wall).add(value);
        if (x[0] > 24 && x[0] < 33 && std::abs(x[1]) < 8 && x[2] < -10 &&
            x[2] > -35)
          {
            steepest_rise = std::max(steepest_rise, gradient[0][dof]);
            ++n_septum;
          }
      }
    for (Range *range : {&lv_wall, &lv_base, &rv_wall, &rv_base})
      range->reduce();
    steepest_rise = dealii::Utilities::MPI::max(steepest_rise, MPI_COMM_WORLD);
    n_septum      = dealii::Utilities::MPI::sum(n_septum, MPI_COMM_WORLD);
    std::cout << "xi_hat: LV free wall [" << lv_wall.min << ", " << lv_wall.max
              << "] over " << lv_wall.n << " nodes, LV base [" << lv_base.min
              << ", " << lv_base.max << "], RV free wall [" << rv_wall.min
              << ", " << rv_wall.max << "] over " << rv_wall.n
              << " nodes, RV base [" << rv_base.min << ", " << rv_base.max
              << "]; septum: d xi_hat/dx <= " << steepest_rise * 1e-3
              << " /mm over " << n_septum << " nodes\n";
    for (const Range *range : {&lv_wall, &lv_base, &rv_wall, &rv_base})
      ASSERT_GT(range->n, 5u);
    EXPECT_GE(lv_wall.min, 0.95);
    EXPECT_GE(lv_base.min, 0.95);
    EXPECT_LE(rv_wall.max, 0.05);
    EXPECT_LE(rv_base.max, 0.05);
    ASSERT_GT(n_septum, 3u);
    EXPECT_LT(steepest_rise, 0.0); // decreasing from the LV to the RV
  }

  INSTANTIATE_TEST_SUITE_P(FibersAllMethods,
                           Methods,
                           ::testing::Values(Method::rrbm,
                                             Method::brbm,
                                             Method::drbm),
                           name_of);
} // namespace solver::fibers
