#include "solver/circulation/limit_cycle.h"

#include "solver/circulation/closed_loop_circulation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace solver::circulation
{
  double
  BeatVolumes::largest_change(const BeatVolumes &next) const
  {
    const auto change = [](double a, double b) {
      return std::abs(b - a) / std::abs(a);
    };
    return std::max({change(lv_edv, next.lv_edv),
                     change(lv_esv, next.lv_esv),
                     change(rv_edv, next.rv_edv),
                     change(rv_esv, next.rv_esv)});
  }

  LimitCycleRun
  run_to_limit_cycle(const CirculationParameters &parameters,
                     const double                 period,
                     const VentricleModel        &left_ventricle,
                     const VentricleModel        &right_ventricle,
                     const CirculationState      &initial,
                     const double                 time_step,
                     const double                 tolerance,
                     const unsigned               max_beats)
  {
    const ClosedLoopCirculation circulation(parameters,
                                            period,
                                            left_ventricle,
                                            right_ventricle);
    const unsigned              n_steps =
      std::max(1u, static_cast<unsigned>(std::lround(period / time_step)));
    const double  dt = period / n_steps;
    LimitCycleRun run;
    run.state            = initial;
    const double volume0 = circulation.total_blood_volume(initial);
    for (unsigned beat = 0; beat < max_beats; ++beat)
      {
        using S = CirculationState;
        BeatVolumes            volumes{run.state[S::V_LV],
                            run.state[S::V_LV],
                            run.state[S::V_RV],
                            run.state[S::V_RV]};
        const CirculationState start = run.state;
        for (unsigned n = 0; n < n_steps; ++n)
          {
            circulation.advance((beat * n_steps + n) * dt, dt, run.state);
            if (!std::all_of(run.state.values.begin(),
                             run.state.values.end(),
                             [](double v) { return std::isfinite(v); }))
              {
                run.state    = start;
                run.diverged = true;
                break;
              }
            volumes.lv_edv = std::max(volumes.lv_edv, run.state[S::V_LV]);
            volumes.lv_esv = std::min(volumes.lv_esv, run.state[S::V_LV]);
            volumes.rv_edv = std::max(volumes.rv_edv, run.state[S::V_RV]);
            volumes.rv_esv = std::min(volumes.rv_esv, run.state[S::V_RV]);
          }
        if (run.diverged)
          break;
        run.beats.push_back(volumes);
        if (run.beats.size() > 1 &&
            run.beats[run.beats.size() - 2].largest_change(volumes) < tolerance)
          {
            run.converged = true;
            break;
          }
      }
    run.blood_volume_drift =
      (circulation.total_blood_volume(run.state) - volume0) / volume0;
    return run;
  }

  LimitCycleRun
  settle_circulation(const CirculationParameters &parameters,
                     const double                 period,
                     const CirculationState      &initial)
  {
    const ElastanceVentricle left(parameters.left_ventricle, period);
    const ElastanceVentricle right(parameters.right_ventricle, period);
    LimitCycleRun            run = run_to_limit_cycle(parameters,
                                           period,
                                           left,
                                           right,
                                           initial,
                                           settling_time_step,
                                           settling_tolerance,
                                           settling_max_beats);
    if (run.diverged)
      throw std::runtime_error(
        "circulation/initial state/start at the 0D limit cycle: the 0D "
        "model diverged in beat " +
        std::to_string(run.beats.size() + 1));
    if (!run.converged)
      throw std::runtime_error(
        "circulation/initial state/start at the 0D limit cycle: the 0D "
        "model is not periodic (1e-4) after " +
        std::to_string(settling_max_beats) + " beats");
    return run;
  }
} // namespace solver::circulation
