// Distributed Trilinos vectors in checkpoint files: each rank stores its
// locally owned entries, in the order of its index set.
#pragma once

#include "solver/io/binary_archive.h"

#include <deal.II/lac/trilinos_vector.h>

#include <string>
#include <vector>

namespace solver::io
{
  inline void
  put_owned(BinaryWriter                                &writer,
            const std::string                           &name,
            const dealii::TrilinosWrappers::MPI::Vector &vector)
  {
    std::vector<double> values;
    values.reserve(vector.locally_owned_elements().n_elements());
    for (const auto i : vector.locally_owned_elements())
      values.push_back(vector[i]);
    writer.put(name, values);
  }

  /// Reads the owned entries into @p vector (owned or ghosted; the ghosts
  /// are imported). Collective.
  inline void
  get_owned(BinaryReader                          &reader,
            const std::string                     &name,
            dealii::TrilinosWrappers::MPI::Vector &vector)
  {
    const dealii::IndexSet &owned = vector.locally_owned_elements();
    std::vector<double>     values;
    reader.get(name, values, owned.n_elements());
    dealii::TrilinosWrappers::MPI::Vector distributed(
      owned, vector.get_mpi_communicator());
    std::size_t k = 0;
    for (const auto i : owned)
      distributed[i] = values[k++];
    distributed.compress(dealii::VectorOperation::insert);
    vector = distributed;
  }
} // namespace solver::io
