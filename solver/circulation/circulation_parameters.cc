// Declaration and parsing of the "circulation" subsection. Defaults: paper
// Table A.2; 0D ventricles: the parameter table of Regazzoni et al. 2022,
// J Comput Phys; initial state: the defaults of the authors' code (GitHub
// FrancescoRegazzoni/cardioemulator, example/circulation_closed_loop.py).
#include "solver/circulation/circulation_parameters.h"

#include "solver/core/input_error.h"

#include <array>
#include <sstream>
#include <string>

namespace solver::circulation
{
  namespace
  {
    using dealii::ParameterHandler;
    using dealii::Patterns::Bool;
    using dealii::Patterns::Double;
    using dealii::Patterns::FileName;
    using dealii::Patterns::Selection;

    std::string
    number(const double value)
    {
      std::ostringstream out;
      out.precision(12);
      out << value;
      return out.str();
    }

    void
    declare_chamber(ParameterHandler        &prm,
                    const std::string       &name,
                    const ChamberParameters &defaults)
    {
      prm.enter_subsection(name);
      prm.declare_entry("active elastance",
                        number(defaults.active_elastance),
                        Double(0),
                        "[mmHg/mL] E_A, amplitude of the elastance above its "
                        "baseline (paper Table A.2: 'elastance amplitude')");
      prm.declare_entry("passive elastance",
                        number(defaults.passive_elastance),
                        Double(0),
                        "[mmHg/mL] E_B, baseline elastance (paper Table A.2: "
                        "'elastance baseline')");
      prm.declare_entry("contraction onset",
                        number(defaults.contraction_onset),
                        Double(0, 1),
                        "[fraction of heartbeat period] t_C, start of "
                        "contraction");
      prm.declare_entry("contraction duration",
                        number(defaults.contraction_duration),
                        Double(1e-6, 1),
                        "[fraction of heartbeat period] T_C");
      prm.declare_entry("relaxation duration",
                        number(defaults.relaxation_duration),
                        Double(1e-6, 1),
                        "[fraction of heartbeat period] T_R; relaxation may "
                        "run past the end of the beat");
      prm.declare_entry("resting volume",
                        number(defaults.resting_volume),
                        Double(0),
                        "[mL] V_0, volume at zero pressure");
      prm.leave_subsection();
    }

    ChamberParameters
    parse_chamber(ParameterHandler &prm, const std::string &name)
    {
      prm.enter_subsection(name);
      ChamberParameters chamber{};
      chamber.active_elastance     = prm.get_double("active elastance");
      chamber.passive_elastance    = prm.get_double("passive elastance");
      chamber.contraction_onset    = prm.get_double("contraction onset");
      chamber.contraction_duration = prm.get_double("contraction duration");
      chamber.relaxation_duration  = prm.get_double("relaxation duration");
      chamber.resting_volume       = prm.get_double("resting volume");
      prm.leave_subsection();
      if (chamber.contraction_duration + chamber.relaxation_duration > 1)
        throw core::InputError(
          "circulation/" + name + "/relaxation duration",
          "contraction duration + relaxation duration exceed one heartbeat");
      return chamber;
    }

    void
    declare_compartment(ParameterHandler            &prm,
                        const std::string           &name,
                        const CompartmentParameters &defaults)
    {
      prm.enter_subsection(name);
      prm.declare_entry("resistance",
                        number(defaults.resistance),
                        Double(1e-12),
                        "[mmHg s/mL] R");
      prm.declare_entry("capacitance",
                        number(defaults.capacitance),
                        Double(1e-12),
                        "[mL/mmHg] C");
      prm.declare_entry("inductance",
                        number(defaults.inductance),
                        Double(1e-12),
                        "[mmHg s^2/mL] L (the paper's 'impedance')");
      prm.leave_subsection();
    }

    CompartmentParameters
    parse_compartment(ParameterHandler &prm, const std::string &name)
    {
      prm.enter_subsection(name);
      const CompartmentParameters compartment{prm.get_double("resistance"),
                                              prm.get_double("capacitance"),
                                              prm.get_double("inductance")};
      prm.leave_subsection();
      return compartment;
    }

    constexpr CirculationState default_initial_state{
      {{65, 120, 65, 145, 80, 30, 35, 24, 0, 0, 0, 0}}};
  } // namespace

  void
  CirculationParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("circulation");

