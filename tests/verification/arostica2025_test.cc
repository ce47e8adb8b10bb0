// The Arostica et al. 2025 benchmark's geometry, fibers and driver
// (solver/verification/arostica2025_*): the cone base through both rims,
// coordinates that invert the parametrisation, an orthonormal fiber frame
// with the prescribed helix angles, the mesh's cavity volume converging to
// the analytic one at second order, the output points in the wall, and a
// short run of Step 1 on the coarsest mesh (1 and 2 ranks).
#include "solver/core/input_error.h"
#include "solver/geometry/cavity_volume.h"
#include "solver/verification/arostica2025_benchmark.h"
#include "solver/verification/arostica2025_problem.h"

#include <deal.II/base/numbers.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/grid/manifold.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace solver::verification::arostica2025
{
  namespace
  {
    constexpr double degree = dealii::numbers::PI / 180;
  }

  TEST(Arostica2025Geometry, BaseIsTheConeThroughBothRims)
  {
    EXPECT_DOUBLE_EQ(base_mu(0), endocardial_base_mu());
    EXPECT_DOUBLE_EQ(base_mu(1), epicardial_base_mu());
    const dealii::Point<3> endo = ellipsoid_point(0, base_mu(0), 0);
    const dealii::Point<3> epi  = ellipsoid_point(1, base_mu(1), 0);
    EXPECT_NEAR(endo[0], 90e-3 * 5 / 17, 1e-15);
    EXPECT_NEAR(epi[0], 97e-3 * 5 / 20, 1e-15);
    for (const double t : {0.25, 0.5, 0.8})
      {
        const dealii::Point<3>     x = ellipsoid_point(t, base_mu(t), 0);
        const dealii::Tensor<1, 3> a = x - endo, b = epi - endo;
        EXPECT_LT(dealii::cross_product_3d(a, b).norm(), 1e-15) << t;
      }
  }

  TEST(Arostica2025Geometry, CoordinatesInvertThePoint)
  {
    for (const double t : {0.0, 0.3, 1.0})
      for (const double mu : {-2.5, -1.5, -1.3})
        for (const double theta : {-2.0, 0.5, 3.0})
          {
            const Coordinates c = coordinates(ellipsoid_point(t, mu, theta));
            EXPECT_NEAR(c.t, t, 1e-12);
            EXPECT_NEAR(c.mu, mu, 1e-12);
            EXPECT_NEAR(c.theta, theta, 1e-12);
          }
  }

  TEST(Arostica2025Geometry, FiberFrameIsOrthonormalWithTheHelixAngles)
  {
    for (const double t : {0.0, 0.5, 1.0})
      {
        const dealii::Point<3>         X     = ellipsoid_point(t, -1.6, 0.7);
        const mechanics::MaterialFrame frame = material_frame(X);
        EXPECT_NEAR(frame.f0.norm(), 1, 1e-14);
        EXPECT_NEAR(frame.s0.norm(), 1, 1e-14);
        EXPECT_NEAR(frame.f0 * frame.s0, 0, 1e-14);
        EXPECT_NEAR(dealii::cross_product_3d(frame.f0, frame.s0) * frame.n0,
                    1,
                    1e-14);
        // The circumferential direction (0, sin theta, -cos theta).
        const dealii::Tensor<1, 3> e_theta({0, std::sin(0.7), -std::cos(0.7)});
        EXPECT_NEAR(frame.f0 * e_theta, std::cos(helix_angle(t)), 1e-12);
        // s0 points outwards, from the cavity.
        const dealii::Tensor<1, 3> radial({0, X[1], X[2]});
        EXPECT_GT(frame.s0 * radial, 0);
      }
    EXPECT_NEAR(helix_angle(0), 60 * degree, 1e-15);
    EXPECT_NEAR(helix_angle(1), -60 * degree, 1e-15);
  }

  namespace
  {
    /// Relative errors of the cavity volume on @p mapping's geometry against
    /// the analytic one, at r = 1, 2, 3 (recorded as test properties).
    std::vector<double>
    cavity_volume_errors(const dealii::Mapping<3> &mapping,
                         const std::string        &property)
    {
      const geometry::CavityVolume cavity({endocardium}, cavity_lid(), mapping);
      const double                 exact = reference_cavity_volume();
      std::vector<double>          errors;
      for (const unsigned r : {1u, 2u, 3u})
        {
          dealii::parallel::distributed::Triangulation<3> tria(MPI_COMM_WORLD);
          create_ellipsoid(tria, r);
          EXPECT_EQ(tria.n_global_active_cells(), 5u << (3 * r));
          errors.push_back(std::abs(cavity.reference(tria) - exact) / exact);
          ::testing::Test::RecordProperty(property + "_r" + std::to_string(r),
                                          ::testing::PrintToString(
                                            errors.back()));
        }
      std::printf("%s %.3e %.3e %.3e\n",
                  property.c_str(),
                  errors[0],
                  errors[1],
                  errors[2]);
      return errors;
    }
  } // namespace

  TEST(Arostica2025Geometry, CavityVolumeConvergesAtSecondOrder)
  {
    const std::vector<double> errors =
      cavity_volume_errors(dealii::StaticMappingQ1<3>::mapping,
                           "trilinear_error");
    // The trilinear facets' chord sag: 1.4 % at r = 3 (32 cells around).
    EXPECT_GT(errors[0] / errors[1], 3.5);
    EXPECT_GT(errors[1] / errors[2], 3.5);
    EXPECT_LT(errors[2], 2e-2);
  }

  // The manifold's new point of one point is that point: its inverse map
  // undoes the map that placed the vertices.
  TEST(Arostica2025Geometry, ManifoldMapsEachVertexOntoItself)
  {
    dealii::parallel::distributed::Triangulation<3> tria(MPI_COMM_WORLD);
    create_ellipsoid(tria, 1);
    const dealii::Manifold<3, 3> &manifold = tria.get_manifold(0);
    const double                  weight[] = {1.0};
    double                        worst    = 0;
    for (const dealii::Point<3> &vertex : tria.get_vertices())
      worst =
        std::max(worst,
                 manifold
                   .get_new_point(dealii::make_array_view(&vertex, &vertex + 1),
                                  dealii::make_array_view(weight))
                   .distance(vertex));
    EXPECT_LT(worst, 1e-12); // [m], of a 0.1 m ellipsoid
  }

  // The ellipsoid's manifold puts a MappingQ(2)'s support points (here the
  // unit points of {0, 1/2, 1}^3, where the mapping interpolates them) of
  // the endo- and epicardial faces on the true surfaces, where the
  // trilinear face centres lie inside by the chord sag.
  TEST(Arostica2025Geometry, QuadraticGeometryLiesOnTheSurfaces)
  {
    dealii::parallel::distributed::Triangulation<3> tria(MPI_COMM_WORLD);
    create_ellipsoid(tria, 1);
    const dealii::MappingQ<3> quadratic(2), trilinear(1);
    const auto level = [](const dealii::Point<3> &x, const double t) {
      return (x[1] * x[1] + x[2] * x[2]) / (short_radius(t) * short_radius(t)) +
             x[0] * x[0] / (long_radius(t) * long_radius(t)) - 1;
    };
    double   worst = 0, sag = 0;
    unsigned n_points = 0;
    for (const auto &cell : tria.active_cell_iterators())
      if (cell->is_locally_owned())
        for (const unsigned f : cell->face_indices())
          if (cell->face(f)->at_boundary() &&
              cell->face(f)->boundary_id() != base)
            {
              const double   t = cell->face(f)->boundary_id() == epicardium;
              const unsigned normal = f / 2;
              for (unsigned i = 0; i < 3; ++i)
                for (unsigned j = 0; j < 3; ++j)
                  {
                    dealii::Point<3> unit;
                    unit[normal]           = f % 2;
                    unit[(normal + 1) % 3] = 0.5 * i;
                    unit[(normal + 2) % 3] = 0.5 * j;
                    worst                  = std::max(
                      worst,
                      std::abs(level(
                        quadratic.transform_unit_to_real_cell(cell, unit), t)));
                    sag = std::max(
                      sag,
                      std::abs(level(
                        trilinear.transform_unit_to_real_cell(cell, unit), t)));
                    ++n_points;
                  }
            }
    if (n_points == 0) // no owned boundary face on this rank
      return;
    EXPECT_LT(worst, 1e-13);
    EXPECT_GT(sag, 1e-2);
  }

  // The same volume on the quadratic geometry: fourth order (the face
  // errors of a quadratic interpolant cancel in the integral), a small
  // fraction of the trilinear error.
  TEST(Arostica2025Geometry, CavityVolumeOnTheQuadraticGeometry)
  {
    const std::vector<double> quadratic =
      cavity_volume_errors(dealii::MappingQ<3>(2), "quadratic_error");
    const std::vector<double> trilinear =
      cavity_volume_errors(dealii::StaticMappingQ1<3>::mapping,
                           "trilinear_error");
    EXPECT_LT(quadratic[0], 0.1 * trilinear[0]);
    EXPECT_GT(quadratic[0] / quadratic[1], 8);
    EXPECT_GT(quadratic[1] / quadratic[2], 8);
  }

  TEST(Arostica2025Geometry, StepsAreTheBenchmarksAndOthersAreRefused)
  {
    EXPECT_FALSE(step("0A").pressure);
    EXPECT_FALSE(step("0B").activation);
    EXPECT_EQ(step("1").material.a, 59);
    EXPECT_EQ(step("2A").material.a_f, 55416);
    EXPECT_EQ(step("2B").sigma0, 100e3);
    EXPECT_EQ(step("2C").material.a_s, 827);
    EXPECT_THROW(step("3"), core::InputError);
  }

  // Step 1 on the 40-cell mesh for 30 ms: the pressure (about 80 Pa) inflates
  // the cavity before the activation starts; p0 and p1 are found in the
  // wall at every output.
  TEST(Arostica2025Run, FirstMillisecondsOfStep1)
  {
    Options options;
    options.refinement      = 1;
    options.end_time        = 0.03;
    options.output_interval = 0.01;
    const Traces traces     = run(step("1"), options, MPI_COMM_WORLD);
    ASSERT_EQ(traces.time.size(), 4u);
    EXPECT_GT(traces.volume.back(), traces.volume.front());
    EXPECT_LT(traces.active_stress.back(), 1.0);
    EXPECT_GT(traces.pressure.back(), 50.0);
    for (std::size_t i = 0; i < traces.time.size(); ++i)
      {
        EXPECT_TRUE(std::isfinite(traces.u0[i].norm()));
        EXPECT_LT(traces.u1[i].norm(), 1e-3);
      }
    EXPECT_GT(traces.u1.back().norm(), 0);
  }
} // namespace solver::verification::arostica2025
