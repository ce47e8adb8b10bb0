// Declaration and parsing of the "activation" subsection. Defaults: paper
// Table A.1 (T_a^max = 840e3 Pa, C_lrv = 0.6, SL_0 = 2 um).
#include "solver/activation/activation_parameters.h"

#include "solver/core/input_error.h"

#include <filesystem>

#ifndef HEARTLOOP_ASSETS_DIR
#  error "HEARTLOOP_ASSETS_DIR must name the assets folder of the source tree"
#endif

namespace solver::activation
{
  namespace
  {
    using dealii::ParameterHandler;
    using namespace dealii::Patterns;

    const std::string section = "activation";

    std::string
    entry_path(const std::string &entry)
    {
      return section + "/" + entry;
    }
  } // namespace

  std::string
  ActivationParameters::default_weights_folder()
  {
    return std::string(HEARTLOOP_ASSETS_DIR) + "/activation/rdq18_ann";
  }

  void
  ActivationParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection(section);
    prm.declare_entry("model",
                      "rdq18-ann",
                      Selection("rdq18-ann"),
                      "'rdq18-ann': the neural-network surrogate of the RDQ18 "
                      "model (Regazzoni, Dede', Quarteroni, CMAME 2020; paper "
                      "Sec. 2.2.2)");
    prm.declare_entry("maximum tension",
                      "840e3",
                      Double(),
                      "[Pa] T_a^max, the active tension at permissivity P = 1 "
                      "in the LV; > 0");
    prm.declare_entry("contractility ratio",
                      "0.6",
                      Double(),
                      "[-] C_lrv in (0, 1]: T_a = T_a^max P [xi + C_lrv (1 - "
                      "xi)] with xi the normalized inter-ventricular distance "
                      "(1 in the LV, 0 in the RV)");
    prm.declare_entry("reference sarcomere length",
                      "2.0",
                      Double(),
                      "[um] SL_0, the sarcomere length of the reference "
                      "configuration: SL = SL_0 sqrt(I_4f); > 0");
    prm.declare_entry("weights folder",
                      "",
                      Anything(),
                      "folder with weights_{0,1,2}.csv, biases_{0,1,2}.csv and "
                      "initial_state.csv; empty: the built-in "
                      "assets/activation/rdq18_ann");
    prm.declare_entry("initial calcium",
                      "0.1",
                      Double(),
                      "[uM] the states start from the steady state at this "
                      "calcium and SL_0; >= 0");
    prm.leave_subsection();
  }

  void
  ActivationParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection(section);
    model                      = Model::rdq18_ann;
    maximum_tension            = prm.get_double("maximum tension");
    contractility_ratio        = prm.get_double("contractility ratio");
    reference_sarcomere_length = prm.get_double("reference sarcomere length");
    weights_folder             = prm.get("weights folder");
    initial_calcium            = prm.get_double("initial calcium");
    prm.leave_subsection();

    if (!(maximum_tension > 0))
      throw core::InputError(entry_path("maximum tension"),
                             "must be positive [Pa]");
    if (!(contractility_ratio > 0 && contractility_ratio <= 1))
      throw core::InputError(entry_path("contractility ratio"),
                             "must lie in (0, 1]");
    if (!(reference_sarcomere_length > 0))
      throw core::InputError(entry_path("reference sarcomere length"),
                             "must be positive [um]");
    if (!(initial_calcium >= 0))
      throw core::InputError(entry_path("initial calcium"),
                             "must be non-negative [uM]");
    if (weights_folder.empty())
      weights_folder = default_weights_folder();
    else if (!std::filesystem::is_directory(weights_folder))
      throw core::InputError(entry_path("weights folder"),
                             "'" + weights_folder + "' is not a folder");
  }

  ActivationParameters
  ActivationParameters::defaults()
  {
    ParameterHandler prm;
    declare(prm);
    ActivationParameters parameters;
    parameters.parse(prm);
    return parameters;
  }
} // namespace solver::activation
