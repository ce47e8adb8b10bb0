// The Land 2015 benchmark building blocks: beam volume and face areas, the
// ellipsoid's volume convergence, surfaces and cell validity, the Problem 3
// fiber frame against finite differences, and the MPI probes on an exactly
// representable displacement. Runs on 1 and 2 ranks.
#include "solver/core/input_error.h"
#include "solver/verification/land2015_problems.h"

#include <deal.II/base/function.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/numbers.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/numerics/vector_tools.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>

using namespace solver::verification::land2015;
using Triangulation = dealii::parallel::distributed::Triangulation<3>;

namespace
{
  constexpr double pi = dealii::numbers::PI;

  bool
  is_root()
  {
    return dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  }

  /// Total area of each boundary id over all ranks [m^2].
  std::map<dealii::types::boundary_id, double>
  boundary_areas(const Triangulation &triangulation)
  {
    std::map<dealii::types::boundary_id, double> areas;
    for (const dealii::types::boundary_id id : {0, 1, 2})
      areas[id] = 0;
    for (const auto &cell : triangulation.active_cell_iterators())
      if (cell->is_locally_owned())
        for (const auto &face : cell->face_iterators())
          if (face->at_boundary())
            areas[face->boundary_id()] += face->measure();
    for (auto &[id, area] : areas)
      area = dealii::Utilities::MPI::sum(area, MPI_COMM_WORLD);
    return areas;
  }

  /// Smallest scaled Jacobian over all cells: at each corner,
  /// det[e1 e2 e3] / (|e1| |e2| |e3|) of the edges leaving it, the scaled
  /// Jacobian determinant of the trilinear map at that vertex.
  double
  min_scaled_jacobian(const Triangulation &triangulation)
  {
    double minimum = 1e300;
    for (const auto &cell : triangulation.active_cell_iterators())
      if (cell->is_locally_owned())
        for (unsigned int c = 0; c < 8; ++c)
          {
            const double               sign_x = (c & 1) ? -1.0 : 1.0;
            const double               sign_y = (c & 2) ? -1.0 : 1.0;
            const double               sign_z = (c & 4) ? -1.0 : 1.0;
            const dealii::Tensor<1, 3> e0 =
              (cell->vertex(c ^ 1) - cell->vertex(c)) * sign_x;
            const dealii::Tensor<1, 3> e1 =
              (cell->vertex(c ^ 2) - cell->vertex(c)) * sign_y;
            const dealii::Tensor<1, 3> e2 =
              (cell->vertex(c ^ 4) - cell->vertex(c)) * sign_z;
            minimum =
              std::min(minimum,
                       dealii::scalar_product(dealii::cross_product_3d(e0, e1),
                                              e2) /
                         (e0.norm() * e1.norm() * e2.norm()));
          }
    return dealii::Utilities::MPI::min(minimum, MPI_COMM_WORLD);
  }

  /// u(X) = A X + b, exactly representable in Q1 on any hexahedral mesh.
  class LinearDisplacement : public dealii::Function<3>
  {
  public:
    LinearDisplacement()
        : dealii::Function<3>(3)
    {
    }

    double
    value(const dealii::Point<3> &X,
          const unsigned int      component) const override
    {
      return displacement(X)[component];
    }

    static dealii::Tensor<1, 3>
    displacement(const dealii::Point<3> &X)
    {
      const double         A[3][3] = {{0.10, -0.05, 0.02},
                                      {0.03, 0.20, -0.04},
                                      {-0.06, 0.01, 0.15}};
      const double         b[3]    = {1e-4, -2e-4, 3e-4};
      dealii::Tensor<1, 3> u;
      for (unsigned int i = 0; i < 3; ++i)
        {
          u[i] = b[i];
          for (unsigned int j = 0; j < 3; ++j)
            u[i] += A[i][j] * X[j];
        }
      return u;
    }

    /// The largest row sum of |A|: |u(X) - u(Y)| <= this * |X - Y| * sqrt 3.
    static constexpr double lipschitz = 0.3;
  };

