// The intergrid transfer (solver/coupling/point_transfer.h) on nested meshes:
// the fine mesh is the coarse one refined once, so a field of the coarse Q1
// space is exactly a field of the fine Q1 space (its prolongation), and so is
// any linear function (Q1 is isoparametric). Evaluated on the fine mesh at
// points of every coarse cell (quadrature points, vertices, face centres),
// the transfer must return the coarse field's values to round-off, wherever
// the points lie: on 2 ranks every rank asks for the points of all cells,
// half of them owned by the other rank. A distorted box and the coarse
// biventricle; a point outside the mesh is refused.
#include "solver/coupling/point_transfer.h"

#include "solver/geometry/biventricle_mesh.h"
#include "solver/geometry/biventricle_parameters.h"

#include <deal.II/base/function.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/vector_tools_interpolate.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <stdexcept>

namespace
{
  using dealii::Point;
  using solver::coupling::PointTransfer;
  using Triangulation = dealii::parallel::distributed::Triangulation<3>;
  using Vector        = dealii::TrilinosWrappers::MPI::Vector;
  using Field         = std::function<double(const Point<3> &)>;

  /// A smooth field, nowhere linear (x in m, about 1 cm).
  double
  wavy(const Point<3> &x)
  {
    return 2 + std::sin(300 * x[0]) * std::cos(200 * x[1]) + 1e4 * x[2] * x[2];
  }

  /// A linear field.
  double
  linear(const Point<3> &x)
  {
    return 0.5 + 120 * x[0] - 70 * x[1] + 210 * x[2];
  }

  /// A 12 x 6 x 4 mm box of 4 x 3 x 2 cells, sheared and bent so that no
  /// cell is a parallelepiped.
  void
  make_box(Triangulation &tria)
  {
    dealii::GridGenerator::subdivided_hyper_rectangle(
      tria, {4, 3, 2}, Point<3>(0, 0, 0), Point<3>(0.012, 0.006, 0.004));
    dealii::GridTools::transform(
      [](const Point<3> &p) {
        return Point<3>(p[0] + 0.2 * p[1] + 4e-4 * std::sin(300 * p[2]),
                        p[1] + 0.1 * p[2] + 3e-4 * std::cos(400 * p[0]),
                        p[2] + 2e-4 * std::sin(500 * p[0] + 300 * p[1]));
      },
      tria);
  }

  /// The idealized biventricle, coarse (mesh size 10 mm; the coupled
  /// tests' 5 mm mesh takes ~50 s here).
  void
  make_biventricle(Triangulation &tria)
  {
    dealii::ParameterHandler prm;
    solver::geometry::BiventricleParameters::declare(prm);
    prm.enter_subsection("geometry");
    prm.set("mesh size", "10");
    prm.leave_subsection();
    solver::geometry::BiventricleParameters parameters;
    parameters.parse(prm);
    solver::geometry::BiventricleMesh(parameters).create(tria);
  }

  /// The coarse mesh and its refinement, with Q1 on the fine one.
  struct NestedMeshes
  {
    Triangulation         coarse{MPI_COMM_WORLD};
    Triangulation         fine{MPI_COMM_WORLD};
    dealii::FE_Q<3>       fe{1};
    dealii::DoFHandler<3> fine_dofs;

    explicit NestedMeshes(const std::function<void(Triangulation &)> &make)
    {
      make(coarse);
      fine.copy_triangulation(coarse);
      fine.refine_global(1);
      fine_dofs.reinit(fine);
      fine_dofs.distribute_dofs(fe);
    }

    /// @p owned as a ghosted vector of the fine mesh.
    Vector
    ghosted(const Vector &owned) const
    {
      dealii::IndexSet relevant;
      dealii::DoFTools::extract_locally_relevant_dofs(fine_dofs, relevant);
      Vector result(fine_dofs.locally_owned_dofs(), relevant, MPI_COMM_WORLD);
      result = owned;
      return result;
    }

    /// The coarse Q1 interpolant of @p f (its values at the coarse
    /// vertices) on the fine mesh: on each fine cell the prolongation of its
    /// parent's vertex values.
    Vector
    coarse_interpolant(const Field &f) const
    {
      Vector owned(fine_dofs.locally_owned_dofs(), MPI_COMM_WORLD);
      const dealii::IndexSet &mine = fine_dofs.locally_owned_dofs();
      std::vector<dealii::types::global_dof_index> dofs(fe.n_dofs_per_cell());
      dealii::Vector<double> parent_values(fe.n_dofs_per_cell()),
        child_values(fe.n_dofs_per_cell());
      for (const auto &cell : fine_dofs.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            const auto parent = cell->parent();
            unsigned   child  = 0;
            while (parent->child_index(child) != cell->index())
              ++child;
            // FE_Q(1): degree of freedom v sits at vertex v.
            for (unsigned v = 0; v < 8; ++v)
              parent_values[v] = f(parent->vertex(v));
            fe.get_prolongation_matrix(child).vmult(child_values,
                                                    parent_values);
            cell->get_dof_indices(dofs);
            for (unsigned k = 0; k < dofs.size(); ++k)
              if (mine.is_element(dofs[k]))
                owned[dofs[k]] = child_values[k];
          }
      owned.compress(dealii::VectorOperation::insert);
      return ghosted(owned);
    }

