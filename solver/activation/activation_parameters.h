// Scene parameters of the active force model, subsection "activation":
// the model, the maximum tension, the LV/RV contractility ratio, the
// reference sarcomere length and the network weights (paper Sec. 2.2.2,
// Table A.1).
#pragma once

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace solver::activation
{
  struct ActivationParameters
  {
    enum class Model
    {
      rdq18_ann ///< Rdq18Ann, Regazzoni, Dede', Quarteroni, CMAME 2020
    };

    Model model;
    /// \f$T_a^{max}\f$, the tension at permissivity 1 [Pa]; Table A.1: 840e3.
    double maximum_tension;
    /// \f$C_{lrv} \in (0, 1]\f$, RV over LV contractility [-]; Table A.1:
    /// 0.6.
    double contractility_ratio;
    /// \f$SL_0\f$, the sarcomere length of the reference configuration
    /// [um]; Table A.1: 2.0.
    double reference_sarcomere_length;
    /// Folder of the network CSV files; the scene's empty default is
    /// resolved to default_weights_folder().
    std::string weights_folder;
    /// Calcium of the steady state the states start from [uM].
    double initial_calcium;

    /// The built-in weights: assets/activation/rdq18_ann of the source tree.
    static std::string
    default_weights_folder();

    static void
    declare(dealii::ParameterHandler &prm);

    /// Throws core::InputError naming the entry ("activation/maximum
    /// tension") for a non-positive tension or reference sarcomere length,
    /// a contractility ratio outside (0, 1], a negative initial calcium or a
    /// weights folder that does not exist.
    void
    parse(dealii::ParameterHandler &prm);

    /// The declared defaults (the paper's values).
    static ActivationParameters
    defaults();
  };
} // namespace solver::activation
