// Declaration and parsing of the "mechanics" subsection. Defaults: paper
// Table A.1 (see PericardiumParameters for the swapped stiffness labels).
#include "solver/mechanics/mechanics_parameters.h"

#include "solver/core/input_error.h"

#include <sstream>

namespace solver::mechanics
{
  namespace
  {
    using dealii::ParameterHandler;
    using namespace dealii::Patterns;

    const std::string section = "mechanics";

    std::string
    format(const double value)
    {
      std::ostringstream text;
      text << value;
      return text.str();
    }

    void
    require_positive(const double value, const std::string &entry)
    {
      if (!(value > 0))
        throw core::InputError(section + "/" + entry,
                               "must be positive, got " + format(value));
    }

    void
    require_non_negative(const double value, const std::string &entry)
    {
      if (!(value >= 0))
        throw core::InputError(section + "/" + entry,
                               "must be >= 0, got " + format(value));
    }

    void
    require_fraction(const double value, const std::string &entry)
    {
      if (!(value > 0 && value < 1))
        throw core::InputError(section + "/" + entry,
                               "must lie in (0, 1), got " + format(value));
    }
  } // namespace

  MechanicsParameters
  MechanicsParameters::defaults()
  {
    MechanicsParameters p;
    p.degree            = 1;
    p.mapping_degree    = 1;
    p.quasi_static      = false;
    p.density           = 1e3;
    p.passive_law       = PassiveLaw::guccione;
    p.material          = GuccioneParameters::defaults();
    p.holzapfel_ogden   = HolzapfelOgdenParameters::defaults();
    p.active_stress     = ActiveStressParameters::defaults();
    p.pericardium       = {2e5, 2e4, 2e4, 2e3};
    p.base              = {BaseConditionParameters::Distribution::weighted,
                           BaseConditionParameters::Linearization::exact};
    p.newton            = {1e-7, 1e-8, 1e-12, 25, true, 1e-8, 1000, false};
    p.base_springs      = {};
    p.viscosity         = 0;
    p.time_scheme       = TimeScheme::bdf1;
    p.generalized_alpha = numerics::GeneralizedAlpha::chung_hulbert(0.2, 0.4);
    return p;
  }

