// Scene entries of the coupled 3D-0D model (subsection "coupling").
#pragma once

#include "solver/core/units.h"
#include "solver/coupling/reference_configuration.h"
#include "solver/coupling/volume_constrained_mechanics.h"

#include <deal.II/base/parameter_handler.h>

namespace solver::coupling
{
  /// Subsection "coupling/limit cycle": the 3D-0D-3D procedure (Sec. 3.3).
  struct LimitCycleParameters
  {
    /// Run it before the reported beats; false: start from the scene's
    /// circulation state.
    bool     emulator;
    unsigned beats_before_emulator; ///< 3D-0D beats fitted (paper: 3)
    /// The 0D run stops when EDV and ESV of both ventricles change by less
    /// than this from one beat to the next (relative).
    double   tolerance;
    unsigned max_emulator_beats;
  };

  /// How the 3D cavities and the circulation exchange pressures and
  /// volumes within a step (docs/coupling.md).
  enum class CirculationCoupling
  {
    /// The paper's SIS scheme (Sec. 3.1): the circulation advanced with the
    /// pressures of the previous step, then the 3D at its volumes.
    staggered,
    /// The circulation advanced with the step's own pressures inside the
    /// volume-constrained Newton (no lag).
    monolithic
  };

  /// Parameters of the 3D-0D electromechanics (paper Secs. 3.1-3.3).
  struct CouplingParameters
  {
    /// false: the all-0D circulation (`heartloop run` as before); true: the
    /// 3D-0D model of eq. (EM).
    bool enabled;
    /// Global refinements of the mechanics mesh that give the EP mesh
    /// (nested meshes of the SIS scheme; the paper: h_EP = h_M / 4 -> 2).
    unsigned ep_refinements;
    /// N_sub: EP steps tau (electrophysiology/time step) per mechanics and
    /// circulation step Delta t = N_sub tau (paper: 500 us / 50 us = 10).
    unsigned substeps;

    /// Delta t = N_sub tau [s] for the EP step @p tau [ms].
    double
    time_step(const double tau) const
    {
      return core::second_per_millisecond * substeps * tau;
    }
    /// Mechano-electric feedback: the monodomain on the deformed
    /// configuration, J F^-1 D F^-T with F recovered from d^n after every
    /// mechanics step (paper eq. (2), Sec. 3.1). Reassembles the EP
    /// matrices once per Delta t (their AMG is kept while it works).
    bool                mechano_electric_feedback;
    CirculationCoupling circulation_coupling;
    /// Load steps of the end-diastolic inflation to the circulation's
    /// initial V_LV, V_RV (paper Sec. 2.3).
    unsigned inflation_steps;
    /// Simulated time [s]; 0 means time/number of heartbeats periods.
    double duration;
    /// Outputs (VTU, frames) every this long [s].
    double output_interval;
    /// PNG frames with the VTUs.
    bool frames;
    /// A checkpoint every this long [s] (0: at the end and on a signal).
    double                           checkpoint_interval;
    unsigned                         checkpoints_kept;
    SaddlePointParameters            saddle_point;
    ReferenceConfigurationParameters reference_configuration;
    LimitCycleParameters             limit_cycle;

    /// Declares subsection "coupling" with the defaults above.
    static void
    declare(dealii::ParameterHandler &prm);

    /// Reads subsection "coupling".
    /// @throws core::InputError naming the entry.
    void
    parse(dealii::ParameterHandler &prm);
  };
} // namespace solver::coupling
