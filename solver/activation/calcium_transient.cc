// The prescribed calcium transient and its "calcium transient" subsection.
#include "solver/activation/calcium_transient.h"

#include "solver/core/input_error.h"

#include <cmath>
#include <sstream>
#include <string>

namespace solver::activation
{
  namespace
  {
    using dealii::ParameterHandler;
    using namespace dealii::Patterns;

    const std::string section = "calcium transient";

    std::string
    format(const double value)
    {
      std::ostringstream text;
      text << value;
      return text.str();
    }

    std::string
    entry_path(const std::string &entry)
    {
      return section + "/" + entry;
    }
  } // namespace

  double
  CalciumTransient::peak_delay() const
  {
    return tau1 * tau2 / (tau2 - tau1) * std::log(tau2 / tau1);
  }

  double
  CalciumTransient::operator()(const double t) const
  {
    if (t < t0)
      return c0;
    const double t_peak = peak_delay();
    const double beta   = std::exp(-t_peak / tau1) - std::exp(-t_peak / tau2);
    const double s      = t - t0;
    return c0 +
           (cmax - c0) / beta * (std::exp(-s / tau1) - std::exp(-s / tau2));
  }

  void
  CalciumTransient::declare(ParameterHandler &prm)
  {
    const CalciumTransient defaults;
    prm.enter_subsection(section);
    prm.declare_entry("c0",
                      format(defaults.c0),
                      Double(),
                      "[uM] resting calcium, before t0; >= 0");
    prm.declare_entry("cmax",
                      format(defaults.cmax),
                      Double(),
                      "[uM] peak calcium; >= c0");
    prm.declare_entry("tau1",
                      format(defaults.tau1),
                      Double(),
                      "[s] first time constant of e^(-t/tau1) - e^(-t/tau2); "
                      "> 0");
    prm.declare_entry("tau2",
                      format(defaults.tau2),
                      Double(),
                      "[s] second time constant; > 0 and != tau1");
    prm.declare_entry("t0",
                      format(defaults.t0),
                      Double(),
                      "[s] onset of the transient");
    prm.leave_subsection();
  }

  void
  CalciumTransient::parse(ParameterHandler &prm)
  {
    prm.enter_subsection(section);
    c0   = prm.get_double("c0");
    cmax = prm.get_double("cmax");
    tau1 = prm.get_double("tau1");
    tau2 = prm.get_double("tau2");
    t0   = prm.get_double("t0");
    prm.leave_subsection();

    if (!(c0 >= 0))
      throw core::InputError(entry_path("c0"), "must be non-negative [uM]");
    if (!(cmax >= c0))
      throw core::InputError(entry_path("cmax"),
                             "must be at least c0 (" + format(c0) + " uM)");
    if (!(tau1 > 0))
      throw core::InputError(entry_path("tau1"), "must be positive [s]");
    if (!(tau2 > 0))
      throw core::InputError(entry_path("tau2"), "must be positive [s]");
    if (std::abs(tau1 - tau2) <= 1e-12 * tau2)
      throw core::InputError(entry_path("tau2"),
                             "must differ from tau1: the transient is "
                             "e^(-t/tau1) - e^(-t/tau2)");
  }
} // namespace solver::activation