  void
  MechanicsParameters::declare(ParameterHandler &prm)
  {
    const MechanicsParameters d = defaults();
    prm.enter_subsection(section);
    prm.declare_entry("degree",
                      "1",
                      Integer(1, 2),
                      "Polynomial degree s of the Q_s displacement (paper: 1)");
    prm.declare_entry("quasi-static",
                      "false",
                      Bool(),
                      "true: no inertia and no epicardial viscosity (inflation "
                      "problems, benchmarks); false: BDF1 with rho_s/dt^2 M "
                      "and F/dt (paper eq. (8))");
    prm.declare_entry("density",
                      format(d.density),
                      Double(),
                      "[kg/m^3] rho_s, tissue density");

    prm.declare_entry("time scheme",
                      "bdf1",
                      Selection("bdf1|generalized-alpha"),
                      "Dynamic time discretization: bdf1 (paper eq. (8)) or "
                      "generalized-alpha (Chung-Hulbert, subsection "
                      "'generalized alpha'; loads are then evaluated by the "
                      "caller at t_{n+1} - alpha_f dt)");
    prm.declare_entry("viscosity",
                      format(d.viscosity),
                      Double(),
                      "[Pa s] eta of the viscous pseudo-potential eta/2 "
                      "tr(dE/dt^2) (Arostica et al. 2025: 100); 0 = none "
                      "(the paper's)");
    prm.enter_subsection("generalized alpha");
    prm.declare_entry("alpha_m",
                      format(d.generalized_alpha.alpha_m),
                      Double(),
                      "[-] weight of a_n in the inertia; alpha_m <= alpha_f");
    prm.declare_entry("alpha_f",
                      format(d.generalized_alpha.alpha_f),
                      Double(),
                      "[-] weight of d_n, v_n and t_n elsewhere; <= 1/2 "
                      "(beta and gamma follow Chung-Hulbert)");
    prm.leave_subsection();

    prm.enter_subsection("material");
    prm.declare_entry("law",
                      "guccione",
                      dealii::Patterns::Selection("guccione|holzapfel-ogden"),
                      "passive strain energy: 'guccione' (paper Sec. 2.2.3, "
                      "the entries below) or 'holzapfel-ogden' (Arostica et "
                      "al. 2025 benchmark form, subsection holzapfel-ogden)");
    GuccioneParameters::declare(prm);
    prm.enter_subsection("holzapfel-ogden");
    HolzapfelOgdenParameters::declare(prm);
    prm.leave_subsection();
    prm.leave_subsection();
    prm.enter_subsection("active stress");
    ActiveStressParameters::declare(prm);
    prm.leave_subsection();

    prm.enter_subsection("pericardium");
    prm.declare_entry("normal stiffness",
                      format(d.pericardium.normal_stiffness),
                      Double(),
                      "[Pa/m] K_perp of the epicardial Robin condition");
    prm.declare_entry("tangential stiffness",
                      format(d.pericardium.tangential_stiffness),
                      Double(),
                      "[Pa/m] K_par of the epicardial Robin condition");
    prm.declare_entry("normal viscosity",
                      format(d.pericardium.normal_viscosity),
                      Double(),
                      "[Pa s/m] C_perp of the epicardial Robin condition");
    prm.declare_entry("tangential viscosity",
                      format(d.pericardium.tangential_viscosity),
                      Double(),
                      "[Pa s/m] C_par of the epicardial Robin condition");
    prm.leave_subsection();

    prm.enter_subsection("base springs");
    prm.declare_entry("stiffness",
                      format(d.base_springs.stiffness),
                      Double(),
                      "[Pa/m] alpha of the traction -alpha d - beta v on the "
                      "whole base, all components (Arostica 2025: 1e5); 0 = "
                      "none");
    prm.declare_entry("viscosity",
                      format(d.base_springs.viscosity),
                      Double(),
                      "[Pa s/m] beta of that traction (Arostica 2025: 5e3)");
    prm.leave_subsection();

    prm.enter_subsection("base condition");
    prm.declare_entry("distribution",
                      "weighted",
                      Selection("none|uniform|per-base|weighted"),
                      "Energy-consistent base traction (paper Appendix B): "
                      "none (traction-free), uniform (eq. B.5), per-base "
                      "(LV base where xi_hat >= 1/2, eq. B.6) or weighted by "
                      "xi_hat (eq. B.7, the paper's choice)");
    prm.declare_entry("linearization",
                      "exact",
                      Selection("exact|frozen"),
                      "Newton tangent of the global integrals of the base "
                      "traction: exact (low-rank part applied matrix-free) or "
                      "frozen at the current iterate (sparse only)");
    prm.leave_subsection();

    prm.enter_subsection("newton");
    prm.declare_entry("residual tolerance",
                      format(d.newton.residual_tolerance),
                      Double(),
                      "Converged when ||R|| <= this * ||R_0||");
    prm.declare_entry("increment tolerance",
                      format(d.newton.increment_tolerance),
                      Double(),
                      "... or when ||delta d|| <= this * ||d|| (paper Sec. "
                      "3.2: convergence on increments)");
    prm.declare_entry("absolute tolerance",
                      format(d.newton.absolute_tolerance),
                      Double(),
                      "[N] ... or when ||R|| <= this");
    prm.declare_entry("max iterations",
                      std::to_string(d.newton.max_iterations),
                      Integer(),
                      "Newton iterations per step before giving up");
    prm.declare_entry("line search",
                      "true",
                      Bool(),
                      "Backtracking on ||R|| (and on J > 0)");
    prm.declare_entry("linear tolerance",
                      format(d.newton.linear_tolerance),
                      Double(),
                      "GMRES relative residual of each Newton correction");
    prm.declare_entry("max linear iterations",
                      std::to_string(d.newton.max_linear_iterations),
                      Integer(),
                      "GMRES iteration limit");
    prm.declare_entry("linear solver",
                      "amg",
                      Selection("amg|direct"),
                      "Preconditioner of GMRES: amg (Trilinos ML with the "
                      "rigid-body modes; scales) or direct (sparse LU of the "
                      "tangent, MUMPS via Amesos; nearly incompressible "
                      "problems)");
    prm.leave_subsection();
    prm.leave_subsection();
  }

  void
  MechanicsParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection(section);
    degree       = prm.get_integer("degree");
    quasi_static = prm.get_bool("quasi-static");
    density      = prm.get_double("density");
    require_positive(density, "density");

