// Scene parameters of the monodomain electrophysiology, subsection
// "electrophysiology": conductivities inside and outside the fast endocardial
// layer, membrane constants, time step and the applied currents (paper
// Sec. 2.2.1, Appendix A, Table A.1).
#pragma once

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>

#include <array>
#include <string>
#include <vector>

namespace solver::ep
{
  /// Conductivities along f0, s0 and n0 [mS/cm].
  struct Conductivities
  {
    double longitudinal; ///< \f$\sigma_\ell\f$ [mS/cm]
    double transversal;  ///< \f$\sigma_t\f$ [mS/cm]
    double normal;       ///< \f$\sigma_n\f$ [mS/cm]
  };

  /**
   * An applied current \f$I_{app}\f$ (paper eq. (EP1)): a constant amplitude
   * on the nodes inside a sphere or an axis-aligned box, switched on for
   * \f$t\in(t_0, t_0+\Delta t_{app}]\f$.
   */
  struct Stimulus
  {
    enum class Shape
    {
      sphere,
      box
    };

    Shape            shape;
    dealii::Point<3> centre;       ///< sphere centre [mm]
    double           radius;       ///< sphere radius [mm]
    dealii::Point<3> lower_corner; ///< box corner with the lowest x, y, z [mm]
    dealii::Point<3> upper_corner; ///< opposite box corner [mm]
    double           amplitude;    ///< [uA/cm^3]
    double           onset;        ///< t_0 [ms]
    double           duration;     ///< [ms]
    /// Scene entry that defines it ("electrophysiology/stimulus 2"), named
    /// by the errors about it.
    std::string entry;

    /// Whether @p point [mm] lies in the sphere or box (boundary included).
    bool
    contains(const dealii::Point<3> &point) const;

    /// Whether the current is on at time @p t [ms]: \f$t_0<t\le t_0+\Delta
    /// t_{app}\f$ up to round-off of the time steps; with @p period > 0
    /// [ms] again in every later period (t_0 + k T, k = 1, 2, ...).
    bool
    is_active(double t, double period = 0) const;
  };

  /**
   * The paper's pacing protocol (Sec. 3, Table A.1): five spheres on the
   * endocardia, LV anterior para-septal wall, LV septal surface, LV
   * postero-basal area, RV septum, RV free wall. Their centres are placed
   * on the mesh by the rules of place_five_site_protocol()
   * (monodomain_solver.h, docs/electrophysiology.md).
   */
  struct FiveSiteProtocol
  {
    double                amplitude; ///< [uA/cm^3], Table A.1: 5e4
    double                duration;  ///< [ms], Table A.1: 3
    double                radius;    ///< [mm], Table A.1: 2.5
    std::array<double, 3> lv_onsets; ///< [ms], Table A.1: 0, 0, 0
    std::array<double, 2> rv_onsets; ///< [ms], Table A.1: 5, 5
  };

  /// Calibration of the conductivities to the EP element size (subsection
  /// "conduction velocity"; solver/ep/conduction_velocity.h).
  struct ConductionVelocityParameters
  {
    enum class Targets
    {
      converged, ///< the scene's sigma on a converged strand
      given      ///< the velocities below
    };

    bool    calibrate = false;
    Targets targets   = Targets::converged;
    /// Along f0, s0, n0 [m/s] (targets = given).
    std::array<double, 3> myocardium_velocities{{0, 0, 0}};
    std::array<double, 3> fast_layer_velocities{{0, 0, 0}};
    /// [mm]; 0: the EP mesh's mean edge length.
    double element_size = 0;
  };

  struct MonodomainParameters
  {
    enum class IonicModel
    {
      ttp06, ///< ten Tusscher-Panfilov 2006 epicardial cell
      none   ///< I_ion = 0: diffusion only (verification)
    };

    enum class Protocol
    {
      paper_five_site, ///< FiveSiteProtocol placed on the biventricle
      spheres          ///< the enabled "stimulus k" subsections
    };

    /// Numbered stimulus subsections "stimulus 1" .. "stimulus 8".
    static constexpr unsigned max_stimuli = 8;

    IonicModel     ionic_model;
    Conductivities myocardium;     ///< \f$\sigma_{k,myo}\f$, outside the layer
    Conductivities fast_layer;     ///< \f$\sigma_{k,fast}\f$, \f$\phi_{fast}\le
                                   ///< \epsilon\f$
    double   fast_layer_threshold; ///< \f$\epsilon\f$ [-]
    double   surface_to_volume;    ///< \f$\chi\f$ [1/cm]
    double   membrane_capacitance; ///< \f$C_m\f$ [uF/cm^2]
    double   time_step;            ///< \f$\tau\f$ [ms]
    double   output_interval;      ///< [ms]
    double   activation_threshold; ///< [mV]
    double   solver_tolerance;     ///< CG relative residual [-]
    unsigned max_iterations;       ///< CG iteration limit [-]
    /// CG's preconditioner (docs/electrophysiology.md).
    enum class Preconditioner
    {
      jacobi,
      amg
    } preconditioner = Preconditioner::jacobi;

    Protocol              protocol;
    FiveSiteProtocol      five_site;
    std::vector<Stimulus> stimuli; ///< the enabled ones (protocol = spheres)
    /// The stimuli repeat with this period [ms]; 0: once. Not a scene entry:
    /// the coupled model sets it to time/heartbeat period, so that every
    /// heartbeat is paced.
    double                       pacing_period = 0;
    ConductionVelocityParameters conduction_velocity;

    static void
    declare(dealii::ParameterHandler &prm);

    /// Throws core::InputError naming the entry for a negative conductivity,
    /// an empty stimulus, an output interval shorter than the time step or a
    /// threshold a TTP06 action potential never crosses.
    void
    parse(dealii::ParameterHandler &prm);

    /// The declared defaults (the paper's values).
    static MonodomainParameters
    defaults();
  };
} // namespace solver::ep
