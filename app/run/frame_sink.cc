// The frames of a coupled run.
#include "app/run/frame_sink.h"

#include "app/outputs/circulation_plots.h"
#include "render/backends/png_file.h"

namespace app
{
  FrameSink::FrameSink(std::filesystem::path      images,
                       const HeartloopParameters &parameters,
                       const SavedStateSink      &states,
                       const TraceSink           &traces)
      : images_(std::move(images))
      , parameters_(parameters)
      , states_(states)
      , traces_(traces)
  {
  }

  FrameSink::~FrameSink() = default;

  void
  FrameSink::frame(RunMoment &now)
  {
    if (!states_.last())
      return; // not rank 0
    if (!renderer_)
      {
        renderer_ = std::make_unique<render::SurfaceRenderer>(
          parameters_.plots.font_size);
        plotter_ =
          std::make_unique<render::FigureRenderer>(parameters_.plots.font_size);
      }
    const SavedState &state = *states_.last();
    state.write_frames(run_style(parameters_), *renderer_, images_);
    // The PV loops so far, with a marker at the current state.
    solver::core::TimeParameters time = parameters_.time;
    time.time_step                    = now.model.time_step();
    const auto &trace                 = traces_.trace();
    render::write_png(
      images_ / ("pv_loop_" + state.tag() + ".png"),
      plotter_->render(pv_loop_frame_figure(
        trace, trace.size() - 1, time, parameters_.plots, state.when())));
  }
} // namespace app
