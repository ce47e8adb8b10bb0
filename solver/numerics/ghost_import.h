// `ghosted = owned` for Trilinos vectors of a fixed parallel layout, with the
// communication pattern found once.
#pragma once

#include <deal.II/lac/trilinos_vector.h>

#include <Epetra_Import.h>

namespace solver::numerics
{
  /**
   * Copies the owned values of one vector into a ghosted vector of the same
   * owned indices (its ghosts filled from their owners). deal.II's
   * assignment of such vectors builds an Epetra_Import, a search of every
   * ghost's owner with communication, on every call; this object builds it
   * once, for vectors of the layouts it was made with.
   */
  class GhostImport
  {
  public:
    using Vector = dealii::TrilinosWrappers::MPI::Vector;

    /// @param[in] owned,ghosted Vectors of the two layouts (not kept).
    GhostImport(const Vector &owned, const Vector &ghosted);

    /// ghosted = owned, both of the constructor's layouts.
    void
    copy(const Vector &owned, Vector &ghosted) const;

  private:
    Epetra_Import import_;
  };
} // namespace solver::numerics
