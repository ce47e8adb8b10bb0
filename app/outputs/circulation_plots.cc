// Building the circulation figures from a trace.
#include "app/outputs/circulation_plots.h"

#include <string>

namespace app
{
  namespace
  {
    using solver::circulation::CirculationState;
    using solver::circulation::CirculationTrace;
    namespace palette = render::palette;

    struct Window
    {
      std::size_t begin, end; ///< samples [begin, end)
      double      time_offset;
      std::string x_label;
      std::string title_suffix;
    };

    unsigned
    completed_beats(const CirculationTrace &trace, const unsigned n_per_beat)
    {
      return static_cast<unsigned>((trace.size() - 1) / n_per_beat);
    }

    Window
    time_window(const CirculationTrace             &trace,
                const solver::core::TimeParameters &time,
                const PlotParameters               &style)
    {
      const unsigned n_per_beat = time.n_steps_per_beat();
      const unsigned n_beats    = completed_beats(trace, n_per_beat);
      if (style.time_window == PlotParameters::TimeWindow::all_beats ||
          n_beats == 0)
        return {0, trace.size(), 0.0, "Time [s]", ""};
      const std::size_t begin = std::size_t(n_beats - 1) * n_per_beat;
      return {begin,
              begin + n_per_beat + 1,
              trace.time[begin],
              "Time since beat start [s]",
              ", beat " + std::to_string(n_beats)};
    }

    render::Figure
    base_figure(const PlotParameters &style)
    {
      render::Figure figure;
      figure.width  = style.width;
      figure.height = style.height;
      return figure;
    }

    render::Series
    series(const std::string  &label,
           const render::Color color,
           const float         width)
    {
      render::Series s;
      s.label      = label;
      s.color      = color;
      s.line_width = width;
      return s;
    }

    template <typename Value>
    render::Series
    time_series(const CirculationTrace &trace,
                const Window           &window,
                const std::string      &label,
                const render::Color     color,
                const Value            &value)
    {
      render::Series s = series(label, color, 3.0f);
      for (std::size_t k = window.begin; k < window.end; ++k)
        {
          s.x.push_back(trace.time[k] - window.time_offset);
          s.y.push_back(value(k));
        }
      return s;
    }
  } // namespace

  render::Figure
  pv_loop_figure(const CirculationTrace             &trace,
                 const solver::core::TimeParameters &time,
                 const PlotParameters               &style)
  {
    render::Figure figure = base_figure(style);
    figure.title          = "Pressure-volume loops";
    figure.x_axis.label   = "Volume [mL]";
    figure.y_axis.label   = "Pressure [mmHg]";

    const unsigned n_per_beat = time.n_steps_per_beat();
    const unsigned n_beats = std::max(1u, completed_beats(trace, n_per_beat));
    const auto     loop =
      [&](const unsigned beat, const bool left, render::Series s) {
        const std::size_t begin = std::size_t(beat) * n_per_beat;
        const std::size_t end = std::min(trace.size(), begin + n_per_beat + 1);
        for (std::size_t k = begin; k < end; ++k)
          {
            s.x.push_back(trace.states[k][left ? CirculationState::V_LV
                                               : CirculationState::V_RV]);
            s.y.push_back(left ? trace.pressures[k].p_LV
                               : trace.pressures[k].p_RV);
          }
        return s;
      };

    render::Color lv_faint = palette::orange, rv_faint = palette::sky_blue;
    lv_faint.a = rv_faint.a = 0.3f;
    for (unsigned beat = 0; beat + 1 < n_beats; ++beat)
      {
        figure.series.push_back(loop(beat, true, series("", lv_faint, 1.5f)));
        figure.series.push_back(loop(beat, false, series("", rv_faint, 1.5f)));
      }
    const std::string last = " (beat " + std::to_string(n_beats) + ")";
    figure.series.push_back(
      loop(n_beats - 1, true, series("LV" + last, palette::orange, 3.5f)));
    figure.series.push_back(
      loop(n_beats - 1, false, series("RV" + last, palette::sky_blue, 3.5f)));
    if (n_beats > 1)
      figure.series.push_back(series("earlier beats", palette::grey, 1.5f));
    return figure;
  }

