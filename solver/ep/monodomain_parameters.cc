// Declaration and parsing of the "electrophysiology" subsection. Defaults:
// paper Table A.1 (chi and C_m with the units swapped back: the table lists
// chi = 1 uF/cm^2 and C_m = 1400 1/cm, a transposition).
#include "solver/ep/monodomain_parameters.h"

#include <cmath>

#include "solver/core/input_error.h"

#include <deal.II/base/utilities.h>

#include <optional>
#include <sstream>

namespace solver::ep
{
  namespace
  {
    using dealii::ParameterHandler;
    using namespace dealii::Patterns;

    const std::string section = "electrophysiology";

    /// Round-off allowance on time comparisons [ms].
    constexpr double time_round_off = 1e-9;

    /// Range that a TTP06 epicardial action potential crosses upwards from
    /// rest (-85.2 mV) to its peak (about +35 mV), with a margin.
    constexpr double lowest_threshold  = -80;
    constexpr double highest_threshold = 30;

    std::string
    format(const double value)
    {
      std::ostringstream text;
      text << value;
      return text.str();
    }

    std::string
    entry_path(const std::string &subsection, const std::string &entry)
    {
      return section + "/" + (subsection.empty() ? "" : subsection + "/") +
             entry;
    }

    void
    declare_conductivities(ParameterHandler     &prm,
                           const std::string    &name,
                           const Conductivities &defaults,
                           const std::string    &where)
    {
      prm.enter_subsection(name);
      prm.declare_entry("longitudinal",
                        format(defaults.longitudinal),
                        Double(),
                        "[mS/cm] sigma_l along the fibers f0 " + where +
                          "; >= 0");
      prm.declare_entry("transversal",
                        format(defaults.transversal),
                        Double(),
                        "[mS/cm] sigma_t along the sheets s0 " + where +
                          "; >= 0");
      prm.declare_entry("normal",
                        format(defaults.normal),
                        Double(),
                        "[mS/cm] sigma_n along the sheet normals n0 " + where +
                          "; >= 0");
      prm.leave_subsection();
    }

    Conductivities
    parse_conductivities(ParameterHandler &prm, const std::string &name)
    {
      prm.enter_subsection(name);
      const Conductivities sigma{prm.get_double("longitudinal"),
                                 prm.get_double("transversal"),
                                 prm.get_double("normal")};
      prm.leave_subsection();
      const std::array<std::pair<const char *, double>, 3> values{
        {{"longitudinal", sigma.longitudinal},
         {"transversal", sigma.transversal},
         {"normal", sigma.normal}}};
      for (const auto &[entry, value] : values)
        if (!(value >= 0))
          throw core::InputError(entry_path(name, entry),
                                 "a conductivity must be non-negative [mS/cm]");
      return sigma;
    }

    /// "x, y, z" as a point; the pattern has checked the format.
    dealii::Point<3>
    get_point(ParameterHandler &prm, const std::string &entry)
    {
      const std::vector<double> values = dealii::Utilities::string_to_double(
        dealii::Utilities::split_string_list(prm.get(entry), ','));
      AssertDimension(values.size(), 3);
      return dealii::Point<3>(values[0], values[1], values[2]);
    }

    template <std::size_t n>
    std::array<double, n>
    get_times(ParameterHandler &prm, const std::string &entry)
    {
      const std::vector<double> values = dealii::Utilities::string_to_double(
        dealii::Utilities::split_string_list(prm.get(entry), ','));
      AssertDimension(values.size(), n);
      std::array<double, n> times;
      for (std::size_t i = 0; i < n; ++i)
        {
          if (!(values[i] >= 0))
            throw core::InputError(entry_path("paper five-site", entry),
                                   "onset times must be non-negative [ms]");
          times[i] = values[i];
        }
      return times;
    }

