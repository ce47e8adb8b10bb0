#include "solver/ep/prepaced_cell.h"

#include "solver/core/units.h"
#include "solver/ep/ttp06_initializer.h"

#include <deal.II/base/mpi.h>

namespace solver::ep
{
  PrepacedCell
  prepaced_cell(const MonodomainParameters &electrophysiology,
                const EpRunParameters      &ep_run,
                const double                heartbeat_period,
                const MPI_Comm              comm)
  {
    Ttp06Protocol protocol;
    protocol.dt      = electrophysiology.time_step;
    protocol.period  = core::millisecond_per_second * heartbeat_period;
    protocol.n_beats = ep_run.prepacing_beats;
    PrepacedCell result;
    result.state   = Ttp06State::initial();
    result.n_beats = protocol.n_beats;
    if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
      {
        Ttp06Initializer initializer(Ttp06Parameters(), protocol);
        result.state             = initializer.state(ep_run.cell_cache_folder);
        result.loaded_from_cache = initializer.loaded_from_cache();
        result.cache_file = initializer.cache_file(ep_run.cell_cache_folder);
      }
    MPI_Bcast(result.state.y.data(),
              static_cast<int>(result.state.y.size()),
              MPI_DOUBLE,
              0,
              comm);
    return result;
  }
} // namespace solver::ep
