// The monodomain equation with the TTP06 cell (paper Sec. 2.2.1, eq. (EP1),
// Sec. 3.1): Q1 on a distributed hexahedral mesh, IMEX BDF2, CG with Jacobi
// or AMG (Trilinos), MPI-parallel. Needs the fiber field of solver/fibers.
#pragma once

#include "solver/ep/diffusion_assembler.h"
#include "solver/ep/fast_layer.h"
#include "solver/ep/monodomain_parameters.h"
#include "solver/fibers/fiber_field.h"

#include "solver/numerics/ghost_import.h"
#include "solver/numerics/preconditioner_reuse.h"

#include <deal.II/base/function.h>
#include <deal.II/base/tensor.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace solver::io
{
  class BinaryReader;
  class BinaryWriter;
} // namespace solver::io

namespace solver::ep
{
  class Ttp06Kernel;
  struct Ttp06State;

  /**
   * Solves the monodomain equation on the reference configuration
   * \f$\Omega_0\f$ (paper eq. (EP1); Regazzoni et al. 2022, J Comput Phys)
   * \f[ J\chi\Big(C_m\frac{\partial u}{\partial t}+I_{ion}(u,\mathbf w)\Big)
   *     -\nabla\cdot\big(J\mathbf F^{-1}\mathbf D\mathbf F^{-T}\nabla u\big)
   *     = J I_{app}, \qquad
   *     \mathbf D=\sum_{k=\ell,t,n}\sigma_k(\phi_{fast})
   *     \frac{\mathbf F\mathbf a_k\otimes\mathbf F\mathbf a_k}
   *          {\|\mathbf F\mathbf a_k\|^2}, \f]
   * \f$\mathbf a_k=\mathbf f_0,\mathbf s_0,\mathbf n_0\f$, with
   * \f$\sigma_k=\sigma_{k,fast}\f$ where \f$\phi_{fast}\le\epsilon\f$ and
   * \f$\sigma_{k,myo}\f$ elsewhere (the layer averaged over the cells that
   * hold it, FastLayer), homogeneous Neumann conditions (eq.
   * (EP3)), and the TTP06 cell (eq. (EP2)) at every node.
   *
   * Scheme (paper Sec. 3.1, \f$(\mathscr E_{IMEX})\f$): BDF2 (BDF1 for the
   * first step), diffusion implicit, ionic and applied currents explicit.
   * With \f$u^*=2u^n-u^{n-1}\f$ (BDF1: \f$u^n\f$),
   * 1. the cells advance \f$\mathbf w^n\to\mathbf w^{n+1}\f$ with \f$u^*\f$
   *    and give \f$I^*_{ion}=I_{ion}(u^*,\mathbf w^{n+1})\f$ at the nodes;
   * 2. \f$\big(\tfrac{\alpha}{\tau}M_J+K\big)u^{n+1}=M_J\big(\tfrac{1}{\tau}
   *    u^{hist}-I^*_{ion}/C_m+I_{app}(t^{n+1})/(\chi C_m)\big)\f$,
   *    \f$\alpha=3/2\f$, \f$u^{hist}=2u^n-\tfrac12u^{n-1}\f$ (BDF1:
   *    \f$\alpha=1\f$, \f$u^{hist}=u^n\f$),
   * where \f$M_J=\int J\varphi_i\varphi_j\f$ is the consistent mass and
   * \f$K=\int\nabla\varphi_i\cdot J\mathbf F^{-1}\mathbf D\mathbf F^{-T}
   * \nabla\varphi_j/(\chi C_m)\f$.
   *
   * Ionic current interpolation at nodes: one TTP06 cell per locally owned
   * dof; the nodal currents are interpolated by the Q1 basis and integrated
   * with the consistent mass (the same M_J as the time derivative). The
   * matrix and its preconditioner (parameters.preconditioner: Jacobi,
   * renewed with the matrix, or AMG) are built once (once more after the
   * single BDF1 start step, and again after set_deformation(); the assembly
   * is DiffusionAssembler's).
   *
   * Units: mesh coordinates in metres (the project's convention), time in
   * ms, potential in mV, I_ion in pA/pF (= uA/uF = mV/ms), parameters in the
   * paper's units (mS/cm, 1/cm, uF/cm^2, uA/cm^3; stimulus geometry in mm).
   * Internally the equation is divided by \f$\chi C_m\f$, so that every term
   * is in mV/ms and \f$\mathbf D/(\chi C_m)\f$ is in m^2/ms.
   */
  class MonodomainSolver
  {
  public:
    using Vector = dealii::TrilinosWrappers::MPI::Vector;