    void
    declare_stimulus(ParameterHandler &prm, const unsigned number)
    {
      prm.enter_subsection("stimulus " + std::to_string(number));
      prm.declare_entry("enabled",
                        "false",
                        Bool(),
                        "whether this applied current is used (protocol = "
                        "spheres)");
      prm.declare_entry("shape",
                        "sphere",
                        Selection("sphere|box"),
                        "'sphere': 'centre' and 'radius'; 'box': 'lower "
                        "corner' and 'upper corner', axis-aligned");
      prm.declare_entry("centre",
                        "0, 0, 0",
                        List(Double(), 3, 3, ","),
                        "[mm] x, y, z of the sphere centre (mesh coordinates)");
      prm.declare_entry("radius", "2.5", Double(), "[mm] sphere radius; > 0");
      prm.declare_entry("lower corner",
                        "0, 0, 0",
                        List(Double(), 3, 3, ","),
                        "[mm] x, y, z of the box corner with the lowest "
                        "coordinates");
      prm.declare_entry("upper corner",
                        "1.5, 1.5, 1.5",
                        List(Double(), 3, 3, ","),
                        "[mm] x, y, z of the opposite box corner");
      prm.declare_entry("amplitude",
                        "50000",
                        Double(),
                        "[uA/cm^3] applied current per unit volume; >= 0");
      prm.declare_entry("onset",
                        "0",
                        Double(),
                        "[ms] time the current starts; >= 0");
      prm.declare_entry("duration",
                        "3",
                        Double(),
                        "[ms] time the current lasts; > 0");
      prm.leave_subsection();
    }

    /// The stimulus if enabled, checked.
    std::optional<Stimulus>
    parse_stimulus(ParameterHandler &prm, const unsigned number)
    {
      const std::string name = "stimulus " + std::to_string(number);
      const auto        path = [&](const std::string &entry) {
        return entry_path(name, entry);
      };
      prm.enter_subsection(name);
      Stimulus   stimulus;
      const bool enabled    = prm.get_bool("enabled");
      stimulus.shape        = prm.get("shape") == "box" ? Stimulus::Shape::box
                                                        : Stimulus::Shape::sphere;
      stimulus.centre       = get_point(prm, "centre");
      stimulus.radius       = prm.get_double("radius");
      stimulus.lower_corner = get_point(prm, "lower corner");
      stimulus.upper_corner = get_point(prm, "upper corner");
      stimulus.amplitude    = prm.get_double("amplitude");
      stimulus.onset        = prm.get_double("onset");
      stimulus.duration     = prm.get_double("duration");
      stimulus.entry        = section + "/" + name;
      prm.leave_subsection();
      if (!enabled)
        return std::nullopt;

      if (stimulus.shape == Stimulus::Shape::sphere && !(stimulus.radius > 0))
        throw core::InputError(path("radius"), "must be positive [mm]");
      if (stimulus.shape == Stimulus::Shape::box)
        for (unsigned d = 0; d < 3; ++d)
          if (!(stimulus.lower_corner[d] < stimulus.upper_corner[d]))
            throw core::InputError(path("upper corner"),
                                   "must exceed the lower corner in x, y "
                                   "and z [mm]");
      if (!(stimulus.amplitude >= 0))
        throw core::InputError(path("amplitude"), "must be non-negative");
      if (!(stimulus.onset >= 0))
        throw core::InputError(path("onset"), "must be non-negative [ms]");
      if (!(stimulus.duration > 0))
        throw core::InputError(path("duration"), "must be positive [ms]");
      return stimulus;
    }
  } // namespace

  bool
  Stimulus::contains(const dealii::Point<3> &point) const
  {
    // Nodes on the surface count: the Niederer cube [0, 1.5]^3 mm includes
    // its face nodes at 1.5 mm.
    constexpr double round_off = 1e-9; // [mm]
    if (shape == Shape::sphere)
      return point.distance(centre) <= radius + round_off;
    for (unsigned d = 0; d < 3; ++d)
      if (point[d] < lower_corner[d] - round_off ||
          point[d] > upper_corner[d] + round_off)
        return false;
    return true;
  }

  bool
  Stimulus::is_active(const double t, const double period) const
  {
    double since = t - onset; // [ms]
    if (since <= time_round_off)
      return false;
    if (period > 0) // the time since the last onset t_0 + k T
      since -= period * std::floor((since - time_round_off) / period);
    return since > time_round_off && since <= duration + time_round_off;
  }

