#include "app/run/limit_cycle_report.h"

#include "solver/core/progress_reporter.h"

#include <iostream>

namespace app
{
  namespace
  {
    using solver::circulation::BeatVolumes;
    using solver::circulation::VentricleEmulator;

    nlohmann::ordered_json
    to_json(const VentricleEmulator &e)
    {
      return {{"V0_mL", e.v0()},
              {"V30_mL", e.v30()},
              {"E_ES_mmHg_per_mL", e.end_systolic_elastance()},
              {"V0_ES_mL", e.end_systolic_v0()}};
    }

    /// Beat k + 1's EDV, ESV and the largest relative change from beat k.
    nlohmann::ordered_json
    beats_json(const std::vector<BeatVolumes> &beats)
    {
      nlohmann::ordered_json json = nlohmann::ordered_json::array();
      for (std::size_t k = 0; k < beats.size(); ++k)
        {
          nlohmann::ordered_json beat = {
            {"beat", k + 1},
            {"LV", {{"EDV_mL", beats[k].lv_edv}, {"ESV_mL", beats[k].lv_esv}}},
            {"RV", {{"EDV_mL", beats[k].rv_edv}, {"ESV_mL", beats[k].rv_esv}}}};
          if (k > 0)
            beat["largest_relative_change"] =
              beats[k - 1].largest_change(beats[k]);
          json.push_back(beat);
        }
      return json;
    }
  } // namespace

  solver::coupling::LimitCycleApproach
  approach_limit_cycle(
    solver::coupling::Electromechanics      &model,
    const solver::coupling::ModelParameters &parameters,
    const std::array<std::vector<solver::circulation::PressureVolumeSample>, 2>
              &inflation,
    const bool is_root)
  {
    const auto  &limit  = parameters.coupling.limit_cycle;
    const double period = parameters.time.heartbeat_period;
    if (is_root && solver::coupling::steps_per_beat(model.time_step(), period))
      std::cerr << "heartloop: limit cycle: " << limit.beats_before_emulator
                << " 3D-0D beats before the emulator\n";
    solver::core::ProgressReporter progress(limit.beats_before_emulator *
                                              period,
                                            period);
    auto approach = solver::coupling::approach_limit_cycle(
      model, parameters, inflation, [&](const double time) {
        if (is_root)
          progress.update(time);
      });
    if (!is_root || approach.lv.empty()) // no step: the period check failed
      return approach;
    if (!approach.beats_done)
      progress.interrupt();
    else
      progress.finish();
    if (approach.emulator_run)
      std::cerr << "heartloop: limit cycle: the emulators "
                << (approach.emulator_run->converged ? "converged"
                                                     : "did not converge")
                << " in " << approach.emulator_run->beats.size()
                << " beats (tolerance " << limit.tolerance << ")\n";
    return approach;
  }

  nlohmann::ordered_json
  limit_cycle_report(const solver::coupling::LimitCycleApproach &approach)
  {
    nlohmann::ordered_json report;
    if (!approach.beats_done)
      return report;
    report["3d_beats"] = beats_json(approach.beats);
    // The samples the emulators are fitted to (for a later look).
    auto &samples = report["3d_samples"];
    for (std::size_t i = 0; i < approach.lv.size(); ++i)
      {
        samples["t_s"].push_back(approach.lv[i].time);
        samples["V_LV_mL"].push_back(approach.lv[i].volume);
        samples["p_LV_mmHg"].push_back(approach.lv[i].pressure);
        samples["V_RV_mL"].push_back(approach.rv[i].volume);
        samples["p_RV_mmHg"].push_back(approach.rv[i].pressure);
      }
    if (approach.lv_emulator && approach.rv_emulator)
      report["emulator"] = {{"LV", to_json(*approach.lv_emulator)},
                            {"RV", to_json(*approach.rv_emulator)}};
    if (approach.emulator_run)
      {
        const auto &run                = *approach.emulator_run;
        report["emulator_beats"]       = beats_json(run.beats);
        report["emulator_converged"]   = run.converged;
        report["emulator_blood_drift"] = run.blood_volume_drift;
      }
    return report;
  }
} // namespace app