    declare_chamber(prm, "left atrium", {0.09, 0.07, 0.80, 0.17, 0.17, 4.0});
    declare_chamber(prm, "right atrium", {0.06, 0.07, 0.80, 0.17, 0.17, 4.0});
    declare_chamber(prm, "left ventricle", {2.75, 0.08, 0.0, 0.34, 0.15, 5.0});
    declare_chamber(prm,
                    "right ventricle",
                    {0.55, 0.05, 0.0, 0.34, 0.15, 10.0});

    declare_compartment(prm, "systemic arterial", {0.416, 1.62, 5e-3});
    declare_compartment(prm, "systemic venous", {0.26, 60.0, 5e-4});
    declare_compartment(prm, "pulmonary arterial", {0.048, 5.0, 5e-4});
    declare_compartment(prm, "pulmonary venous", {0.036, 16.0, 5e-4});

    prm.enter_subsection("valves");
    prm.declare_entry("law",
                      "sharp",
                      Selection("sharp|smooth"),
                      "non-ideal diode law: 'sharp' switches between R_min "
                      "and R_max at zero pressure jump; 'smooth' blends them "
                      "in log space through an arctan Heaviside");
    prm.declare_entry("minimum resistance",
                      "0.0075",
                      Double(1e-12),
                      "[mmHg s/mL] R_min, open valve");
    prm.declare_entry("maximum resistance",
                      "75000",
                      Double(1e-12),
                      "[mmHg s/mL] R_max, closed valve");
    prm.declare_entry("smoothing steepness",
                      "100",
                      Double(1e-6),
                      "[1/mmHg] k of the smooth law, H(x) = 1/2 + "
                      "atan(k pi x)/pi");
    prm.leave_subsection();

    prm.enter_subsection("initial state");
    prm.declare_entry("state file",
                      "",
                      FileName(),
                      "JSON file with the 12 state components (for example "
                      "the final_state.json of an earlier run); empty: use "
                      "the entries below");
    prm.declare_entry("start at the 0D limit cycle",
                      "false",
                      Bool(),
                      "true: run the circulation with its 0D elastance "
                      "ventricles from this state to its limit cycle "
                      "(1e-4, seconds) and start from the beginning of a "
                      "beat of that cycle; the 3D ventricles of a 3D-0D "
                      "run are then inflated to its V_LV, V_RV");
    for (unsigned i = 0; i < CirculationState::n_components; ++i)
      {
        const std::string name(CirculationState::name(i));
        const std::string unit(CirculationState::unit(i));
        prm.declare_entry(name,
                          number(default_initial_state[i]),
                          i < CirculationState::Q_AR_SYS ? Double(0) : Double(),
                          "[" + unit + "] initial " + name);
      }
    prm.leave_subsection();

    prm.leave_subsection();
  }

  void
  CirculationParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("circulation");

    left_atrium     = parse_chamber(prm, "left atrium");
    right_atrium    = parse_chamber(prm, "right atrium");
    left_ventricle  = parse_chamber(prm, "left ventricle");
    right_ventricle = parse_chamber(prm, "right ventricle");

    systemic_arterial  = parse_compartment(prm, "systemic arterial");
    systemic_venous    = parse_compartment(prm, "systemic venous");
    pulmonary_arterial = parse_compartment(prm, "pulmonary arterial");
    pulmonary_venous   = parse_compartment(prm, "pulmonary venous");

    prm.enter_subsection("valves");
    valves.law =
      prm.get("law") == "smooth" ? ValveLaw::smooth : ValveLaw::sharp;
    valves.minimum_resistance  = prm.get_double("minimum resistance");
    valves.maximum_resistance  = prm.get_double("maximum resistance");
    valves.smoothing_steepness = prm.get_double("smoothing steepness");
    prm.leave_subsection();
    if (valves.minimum_resistance >= valves.maximum_resistance)
      throw core::InputError("circulation/valves/maximum resistance",
                             "must be larger than the minimum resistance");

    prm.enter_subsection("initial state");
    initial_state_file   = prm.get("state file");
    start_at_limit_cycle = prm.get_bool("start at the 0D limit cycle");
    for (unsigned i = 0; i < CirculationState::n_components; ++i)
      initial_state[i] = prm.get_double(std::string(CirculationState::name(i)));
    prm.leave_subsection();

    prm.leave_subsection();
  }
} // namespace solver::circulation
