// The coupled run's traces.
#include "app/run/trace_sink.h"

#include "solver/circulation/state_file.h"
#include "solver/io/atomic_file.h"

#include <deal.II/base/mpi.h>

namespace app
{
  TraceSink::TraceSink(const solver::coupling::Electromechanics &model,
                       std::filesystem::path                     out)
      : out_(std::move(out))
      , wall_motion_(model.mechanics())
  {
  }

  void
  TraceSink::sample(RunMoment &now)
  {
    const solver::coupling::Electromechanics &model = now.model;
    wall_.push_back(wall_motion_.measure());
    trace_.time.push_back(model.time());
    trace_.states.push_back(model.circulation_state());
    trace_.pressures.push_back(model.chamber_pressures());
    trace_.flows.push_back(
      model.circulation().valve_flows(trace_.pressures.back(),
                                      trace_.states.back()));
    trace_.blood_volume.push_back(model.total_blood_volume());
  }

  void
  TraceSink::finish(RunMoment &now)
  {
    if (dealii::Utilities::MPI::this_mpi_process(
          now.model.mechanics().dof_handler().get_communicator()) != 0)
      return;
    solver::io::AtomicFile traces(out_ / "traces.csv");
    trace_.write_csv(traces.stream(), 1);
    traces.commit();
    solver::circulation::write_state_file(out_ / "final_state.json",
                                          trace_.states.back(),
                                          trace_.time.back());
    write_wall_csv(trace_, wall_, out_ / "wall_traces.csv");
  }

  void
  TraceSink::save(CoupledRunRecord &record) const
  {
    record.trace = trace_;
    record.wall  = wall_;
  }

  void
  TraceSink::restore(const CoupledRunRecord &record)
  {
    trace_ = record.trace;
    wall_  = record.wall;
  }
} // namespace app
