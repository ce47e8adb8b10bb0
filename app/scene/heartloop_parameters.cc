// Declaration of all scene subsections.
#include "app/scene/heartloop_parameters.h"

#include "solver/core/input_error.h"

namespace app
{
  void
  PlotParameters::declare(dealii::ParameterHandler &prm)
  {
    using namespace dealii::Patterns;
    prm.enter_subsection("plots");
    prm.declare_entry("enabled",
                      "true",
                      Bool(),
                      "write plots/pv_loop.png, plots/pressures.png and "
                      "plots/volumes.png");
    prm.declare_entry("width", "1200", Integer(200, 8000), "[px] image width");
    prm.declare_entry("height", "900", Integer(150, 8000), "[px] image height");
    prm.declare_entry("font size",
                      "22",
                      Double(6, 200),
                      "[px] size of tick labels, axis labels and legend; the "
                      "title is 1.25 times larger");
    prm.declare_entry("time window",
                      "last beat",
                      Selection("last beat|all beats"),
                      "time span of pressures.png and volumes.png");
    prm.leave_subsection();
  }

  void
  PlotParameters::parse(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("plots");
    enabled     = prm.get_bool("enabled");
    width       = prm.get_integer("width");
    height      = prm.get_integer("height");
    font_size   = static_cast<float>(prm.get_double("font size"));
    time_window = prm.get("time window") == "all beats" ? TimeWindow::all_beats
                                                        : TimeWindow::last_beat;
    prm.leave_subsection();
    if (font_size * 12 > height)
      throw solver::core::InputError("plots/font size",
                                     "too large for the image height");
  }

  void
  HeartloopParameters::declare(dealii::ParameterHandler &prm)
  {
    solver::core::TimeParameters::declare(prm);
    solver::circulation::CirculationParameters::declare(prm);
    PlotParameters::declare(prm);
    solver::geometry::BiventricleParameters::declare(prm);
    solver::fibers::FiberParameters::declare(prm);
    solver::ep::MonodomainParameters::declare(prm);
    solver::ep::EpRunParameters::declare(prm);
    solver::mechanics::MechanicsParameters::declare(prm);
    solver::activation::ActivationParameters::declare(prm);
    solver::activation::CalciumTransient::declare(prm);
    MechanicsRunParameters::declare(prm);
    solver::coupling::CouplingParameters::declare(prm);
  }

  void
  HeartloopParameters::parse(const solver::core::Scene &scene)
  {
    // The model's subsections first: bad input is reported in the same
    // order as before the split (plots, then mechanics run, last).
    ModelParameters::parse(scene);
    scene.parse([this](dealii::ParameterHandler &prm) { plots.parse(prm); });
    scene.parse(
      [this](dealii::ParameterHandler &prm) { mechanics_run.parse(prm); });
  }
} // namespace app