  /// A Q1 vector DoFHandler with the linear displacement interpolated.
  struct LinearField
  {
    explicit LinearField(const Triangulation &triangulation)
        : fe(dealii::FE_Q<3>(1), 3)
        , dof_handler(triangulation)
    {
      dof_handler.distribute_dofs(fe);
      const dealii::IndexSet owned = dof_handler.locally_owned_dofs();
      dealii::IndexSet       relevant;
      dealii::DoFTools::extract_locally_relevant_dofs(dof_handler, relevant);
      dealii::TrilinosWrappers::MPI::Vector owned_values(owned, MPI_COMM_WORLD);
      dealii::VectorTools::interpolate(mapping,
                                       dof_handler,
                                       LinearDisplacement(),
                                       owned_values);
      displacement.reinit(owned, relevant, MPI_COMM_WORLD);
      displacement = owned_values;
    }

    dealii::FESystem<3>                   fe;
    dealii::MappingQ<3>                   mapping{1};
    dealii::DoFHandler<3>                 dof_handler;
    dealii::TrilinosWrappers::MPI::Vector displacement;
  };

  void
  expect_same_on_all_ranks(const dealii::Point<3> &x)
  {
    for (unsigned int d = 0; d < 3; ++d)
      EXPECT_EQ(dealii::Utilities::MPI::min(x[d], MPI_COMM_WORLD),
                dealii::Utilities::MPI::max(x[d], MPI_COMM_WORLD));
  }
} // namespace

// ---- Problem 1 --------------------------------------------------------------

TEST(Land2015Beam, VolumeFaceAreasAndCellCounts)
{
  for (unsigned int r = 0; r < 3; ++r)
    {
      Triangulation triangulation(MPI_COMM_WORLD);
      create_beam(triangulation, r);
      EXPECT_EQ(triangulation.n_global_active_cells(), n_beam_cells(r));
      EXPECT_NEAR(dealii::GridTools::volume(triangulation), 1e-8, 1e-20);
      const auto areas = boundary_areas(triangulation);
      EXPECT_NEAR(areas.at(beam_clamped), 1e-6, 1e-18);
      EXPECT_NEAR(areas.at(beam_pressure), 1e-5, 1e-17);
      EXPECT_NEAR(areas.at(beam_free), 2e-5 + 1e-5 + 1e-6, 1e-17);
      if (is_root())
        std::cout << "beam r = " << r
                  << ": cells = " << triangulation.n_global_active_cells()
                  << ", vertices = " << triangulation.n_vertices()
                  << " (coarse: " << triangulation.n_cells(0) << ")\n";
    }
}

TEST(Land2015Beam, FrameAndDeflectionLine)
{
  const auto frame = beam_material_frame(dealii::Point<3>(1e-3, 0, 0));
  EXPECT_EQ(frame.f0[0], 1);
  EXPECT_EQ(dealii::scalar_product(dealii::cross_product_3d(frame.f0, frame.s0),
                                   frame.n0),
            1);
  const auto line = beam_deflection_line(11);
  ASSERT_EQ(line.size(), 11u);
  EXPECT_EQ(line.front(), dealii::Point<3>(0, 0.5e-3, 1e-3));
  EXPECT_EQ(line.back(), beam_tip());
  EXPECT_THROW(beam_deflection_line(1), solver::core::InputError);

  Triangulation triangulation(MPI_COMM_WORLD);
  create_beam(triangulation, 0);
  EXPECT_THROW(create_beam(triangulation, 0), solver::core::InputError);
}

// ---- Problems 2 and 3: geometry
// ------------------------------------------------

