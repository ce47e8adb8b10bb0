// The outputs of a circulation trace: biomarkers and plots (the 0D run and
// the coupled 3D-0D run).
#include "app/outputs/circulation_outputs.h"

#include "app/outputs/circulation_plots.h"
#include "render/backends/figure_renderer.h"
#include "render/backends/png_file.h"
#include "solver/analysis/ventricle_biomarkers.h"

namespace app
{
  using solver::analysis::VentricleBiomarkers;
  using solver::circulation::CirculationState;
  using solver::circulation::CirculationTrace;
  namespace fs = std::filesystem;

  namespace
  {
    nlohmann::ordered_json
    to_json(const VentricleBiomarkers &b)
    {
      return {{"EDV_mL", b.end_diastolic_volume},
              {"ESV_mL", b.end_systolic_volume},
              {"SV_mL", b.stroke_volume},
              {"EF_percent", 100 * b.ejection_fraction},
              {"peak_pressure_mmHg", b.peak_pressure}};
    }

  } // namespace

  /// Biomarkers of every completed beat, the last beat, its change from
  /// the beat before, and the blood-volume drift.
  nlohmann::ordered_json
  biomarkers_json(const CirculationTrace             &trace,
                  const solver::core::TimeParameters &time,
                  const std::string                  &scene_file)
  {
    const unsigned n_per_beat = time.n_steps_per_beat();
    const unsigned n_beats =
      static_cast<unsigned>((trace.size() - 1) / n_per_beat);

    std::vector<VentricleBiomarkers>    lv, rv;
    std::vector<nlohmann::ordered_json> alternation;
    nlohmann::ordered_json per_beat = nlohmann::ordered_json::array();
    for (unsigned beat = 0; beat < n_beats; ++beat)
      {
        const std::size_t   begin = std::size_t(beat) * n_per_beat;
        const std::size_t   end   = begin + n_per_beat + 1;
        std::vector<double> p_lv, p_rv;
        for (std::size_t k = begin; k < end; ++k)
          {
            p_lv.push_back(trace.pressures[k].p_LV);
            p_rv.push_back(trace.pressures[k].p_RV);
          }
        lv.push_back(solver::analysis::measure_beat(
          trace.component(CirculationState::V_LV, begin, end), p_lv));
        rv.push_back(solver::analysis::measure_beat(
          trace.component(CirculationState::V_RV, begin, end), p_rv));
        // The sawtooth: alternation of p in ejection and in filling.
        std::vector<bool> mitral, aortic, tricuspid, pulmonary;
        for (std::size_t k = begin; k < end; ++k)
          {
            mitral.push_back(trace.flows[k].Q_MV > 0);
            aortic.push_back(trace.flows[k].Q_AV > 0);
            tricuspid.push_back(trace.flows[k].Q_TV > 0);
            pulmonary.push_back(trace.flows[k].Q_PV > 0);
          }
        using solver::analysis::pressure_alternation;
        alternation.push_back(
          {{"LV",
            {{"ejection", pressure_alternation(p_lv, aortic)},
             {"filling", pressure_alternation(p_lv, mitral)}}},
           {"RV",
            {{"ejection", pressure_alternation(p_rv, pulmonary)},
             {"filling", pressure_alternation(p_rv, tricuspid)}}}});
        per_beat.push_back({{"beat", beat + 1},
                            {"LV", to_json(lv.back())},
                            {"RV", to_json(rv.back())},
                            {"pressure_alternation_mmHg", alternation.back()}});
      }

    nlohmann::ordered_json json;
    json["scene"]              = scene_file;
    json["heartbeat_period_s"] = time.heartbeat_period;
    json["completed_beats"]    = n_beats;
    if (n_beats > 0)
      json["last_beat"] = {{"LV", to_json(lv.back())},
                           {"RV", to_json(rv.back())},
                           {"pressure_alternation_mmHg", alternation.back()}};
    if (n_beats > 1)
      {
        const auto change = [](const VentricleBiomarkers &a,
                               const VentricleBiomarkers &b) {
          return nlohmann::ordered_json{
            {"EDV",
             solver::analysis::relative_change(a.end_diastolic_volume,
                                               b.end_diastolic_volume)},
            {"ESV",
             solver::analysis::relative_change(a.end_systolic_volume,
                                               b.end_systolic_volume)}};
        };
        json["beat_to_beat_relative_change"] = {
          {"LV", change(lv[n_beats - 2], lv[n_beats - 1])},
          {"RV", change(rv[n_beats - 2], rv[n_beats - 1])}};
        double largest = 0;
        for (const auto &ventricle : json["beat_to_beat_relative_change"])
          for (const auto &value : ventricle)
            largest = std::max(largest, value.get<double>());
        json["limit_cycle_reached"] = largest < 1e-3;
      }
    const double v0      = trace.blood_volume.front();
    const double v1      = trace.blood_volume.back();
    json["blood_volume"] = {{"initial_mL", v0},
                            {"final_mL", v1},
                            {"relative_drift", (v1 - v0) / v0}};
    json["per_beat"]     = per_beat;
    return json;
  }

  void
  write_plots(const CirculationTrace    &trace,
              const HeartloopParameters &parameters,
              const fs::path            &folder)
  {
    fs::create_directories(folder);
    render::FigureRenderer renderer(parameters.plots.font_size);
    render::write_png(folder / "pv_loop.png",
                      renderer.render(pv_loop_figure(trace,
                                                     parameters.time,
                                                     parameters.plots)));
    render::write_png(folder / "pressures.png",
                      renderer.render(pressures_figure(trace,
                                                       parameters.time,
                                                       parameters.plots)));
    render::write_png(folder / "volumes.png",
                      renderer.render(volumes_figure(trace,
                                                     parameters.time,
                                                     parameters.plots)));
  }

  /// Plots of an earlier run into the same folder would no longer match.
  void
  remove_plots(const fs::path &folder)
  {
    for (const char *name : {"pv_loop.png", "pressures.png", "volumes.png"})
      fs::remove(folder / name);
  }
} // namespace app