    /**
     * Sets up dofs, stimuli (parameters.protocol), the matrices and the
     * cells (rest state: the TTP06 standard epicardial initial state; with
     * ionic model none, u = 0).
     *
     * @param[in] parameters copied.
     * @param[in] fibers f0, s0, n0 and phi_fast on a scalar Q1 DoFHandler;
     *   not owned, must outlive this object. Its DoFHandler is the solver's.
     * @throws core::InputError naming a stimulus entry when no mesh node
     *   lies inside the stimulus, or "electrophysiology/protocol" when the
     *   mesh lacks the endocardia the paper's protocol needs.
     */
    MonodomainSolver(const MonodomainParameters &parameters,
                     const fibers::FiberField   &fibers);

    ~MonodomainSolver();

    MonodomainSolver(const MonodomainSolver &) = delete;
    MonodomainSolver &
    operator=(const MonodomainSolver &) = delete;

    /// Sets u^n = u^{n-1} to @p potential [mV] (argument in m) and restarts
    /// the BDF history (the next step is BDF1). Leaves the cells as they are.
    void
    set_potential(const dealii::Function<3> &potential);

    /// Sets every cell and u^n = u^{n-1} to @p state (e.g. the limit cycle
    /// of Ttp06Initializer) and restarts the BDF history. Needs ionic model
    /// ttp06.
    void
    set_cell_state(const Ttp06State &state);

    /**
     * Uses F = I + @p G for the diffusion and mass terms from the next step
     * on (reassembly in place; the AMG is kept while CG converges about as
     * fast as with a fresh one). All null means F = I.
     * @param[in] G pointers copied; the vectors must outlive their use.
     */
    void
    set_deformation(const DisplacementGradient &G);

    /// Advances one step, t^n -> t^{n+1} = t^n + tau.
    void
    step();

    /// t^n [ms].
    double
    time() const
    {
      return time_;
    }

    /// tau [ms].
    double
    time_step() const
    {
      return parameters_.time_step;
    }

    unsigned
    n_steps() const
    {
      return n_steps_;
    }

    /// Whether t^n is a multiple of the output interval (t = 0 included).
    bool
    is_output_time() const;

    /// CG iterations of the last step.
    unsigned
    last_n_iterations() const
    {
      return last_n_iterations_;
    }

    /// Mean CG iterations per step so far (0 before the first step).
    double
    average_n_iterations() const;

    /// The stimuli in use (placed ones for the paper's protocol).
    const std::vector<Stimulus> &
    stimuli() const
    {
      return stimuli_;
    }

    const dealii::DoFHandler<3> &
    dof_handler() const
    {
      return *dof_handler_;
    }

    /// K + (alpha/tau) M_J of the last step (the pattern for benchmarks).
    const dealii::TrilinosWrappers::SparseMatrix &
    system_matrix() const
    {
      return system_matrix_;
    }

    /// The fast endocardial layer the conductivities use.
    const FastLayer &
    fast_layer() const
    {
      return fast_layer_;
    }

    /// u^n [mV], ghosted. Collective (imports the ghosts).
    const Vector &
    potential() const;

    /// Ca_i^n [mM] of the cells, ghosted (zero with ionic model none).
    /// Collective.
    const Vector &
    calcium() const;

    /// Activation time [ms] (first upward crossing of the threshold,
    /// linearly interpolated in time), -1 where not reached yet; ghosted.
    /// Collective.
    const Vector &
    activation_time() const;

    /// Number of nodes not activated yet, summed over ranks. Collective.
    dealii::types::global_dof_index
    n_inactive_nodes() const;

    /// Writes the state of a checkpoint: u^n, u^{n-1}, the activation times,
    /// every cell's TTP06 state, the step counters. Per rank (owned dofs).
    void
    save(io::BinaryWriter &writer) const;

    /// Reads what save() wrote on the same mesh and number of ranks, and
    /// renews the preconditioner. The deformation (MEF) is not part of the
    /// state: set it again with set_deformation(). Collective.
    void
    load(io::BinaryReader &reader);

    /// The next step sets up a new AMG (Jacobi is renewed with every
    /// assembly anyway). A checkpoint calls it, so that a
    /// resumed run and the uninterrupted one use the same preconditioners.
    void
    renew_preconditioner()
    {
      rebuild_preconditioner_ = true;
    }

    /// Writes u [mV], Ca_i [mM] and the activation time [ms] to @p path
    /// (one .vtu written by all ranks, each node once per rank:
    /// io::write_nodal_vtu). Collective.
    void
    write_vtu(const std::string &path) const;

  private:
    /// M_J and the system matrix K + (alpha/tau) M_J.
    void
    assemble_matrices(double alpha);

