// A VTU written by all ranks (DataOut::write_vtu_in_parallel) that appears
// whole or not at all, like AtomicFile for one writer.
#pragma once

#include <deal.II/base/mpi.h>
#include <deal.II/numerics/data_out.h>

#include <filesystem>
#include <string>

namespace solver::io
{
  /// Writes @p data_out to "<path>.partial" (MPI-IO, all ranks), then rank 0
  /// renames it to @p path. Collective; returns when the file is in place.
  /// zlib at its fastest level: deal.II's default, its best compression,
  /// took most of an output's time at the paper's resolution for files
  /// only a little smaller (docs/performance.md).
  inline void
  write_vtu_atomically(dealii::DataOut<3> &data_out,
                       const std::string  &path,
                       const MPI_Comm      communicator)
  {
    dealii::DataOutBase::VtkFlags flags;
    flags.compression_level = dealii::DataOutBase::VtkFlags::best_speed;
    data_out.set_flags(flags);
    const std::string temporary = path + ".partial";
    data_out.write_vtu_in_parallel(temporary, communicator);
    if (dealii::Utilities::MPI::this_mpi_process(communicator) == 0)
      std::filesystem::rename(temporary, path);
    MPI_Barrier(communicator);
  }
} // namespace solver::io
