// The three plots of a circulation run, as render::Figure data:
// PV loops, chamber and arterial pressures, chamber volumes.
#pragma once

#include "app/scene/heartloop_parameters.h"

#include "render/core/figure.h"
#include "solver/circulation/circulation_simulation.h"

namespace app
{
  /// LV and RV pressure-volume loops: earlier beats faint, last beat bold.
  render::Figure
  pv_loop_figure(const solver::circulation::CirculationTrace &trace,
                 const solver::core::TimeParameters          &time,
                 const PlotParameters                        &style);

  /// The PV-loop frame of a run's output at sample @p now: the loops of
  /// samples 0..now with markers at sample now; the title ends in @p when.
  render::Figure
  pv_loop_frame_figure(const solver::circulation::CirculationTrace &trace,
                       std::size_t                                  now,
                       const solver::core::TimeParameters          &time,
                       const PlotParameters                        &style,
                       const std::string                           &when);

  /// p_LA, p_LV, p_RA, p_RV and the systemic and pulmonary arterial
  /// pressures over the plot's time window.
  render::Figure
  pressures_figure(const solver::circulation::CirculationTrace &trace,
                   const solver::core::TimeParameters          &time,
                   const PlotParameters                        &style);

  /// V_LA, V_LV, V_RA, V_RV over the plot's time window.
  render::Figure
  volumes_figure(const solver::circulation::CirculationTrace &trace,
                 const solver::core::TimeParameters          &time,
                 const PlotParameters                        &style);
} // namespace app
