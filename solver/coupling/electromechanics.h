// The 3D-0D closed-loop electromechanics, time-advanced by the
// segregated-intergrid-staggered scheme (paper eq. (EM), Sec. 3.1).
#pragma once

#include "solver/activation/activation_parameters.h"
#include "solver/activation/active_force_model.h"
#include "solver/circulation/circulation_parameters.h"
#include "solver/circulation/closed_loop_circulation.h"
#include "solver/coupling/coupling_parameters.h"
#include "solver/coupling/deformation_recovery.h"
#include "solver/coupling/point_transfer.h"
#include "solver/coupling/volume_constrained_mechanics.h"
#include "solver/ep/monodomain_solver.h"
#include "solver/ep/ttp06_cell.h"
#include "solver/fibers/fiber_field.h"
#include "solver/mechanics/mechanics_solver.h"

#include <deal.II/base/timer.h>

#include <array>
#include <memory>

namespace solver::io
{
  class BinaryReader;
  class BinaryWriter;
} // namespace solver::io

namespace solver::coupling
{
  /// Everything the coupled model is built from. References are not owned
  /// and must outlive the simulation.
  struct ElectromechanicsSetup
  {
    const ep::MonodomainParameters           &electrophysiology;
    const mechanics::MechanicsParameters     &mechanics;
    const activation::ActivationParameters   &activation;
    const activation::Rdq18Ann               &network;
    const circulation::CirculationParameters &circulation;
    const CouplingParameters                 &coupling;
    double                                    heartbeat_period; ///< [s]
    /// Fibers (and xi_hat, phi_fast) on the mechanics mesh and on the EP
    /// mesh, nested in it.
    const fibers::FiberField &mechanics_fibers;
    const fibers::FiberField &ep_fibers;
    /// Cavities of the mechanics mesh (lids from the base, paper Sec. 2.2.4;
    /// docs/geometry.md).
    geometry::CavityVolume lv_cavity, rv_cavity;
    /// The cells' initial state (single-cell prepacing, paper Sec. 3.3).
    std::optional<ep::Ttp06State> cell_state;
  };

  /// Wall time per part of the model [s], summed over the steps.
  struct TimeSplit
  {
    double electrophysiology = 0, activation = 0, mechanics = 0,
           circulation = 0;
  };

  /**
   * Per step t^n -> t^{n+1} = t^n + Delta t (Delta t = N_sub tau):
   * 1. (EP) N_sub monodomain + TTP06 steps of tau on the fine mesh;
   * 2. (Act) RDQ18-ANN at the mechanics quadrature points, explicit, with
   *    the calcium of the fine mesh evaluated there (PointTransfer) and
   *    SL = SL_0 sqrt(I4f) of d^n; T_a^{n+1};
   * 3. (Circ) RK4 over Delta t with the ventricular pressures p^n (the
   *    Lagrange multipliers of the last step), giving V_LV^{n+1}, V_RV^{n+1};
   * 4. (Mec-Coupl) BDF1 mechanics with V3D_k(d^{n+1}) = V_k^{n+1}, solved
   *    by VolumeConstrainedMechanics for d^{n+1}, p_LV^{n+1}, p_RV^{n+1}.
   * The 0D state is integrated identically on every rank (it is
   * replicated). The paper orders (Circ) after (Mec-Coupl); both read the
   * same data: the circulation step uses the pressures of the previous
   * mechanics solve and its volumes are the targets of the next.
   * 5. (MEF) with coupling/mechano-electric feedback, grad d^{n+1}
   *    recovered on the EP mesh (DeformationRecovery): the next N_sub EP
   *    steps use J F^{-1} D F^{-T} and J M.
   */
  class Electromechanics
  {
  public:
    explicit Electromechanics(const ElectromechanicsSetup         &setup,
                              const circulation::CirculationState &initial);
    ~Electromechanics();

    /**
     * Paper Sec. 2.3: the static inflation of the reference configuration
     * with the residual T_a = 0 to the circulation's V_LV, V_RV (m^3 via
     * mL), in CouplingParameters::inflation_steps volume steps (a failed
     * step is halved, at most 6 times); the pressures found are the initial
     * multipliers.
     * @throws mechanics::NewtonDivergence if a target cannot be reached:
     *   Newton fails after 6 halvings, or a pressure passes 50 mmHg.
     */
    std::vector<ConstrainedStepReport>
    inflate_to_end_diastole();

