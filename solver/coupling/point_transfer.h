// Values of a scalar Q1 field of one mesh at points of another (the
// intergrid transfer of the SIS scheme, paper Sec. 3.1).
#pragma once

#include <deal.II/base/mpi_remote_point_evaluation.h>
#include <deal.II/base/point.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/lac/trilinos_vector.h>

#include <array>
#include <vector>

namespace solver::coupling
{
  /**
   * Evaluates fields of a source DoFHandler at fixed points of the reference
   * configuration, wherever (on whichever rank) they lie: the EP mesh's
   * calcium at the mechanics quadrature points, grad d at the EP nodes. On
   * nested meshes the evaluation of a field of the coarse space is exact
   * interpolation.
   *
   * The points are fixed, so everything but the field's values is found
   * once: the cells (deal.II's RemotePointEvaluation), their dof indices and
   * the shape values at the points. An evaluation is then a weighted sum
   * per point and one communication, for one field or several at once.
   * A point on a face, edge or vertex shared by several cells gets the mean
   * of their values (as deal.II's VectorTools::point_values).
   */
  class PointTransfer
  {
  public:
    using Vector = dealii::TrilinosWrappers::MPI::Vector;

    /// @param[in] source Not owned; scalar FE_Q; must outlive this object.
    /// @param[in] points This rank's points [m].
    /// @throws std::runtime_error if a point lies in no cell.
    PointTransfer(const dealii::DoFHandler<3>         &source,
                  const std::vector<dealii::Point<3>> &points);

    /// The values of @p field (ghosted, on the source) at the points.
    std::vector<double>
    values(const Vector &field) const;

    /// The values of N fields (each ghosted, on the source) at the points,
    /// point by point: result[k][f] is field f at point k.
    template <std::size_t N>
    std::vector<std::array<double, N>>
    values(const std::array<const Vector *, N> &fields) const;

  private:
    dealii::MappingQ<3>                              mapping_;
    dealii::Utilities::MPI::RemotePointEvaluation<3> evaluation_;
    unsigned int                                     dofs_per_cell_;
    /// Of the points that lie in this rank's cells, in the order of the
    /// evaluation's cell data: the dof indices of each such cell, and the
    /// shape values at each point (dofs_per_cell_ per cell and per point).
    std::vector<dealii::types::global_dof_index> cell_dofs_;
    std::vector<unsigned int>                    cell_points_; // CSR offsets
    std::vector<double>                          shape_values_;
  };
} // namespace solver::coupling
