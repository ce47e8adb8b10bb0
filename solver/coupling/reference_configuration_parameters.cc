// Scene entries of the reference configuration (subsection "coupling/
// reference configuration"), apart from the fixed point so that the scene
// can be read without the mechanics.
#include "solver/coupling/reference_configuration.h"

#include "solver/core/input_error.h"
#include "solver/core/units.h"

namespace solver::coupling
{
  void
  ReferenceConfigurationParameters::declare(dealii::ParameterHandler &prm)
  {
    using dealii::Patterns::Bool;
    using dealii::Patterns::Double;
    using dealii::Patterns::Integer;
    prm.enter_subsection("coupling");
    prm.enter_subsection("reference configuration");
    prm.declare_entry("recover",
                      "true",
                      Bool(),
                      "find the stress-free Omega_0 of the (imaged) mesh "
                      "loaded with the residual pressures and tension "
                      "(paper Sec. 2.3); false: the mesh is stress free");
    prm.declare_entry("residual LV pressure",
                      "600",
                      Double(0),
                      "p~_LV of the imaged state [Pa] (paper: 600)");
    prm.declare_entry("residual RV pressure",
                      "400",
                      Double(0),
                      "p~_RV of the imaged state [Pa] (paper: 400)");
    prm.declare_entry("residual active tension",
                      "350e3",
                      Double(0),
                      "T~_a [Pa] (paper: 350e3): the residual state's "
                      "T_a = T~_a P_0 [xi_hat + C_r (1 - xi_hat)], P_0 the "
                      "resting permissivity of the force model");
    prm.declare_entry("residual contractility ratio",
                      "1",
                      Double(0),
                      "C_r [-] (paper: 1)");
    prm.declare_entry("tolerance",
                      "0.01",
                      Double(0),
                      "stop when the inflated Omega_0 matches every imaged "
                      "vertex to this distance [mm]");
    prm.declare_entry("max iterations", "20", Integer(1, 1000), "");
    prm.declare_entry("anderson depth",
                      "5",
                      Integer(0, 20),
                      "differences of earlier iterates that Anderson "
                      "acceleration mixes into each fixed-point step; 0: "
                      "the plain iteration (Sellier's)");
    prm.declare_entry("load steps",
                      "2",
                      Integer(1, 100),
                      "pressure steps of each inflation to p~");
    prm.leave_subsection();
    prm.leave_subsection();
  }

  void
  ReferenceConfigurationParameters::parse(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("coupling");
    prm.enter_subsection("reference configuration");
    recover                      = prm.get_bool("recover");
    lv_pressure                  = prm.get_double("residual LV pressure");
    rv_pressure                  = prm.get_double("residual RV pressure");
    residual_tension             = prm.get_double("residual active tension");
    residual_contractility_ratio = prm.get_double("residual contractility "
                                                  "ratio");
    tolerance      = core::metre_per_millimetre * prm.get_double("tolerance");
    max_iterations = prm.get_integer("max iterations");
    anderson_depth = prm.get_integer("anderson depth");
    load_steps     = prm.get_integer("load steps");
    prm.leave_subsection();
    prm.leave_subsection();
    if (!(tolerance > 0))
      throw core::InputError("coupling/reference configuration/tolerance",
                             "must be positive");
  }
} // namespace solver::coupling