TEST(Land2015Ellipsoid, VolumeConvergesToTheAnalyticVolume)
{
  const double exact    = ellipsoid_myocardial_volume();
  double       previous = 0;
  // The same formula written out in mm for (a, c, h) = (10, 20, 5), (7, 17, 5).
  const double epi  = pi * 100 * (25 - (125 + 8000) / (3.0 * 400));
  const double endo = pi * 49 * (22 - (125 + 4913) / (3.0 * 289));
  EXPECT_NEAR(exact, (epi - endo) * 1e-9, 1e-20);
  for (unsigned int r = 0; r < 4; ++r)
    {
      Triangulation triangulation(MPI_COMM_WORLD);
      create_ellipsoid(triangulation, r);
      EXPECT_EQ(triangulation.n_global_active_cells(), n_ellipsoid_cells(r));
      const double error =
        std::abs(dealii::GridTools::volume(triangulation) - exact) / exact;
      if (is_root())
        std::cout << "ellipsoid r = " << r
                  << ": cells = " << triangulation.n_global_active_cells()
                  << ", vertices = " << triangulation.n_vertices()
                  << ", relative volume error = " << error
                  << (r > 0 ? ", ratio = " + std::to_string(previous / error)
                            : std::string())
                  << ", min scaled Jacobian = "
                  << min_scaled_jacobian(triangulation) << '\n';
      else
        min_scaled_jacobian(triangulation);
      if (r > 0)
        {
          EXPECT_LT(error, previous);
        }
      if (r > 1)
        {
          EXPECT_GT(previous / error, 3.0); // O(h^2)
        }
      previous = error;
    }
  EXPECT_LT(previous, 2e-2);
}

TEST(Land2015Ellipsoid, BoundaryVerticesLieOnTheirSurfaces)
{
  Triangulation triangulation(MPI_COMM_WORLD);
  create_ellipsoid(triangulation, 2);
  const auto on_ellipsoid = [](const dealii::Point<3> &X, const double t) {
    const double r_s = short_radius(t), r_l = long_radius(t);
    return (X[0] * X[0] + X[1] * X[1]) / (r_s * r_s) +
           X[2] * X[2] / (r_l * r_l) - 1;
  };
  unsigned int n_faces[3] = {0, 0, 0};
  for (const auto &cell : triangulation.active_cell_iterators())
    if (cell->is_locally_owned())
      for (const auto &face : cell->face_iterators())
        if (face->at_boundary())
          {
            ASSERT_LT(face->boundary_id(), 3u);
            ++n_faces[face->boundary_id()];
            for (const unsigned int v : face->vertex_indices())
              {
                const dealii::Point<3> X = face->vertex(v);
                EXPECT_LE(X[2], base_height * (1 + 1e-12));
                if (face->boundary_id() == ellipsoid_endocardium)
                  EXPECT_NEAR(on_ellipsoid(X, 0), 0, 1e-12);
                else if (face->boundary_id() == ellipsoid_epicardium)
                  EXPECT_NEAR(on_ellipsoid(X, 1), 0, 1e-12);
                else
                  EXPECT_NEAR(X[2], base_height, 1e-12 * base_height);
              }
          }
  for (unsigned int id = 0; id < 3; ++id)
    EXPECT_GT(dealii::Utilities::MPI::sum(n_faces[id], MPI_COMM_WORLD), 0u);

  // Both apices are vertices.
  bool found[2] = {false, false};
  for (const auto &X : triangulation.get_vertices())
    {
      found[0] = found[0] || X.distance(endocardial_apex()) < 1e-15;
      found[1] = found[1] || X.distance(epicardial_apex()) < 1e-15;
    }
  EXPECT_TRUE(found[0] && found[1]);
}

TEST(Land2015Ellipsoid, NoDegenerateCells)
{
  for (unsigned int r = 0; r < 4; ++r)
    {
      Triangulation triangulation(MPI_COMM_WORLD);
      create_ellipsoid(triangulation, r);
      EXPECT_GT(min_scaled_jacobian(triangulation), 0.1) << "r = " << r;
    }
}

// ---- Problem 3: fibers
// ----------------------------------------------------------