    /// The nodal interpolant of @p f on the fine mesh.
    Vector
    fine_interpolant(const Field &f) const
    {
      Vector owned(fine_dofs.locally_owned_dofs(), MPI_COMM_WORLD);
      dealii::VectorTools::interpolate(
        fine_dofs, dealii::ScalarFunctionFromFunctionObject<3>(f), owned);
      return ghosted(owned);
    }
  };

  /// Points of every coarse cell (on every rank: most of them in cells of
  /// other ranks when there are several) at reference points @p xi, with
  /// the coarse Q1 interpolant of each field there (sum_v f(x_v) phi_v(xi)).
  struct CoarsePoints
  {
    std::vector<Point<3>>            points;
    std::vector<std::vector<double>> exact; ///< per field, per point

    CoarsePoints(const NestedMeshes               &meshes,
                 const std::vector<Point<3>>      &xi,
                 const std::vector<const Field *> &fields)
        : exact(fields.size())
    {
      for (const auto &cell : meshes.coarse.cell_iterators_on_level(0))
        for (const Point<3> &q : xi)
          {
            Point<3> x;
            for (unsigned v = 0; v < 8; ++v)
              x += meshes.fe.shape_value(v, q) * cell->vertex(v);
            points.push_back(x);
            for (std::size_t k = 0; k < fields.size(); ++k)
              {
                double value = 0;
                for (unsigned v = 0; v < 8; ++v)
                  value +=
                    meshes.fe.shape_value(v, q) * (*fields[k])(cell->vertex(v));
                exact[k].push_back(value);
              }
          }
    }
  };

  /// Gauss points (2^3), the vertices and the face centres of the unit
  /// cell: inside cells, on faces and edges shared between cells (and
  /// ranks), and on the boundary.
  std::vector<Point<3>>
  reference_points()
  {
    std::vector<Point<3>>       xi = dealii::QGauss<3>(2).get_points();
    const dealii::QTrapezoid<3> vertices;
    for (const Point<3> &p : vertices.get_points())
      xi.push_back(p);
    for (unsigned d = 0; d < 3; ++d)
      for (const double side : {0.0, 1.0})
        {
          Point<3> p(0.5, 0.5, 0.5);
          p[d] = side;
          xi.push_back(p);
        }
    return xi;
  }

  /// max |got - exact| / max |exact| over all ranks.
  double
  relative_error(const std::vector<double> &got,
                 const std::vector<double> &exact)
  {
    EXPECT_EQ(got.size(), exact.size());
    double error = 0, scale = 0;
    for (std::size_t i = 0; i < std::min(got.size(), exact.size()); ++i)
      {
        error = std::max(error, std::abs(got[i] - exact[i]));
        scale = std::max(scale, std::abs(exact[i]));
      }
    return dealii::Utilities::MPI::max(error, MPI_COMM_WORLD) /
           dealii::Utilities::MPI::max(scale, MPI_COMM_WORLD);
  }

  TEST(PointTransfer, CoarseQ1FieldAndLinearFieldAreExactOnNestedBox)
  {
    const NestedMeshes meshes(make_box);
    ASSERT_EQ(meshes.fine.n_global_active_cells(),
              8 * meshes.coarse.n_global_active_cells());
    const Field        wavy_field = wavy, linear_field = linear;
    const CoarsePoints targets(meshes,
                               reference_points(),
                               {&wavy_field, &linear_field});
    ASSERT_EQ(targets.points.size(), 24u * 22u);
    // On several ranks, points of cells another rank owns.
    unsigned n_remote = 0;
    for (const auto &cell : meshes.fine.cell_iterators_on_level(0))
      n_remote += !cell->child(0)->is_locally_owned();
    if (dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) > 1)
      {
        EXPECT_GT(n_remote, 0u);
      }