  void
  MonodomainParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection(section);
    prm.declare_entry("ionic model",
                      "ttp06",
                      Selection("ttp06|none"),
                      "'ttp06': ten Tusscher-Panfilov 2006 epicardial cell "
                      "(paper Sec. 2.2.1); 'none': I_ion = 0, diffusion only");
    declare_conductivities(prm,
                           "myocardium conductivity",
                           {1.07, 0.49, 0.16},
                           "outside the fast endocardial layer");
    declare_conductivities(prm,
                           "fast layer conductivity",
                           {4.28, 1.96, 0.64},
                           "inside the fast endocardial layer phi_fast <= "
                           "epsilon");
    prm.declare_entry("fast layer threshold",
                      "0.01",
                      Double(0, 1),
                      "[-] epsilon: the fast endocardial layer is phi_fast <= "
                      "epsilon");
    prm.declare_entry("surface to volume ratio",
                      "1400",
                      Double(1e-3, 1e6),
                      "[1/cm] chi, membrane area per tissue volume");
    prm.declare_entry("membrane capacitance",
                      "1",
                      Double(1e-3, 1e3),
                      "[uF/cm^2] C_m, capacitance per membrane area");
    prm.declare_entry("time step",
                      "0.05",
                      Double(1e-6, 10),
                      "[ms] tau, the step of the IMEX BDF2 scheme");
    prm.declare_entry("output interval",
                      "5",
                      Double(1e-6, 1e6),
                      "[ms] time between two output frames; >= time step");
    prm.declare_entry("activation threshold",
                      "0",
                      Double(),
                      "[mV] the activation time of a node is the first "
                      "upward crossing of this potential");
    prm.declare_entry("solver tolerance",
                      "1e-6",
                      Double(1e-14, 1e-2),
                      "[-] relative residual at which CG stops");
    prm.declare_entry("max iterations",
                      "1000",
                      Integer(1, 100000),
                      "[-] CG iterations allowed per time step");
    prm.declare_entry("preconditioner",
                      "jacobi",
                      Selection("jacobi|amg"),
                      "CG's preconditioner: 'jacobi' (the system is "
                      "dominated by its mass term while tau sigma / (chi "
                      "C_m h^2) << 1, as at every shipped resolution: "
                      "fewer operations per step), 'amg' (Trilinos ML, "
                      "robust when that ratio is large)");
    prm.declare_entry("protocol",
                      "paper five-site",
                      Selection("paper five-site|spheres"),
                      "'paper five-site': the five endocardial spheres of "
                      "the paper placed on the biventricle (subsection "
                      "'paper five-site'); 'spheres': the enabled "
                      "'stimulus k' subsections (spheres or boxes)");

    prm.enter_subsection("paper five-site");
    prm.declare_entry("amplitude",
                      "50000",
                      Double(0),
                      "[uA/cm^3] applied current of each sphere");
    prm.declare_entry("duration",
                      "3",
                      Double(1e-6),
                      "[ms] duration of each applied current");
    prm.declare_entry("radius", "2.5", Double(1e-6), "[mm] sphere radius");
    prm.declare_entry("lv onsets",
                      "0, 0, 0",
                      List(Double(), 3, 3, ","),
                      "[ms] onsets on the LV anterior para-septal wall, the "
                      "LV septal surface and the LV postero-basal area");
    prm.declare_entry("rv onsets",
                      "5, 5",
                      List(Double(), 2, 2, ","),
                      "[ms] onsets on the RV septum and the RV free wall");
    prm.leave_subsection();

    prm.enter_subsection("conduction velocity");
    prm.declare_entry("calibrate",
                      "false",
                      Bool(),
                      "tune the conductivities to the EP element size, time "
                      "step and cells, so that fronts run at the target "
                      "velocities (a coarse mesh slows them down; "
                      "docs/electrophysiology.md)");
    prm.declare_entry("targets",
                      "converged",
                      Selection("converged|given"),
                      "'converged': the velocities of the conductivities "
                      "above on a converged strand (0.05 mm, 0.005 ms); "
                      "'given': the velocities below");
    prm.declare_entry("myocardium velocities",
                      "0.6, 0.4, 0.2",
                      List(Double(), 3, 3, ","),
                      "[m/s] along f0, s0, n0 outside the fast layer "
                      "(targets = given)");
    prm.declare_entry("fast layer velocities",
                      "1.2, 0.8, 0.4",
                      List(Double(), 3, 3, ","),
                      "[m/s] along f0, s0, n0 in the fast layer (targets = "
                      "given)");
    prm.declare_entry("element size",
                      "0",
                      Double(0),
                      "[mm] the element size calibrated for; 0: the mean edge "
                      "length of the EP mesh");
    prm.leave_subsection();

