// The frames of a coupled run: images/FIELD_NNNN.png of every field
// (calcium, displacement, S_ff, S_ss, S_nn, fibers, ...) drawn off-screen
// from the saved state, and images/pv_loop_NNNN.png, the PV loops so far
// with the current state marked.
#pragma once

#include "app/run/run_sink.h"
#include "app/run/saved_state_sink.h"
#include "app/run/trace_sink.h"
#include "app/scene/heartloop_parameters.h"
#include "render/backends/figure_renderer.h"
#include "render/backends/surface_renderer.h"

#include <filesystem>
#include <memory>

namespace app
{
  class FrameSink : public RunSink
  {
  public:
    /// Draws from @p states' last state and @p traces (sinks fed before
    /// this one); @p parameters give the style and the time step of the
    /// plots' beats.
    FrameSink(std::filesystem::path      images,
              const HeartloopParameters &parameters,
              const SavedStateSink      &states,
              const TraceSink           &traces);
    ~FrameSink();

    /// Rank 0 draws.
    void
    frame(RunMoment &now) override;

  private:
    std::filesystem::path                    images_;
    const HeartloopParameters               &parameters_;
    const SavedStateSink                    &states_;
    const TraceSink                         &traces_;
    std::unique_ptr<render::SurfaceRenderer> renderer_;
    std::unique_ptr<render::FigureRenderer>  plotter_;
  };
} // namespace app