    /**
     * Writes this rank's part of a checkpoint: t, the 0D state, the EP
     * state (potentials, cells, activation times), the force model's
     * states, the mechanics (d^n, d^{n-1}, pressures, T_a) and the wall time
     * split. Then renews the preconditioners, as load() does, so that the
     * run continuing from here and a run resumed from the file are the
     * same computation (bit for bit on the same number of ranks).
     */
    void
    save(io::BinaryWriter &writer);

    /// Replaces the state by what save() wrote, on the same meshes, scene
    /// and number of ranks (instead of inflate_to_end_diastole()); the
    /// deformation of the EP mesh (MEF) follows from d^n. Collective.
    /// @throws io::ArchiveError for a file that does not fit.
    void
    load(io::BinaryReader &reader);

    /// One step of the SIS scheme.
    /// @throws mechanics::NewtonDivergence (mechanics), std::runtime_error
    ///   (EP diverged) naming the time.
    ConstrainedStepReport
    step();

    double
    time() const
    {
      return time_;
    }
    double
    time_step() const
    {
      return time_step_;
    }
    const circulation::CirculationState &
    circulation_state() const
    {
      return state_;
    }
    /// p_LV, p_RV [mmHg].
    std::array<double, 2>
    pressures_mmHg() const;
    /// The four chamber pressures [mmHg]: the atria of the 0D model, the
    /// ventricles' Lagrange multipliers.
    circulation::ChamberPressures
    chamber_pressures() const;

    /// V3D_LV, V3D_RV [mL].
    std::array<double, 2>
    volumes_mL() const;
    /// 0D compartments with the 3D cavities in place of V_LV, V_RV [mL].
    double
    total_blood_volume() const;
    /// Largest T_a over the mechanics quadrature points [Pa].
    double
    peak_active_tension() const;
    /// Mean calcium over the mechanics quadrature points [uM].
    double
    mean_calcium() const;

    const mechanics::MechanicsSolver &
    mechanics() const
    {
      return *mechanics_;
    }
    const ep::MonodomainSolver &
    electrophysiology() const
    {
      return *ep_;
    }
    const circulation::ClosedLoopCirculation &
    circulation() const
    {
      return *circulation_;
    }
    const TimeSplit &
    time_split() const
    {
      return split_;
    }
    /// Of time_split().electrophysiology: the recovery of grad d on the EP
    /// nodes for the mechano-electric feedback [s], in this process (not
    /// carried across a resume, unlike the split).
    double
    deformation_recovery_time() const
    {
      return deformation_recovery_time_;
    }

  private:
    /// The communicator of the mechanics mesh (every 3D field's).
    MPI_Comm
    communicator() const
    {
      return mechanics_->dof_handler().get_communicator();
    }

    void
    update_activation();
    /// Steps 3-4 of step(), the paper's way: the circulation with p^n
    /// (its time added to the split, @p timer restarted), then the 3D.
    ConstrainedStepReport
    staggered_circulation_and_mechanics(dealii::Timer &timer);
    /// Steps 3-4 without lag: the circulation with p^{n+1} inside the
    /// volume-constrained Newton.
    ConstrainedStepReport
    monolithic_circulation_and_mechanics();
    /// MEF: the EP matrices from the current displacement.
    void
    update_deformation();

    CouplingParameters                                  coupling_;
    double                                              time_step_, time_ = 0;
    double                                              reference_sl_;
    std::unique_ptr<mechanics::MechanicsSolver>         mechanics_;
    std::unique_ptr<ep::MonodomainSolver>               ep_;
    std::unique_ptr<activation::ActiveForceModel>       force_;
    std::unique_ptr<PointTransfer>                      calcium_transfer_;
    std::unique_ptr<VolumeConstrainedMechanics>         constrained_;
    std::unique_ptr<DeformationRecovery>                deformation_;
    circulation::PrescribedPressureVentricle            lv_, rv_;
    std::unique_ptr<circulation::ClosedLoopCirculation> circulation_;
    circulation::CirculationState                       state_;
    std::vector<double>                                 calcium_, sl_;
    TimeSplit                                           split_;
    double deformation_recovery_time_ = 0;
  };
} // namespace solver::coupling