TEST(Land2015Fibers, CoordinatesInvertTheParametrisation)
{
  for (const double t : {0.0, 0.1, 0.5, 0.9, 1.0})
    for (const double mu : {-pi, -2.5, -1.6, base_mu(t)})
      for (const double theta : {-2.0, 0.0, 1.0, 3.0})
        {
          const dealii::Point<3> X = ellipsoid_point(t, mu, theta);
          const auto             c = ellipsoid_coordinates(X);
          EXPECT_NEAR(c.t, t, 1e-12);
          EXPECT_NEAR(ellipsoid_transmural_coordinate(X), t, 1e-12);
          EXPECT_NEAR(c.mu, mu, 1e-10);
          if (mu != -pi)
            {
              EXPECT_NEAR(std::remainder(c.theta - theta, 2 * pi), 0, 1e-10);
            }
        }
  EXPECT_EQ(ellipsoid_transmural_coordinate(dealii::Point<3>()), 0);
  EXPECT_EQ(ellipsoid_transmural_coordinate(dealii::Point<3>(0, 0, -1)), 1);
}

TEST(Land2015Fibers, FrameIsOrthonormalRightHandedAndFollowsTheHelixRule)
{
  const double h = 1e-6;
  for (const double t : {0.0, 0.25, 0.5, 0.75, 1.0})
    for (const double mu : {-3.0, -2.0, -1.3})
      for (const double theta : {-2.5, 0.0, 0.7, 2.0})
        {
          const auto [f0, s0, n0] =
            ellipsoid_fiber_frame(ellipsoid_point(t, mu, theta));
          EXPECT_NEAR(f0.norm(), 1, 1e-14);
          EXPECT_NEAR(s0.norm(), 1, 1e-14);
          EXPECT_NEAR(n0.norm(), 1, 1e-14);
          EXPECT_NEAR(f0 * s0, 0, 1e-14);
          EXPECT_NEAR(f0 * n0, 0, 1e-14);
          EXPECT_NEAR(s0 * n0, 0, 1e-14);
          EXPECT_NEAR(dealii::cross_product_3d(f0, s0) * n0, 1, 1e-14);

          // The benchmark's unit vectors by central differences.
          dealii::Tensor<1, 3> e_mu = ellipsoid_point(t, mu + h, theta) -
                                      ellipsoid_point(t, mu - h, theta);
          dealii::Tensor<1, 3> e_theta = ellipsoid_point(t, mu, theta + h) -
                                         ellipsoid_point(t, mu, theta - h);
          e_mu /= e_mu.norm();
          e_theta /= e_theta.norm();
          EXPECT_GE(e_mu[2], 0); // apex to base
          const double alpha = pi / 2 - pi * t;
          EXPECT_NEAR(ellipsoid_helix_angle(t), alpha, 1e-15);
          EXPECT_NEAR(
            (f0 - (std::sin(alpha) * e_mu + std::cos(alpha) * e_theta)).norm(),
            0,
            1e-8);
          // s0: outward, normal to the ellipsoid through the point.
          EXPECT_NEAR(s0 * e_mu, 0, 1e-8);
          EXPECT_NEAR(s0 * e_theta, 0, 1e-8);
          dealii::Tensor<1, 3> outward = ellipsoid_point(t + h, mu, theta) -
                                         ellipsoid_point(t - h, mu, theta);
          EXPECT_GT(s0 * outward, 0);
          EXPECT_NEAR((dealii::cross_product_3d(e_theta, e_mu) - s0).norm(),
                      0,
                      1e-8);

          if (t == 0.0)
            {
              EXPECT_NEAR(f0 * e_mu, 1, 1e-8);
            }
          if (t == 1.0)
            {
              EXPECT_NEAR(std::abs(f0 * e_mu), 1, 1e-8);
            }
          if (t == 0.5)
            {
              EXPECT_NEAR(f0 * e_theta, 1, 1e-8);
              EXPECT_NEAR(f0[2], 0, 1e-14);
            }
        }
}

TEST(Land2015Fibers, ApexUsesTheThetaZeroLimit)
{
  for (const auto &apex : {endocardial_apex(), epicardial_apex()})
    {
      const auto [f0, s0, n0] = ellipsoid_fiber_frame(apex);
      EXPECT_NEAR(s0[2], -1, 1e-15);
      EXPECT_NEAR(dealii::cross_product_3d(f0, s0) * n0, 1, 1e-14);
      // The limit of the frame along the meridian theta = 0.
      const double t = ellipsoid_transmural_coordinate(apex);
      const auto   limit =
        ellipsoid_fiber_frame(ellipsoid_point(t, -pi + 1e-9, 0));
      EXPECT_NEAR((f0 - limit[0]).norm(), 0, 1e-8);
      EXPECT_NEAR((s0 - limit[1]).norm(), 0, 1e-8);
    }
}

