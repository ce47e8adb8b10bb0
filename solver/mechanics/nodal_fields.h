// The mechanics state as scalar Q1 nodal fields (one value per mesh vertex):
// what the surface renderer and the gathered surface VTU read.
#pragma once

#include "solver/mechanics/mechanics_solver.h"

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/trilinos_vector.h>

#include <map>
#include <string>

namespace solver::mechanics
{
  /**
   * Displacement components at the vertices (exact: they are vertex dofs of
   * the Q1 or Q2 displacement), |d|, and the vertex averages (weighted by
   * cell volume) of the cell fields J, T_a, S_ff, S_ss, S_nn. Names: "d_x",
   * "d_y", "d_z", "|d|", "J", "T_a", "S_ff", "S_ss", "S_nn"; units m, Pa.
   * With @p fibers (on the same triangulation) also the current fiber
   * direction f = F f0 / |F f0| ("f_x", "f_y", "f_z"; F of the cells at the
   * vertex, averaged) and the reference helix angle of f0 ("helix_angle",
   * deg; long axis +z, the fibers' transmural direction). Collective.
   */
  class NodalFields
  {
  public:
    using Vector = dealii::TrilinosWrappers::MPI::Vector;

    explicit NodalFields(const MechanicsSolver    &solver,
                         const fibers::FiberField *fibers = nullptr);

    const dealii::DoFHandler<3> &
    dof_handler() const
    {
      return dof_handler_;
    }

    /// Ghosted values of field @p name.
    const Vector &
    operator[](const std::string &name) const
    {
      return fields_.at(name);
    }

    const std::map<std::string, Vector> &
    fields() const
    {
      return fields_;
    }

  private:
    void
    add_fiber_directions(const MechanicsSolver         &solver,
                         const fibers::FiberField      &fibers,
                         std::map<std::string, Vector> &sums) const;

    dealii::DoFHandler<3>         dof_handler_;
    std::map<std::string, Vector> fields_;
  };
} // namespace solver::mechanics
