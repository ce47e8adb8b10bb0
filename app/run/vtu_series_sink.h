// The volume fields of a coupled run for ParaView: vtu/mechanics_NNNN.vtu
// (displacement, J, T_a, S_ff, S_ss, S_nn, fibers) and vtu/ep_NNNN.vtu at
// each output frame, indexed in time by electromechanics.pvd.
#pragma once

#include "app/run/run_sink.h"
#include "solver/fibers/fiber_field.h"

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace app
{
  class VtuSeriesSink : public RunSink
  {
  public:
    /// @param[in] fibers On the mechanics mesh, written with each frame.
    VtuSeriesSink(std::filesystem::path             out,
                  const solver::fibers::FiberField &fibers);

    void
    frame(RunMoment &now) override;

    /// electromechanics.pvd (rank 0).
    void
    finish(RunMoment &now) override;

    void
    save(CoupledRunRecord &record) const override;

    void
    restore(const CoupledRunRecord &record) override;

    /// (time [s], mechanics VTU) of the frames so far.
    const std::vector<std::pair<double, std::string>> &
    series() const
    {
      return series_;
    }

  private:
    std::filesystem::path                       out_;
    const solver::fibers::FiberField           &fibers_;
    std::vector<std::pair<double, std::string>> series_;
  };
} // namespace app