// ---- Probes
// -----------------------------------------------------------------------

TEST(Land2015Probes, BeamLinearDisplacementIsExact)
{
  Triangulation triangulation(MPI_COMM_WORLD);
  create_beam(triangulation, 1);
  const LinearField field(triangulation);

  auto points = beam_deflection_line(13);
  points.push_back(beam_tip());
  points.push_back(dealii::Point<3>(3.3e-3, 0.27e-3, 0.81e-3));
  const auto deformed =
    deformed_line(field.dof_handler, field.displacement, field.mapping, points);
  ASSERT_EQ(deformed.size(), points.size());
  for (unsigned int i = 0; i < points.size(); ++i)
    {
      const dealii::Point<3> expected =
        points[i] + LinearDisplacement::displacement(points[i]);
      EXPECT_NEAR(deformed[i].distance(expected), 0, 1e-15) << "point " << i;
      expect_same_on_all_ranks(deformed[i]);
    }
  const dealii::Point<3> tip = deformed_position(field.dof_handler,
                                                 field.displacement,
                                                 beam_tip(),
                                                 field.mapping);
  EXPECT_NEAR(tip.distance(beam_tip() +
                           LinearDisplacement::displacement(beam_tip())),
              0,
              1e-15);

  EXPECT_THROW(deformed_position(field.dof_handler,
                                 field.displacement,
                                 dealii::Point<3>(0.02, 0, 0),
                                 field.mapping),
               solver::core::InputError);
}

TEST(Land2015Probes, EllipsoidLinesAndApices)
{
  Triangulation triangulation(MPI_COMM_WORLD);
  create_ellipsoid(triangulation, 2);
  const LinearField field(triangulation);
  const auto        exact = [](const dealii::Point<3> &X) {
    return X + LinearDisplacement::displacement(X);
  };

  // Apices are vertices; the endocardial and midwall lines lie inside the
  // trilinear mesh (the chords of a convex surface are inside it).
  std::vector<dealii::Point<3>> points = {endocardial_apex(),
                                          epicardial_apex()};
  for (const double t : {0.0, 0.5})
    {
      const auto line = ellipsoid_line(t, 9);
      EXPECT_EQ(line.front(), dealii::Point<3>(0, 0, -long_radius(t)));
      EXPECT_EQ(line.back()[2], base_height);
      points.insert(points.end(), line.begin(), line.end());
    }
  const auto deformed =
    deformed_line(field.dof_handler, field.displacement, field.mapping, points);
  for (unsigned int i = 0; i < points.size(); ++i)
    {
      EXPECT_NEAR(deformed[i].distance(exact(points[i])), 0, 1e-15)
        << "point " << i;
      expect_same_on_all_ranks(deformed[i]);
    }

  // The epicardial line is O(h^2) outside the mesh between vertices.
  const auto   epicardial_line = ellipsoid_line(1, 9);
  ProbeOptions options;
  options.max_distance_outside   = 2e-3; // about 1.1 mm at the apex, r = 2
  const auto deformed_epicardium = deformed_line(field.dof_handler,
                                                 field.displacement,
                                                 field.mapping,
                                                 epicardial_line,
                                                 options);
  for (unsigned int i = 0; i < epicardial_line.size(); ++i)
    {
      EXPECT_LE(deformed_epicardium[i].distance(exact(epicardial_line[i])),
                LinearDisplacement::lipschitz * std::sqrt(3.0) *
                  options.max_distance_outside);
      expect_same_on_all_ranks(deformed_epicardium[i]);
    }
  EXPECT_THROW(deformed_line(field.dof_handler,
                             field.displacement,
                             field.mapping,
                             {dealii::Point<3>(0, 0, -25e-3)},
                             options),
               solver::core::InputError);
  EXPECT_THROW(ellipsoid_line(1.5, 9), solver::core::InputError);
}
