// The fast endocardial layer (solver/ep/fast_layer.h): the sublevel fraction
// of a trilinear cell against closed forms, and on the coarse idealized
// biventricle and once refined a layer that covers every endocardial face
// and keeps the paper's thickness, epsilon times the wall, on both meshes.
#include "solver/ep/fast_layer.h"
#include "solver/fibers/fiber_generator.h"
#include "solver/geometry/boundary_ids.h"
#include "tests/fibers/coarse_mesh.h"

#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_values.h>

#include <gtest/gtest.h>

#include <iostream>

namespace
{
  using solver::ep::FastLayer;
  using solver::ep::sublevel_fraction;

  /// Vertex values of f(x, y, z) on the unit cube, lexicographic order.
  template <typename Function>
  std::array<double, 8>
  vertex_values(const Function &f)
  {
    std::array<double, 8> v;
    for (unsigned i = 0; i < 8; ++i)
      v[i] = f(i & 1, (i >> 1) & 1, (i >> 2) & 1);
    return v;
  }

  TEST(FastLayer, SublevelFractionOfTrilinearFunctions)
  {
    // Linear along x: exact.
    const auto along_x = vertex_values([](int x, int, int) { return 1.0 * x; });
    EXPECT_NEAR(sublevel_fraction(along_x, 0.01), 0.01, 1e-14);
    EXPECT_NEAR(sublevel_fraction(along_x, 0.7), 0.7, 1e-14);
    const auto minus_x = vertex_values([](int x, int, int) { return 1.0 - x; });
    EXPECT_NEAR(sublevel_fraction(minus_x, 0.2), 0.2, 1e-14);
    // Linear along z, constant along x: exact.
    const auto along_z = vertex_values([](int, int, int z) { return 2.0 * z; });
    EXPECT_NEAR(sublevel_fraction(along_z, 0.5), 0.25, 1e-12);
    // (x + y) / 2 <= t is the triangle of area 2 t^2 (t <= 1/2): the kink
    // in y is integrated by the Gauss rule.
    const auto diagonal =
      vertex_values([](int x, int y, int) { return 0.5 * (x + y); });
    EXPECT_NEAR(sublevel_fraction(diagonal, 0.25), 0.125, 2e-3);
    // All in, none in.
    EXPECT_EQ(sublevel_fraction(along_x, 1.0), 1.0);
    EXPECT_EQ(sublevel_fraction(along_x, -0.1), 0.0);
  }

  /// The volume of the Gauss points with phi_fast <= epsilon: the layer as
  /// it was tested before (Q1, 2 x 2 x 2 points) [m^3].
  double
  gauss_point_layer_volume(const solver::fibers::FiberField &fibers,
                           const double                      epsilon)
  {
    const dealii::QGauss<3> quadrature(2);
    dealii::FEValues<3>     values(fibers.dof_handler->get_fe(),
                               quadrature,
                               dealii::update_values |
                                 dealii::update_JxW_values);
    std::vector<double>     phi(quadrature.size());
    double                  volume = 0;
    for (const auto &cell : fibers.dof_handler->active_cell_iterators())
      if (cell->is_locally_owned())
        {
          values.reinit(cell);
          values.get_function_values(fibers.phi_fast, phi);
          for (unsigned q = 0; q < quadrature.size(); ++q)
            volume += phi[q] <= epsilon ? values.JxW(q) : 0.0;
        }
    return dealii::Utilities::MPI::sum(volume, MPI_COMM_WORLD);
  }

