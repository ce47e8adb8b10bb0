#include "solver/coupling/limit_cycle_procedure.h"

#include "solver/analysis/ventricle_biomarkers.h"

#include <cmath>
#include <stdexcept>

namespace solver::coupling
{
  namespace
  {
    using circulation::BeatVolumes;
    using circulation::PressureVolumeSample;
    using circulation::VentricleEmulator;

    /// EDV, ESV per beat of samples taken every step, beat k holding
    /// samples [k n, (k + 1) n].
    std::vector<BeatVolumes>
    beat_volumes(const std::vector<PressureVolumeSample> &lv,
                 const std::vector<PressureVolumeSample> &rv,
                 const unsigned                           n_per_beat)
    {
      std::vector<BeatVolumes> volumes;
      for (std::size_t begin = 0; begin + n_per_beat < lv.size();
           begin += n_per_beat)
        {
          std::array<analysis::VentricleBiomarkers, 2> b;
          for (unsigned k = 0; k < 2; ++k)
            {
              const auto         &s = k == 0 ? lv : rv;
              std::vector<double> v, p;
              for (std::size_t i = begin; i <= begin + n_per_beat; ++i)
                {
                  v.push_back(s[i].volume);
                  p.push_back(s[i].pressure);
                }
              b[k] = analysis::measure_beat(v, p);
            }
          volumes.push_back({b[0].end_diastolic_volume,
                             b[0].end_systolic_volume,
                             b[1].end_diastolic_volume,
                             b[1].end_systolic_volume});
        }
      return volumes;
    }
  } // namespace

  std::optional<unsigned>
  steps_per_beat(const double time_step, const double period)
  {
    const unsigned n = static_cast<unsigned>(std::lround(period / time_step));
    if (std::abs(n * time_step - period) > 1e-9 * period)
      return std::nullopt;
    return n;
  }

  LimitCycleApproach
  approach_limit_cycle(
    Electromechanics                                       &model,
    const ModelParameters                                  &parameters,
    const std::array<std::vector<PressureVolumeSample>, 2> &inflation,
    const std::function<void(double)>                      &after_step)
  {
    const auto                   &limit  = parameters.coupling.limit_cycle;
    const double                  period = parameters.time.heartbeat_period;
    const std::optional<unsigned> beat =
      steps_per_beat(model.time_step(), period);
    LimitCycleApproach result;
    if (!beat)
      {
        result.failure = "the limit-cycle procedure needs a step that "
                         "divides the heartbeat period";
        return result;
      }
    const unsigned n_per_beat = *beat;

    // 1. 3D-0D beats; the pressures are the multipliers, the volumes V3D.
    const auto sample = [&]() {
      const auto v = model.volumes_mL();
      const auto p = model.pressures_mmHg();
      result.lv.push_back({model.time(), v[0], p[0]});
      result.rv.push_back({model.time(), v[1], p[1]});
    };
    sample();
    for (unsigned n = 1; n <= limit.beats_before_emulator * n_per_beat; ++n)
      {
        try
          {
            model.step();
          }
        catch (const std::exception &error)
          {
            result.failure = error.what();
            return result;
          }
        sample();
        if (after_step)
          after_step(model.time());
      }
    result.beats_done = true;
    result.beats      = beat_volumes(result.lv, result.rv, n_per_beat);

    // 2. The emulators, from the last beats (t = 0 at a beat's start).
    std::vector<PressureVolumeSample> lv = result.lv, rv = result.rv;
    const double                      t0 = lv.front().time;
    for (auto *s : {&lv, &rv})
      for (auto &point : *s)
        point.time -= t0;
    try
      {
        VentricleEmulator::Options lv_options, rv_options;
        lv_options.inflation = inflation[0];
        rv_options.inflation = inflation[1];
        result.lv_emulator   = VentricleEmulator::fit(lv, period, lv_options);
        result.rv_emulator   = VentricleEmulator::fit(rv, period, rv_options);

        // 3. The circulation with the emulators, beat by beat, at the 0D
        // model's own step (time/time step), finer than the 3D-0D one.
        result.emulator_run =
          circulation::run_to_limit_cycle(parameters.circulation,
                                          period,
                                          *result.lv_emulator,
                                          *result.rv_emulator,
                                          model.circulation_state(),
                                          parameters.time.time_step,
                                          limit.tolerance,
                                          limit.max_emulator_beats);
        result.restart = result.emulator_run->state;
        if (result.emulator_run->diverged)
          result.failure =
            "limit cycle: the circulation with the emulators "
            "diverged in beat " +
            std::to_string(result.emulator_run->beats.size() + 1) +
            " (see limit_cycle in coupled_report.json)";
      }
    catch (const std::invalid_argument &error)
      {
        result.failure = std::string("limit cycle: ") + error.what();
      }
    return result;
  }
} // namespace solver::coupling
