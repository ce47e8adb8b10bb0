#include "solver/numerics/ghost_import.h"

#include <deal.II/base/exceptions.h>

namespace solver::numerics
{
  GhostImport::GhostImport(const Vector &owned, const Vector &ghosted)
      : import_(ghosted.trilinos_vector().Map(), owned.trilinos_vector().Map())
  {
  }

  void
  GhostImport::copy(const Vector &owned, Vector &ghosted) const
  {
    Assert(owned.trilinos_vector().Map().SameAs(import_.SourceMap()) &&
             ghosted.trilinos_vector().Map().SameAs(import_.TargetMap()),
           dealii::ExcMessage("GhostImport: a vector of another layout"));
    const int error = ghosted.trilinos_vector().Import(owned.trilinos_vector(),
                                                       import_,
                                                       Insert);
    AssertThrow(error == 0, dealii::ExcTrilinosError(error));
  }
} // namespace solver::numerics
