#include "app/run/limit_cycle_run.h"

#include "solver/analysis/ventricle_biomarkers.h"
#include "solver/circulation/limit_cycle.h"
#include "solver/circulation/ventricle_emulator.h"
#include "solver/core/progress_reporter.h"

#include <cmath>
#include <iostream>

namespace app
{
  namespace
  {
    using solver::circulation::PressureVolumeSample;
    using solver::circulation::VentricleEmulator;

    nlohmann::ordered_json
    to_json(const VentricleEmulator &e)
    {
      return {{"V0_mL", e.v0()},
              {"V30_mL", e.v30()},
              {"E_ES_mmHg_per_mL", e.end_systolic_elastance()},
              {"V0_ES_mL", e.end_systolic_v0()}};
    }

    /// EDV, ESV per beat of samples taken every step, beat k holding
    /// samples [k n, (k + 1) n].
    nlohmann::ordered_json
    beats_json(const std::vector<PressureVolumeSample> &lv,
               const std::vector<PressureVolumeSample> &rv,
               const unsigned                           n_per_beat)
    {
      nlohmann::ordered_json beats = nlohmann::ordered_json::array();
      std::vector<solver::circulation::BeatVolumes> volumes;
      for (std::size_t begin = 0; begin + n_per_beat < lv.size();
           begin += n_per_beat)
        {
          std::array<solver::analysis::VentricleBiomarkers, 2> b;
          for (unsigned k = 0; k < 2; ++k)
            {
              const auto         &s = k == 0 ? lv : rv;
              std::vector<double> v, p;
              for (std::size_t i = begin; i <= begin + n_per_beat; ++i)
                {
                  v.push_back(s[i].volume);
                  p.push_back(s[i].pressure);
                }
              b[k] = solver::analysis::measure_beat(v, p);
            }
          volumes.push_back({b[0].end_diastolic_volume,
                             b[0].end_systolic_volume,
                             b[1].end_diastolic_volume,
                             b[1].end_systolic_volume});
          nlohmann::ordered_json beat = {{"beat", volumes.size()},
                                         {"LV",
                                          {{"EDV_mL", volumes.back().lv_edv},
                                           {"ESV_mL", volumes.back().lv_esv}}},
                                         {"RV",
                                          {{"EDV_mL", volumes.back().rv_edv},
                                           {"ESV_mL", volumes.back().rv_esv}}}};
          if (volumes.size() > 1)
            beat["largest_relative_change"] =
              volumes[volumes.size() - 2].largest_change(volumes.back());
          beats.push_back(beat);
        }
      return beats;
    }
  } // namespace

  LimitCycleApproach
  approach_limit_cycle(
    solver::coupling::Electromechanics                     &model,
    const HeartloopParameters                              &parameters,
    const std::array<std::vector<PressureVolumeSample>, 2> &inflation,
    const bool                                              is_root)
  {
    const auto    &limit      = parameters.coupling.limit_cycle;
    const double   period     = parameters.time.heartbeat_period;
    const double   dt         = model.time_step();
    const unsigned n_per_beat = static_cast<unsigned>(std::lround(period / dt));
    LimitCycleApproach result;
    if (std::abs(n_per_beat * dt - period) > 1e-9 * period)
      {
        result.failure = "the limit-cycle procedure needs a step that "
                         "divides the heartbeat period";
        return result;
      }

    // 1. 3D-0D beats; the pressures are the multipliers, the volumes V3D.
    std::vector<PressureVolumeSample> lv, rv;
    const auto                        sample = [&]() {
      const auto v = model.volumes_mL();
      const auto p = model.pressures_mmHg();
      lv.push_back({model.time(), v[0], p[0]});
      rv.push_back({model.time(), v[1], p[1]});
    };
    if (is_root)
      std::cerr << "heartloop: limit cycle: " << limit.beats_before_emulator
                << " 3D-0D beats before the emulator\n";
    solver::core::ProgressReporter progress(limit.beats_before_emulator *
                                              period,
                                            period);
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
            if (is_root)
              progress.interrupt();
            return result;
          }
        sample();
        if (is_root)
          progress.update(model.time());
      }
    if (is_root)
      progress.finish();
    result.report["3d_beats"] = beats_json(lv, rv, n_per_beat);
    // The samples the emulators are fitted to (for a later look).
    auto &samples = result.report["3d_samples"];
    for (std::size_t i = 0; i < lv.size(); ++i)
      {
        samples["t_s"].push_back(lv[i].time);
        samples["V_LV_mL"].push_back(lv[i].volume);
        samples["p_LV_mmHg"].push_back(lv[i].pressure);
        samples["V_RV_mL"].push_back(rv[i].volume);
        samples["p_RV_mmHg"].push_back(rv[i].pressure);
      }

    // 2. The emulators, from the last beats (t = 0 at a beat's start).
    const double t0 = lv.front().time;
    for (auto *s : {&lv, &rv})
      for (auto &point : *s)
        point.time -= t0;
    try
      {
        VentricleEmulator::Options lv_options, rv_options;
        lv_options.inflation = inflation[0];
        rv_options.inflation = inflation[1];
        const VentricleEmulator lv_emulator =
          VentricleEmulator::fit(lv, period, lv_options);
        const VentricleEmulator rv_emulator =
          VentricleEmulator::fit(rv, period, rv_options);
        result.report["emulator"] = {{"LV", to_json(lv_emulator)},
                                     {"RV", to_json(rv_emulator)}};

        // 3. The circulation with the emulators, beat by beat, at the 0D
        // model's own step (time/time step), finer than the 3D-0D one.
        const auto run =
          solver::circulation::run_to_limit_cycle(parameters.circulation,
                                                  period,
                                                  lv_emulator,
                                                  rv_emulator,
                                                  model.circulation_state(),
                                                  parameters.time.time_step,
                                                  limit.tolerance,
                                                  limit.max_emulator_beats);
        nlohmann::ordered_json beats = nlohmann::ordered_json::array();
        for (std::size_t k = 0; k < run.beats.size(); ++k)
          {
            nlohmann::ordered_json beat = {{"beat", k + 1},
                                           {"LV",
                                            {{"EDV_mL", run.beats[k].lv_edv},
                                             {"ESV_mL", run.beats[k].lv_esv}}},
                                           {"RV",
                                            {{"EDV_mL", run.beats[k].rv_edv},
                                             {"ESV_mL", run.beats[k].rv_esv}}}};
            if (k > 0)
              beat["largest_relative_change"] =
                run.beats[k - 1].largest_change(run.beats[k]);
            beats.push_back(beat);
          }
        result.report["emulator_beats"]       = beats;
        result.report["emulator_converged"]   = run.converged;
        result.report["emulator_blood_drift"] = run.blood_volume_drift;
        result.restart                        = run.state;
        if (run.diverged)
          result.failure = "limit cycle: the circulation with the emulators "
                           "diverged in beat " +
                           std::to_string(run.beats.size() + 1) +
                           " (see limit_cycle in coupled_report.json)";
        if (is_root)
          std::cerr << "heartloop: limit cycle: the emulators "
                    << (run.converged ? "converged" : "did not converge")
                    << " in " << run.beats.size() << " beats (tolerance "
                    << limit.tolerance << ")\n";
      }
    catch (const std::invalid_argument &error)
      {
        result.failure = std::string("limit cycle: ") + error.what();
      }
    return result;
  }
} // namespace app
