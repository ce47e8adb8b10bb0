// A finished (or interrupted) coupled run's folder, opened for re-rendering
// and replay: its resolved scene, its saved states and its trace.
#pragma once

#include "app/outputs/saved_state.h"
#include "app/scene/heartloop_parameters.h"

#include "render/core/figure.h"
#include "solver/circulation/circulation_simulation.h"

#include <filesystem>
#include <optional>

namespace app
{
  /**
   * RUN_DIR of `heartloop run` with coupling: scene.resolved.prm (the plot
   * size and font), vtu/mechanics_surface_NNNN.vtu and ep_surface_NNNN.vtu
   * (the saved states, numbered 0..n-1 without gaps) and traces.csv (the PV
   * loops; absent while the run is going: the PV frames need it).
   */
  class RunFolder
  {
  public:
    /// Throws solver::core::InputError naming the file and what is wrong.
    explicit RunFolder(const std::filesystem::path &folder);

    const std::filesystem::path &
    folder() const
    {
      return folder_;
    }

    const HeartloopParameters &
    parameters() const
    {
      return parameters_;
    }

    unsigned
    n_states() const
    {
      return n_states_;
    }

    /// Saved state @p frame < n_states(), read from its files.
    SavedState
    state(unsigned frame) const;

    bool
    has_trace() const
    {
      return trace_.has_value();
    }

    const solver::circulation::CirculationTrace &
    trace() const
    {
      return *trace_;
    }

    /// The sample of the trace at exactly @p time [s], if there is one.
    std::optional<std::size_t>
    find_sample(double time) const;

    /// The sample of the trace at the state's time. Throws
    /// std::runtime_error if the trace has none.
    std::size_t
    sample_of(const SavedState &state) const;

    /// The PV-loop frame of @p state, as the run drew it.
    render::Figure
    pv_loop_frame(const SavedState &state) const;

    /// The PV loops of the whole trace (plots/pv_loop.png).
    render::Figure
    pv_loop() const;

  private:
    std::filesystem::path                                folder_;
    HeartloopParameters                                  parameters_;
    solver::core::TimeParameters                         coupled_time_;
    unsigned                                             n_states_ = 0;
    std::optional<solver::circulation::CirculationTrace> trace_;
  };
} // namespace app
