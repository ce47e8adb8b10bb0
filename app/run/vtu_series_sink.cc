// The volume fields of a coupled run.
#include "app/run/vtu_series_sink.h"

#include "solver/io/atomic_file.h"

#include <deal.II/base/data_out_base.h>
#include <deal.II/base/mpi.h>

#include <cstdio>
#include <sstream>

namespace app
{
  VtuSeriesSink::VtuSeriesSink(std::filesystem::path             out,
                               const solver::fibers::FiberField &fibers)
      : out_(std::move(out))
      , fibers_(fibers)
  {
  }

  void
  VtuSeriesSink::frame(RunMoment &now)
  {
    char name[48];
    std::snprintf(name,
                  sizeof name,
                  "vtu/mechanics_%04u.vtu",
                  now.progress.frame);
    now.model.mechanics().write_vtu((out_ / name).string(), &fibers_);
    series_.emplace_back(now.model.time(), name);
    std::snprintf(name, sizeof name, "vtu/ep_%04u.vtu", now.progress.frame);
    now.model.electrophysiology().write_vtu((out_ / name).string());
  }

  void
  VtuSeriesSink::finish(RunMoment &now)
  {
    if (dealii::Utilities::MPI::this_mpi_process(
          now.model.mechanics().dof_handler().get_communicator()) != 0)
      return;
    std::ostringstream pvd;
    dealii::DataOutBase::write_pvd_record(pvd, series_);
    solver::io::AtomicFile::write(out_ / "electromechanics.pvd", pvd.str());
  }

  void
  VtuSeriesSink::save(CoupledRunRecord &record) const
  {
    record.series = series_;
  }

  void
  VtuSeriesSink::restore(const CoupledRunRecord &record)
  {
    series_ = record.series;
  }
} // namespace app