  /// The mean over each endocardium (0 LV, 1 RV) of epsilon / |grad phi_h|:
  /// the thickness of a thin layer phi <= epsilon measured from the
  /// gradient at the wall rather than from the sublevel fractions [m].
  std::array<double, 2>
  gradient_thickness(const solver::fibers::FiberField &fibers,
                     const double                      epsilon)
  {
    const dealii::QGauss<2>           quadrature(2);
    dealii::FEFaceValues<3>           values(fibers.dof_handler->get_fe(),
                                   quadrature,
                                   dealii::update_gradients |
                                     dealii::update_JxW_values);
    std::vector<dealii::Tensor<1, 3>> gradient(quadrature.size());
    std::array<double, 2>             integral{{0, 0}}, area{{0, 0}};
    for (const auto &cell : fibers.dof_handler->active_cell_iterators())
      if (cell->is_locally_owned())
        for (const unsigned f : cell->face_indices())
          {
            if (!cell->at_boundary(f))
              continue;
            const int k = solver::geometry::endocardium_ventricle(
              cell->face(f)->boundary_id());
            if (k < 0)
              continue;
            values.reinit(cell, f);
            values.get_function_gradients(fibers.phi_fast, gradient);
            for (unsigned q = 0; q < quadrature.size(); ++q)
              {
                integral[k] += epsilon / gradient[q].norm() * values.JxW(q);
                area[k] += values.JxW(q);
              }
          }
    std::array<double, 2> thickness;
    for (unsigned k = 0; k < 2; ++k)
      thickness[k] = dealii::Utilities::MPI::sum(integral[k], MPI_COMM_WORLD) /
                     dealii::Utilities::MPI::sum(area[k], MPI_COMM_WORLD);
    return thickness;
  }

  TEST(FastLayer, CoversEveryEndocardialFaceWithTheEpsilonLayerOnAnyMesh)
  {
    constexpr double      epsilon = 0.01; // Table A.1
    std::array<double, 2> thickness_lv{{0, 0}}, thickness_rv{{0, 0}};
    for (const unsigned refinements : {0u, 1u})
      {
        dealii::parallel::distributed::Triangulation<3> triangulation(
          MPI_COMM_WORLD);
        solver::fibers::testing::create_coarse_mesh(triangulation);
        triangulation.refine_global(refinements);
        const auto fibers = solver::fibers::FiberGenerator(
                              triangulation,
                              solver::fibers::testing::default_fiber_parameters(
                                solver::fibers::Method::drbm))
                              .generate();
        const FastLayer         layer(fibers, epsilon);
        const FastLayer::Extent extent = layer.extent();
        const double gauss = gauss_point_layer_volume(fibers, epsilon);
        std::cout << "refinements " << refinements << " ("
                  << triangulation.n_global_active_cells()
                  << " cells): layer LV " << 1e6 * extent.volume[0]
                  << " mL, mean thickness " << 1e3 * extent.thickness[0]
                  << " mm; RV " << 1e6 * extent.volume[1] << " mL, "
                  << 1e3 * extent.thickness[1] << " mm; in " << extent.cells
                  << " cells; " << extent.covered_faces << " of "
                  << extent.endocardial_faces
                  << " endocardial faces covered; at the Gauss points "
                  << 1e6 * gauss << " mL\n";
        ASSERT_GT(extent.endocardial_faces, 0u);
        EXPECT_EQ(extent.covered_faces, extent.endocardial_faces);
        for (unsigned k = 0; k < 2; ++k)
          {
            EXPECT_GT(extent.volume[k], 0);
            EXPECT_GT(extent.endocardial_area[k], 0);
          }
        // The epsilon-layer's thickness, epsilon / |grad phi_fast| at the
        // wall (a tenth of a millimetre or less: phi_fast is steeper than
        // 1 / wall at a concave endocardium).
        const std::array<double, 2> expected =
          gradient_thickness(fibers, epsilon);
        std::cout << "  epsilon / |grad phi_fast| at the wall: LV "
                  << 1e3 * expected[0] << " mm, RV " << 1e3 * expected[1]
                  << " mm\n";
        // Both are estimates from the interpolant of phi_fast, apart by its
        // error: 28 % on the 8 mm mesh (one element across the RV wall),
        // 15 % once refined.
        for (unsigned k = 0; k < 2; ++k)
          EXPECT_NEAR(extent.thickness[k] / expected[k],
                      1,
                      refinements == 0 ? 0.3 : 0.2);
        // The layer at the Gauss points is (nearly) empty: what was fixed.
        EXPECT_LT(gauss, 0.1 * (extent.volume[0] + extent.volume[1]));
        thickness_lv[refinements] = extent.thickness[0];
        thickness_rv[refinements] = extent.thickness[1];
      }
    // The same layer on both meshes, up to the interpolation error of
    // phi_fast (the 8 mm mesh has one element across the 4 mm RV wall).
    EXPECT_NEAR(thickness_lv[1] / thickness_lv[0], 1, 0.2);
    EXPECT_NEAR(thickness_rv[1] / thickness_rv[0], 1, 0.2);
  }
} // namespace