  render::Figure
  pv_loop_frame_figure(const CirculationTrace             &trace,
                       const std::size_t                   now,
                       const solver::core::TimeParameters &time,
                       const PlotParameters               &style,
                       const std::string                  &when)
  {
    CirculationTrace so_far;
    so_far.time.assign(trace.time.begin(), trace.time.begin() + now + 1);
    so_far.states.assign(trace.states.begin(), trace.states.begin() + now + 1);
    so_far.pressures.assign(trace.pressures.begin(),
                            trace.pressures.begin() + now + 1);
    so_far.flows.assign(trace.flows.begin(), trace.flows.begin() + now + 1);
    render::Figure figure = pv_loop_figure(so_far, time, style);
    figure.title += ", " + when;
    figure.markers.push_back({trace.states[now][CirculationState::V_LV],
                              trace.pressures[now].p_LV,
                              palette::orange,
                              9.0f});
    figure.markers.push_back({trace.states[now][CirculationState::V_RV],
                              trace.pressures[now].p_RV,
                              palette::sky_blue,
                              9.0f});
    return figure;
  }

  render::Figure
  pressures_figure(const CirculationTrace             &trace,
                   const solver::core::TimeParameters &time,
                   const PlotParameters               &style)
  {
    const Window   window = time_window(trace, time, style);
    render::Figure figure = base_figure(style);
    figure.title          = "Pressures" + window.title_suffix;
    figure.x_axis.label   = window.x_label;
    figure.y_axis.label   = "Pressure [mmHg]";
    const auto &p         = trace.pressures;
    const auto &c         = trace.states;
    figure.series         = {
              time_series(trace,
                  window,
                  "p_AR_SYS",
                  palette::black,
                  [&](auto k) { return c[k][CirculationState::p_AR_SYS]; }),
              time_series(trace,
                  window,
                  "p_LV",
                  palette::orange,
                  [&](auto k) { return p[k].p_LV; }),
              time_series(trace,
                  window,
                  "p_LA",
                  palette::vermillion,
                  [&](auto k) { return p[k].p_LA; }),
              time_series(trace,
                  window,
                  "p_AR_PUL",
                  palette::green,
                  [&](auto k) { return c[k][CirculationState::p_AR_PUL]; }),
              time_series(trace,
                  window,
                  "p_RV",
                  palette::sky_blue,
                  [&](auto k) { return p[k].p_RV; }),
              time_series(trace, window, "p_RA", palette::blue, [&](auto k) {
        return p[k].p_RA;
      })};
    return figure;
  }

  render::Figure
  volumes_figure(const CirculationTrace             &trace,
                 const solver::core::TimeParameters &time,
                 const PlotParameters               &style)
  {
    const Window   window = time_window(trace, time, style);
    render::Figure figure = base_figure(style);
    figure.title          = "Chamber volumes" + window.title_suffix;
    figure.x_axis.label   = window.x_label;
    figure.y_axis.label   = "Volume [mL]";
    const auto &c         = trace.states;
    figure.series         = {
              time_series(trace,
                  window,
                  "V_LV",
                  palette::orange,
                  [&](auto k) { return c[k][CirculationState::V_LV]; }),
              time_series(trace,
                  window,
                  "V_LA",
                  palette::vermillion,
                  [&](auto k) { return c[k][CirculationState::V_LA]; }),
              time_series(trace,
                  window,
                  "V_RV",
                  palette::sky_blue,
                  [&](auto k) { return c[k][CirculationState::V_RV]; }),
              time_series(trace, window, "V_RA", palette::blue, [&](auto k) {
        return c[k][CirculationState::V_RA];
      })};
    return figure;
  }
} // namespace app
