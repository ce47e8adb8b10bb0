// The all-0D run: the closed-loop circulation with 0D ventricles integrated
// over a number of heartbeats, recording every step.
#pragma once

#include "solver/circulation/closed_loop_circulation.h"
#include "solver/core/time_parameters.h"

#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace solver::circulation
{
  /// Everything recorded at every time step of a run.
  struct CirculationTrace
  {
    std::vector<double>           time; ///< [s]
    std::vector<CirculationState> states;
    std::vector<ChamberPressures> pressures;
    std::vector<ValveFlows>       flows;
    std::vector<double>           blood_volume; ///< total stressed [mL]

    /// Set when the run stopped early; says where and when.
    std::string failure;

    std::size_t
    size() const
    {
      return time.size();
    }

    /// Component @p i of the state over samples [begin, end).
    std::vector<double>
    component(unsigned i, std::size_t begin, std::size_t end) const;

    /// CSV with a header naming every column and its unit: time, the 12
    /// states, the four chamber pressures and the four valve flows; every
    /// @p interval-th sample. Numbers in the shortest form that reads back
    /// exactly (std::to_chars), so read_csv() returns the same doubles.
    void
    write_csv(std::ostream &out, unsigned interval) const;

    /// A trace written by write_csv() (blood_volume stays empty: it is not a
    /// column). Throws core::InputError naming @p file, the line and the
    /// column of the first bad entry.
    static CirculationTrace
    read_csv(std::istream &in, const std::string &file);
  };

  /**
   * Runs the circulation with both ventricles as time-varying elastances
   * (the "all-0D" mode). The time step divides the heartbeat period, so beat
   * k holds samples [k N, (k+1) N] with N steps per beat.
   */
  class CirculationSimulation
  {
  public:
    CirculationSimulation(const CirculationParameters &parameters,
                          const core::TimeParameters  &time);

    CirculationSimulation(const CirculationSimulation &) = delete;
    CirculationSimulation &
    operator=(const CirculationSimulation &) = delete;

    /// Integrates from @p initial at t = 0; calls @p on_step (if set) with
    /// the time after each step. Stops at the first non-finite state.
    CirculationTrace
    run(const CirculationState                 &initial,
        const std::function<void(double time)> &on_step = {}) const;

    const ClosedLoopCirculation &
    circulation() const
    {
      return circulation_;
    }

  private:
    core::TimeParameters  time_;
    ElastanceVentricle    left_ventricle_;
    ElastanceVentricle    right_ventricle_;
    ClosedLoopCirculation circulation_;
  };
} // namespace solver::circulation
