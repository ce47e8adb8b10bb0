// The cells' initial state: the TTP06 cell paced at the heart period (paper
// Sec. 3.4, 1000 single-cell beats), computed or read from the cache once.
#pragma once

#include "solver/ep/ep_run_parameters.h"
#include "solver/ep/monodomain_parameters.h"
#include "solver/ep/ttp06_cell.h"

#include <mpi.h>

#include <filesystem>

namespace solver::ep
{
  struct PrepacedCell
  {
    Ttp06State            state;
    unsigned              n_beats           = 0;
    bool                  loaded_from_cache = false; ///< on rank 0
    std::filesystem::path cache_file;
  };

  /// ep_run.prepacing_beats beats of period @p heartbeat_period [s] at the
  /// monodomain's time step, on rank 0 (or from ep_run.cell_cache_folder),
  /// broadcast to every rank of @p comm. Collective.
  PrepacedCell
  prepaced_cell(const MonodomainParameters &electrophysiology,
                const EpRunParameters      &ep_run,
                double                      heartbeat_period,
                MPI_Comm                    comm);
} // namespace solver::ep
