// Opening a coupled run's folder: scene, saved states, trace.
#include "app/outputs/run_folder.h"

#include "app/outputs/circulation_plots.h"
#include "solver/core/input_error.h"
#include "solver/core/scene.h"

#include <fstream>
#include <stdexcept>

namespace app
{
  namespace fs = std::filesystem;
  using solver::core::InputError;

  RunFolder::RunFolder(const fs::path &folder)
      : folder_(folder)
  {
    if (!fs::is_directory(folder))
      throw InputError(folder.string(), 0, "RUN_DIR", "no such folder");
    const fs::path scene_file = folder / "scene.resolved.prm";
    if (!fs::is_regular_file(scene_file))
      throw InputError(scene_file.string(),
                       0,
                       "RUN_DIR",
                       "missing: not the folder of a heartloop run");
    solver::core::Scene scene(HeartloopParameters::declare);
    scene.read(scene_file);
    parameters_.parse(scene);
    if (!parameters_.coupling.enabled)
      throw InputError(scene_file.string(),
                       0,
                       "coupling/enabled",
                       "a 0D run has no saved 3D states to draw");
    coupled_time_ = parameters_.time;
    coupled_time_.time_step =
      parameters_.coupling.time_step(parameters_.electrophysiology.time_step);

    while (fs::is_regular_file(
      folder / "vtu" /
      ("mechanics_surface_" + SavedState::tag(n_states_) + ".vtu")))
      ++n_states_;
    if (n_states_ == 0)
      throw InputError((folder / "vtu").string(),
                       0,
                       "RUN_DIR",
                       "no saved states (mechanics_surface_0000.vtu)");

    const fs::path trace_file = folder / "traces.csv";
    if (fs::is_regular_file(trace_file))
      {
        std::ifstream in(trace_file);
        trace_ =
          solver::circulation::CirculationTrace::read_csv(in,
                                                          trace_file.string());
      }
  }

  SavedState
  RunFolder::state(const unsigned frame) const
  {
    if (frame >= n_states_)
      throw std::out_of_range("state " + std::to_string(frame) + " of " +
                              std::to_string(n_states_));
    return SavedState::read(folder_, frame);
  }

  std::optional<std::size_t>
  RunFolder::find_sample(const double time) const
  {
    if (trace_)
      for (std::size_t k = 0; k < trace_->size(); ++k)
        if (trace_->time[k] == time)
          return k;
    return std::nullopt;
  }

  std::size_t
  RunFolder::sample_of(const SavedState &state) const
  {
    if (!trace_)
      throw std::runtime_error((folder_ / "traces.csv").string() +
                               ": missing (the run has not finished)");
    if (const auto sample = find_sample(state.time))
      return *sample;
    throw std::runtime_error(
      (folder_ / "traces.csv").string() + ": no sample at t = " +
      std::to_string(state.time) + " s (state " + state.tag() + ")");
  }

  render::Figure
  RunFolder::pv_loop_frame(const SavedState &state) const
  {
    return pv_loop_frame_figure(*trace_,
                                sample_of(state),
                                coupled_time_,
                                parameters_.plots,
                                state.when());
  }

  render::Figure
  RunFolder::pv_loop() const
  {
    return pv_loop_figure(*trace_, coupled_time_, parameters_.plots);
  }
} // namespace app
