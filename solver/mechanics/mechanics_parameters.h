// Scene parameters of the tissue mechanics, subsection "mechanics": element
// degree, inertia, the material and active stress laws, the pericardial
// Robin condition, the energy-consistent base condition and Newton's method
// (paper Sec. 2.2.3, eq. (8), Appendices A and B).
#pragma once

#include "solver/mechanics/material_parameters.h"
#include "solver/numerics/generalized_alpha.h"

#include <deal.II/base/parameter_handler.h>

namespace solver::mechanics
{
  /**
   * The generalized Robin condition on the epicardium (paper eq. (Mec2)):
   * the traction \f$-(K_\perp\mathbf N\otimes\mathbf N + K_\parallel(\mathbf
   * I-\mathbf N\otimes\mathbf N))\mathbf d - (C_\perp\mathbf N\otimes\mathbf N
   * + C_\parallel(\mathbf I-\mathbf N\otimes\mathbf N))\dot{\mathbf d}\f$.
   *
   * Table A.1 lists K_perp = 2e4 as "normal" next to the symbol of the
   * tangential one and K_par = 2e5 the other way round; we follow the
   * symbols and Regazzoni et al. 2020 (normal springs ten times stiffer than
   * tangential ones): normal 2e5, tangential 2e4 Pa/m (docs/mechanics.md).
   */
  struct PericardiumParameters
  {
    double normal_stiffness;     ///< \f$K_\perp\f$ [Pa/m]
    double tangential_stiffness; ///< \f$K_\parallel\f$ [Pa/m]
    double normal_viscosity;     ///< \f$C_\perp\f$ [Pa s/m]
    double tangential_viscosity; ///< \f$C_\parallel\f$ [Pa s/m]
  };

  /// Spring-dashpots on the whole base, all three components (the "top"
  /// condition of the Arostica et al. 2025 benchmark): the traction
  /// \f$-\alpha\mathbf d-\beta\dot{\mathbf d}\f$. Zero (the default) is off.
  struct BaseSpringParameters
  {
    double stiffness = 0; ///< \f$\alpha_{top}\f$ [Pa/m] (benchmark: 1e5)
    double viscosity = 0; ///< \f$\beta_{top}\f$ [Pa s/m] (benchmark: 5e3)

    bool
    any() const
    {
      return stiffness > 0 || viscosity > 0;
    }
  };

  /// The time discretization of the dynamic mechanics.
  enum class TimeScheme
  {
    bdf1,             ///< paper eq. (8): the default, and the paper's
    generalized_alpha ///< Chung-Hulbert (the Arostica 2025 benchmark's)
  };

  /// The energy-consistent base condition (paper Appendix B).
  struct BaseConditionParameters
  {
    /// How the basal force is distributed, the weight w of eq. (B.4).
    enum class Distribution
    {
      none,     ///< traction-free base (or a Dirichlet base)
      uniform,  ///< w = 1/2 on the whole base (eq. (B.5))
      per_base, ///< w = 1 on the LV part of the base, 0 on the RV part
      weighted  ///< w = xi_hat (eq. (B.7), the paper's choice)
    };
    /// Newton's tangent of the global integrals in v_k^base.
    enum class Linearization
    {
      exact, ///< with the dense low-rank part (applied matrix-free)
      frozen ///< the integrals taken at the current iterate (sparse only)
    };
    Distribution  distribution;
    Linearization linearization;
  };

  struct NewtonParameters
  {
    double   residual_tolerance;  ///< ||R|| / ||R_0|| [-]
    double   increment_tolerance; ///< ||delta d|| / ||d|| [-] (paper)
    double   absolute_tolerance;  ///< ||R|| [N]
    unsigned max_iterations;
    bool     line_search;
    double   linear_tolerance; ///< GMRES relative residual
    unsigned max_linear_iterations;
    /// GMRES preconditioned by a sparse LU of the tangent (MUMPS via Amesos)
    /// instead of AMG: for small, nearly incompressible problems (Q2 with a
    /// large bulk modulus), where AMG needs hundreds of iterations.
    bool direct_solver;
  };

  struct MechanicsParameters
  {
    unsigned degree; ///< Q_s displacement, s = 1 (paper) or 2
    /// Degree of the geometry's MappingQ: 1 (trilinear, the paper's), or
    /// higher on a triangulation whose manifolds describe curved surfaces
    /// (the Arostica 2025 ellipsoid). No scene entry: the gmsh meshes of the
    /// scenes are flat.
    unsigned           mapping_degree = 1;
    bool               quasi_static; ///< no inertia and no epicardial viscosity
    double             density;      ///< \f$\rho_s\f$ [kg/m^3]
    PassiveLaw         passive_law;  ///< "material/law"
    GuccioneParameters material;     ///< the Guccione law, "material"
    /// The Holzapfel-Ogden law, "material/holzapfel-ogden".
    HolzapfelOgdenParameters holzapfel_ogden;
    ActiveStressParameters   active_stress;
    PericardiumParameters    pericardium;
    BaseConditionParameters  base;
    BaseSpringParameters     base_springs; ///< "base springs"
    NewtonParameters         newton;
    /// \f$\eta\f$ of the viscous pseudo-potential \f$\frac\eta2\mathrm{tr}
    /// \dot E^2\f$ [Pa s]; 0 (the paper's) is none.
    double                     viscosity;
    TimeScheme                 time_scheme;       ///< "time scheme"
    numerics::GeneralizedAlpha generalized_alpha; ///< "generalized alpha"

    /// Declares subsection "mechanics" with the paper's Table A.1 values.
    static void
    declare(dealii::ParameterHandler &prm);

    /// Throws core::InputError naming the entry for a degree other than 1
    /// or 2, a non-positive density or stiffness, negative viscosity, a
    /// tolerance outside (0, 1) or no Newton iterations.
    void
    parse(dealii::ParameterHandler &prm);

    /// The declared defaults.
    static MechanicsParameters
    defaults();
  };
} // namespace solver::mechanics