    time_scheme = prm.get("time scheme") == "bdf1"
                    ? TimeScheme::bdf1
                    : TimeScheme::generalized_alpha;
    viscosity   = prm.get_double("viscosity");
    require_non_negative(viscosity, "viscosity");
    prm.enter_subsection("generalized alpha");
    const double alpha_m = prm.get_double("alpha_m");
    const double alpha_f = prm.get_double("alpha_f");
    prm.leave_subsection();
    if (!(alpha_m <= alpha_f && alpha_f <= 0.5))
      throw core::InputError(section + "/generalized alpha/alpha_m",
                             "need alpha_m <= alpha_f <= 1/2 (stability), got "
                             "alpha_m = " +
                               format(alpha_m) +
                               ", alpha_f = " + format(alpha_f));
    generalized_alpha =
      numerics::GeneralizedAlpha::chung_hulbert(alpha_m, alpha_f);

    prm.enter_subsection("material");
    passive_law = prm.get("law") == "guccione" ? PassiveLaw::guccione
                                               : PassiveLaw::holzapfel_ogden;
    material.parse(prm);
    prm.enter_subsection("holzapfel-ogden");
    holzapfel_ogden.parse(prm);
    prm.leave_subsection();
    prm.leave_subsection();
    prm.enter_subsection("active stress");
    active_stress.parse(prm);
    prm.leave_subsection();

    prm.enter_subsection("pericardium");
    pericardium.normal_stiffness     = prm.get_double("normal stiffness");
    pericardium.tangential_stiffness = prm.get_double("tangential stiffness");
    pericardium.normal_viscosity     = prm.get_double("normal viscosity");
    pericardium.tangential_viscosity = prm.get_double("tangential viscosity");
    prm.leave_subsection();
    require_non_negative(pericardium.normal_stiffness,
                         "pericardium/normal stiffness");
    require_non_negative(pericardium.tangential_stiffness,
                         "pericardium/tangential stiffness");
    require_non_negative(pericardium.normal_viscosity,
                         "pericardium/normal viscosity");
    require_non_negative(pericardium.tangential_viscosity,
                         "pericardium/tangential viscosity");

    prm.enter_subsection("base springs");
    base_springs.stiffness = prm.get_double("stiffness");
    base_springs.viscosity = prm.get_double("viscosity");
    prm.leave_subsection();
    require_non_negative(base_springs.stiffness, "base springs/stiffness");
    require_non_negative(base_springs.viscosity, "base springs/viscosity");

    prm.enter_subsection("base condition");
    const std::string distribution = prm.get("distribution");
    using D                        = BaseConditionParameters::Distribution;
    base.distribution              = distribution == "none"       ? D::none
                                     : distribution == "uniform"  ? D::uniform
                                     : distribution == "per-base" ? D::per_base
                                                                  : D::weighted;
    base.linearization             = prm.get("linearization") == "exact"
                                       ? BaseConditionParameters::Linearization::exact
                                       : BaseConditionParameters::Linearization::frozen;
    prm.leave_subsection();

    prm.enter_subsection("newton");
    newton.residual_tolerance  = prm.get_double("residual tolerance");
    newton.increment_tolerance = prm.get_double("increment tolerance");
    newton.absolute_tolerance  = prm.get_double("absolute tolerance");
    const long max_iterations  = prm.get_integer("max iterations");
    newton.line_search         = prm.get_bool("line search");
    newton.linear_tolerance    = prm.get_double("linear tolerance");
    const long max_linear      = prm.get_integer("max linear iterations");
    newton.direct_solver       = prm.get("linear solver") == "direct";
    prm.leave_subsection();
    prm.leave_subsection();

    require_fraction(newton.residual_tolerance, "newton/residual tolerance");
    require_fraction(newton.increment_tolerance, "newton/increment tolerance");
    require_non_negative(newton.absolute_tolerance,
                         "newton/absolute tolerance");
    require_fraction(newton.linear_tolerance, "newton/linear tolerance");
    if (max_iterations < 1)
      throw core::InputError(section + "/newton/max iterations",
                             "must be at least 1, got " +
                               std::to_string(max_iterations));
    if (max_linear < 1)
      throw core::InputError(section + "/newton/max linear iterations",
                             "must be at least 1, got " +
                               std::to_string(max_linear));
    newton.max_iterations        = max_iterations;
    newton.max_linear_iterations = max_linear;
  }
} // namespace solver::mechanics
