// Values of a scalar Q1 field of one mesh at points of another (the
// intergrid transfer of the SIS scheme, paper Sec. 3.1).
#pragma once

#include <deal.II/base/mpi_remote_point_evaluation.h>
#include <deal.II/base/point.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/lac/trilinos_vector.h>

#include <vector>

namespace solver::coupling
{
  /**
   * Evaluates fields of a source DoFHandler at fixed points of the reference
   * configuration, wherever (on whichever rank) they lie: the EP mesh's
   * calcium at the mechanics quadrature points. On nested meshes the
   * evaluation of a field of the coarse space is exact interpolation; the
   * search is done once (deal.II's RemotePointEvaluation), evaluations are
   * one communication each.
   */
  class PointTransfer
  {
  public:
    /// @param[in] source Not owned; scalar FE_Q; must outlive this object.
    /// @param[in] points This rank's points [m].
    /// @throws std::runtime_error if a point lies in no cell.
    PointTransfer(const dealii::DoFHandler<3>         &source,
                  const std::vector<dealii::Point<3>> &points);

    /// The values of @p field (ghosted, on the source) at the points.
    std::vector<double>
    values(const dealii::TrilinosWrappers::MPI::Vector &field);

  private:
    const dealii::DoFHandler<3>                     &source_;
    dealii::MappingQ<3>                              mapping_;
    dealii::Utilities::MPI::RemotePointEvaluation<3> evaluation_;
  };
} // namespace solver::coupling
