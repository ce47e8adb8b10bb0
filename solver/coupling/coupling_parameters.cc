#include "solver/coupling/coupling_parameters.h"

#include "solver/core/input_error.h"

namespace solver::coupling
{
  void
  CouplingParameters::declare(dealii::ParameterHandler &prm)
  {
    using dealii::Patterns::Bool;
    using dealii::Patterns::Double;
    using dealii::Patterns::Integer;
    prm.enter_subsection("coupling");
    prm.declare_entry("enabled",
                      "false",
                      Bool(),
                      "true: the 3D-0D electromechanics of eq. (EM) (the 3D "
                      "ventricles replace the 0D ones); false: the all-0D "
                      "circulation");
    prm.declare_entry("ep refinements",
                      "1",
                      Integer(0, 3),
                      "global refinements of the mechanics mesh that give "
                      "the nested EP mesh (paper: 2, h_EP = h_M / 4)");
    prm.declare_entry("substeps",
                      "10",
                      Integer(1, 1000),
                      "N_sub: EP steps per mechanics/circulation step, "
                      "Delta t = N_sub * electrophysiology/time step");
    prm.declare_entry("mechano-electric feedback",
                      "true",
                      Bool(),
                      "Monodomain on the deformed configuration, "
                      "J F^-1 D F^-T with F from the L2-projected grad d "
                      "(paper eq. (2)); updated every mechanics step");
    prm.declare_entry("circulation coupling",
                      "staggered",
                      dealii::Patterns::Selection("staggered|monolithic"),
                      "'staggered': the paper's SIS scheme, the circulation "
                      "advanced with the previous step's pressures; "
                      "'monolithic': with the step's own pressures, inside "
                      "the volume-constrained Newton (no lag, no sawtooth "
                      "at large Delta t)");
    prm.declare_entry("inflation steps",
                      "4",
                      Integer(1, 100),
                      "load steps of the end-diastolic inflation to the "
                      "circulation's initial V_LV, V_RV");
    prm.declare_entry("duration",
                      "0",
                      Double(0),
                      "simulated time [s]; 0: time/number of heartbeats "
                      "periods");
    prm.declare_entry("output interval",
                      "0.01",
                      Double(0),
                      "VTU and frames every this long [s]");
    prm.declare_entry("frames", "true", Bool(), "PNG frames with the VTUs");
    prm.declare_entry("checkpoint interval",
                      "0.1",
                      Double(0),
                      "a checkpoint (checkpoints/ in the output folder: "
                      "the whole state, for heartloop run --resume) every "
                      "this long [s]; 0: only at the end and on SIGINT or "
                      "SIGTERM");
    prm.declare_entry("checkpoints kept",
                      "2",
                      Integer(1, 1000),
                      "the latest checkpoints kept; older ones are removed");
    prm.enter_subsection("saddle point");
    prm.declare_entry("increment tolerance",
                      "1e-7",
                      Double(0),
                      "Newton on (d, p_LV, p_RV): |delta d| / |d| and "
                      "|delta p| / max(|p|, 1 mmHg) (paper Appendix C)");
    prm.declare_entry("volume tolerance",
                      "1e-7",
                      Double(0),
                      "|V3D - V| / V at convergence");
    prm.declare_entry("max iterations", "25", Integer(1, 1000), "");
    prm.leave_subsection();
    prm.enter_subsection("limit cycle");
    prm.declare_entry("emulator",
                      "false",
                      Bool(),
                      "the 3D-0D-3D procedure before the reported beats: "
                      "3D-0D beats, a 0D emulator of each ventricle fitted "
                      "to them run with the circulation to its limit cycle, "
                      "the 3D-0D model restarted from that state");
    prm.declare_entry("beats before emulator",
                      "3",
                      Integer(1, 100),
                      "3D-0D beats the emulators are fitted to (paper: 3)");
    prm.declare_entry("tolerance",
                      "1e-3",
                      Double(0),
                      "the emulator run stops when EDV and ESV change by "
                      "less than this from one beat to the next (relative)");
    prm.declare_entry("max emulator beats", "1000", Integer(1, 100000), "");
    prm.leave_subsection();
    prm.leave_subsection();
    ReferenceConfigurationParameters::declare(prm);
  }

  void
  CouplingParameters::parse(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("coupling");
    enabled                   = prm.get_bool("enabled");
    ep_refinements            = prm.get_integer("ep refinements");
    substeps                  = prm.get_integer("substeps");
    inflation_steps           = prm.get_integer("inflation steps");
    mechano_electric_feedback = prm.get_bool("mechano-electric feedback");
    circulation_coupling      = prm.get("circulation coupling") == "monolithic"
                                  ? CirculationCoupling::monolithic
                                  : CirculationCoupling::staggered;
    duration                  = prm.get_double("duration");
    output_interval           = prm.get_double("output interval");
    frames                    = prm.get_bool("frames");
    checkpoint_interval       = prm.get_double("checkpoint interval");
    checkpoints_kept          = prm.get_integer("checkpoints kept");
    prm.enter_subsection("saddle point");
    saddle_point.increment_tolerance = prm.get_double("increment tolerance");
    saddle_point.volume_tolerance    = prm.get_double("volume tolerance");
    saddle_point.max_iterations      = prm.get_integer("max iterations");
    prm.leave_subsection();
    prm.enter_subsection("limit cycle");
    limit_cycle.emulator = prm.get_bool("emulator");
    limit_cycle.beats_before_emulator =
      prm.get_integer("beats before emulator");
    limit_cycle.tolerance          = prm.get_double("tolerance");
    limit_cycle.max_emulator_beats = prm.get_integer("max emulator beats");
    prm.leave_subsection();
    prm.leave_subsection();
    reference_configuration.parse(prm);
    if (!(saddle_point.increment_tolerance > 0))
      throw core::InputError("coupling/saddle point/increment tolerance",
                             "must be positive");
    if (!(saddle_point.volume_tolerance > 0))
      throw core::InputError("coupling/saddle point/volume tolerance",
                             "must be positive");
  }
} // namespace solver::coupling