    // One search, two fields (as the coupled model evaluates each step's
    // calcium).
    PointTransfer             transfer(meshes.fine_dofs, targets.points);
    const std::vector<double> coarse_values =
      transfer.values(meshes.coarse_interpolant(wavy));
    EXPECT_LT(relative_error(coarse_values, targets.exact[0]), 1e-12);
    // The linear field interpolated on the fine mesh directly: exact at
    // any point, so the coarse interpolant of it too.
    const std::vector<double> linear_values =
      transfer.values(meshes.fine_interpolant(linear));
    EXPECT_LT(relative_error(linear_values, targets.exact[1]), 1e-12);
    // Point by point, against the function itself.
    double scale = 0;
    for (const Point<3> &x : targets.points)
      scale = std::max(scale, std::abs(linear(x)));
    for (std::size_t i = 0; i < targets.points.size(); ++i)
      EXPECT_NEAR(linear_values[i], linear(targets.points[i]), 1e-12 * scale)
        << "point " << i;

    // The coarse interpolant of the wavy field is not the field itself (the
    // comparison above is not trivially true), and evaluating it again
    // after another field gives the same numbers.
    double interpolation_error = 0;
    for (std::size_t i = 0; i < targets.points.size(); ++i)
      interpolation_error =
        std::max(interpolation_error,
                 std::abs(coarse_values[i] - wavy(targets.points[i])));
    EXPECT_GT(dealii::Utilities::MPI::max(interpolation_error, MPI_COMM_WORLD),
              1e-3);
    EXPECT_EQ(transfer.values(meshes.coarse_interpolant(wavy)), coarse_values);
  }

  // The deformation recovery transfers the nine components of grad d in
  // one evaluation: each must be what the field alone gives, bit for bit
  // (the same sums), at every kind of point (the mean where a point lies in
  // several cells).
  TEST(PointTransfer, SeveralFieldsAtOnceEqualEachAlone)
  {
    const NestedMeshes  meshes(make_box);
    const Field         wavy_field = wavy, linear_field = linear;
    const CoarsePoints  targets(meshes,
                               reference_points(),
                               {&wavy_field, &linear_field});
    PointTransfer       transfer(meshes.fine_dofs, targets.points);
    std::vector<Vector> fields;
    for (unsigned k = 0; k < 9; ++k)
      fields.push_back(meshes.fine_interpolant(
        [k](const Point<3> &x) { return (k + 1) * wavy(x) + k * linear(x); }));
    std::array<const Vector *, 9> pointers;
    for (unsigned k = 0; k < 9; ++k)
      pointers[k] = &fields[k];
    const std::vector<std::array<double, 9>> together =
      transfer.values<9>(pointers);
    ASSERT_EQ(together.size(), targets.points.size());
    for (unsigned k = 0; k < 9; ++k)
      {
        const std::vector<double> alone = transfer.values(fields[k]);
        for (std::size_t i = 0; i < alone.size(); ++i)
          ASSERT_EQ(together[i][k], alone[i])
            << "field " << k << ", point " << i;
      }
    // Fields of another layout are refused.
    const auto       n_dofs = meshes.fine_dofs.n_dofs();
    dealii::IndexSet longer(n_dofs + 1);
    if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      longer.add_range(0, n_dofs + 1);
    const Vector other(longer, MPI_COMM_WORLD);
    pointers[4] = &other;
    EXPECT_THROW(transfer.values<9>(pointers), std::logic_error);
  }

  TEST(PointTransfer, CoarseQ1FieldIsExactOnNestedBiventricle)
  {
    const NestedMeshes meshes(make_biventricle);
    ASSERT_EQ(meshes.fine.n_global_active_cells(),
              8 * meshes.coarse.n_global_active_cells());
    // Lengths of the biventricle are ~5 cm: the same fields, scaled.
    const Field field = [](const Point<3> &x) { return wavy(0.2 * x); };
    const Field plane = [](const Point<3> &x) { return linear(0.2 * x); };
    const CoarsePoints targets(meshes,
                               dealii::QGauss<3>(2).get_points(),
                               {&field, &plane});
    PointTransfer      transfer(meshes.fine_dofs, targets.points);
    EXPECT_LT(relative_error(transfer.values(meshes.coarse_interpolant(field)),
                             targets.exact[0]),
              1e-12);
    EXPECT_LT(relative_error(transfer.values(meshes.fine_interpolant(plane)),
                             targets.exact[1]),
              1e-12);
  }

  TEST(PointTransfer, PointOutsideTheSourceMeshIsRefused)
  {
    const NestedMeshes    meshes(make_box);
    std::vector<Point<3>> points{Point<3>(0.005, 0.003, 0.002),
                                 Point<3>(0.005, 0.003, 0.0045)};
    EXPECT_THROW(PointTransfer(meshes.fine_dofs, points), std::runtime_error);
  }
} // namespace
