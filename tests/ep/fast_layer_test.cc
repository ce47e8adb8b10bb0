// The fast endocardial layer at the nodes (solver/ep/fast_layer.h) on the
// coarse idealized biventricle and once refined: it covers every
// endocardial face, and its thickness follows the mesh (about half an
// element) where the paper's epsilon-layer is thinner than an element.
#include "solver/ep/fast_layer.h"
#include "solver/fibers/fiber_generator.h"
#include "tests/fibers/coarse_mesh.h"

#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_values.h>

#include <gtest/gtest.h>

#include <iostream>

namespace
{
  using solver::ep::FastLayer;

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

  TEST(FastLayer, CoversEveryEndocardialFaceAndFollowsTheMesh)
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
                  << 1e3 * extent.thickness[1] << " mm; "
                  << extent.covered_faces << " of " << extent.endocardial_faces
                  << " endocardial faces covered; at the Gauss points "
                  << 1e6 * gauss << " mL\n";
        ASSERT_GT(extent.endocardial_faces, 0u);
        EXPECT_EQ(extent.covered_faces, extent.endocardial_faces);
        for (unsigned k = 0; k < 2; ++k)
          {
            EXPECT_GT(extent.volume[k], 0);
            EXPECT_GT(extent.endocardial_area[k], 0);
          }
        // The layer at the Gauss points is (nearly) empty: what was fixed.
        EXPECT_LT(gauss, 0.1 * (extent.volume[0] + extent.volume[1]));
        thickness_lv[refinements] = extent.thickness[0];
        thickness_rv[refinements] = extent.thickness[1];
      }
    // About half an element: halves with the element size.
    EXPECT_NEAR(thickness_lv[1] / thickness_lv[0], 0.5, 0.15);
    EXPECT_NEAR(thickness_rv[1] / thickness_rv[0], 0.5, 0.15);
  }
} // namespace