    /// Jacobi: renewed after every assembly. AMG: a new one when alpha
    /// changed or renew_preconditioner() asked.
    void
    update_preconditioner(double alpha);

    void
    update_activation_times(const Vector &old_potential);

    MonodomainParameters                         parameters_;
    const fibers::FiberField                    &fibers_;
    FastLayer                                    fast_layer_;
    std::shared_ptr<const dealii::DoFHandler<3>> dof_handler_;
    MPI_Comm                                     communicator_;
    dealii::IndexSet                             locally_owned_;
    dealii::IndexSet                             locally_relevant_;

    std::vector<Stimulus> stimuli_;
    /// Per stimulus, the local indices (into the owned range) of its nodes.
    std::vector<std::vector<unsigned>> stimulus_nodes_;

    DisplacementGradient                   deformation_{};
    std::unique_ptr<DiffusionAssembler>    assembler_;
    dealii::TrilinosWrappers::SparseMatrix mass_matrix_; ///< M_J
    /// K + (alpha/tau) M_J, assembled together with M_J.
    dealii::TrilinosWrappers::SparseMatrix       system_matrix_;
    dealii::TrilinosWrappers::PreconditionAMG    preconditioner_;
    dealii::TrilinosWrappers::PreconditionJacobi jacobi_;
    bool   jacobi_stale_ = true; ///< system_matrix_ changed since jacobi_
    double system_alpha_;        ///< alpha of system_matrix_, 0: not built
    /// A later deformation keeps the AMG while CG needs at most 1.5 times
    /// (plus 2) its iterations right after the set-up.
    numerics::PreconditionerReuse cg_reuse_{1.5, 2};
    double preconditioner_alpha_   = 0; ///< alpha the AMG was built for
    bool   rebuild_preconditioner_ = true;
    bool   matrices_assembled_;

    std::unique_ptr<Ttp06Kernel> cells_;

    Vector              potential_;          ///< u^n, owned
    Vector              previous_potential_; ///< u^{n-1}, owned
    Vector              activation_owned_;
    Vector              rhs_;
    Vector              work_;
    std::vector<double> extrapolated_; ///< u^* at the owned nodes
    std::vector<double> ionic_current_;
    bool                history_valid_; ///< u^{n-1} may be used (BDF2)

    mutable Vector potential_ghosted_;
    mutable Vector calcium_owned_;
    mutable Vector calcium_ghosted_;
    mutable Vector activation_ghosted_;
    /// The owned -> ghosted copies of the three above (one Epetra_Import).
    std::unique_ptr<numerics::GhostImport> to_ghosts_;

    double             time_;
    unsigned           n_steps_;
    unsigned           last_n_iterations_;
    unsigned long long total_n_iterations_;
  };

  /**
   * Places the paper's five stimuli (Sec. 3, FiveSiteProtocol) on a
   * biventricular mesh with the boundary ids of geometry/boundary_ids.h.
   * Frame: the LV axis is the vertical line through the centroid of the
   * LV endocardial nodes; heights run from the LV endocardium's highest node
   * (base, h = 0) to its lowest (apex, h = 1); azimuths are measured about
   * the axis from +x (towards the RV) to +y (anterior). Each site is the
   * node of the named surface nearest to the horizontal half-line leaving
   * the axis at height h and azimuth a:
   * - LV anterior para-septal wall: LV endocardium, a = 45 deg, h = 0.3;
   * - LV septal surface: LV endocardium, a = 0, h = 0.5;
   * - LV postero-basal area (its bottom): LV endocardium, a = -90 deg,
   *   h = 1/3;
   * - RV septum: RV septal endocardium, a = 0, h = 0.5;
   * - RV free wall: RV free-wall endocardium, a = 0, h = 0.5.
   * Collective.
   *
   * @throws core::InputError naming "electrophysiology/protocol" when the
   *   mesh has no LV or RV endocardial faces.
   */
  std::vector<Stimulus>
  place_five_site_protocol(const dealii::DoFHandler<3> &dof_handler,
                           const FiveSiteProtocol      &protocol);

  /**
   * A fiber field with the same directions everywhere (f0, s0, n0
   * orthonormal), phi_fast = 1 (no fast layer), phi = psi = xi_hat = 0: for
   * slabs and verification. The DoFHandler (scalar Q1) is owned by the field.
   */
  fibers::FiberField
  make_uniform_fiber_field(
    const dealii::parallel::distributed::Triangulation<3> &triangulation,
    const dealii::Tensor<1, 3>                            &f0,
    const dealii::Tensor<1, 3>                            &s0,
    const dealii::Tensor<1, 3>                            &n0);
} // namespace solver::ep
