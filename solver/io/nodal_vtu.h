// Scalar Q1 fields of a distributed hexahedral mesh as one VTU, each node
// written once per rank (deal.II's DataOut writes a cell's 8 vertices for
// every cell: 8 times the points, which made the EP output the largest part
// of the outputs at the paper's resolution; docs/performance.md).
#pragma once

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/trilinos_vector.h>

#include <mpi.h>

#include <string>
#include <vector>

namespace solver::io
{
  /// A named scalar field: one value per dof of a scalar FE_Q(1), ghosted
  /// on the locally relevant dofs.
  struct NodalField
  {
    std::string                                  name;
    const dealii::TrilinosWrappers::MPI::Vector *values;
  };

  /**
   * Writes @p fields on the locally owned cells of @p dofs (a scalar
   * FE_Q(1)) to @p path as one VTK XML unstructured grid: one <Piece> per
   * rank (the nodes of its cells, the hexahedra, the fields at the nodes as
   * Float32, like DataOut), raw appended binary, written with MPI-IO to
   * "<path>.partial" and renamed, so the file appears whole or not at all.
   * ParaView and VTK's reader open it. Collective. Throws
   * std::runtime_error naming the file if it cannot be written.
   */
  void
  write_nodal_vtu(const dealii::DoFHandler<3>   &dofs,
                  const std::vector<NodalField> &fields,
                  const std::string             &path);
} // namespace solver::io