    for (unsigned k = 1; k <= max_stimuli; ++k)
      declare_stimulus(prm, k);
    prm.leave_subsection();
  }

  void
  MonodomainParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection(section);
    ionic_model =
      prm.get("ionic model") == "none" ? IonicModel::none : IonicModel::ttp06;
    myocardium           = parse_conductivities(prm, "myocardium conductivity");
    fast_layer           = parse_conductivities(prm, "fast layer conductivity");
    fast_layer_threshold = prm.get_double("fast layer threshold");
    surface_to_volume    = prm.get_double("surface to volume ratio");
    membrane_capacitance = prm.get_double("membrane capacitance");
    time_step            = prm.get_double("time step");
    output_interval      = prm.get_double("output interval");
    activation_threshold = prm.get_double("activation threshold");
    solver_tolerance     = prm.get_double("solver tolerance");
    max_iterations       = prm.get_integer("max iterations");
    preconditioner       = prm.get("preconditioner") == "amg"
                             ? Preconditioner::amg
                             : Preconditioner::jacobi;
    protocol             = prm.get("protocol") == "spheres" ? Protocol::spheres
                                                            : Protocol::paper_five_site;

    prm.enter_subsection("paper five-site");
    five_site.amplitude = prm.get_double("amplitude");
    five_site.duration  = prm.get_double("duration");
    five_site.radius    = prm.get_double("radius");
    five_site.lv_onsets = get_times<3>(prm, "lv onsets");
    five_site.rv_onsets = get_times<2>(prm, "rv onsets");
    prm.leave_subsection();

    prm.enter_subsection("conduction velocity");
    ConductionVelocityParameters &cv = conduction_velocity;
    cv.calibrate                     = prm.get_bool("calibrate");
    cv.targets                       = prm.get("targets") == "given"
                                         ? ConductionVelocityParameters::Targets::given
                                         : ConductionVelocityParameters::Targets::converged;
    cv.element_size                  = prm.get_double("element size");
    for (const auto &[entry, velocities] :
         {std::pair{"myocardium velocities", &cv.myocardium_velocities},
          std::pair{"fast layer velocities", &cv.fast_layer_velocities}})
      {
        const std::vector<double> values = dealii::Utilities::string_to_double(
          dealii::Utilities::split_string_list(prm.get(entry), ','));
        AssertDimension(values.size(), 3);
        for (unsigned k = 0; k < 3; ++k)
          {
            if (!(values[k] > 0) || !(values[k] < 100))
              throw core::InputError(entry_path("conduction velocity", entry),
                                     "velocities must be positive and below "
                                     "100 m/s [m/s]");
            (*velocities)[k] = values[k];
          }
      }
    prm.leave_subsection();

    stimuli.clear();
    for (unsigned k = 1; k <= max_stimuli; ++k)
      if (const std::optional<Stimulus> stimulus = parse_stimulus(prm, k))
        stimuli.push_back(*stimulus);
    prm.leave_subsection();

    if (output_interval < time_step * (1 - 1e-12))
      throw core::InputError(entry_path("", "output interval"),
                             "must be at least the time step (" +
                               format(time_step) + " ms)");
    if (ionic_model == IonicModel::ttp06 &&
        !(activation_threshold > lowest_threshold &&
          activation_threshold < highest_threshold))
      throw core::InputError(
        entry_path("", "activation threshold"),
        "a TTP06 action potential (rest -85 mV, peak about +35 mV) never "
        "crosses " +
          format(activation_threshold) + " mV upwards; use a value in (" +
          format(lowest_threshold) + ", " + format(highest_threshold) + ") mV");
  }

  MonodomainParameters
  MonodomainParameters::defaults()
  {
    ParameterHandler prm;
    declare(prm);
    MonodomainParameters parameters;
    parameters.parse(prm);
    return parameters;
  }
} // namespace solver::ep
