// Assembly, IMEX BDF2 stepping, activation times and output of the
// monodomain solver; placement of the paper's five-site pacing protocol.
#include "solver/ep/monodomain_solver.h"

#include "solver/numerics/amg.h"

#include "solver/core/input_error.h"
#include "solver/core/memory.h"
#include "solver/core/units.h"
#include "solver/ep/ttp06_kernel.h"
#include "solver/geometry/boundary_ids.h"
#include "solver/io/nodal_vtu.h"
#include "solver/io/vector_archive.h"

#include <deal.II/base/mpi.h>
#include <deal.II/base/numbers.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/numerics/vector_tools.h>

#include <cmath>
#include <limits>
#include <set>

namespace solver::ep
{
  using dealii::types::global_dof_index;

  namespace
  {
    /**
     * sigma / (chi C_m) in m^2/ms for sigma [mS/cm], chi [1/cm] and
     * C_m [uF/cm^2]: sigma 1e-1 S/m, chi 1e2 1/m, C_m 1e-2 F/m^2 give
     * m^2/s, and 1e-3 s/ms.
     */
    constexpr double diffusivity_factor = 1e-1 / (1e2 * 1e-2) * 1e-3;

    /**
     * I_app / (chi C_m) in mV/ms for I_app [uA/cm^3], chi [1/cm] and
     * C_m [uF/cm^2]: uA/cm^3 = A/m^3 over (1e2 1/m)(1e-2 F/m^2) gives V/s,
     * which is mV/ms.
     */
    constexpr double applied_current_factor = 1.0 / (1e2 * 1e-2);

    /// Distance from @p point to the half-line from @p origin along the
    /// unit vector @p direction.
    double
    distance_to_ray(const dealii::Point<3>     &point,
                    const dealii::Point<3>     &origin,
                    const dealii::Tensor<1, 3> &direction)
    {
      const dealii::Tensor<1, 3> offset = point - origin;
      const double               along  = std::max(0.0, offset * direction);
      return (offset - along * direction).norm();
    }

    /// Vertices of boundary faces with one of @p ids whose dof this rank
    /// owns (so each vertex is counted on exactly one rank), in metres.
    std::vector<dealii::Point<3>>
    owned_boundary_vertices(const dealii::DoFHandler<3>                &dofs,
                            const std::set<dealii::types::boundary_id> &ids)
    {
      const dealii::IndexSet       &owned = dofs.locally_owned_dofs();
      std::set<global_dof_index>    seen;
      std::vector<dealii::Point<3>> vertices;
      for (const auto &cell : dofs.active_cell_iterators())
        if (!cell->is_artificial())
          for (const auto &face : cell->face_iterators())
            if (face->at_boundary() && ids.count(face->boundary_id()) > 0)
              for (const unsigned v : face->vertex_indices())
                {
                  const global_dof_index dof = face->vertex_dof_index(v, 0);
                  if (owned.is_element(dof) && seen.insert(dof).second)
                    vertices.push_back(face->vertex(v));
                }
      return vertices;
    }

    /// The point of @p candidates (distributed over the ranks) nearest to
    /// the half-line; the same on every rank. Collective.
    dealii::Point<3>
    nearest_to_ray(const std::vector<dealii::Point<3>> &candidates,
                   const dealii::Point<3>              &origin,
                   const dealii::Tensor<1, 3>          &direction,
                   const MPI_Comm                       communicator)
    {
      struct
      {
        double distance;
        int    rank;
      } local{std::numeric_limits<double>::max(),
              static_cast<int>(
                dealii::Utilities::MPI::this_mpi_process(communicator))},
        global{};
      dealii::Point<3> best;
      for (const dealii::Point<3> &point : candidates)
        {
          const double distance = distance_to_ray(point, origin, direction);
          if (distance < local.distance)
            {
              local.distance = distance;
              best           = point;
            }
        }
      MPI_Allreduce(
        &local, &global, 1, MPI_DOUBLE_INT, MPI_MINLOC, communicator);
      std::array<double, 3> coordinates{{best[0], best[1], best[2]}};
      MPI_Bcast(coordinates.data(), 3, MPI_DOUBLE, global.rank, communicator);
      return dealii::Point<3>(coordinates[0], coordinates[1], coordinates[2]);
    }
  } // namespace

  std::vector<Stimulus>
  place_five_site_protocol(const dealii::DoFHandler<3> &dof_handler,
                           const FiveSiteProtocol      &protocol)
  {
    namespace id                     = geometry::boundary_id;
    const MPI_Comm    communicator   = dof_handler.get_communicator();
    const std::string protocol_entry = "electrophysiology/protocol";

    const std::vector<dealii::Point<3>> lv =
      owned_boundary_vertices(dof_handler, {id::lv_endocardium});
    const std::vector<dealii::Point<3>> rv_septum =
      owned_boundary_vertices(dof_handler, {id::rv_endocardium_septum});
    const std::vector<dealii::Point<3>> rv_free_wall =
      owned_boundary_vertices(dof_handler, {id::rv_endocardium_free_wall});
    const auto global_size = [&](const std::vector<dealii::Point<3>> &nodes) {
      return dealii::Utilities::MPI::sum(nodes.size(), communicator);
    };
    if (global_size(lv) == 0 || global_size(rv_free_wall) == 0)
      throw core::InputError(protocol_entry,
                             "'paper five-site' needs a biventricular mesh "
                             "with LV and RV endocardial faces (boundary ids "
                             "1 and 2); use protocol = spheres");
    if (global_size(rv_septum) == 0)
      throw core::InputError(protocol_entry,
                             "'paper five-site' needs the RV septal "
                             "endocardium (boundary id 3, geometry/rv septum "
                             "group)");

    // The LV frame: axis through the centroid of the LV endocardium, heights
    // from its highest node (base) to its lowest (apex).
    double x_sum = 0, y_sum = 0;
    double z_top    = -std::numeric_limits<double>::max();
    double z_bottom = std::numeric_limits<double>::max();
    for (const dealii::Point<3> &point : lv)
      {
        x_sum += point[0];
        y_sum += point[1];
        z_top    = std::max(z_top, point[2]);
        z_bottom = std::min(z_bottom, point[2]);
      }
    const double n_lv = global_size(lv);
    const double axis_x =
      dealii::Utilities::MPI::sum(x_sum, communicator) / n_lv;
    const double axis_y =
      dealii::Utilities::MPI::sum(y_sum, communicator) / n_lv;
    z_top    = dealii::Utilities::MPI::max(z_top, communicator);
    z_bottom = dealii::Utilities::MPI::min(z_bottom, communicator);

    struct Site
    {
      const std::vector<dealii::Point<3>> *surface;
      double                               azimuth; ///< [deg]
      double                               height;  ///< 0 base, 1 apex
      double                               onset;   ///< [ms]
    };
    const std::array<Site, 5> sites{{
      {&lv, 45, 0.3, protocol.lv_onsets[0]},     // anterior para-septal
      {&lv, 0, 0.5, protocol.lv_onsets[1]},      // left septal surface
      {&lv, -90, 1. / 3, protocol.lv_onsets[2]}, // postero-basal
      {&rv_septum, 0, 0.5, protocol.rv_onsets[0]},
      {&rv_free_wall, 0, 0.5, protocol.rv_onsets[1]},
    }};

    std::vector<Stimulus> stimuli;
    for (const Site &site : sites)
      {
        const double           angle = site.azimuth * dealii::numbers::PI / 180;
        const dealii::Point<3> origin(axis_x,
                                      axis_y,
                                      z_top - site.height * (z_top - z_bottom));
        dealii::Tensor<1, 3>   direction;
        direction[0] = std::cos(angle);
        direction[1] = std::sin(angle);
        const dealii::Point<3> centre =
          nearest_to_ray(*site.surface, origin, direction, communicator);

        Stimulus stimulus;
        stimulus.shape        = Stimulus::Shape::sphere;
        stimulus.centre       = centre * core::millimetre_per_metre;
        stimulus.radius       = protocol.radius;
        stimulus.lower_corner = stimulus.centre;
        stimulus.upper_corner = stimulus.centre;
        stimulus.amplitude    = protocol.amplitude;
        stimulus.onset        = site.onset;
        stimulus.duration     = protocol.duration;
        stimulus.entry        = "electrophysiology/paper five-site";
        stimuli.push_back(stimulus);
      }
    return stimuli;
  }

  fibers::FiberField
  make_uniform_fiber_field(
    const dealii::parallel::distributed::Triangulation<3> &triangulation,
    const dealii::Tensor<1, 3>                            &f0,
    const dealii::Tensor<1, 3>                            &s0,
    const dealii::Tensor<1, 3>                            &n0)
  {
    auto dof_handler = std::make_shared<dealii::DoFHandler<3>>(triangulation);
    dof_handler->distribute_dofs(dealii::FE_Q<3>(1));
    const dealii::IndexSet owned = dof_handler->locally_owned_dofs();
    dealii::IndexSet       relevant;
    dealii::DoFTools::extract_locally_relevant_dofs(*dof_handler, relevant);
    const MPI_Comm communicator = triangulation.get_communicator();

    const fibers::FiberField::Vector layout(owned, relevant, communicator);
    const auto                       constant = [&](const double value) {
      fibers::FiberField::Vector owned_vector(owned, communicator);
      owned_vector = value;
      fibers::FiberField::Vector ghosted;
      ghosted.reinit(layout); // one Epetra map for all
      ghosted = owned_vector;
      return ghosted;
    };
    fibers::FiberField field;
    field.dof_handler = dof_handler;
    for (unsigned d = 0; d < 3; ++d)
      {
        field.f0[d]         = constant(f0[d]);
        field.s0[d]         = constant(s0[d]);
        field.n0[d]         = constant(n0[d]);
        field.transmural[d] = constant(s0[d]);
      }
    field.phi      = constant(0);
    field.psi      = constant(0);
    field.xi_hat   = constant(0);
    field.phi_fast = constant(1);
    return field;
  }

  MonodomainSolver::MonodomainSolver(const MonodomainParameters &parameters,
                                     const fibers::FiberField   &fibers)
      : parameters_(parameters)
      , fibers_(fibers)
      , fast_layer_(fibers, parameters.fast_layer_threshold)
      , dof_handler_(fibers.dof_handler)
      , communicator_(fibers.dof_handler->get_communicator())
      , locally_owned_(fibers.dof_handler->locally_owned_dofs())
      , system_alpha_(0)
      , matrices_assembled_(false)
      , history_valid_(false)
      , time_(0)
      , n_steps_(0)
      , last_n_iterations_(0)
      , total_n_iterations_(0)
  {
    AssertThrow(dof_handler_->get_fe().n_components() == 1 &&
                  dof_handler_->get_fe().n_dofs_per_vertex() == 1 &&
                  dof_handler_->get_fe().n_dofs_per_cell() == 8,
                dealii::ExcMessage("the monodomain solver needs the fiber "
                                   "field on scalar Q1 dofs"));
    dealii::DoFTools::extract_locally_relevant_dofs(*dof_handler_,
                                                    locally_relevant_);
    {
      dealii::AffineConstraints<double> hanging(locally_relevant_);
      dealii::DoFTools::make_hanging_node_constraints(*dof_handler_, hanging);
      AssertThrow(dealii::Utilities::MPI::sum(hanging.n_constraints(),
                                              communicator_) == 0,
                  dealii::ExcMessage("the monodomain solver needs a mesh "
                                     "without hanging nodes"));
    }

    // Node coordinates of the owned dofs, in the order of the local range.
    const unsigned                n_owned = locally_owned_.n_elements();
    std::vector<dealii::Point<3>> nodes(n_owned);
    for (const auto &cell : dof_handler_->active_cell_iterators())
      if (cell->is_locally_owned())
        for (const unsigned v : cell->vertex_indices())
          {
            const global_dof_index dof = cell->vertex_dof_index(v, 0);
            if (locally_owned_.is_element(dof))
              nodes[locally_owned_.index_within_set(dof)] = cell->vertex(v);
          }

    stimuli_ =
      parameters_.protocol == MonodomainParameters::Protocol::spheres
        ? parameters_.stimuli
        : place_five_site_protocol(*dof_handler_, parameters_.five_site);
    for (const Stimulus &stimulus : stimuli_)
      {
        std::vector<unsigned> inside;
        for (unsigned i = 0; i < n_owned; ++i)
          if (stimulus.contains(nodes[i] * core::millimetre_per_metre))
            inside.push_back(i);
        if (dealii::Utilities::MPI::sum(inside.size(), communicator_) == 0)
          throw core::InputError(
            stimulus.entry + (stimulus.shape == Stimulus::Shape::sphere
                                ? "/centre"
                                : "/lower corner"),
            stimulus.shape == Stimulus::Shape::sphere
              ? "no mesh node lies within the radius of the centre: the "
                "stimulus is outside the domain (coordinates in mm)"
              : "no mesh node lies inside the box: the stimulus is outside "
                "the domain (coordinates in mm)");
        stimulus_nodes_.push_back(std::move(inside));
      }

    potential_.reinit(locally_owned_, communicator_);
    previous_potential_.reinit(locally_owned_, communicator_);
    activation_owned_.reinit(locally_owned_, communicator_);
    rhs_.reinit(locally_owned_, communicator_);
    work_.reinit(locally_owned_, communicator_);
    AssertThrow(static_cast<unsigned>(
                  fibers.f0[0].trilinos_vector().Map().NumMyElements()) ==
                  locally_relevant_.n_elements(),
                dealii::ExcMessage("the fiber field must be ghosted on the "
                                   "locally relevant dofs of its DoFHandler"));
    // The fibers' layout, whose Epetra map the ghosted vectors share (one
    // of its own costs 30-70 bytes per relevant dof).
    potential_ghosted_.reinit(fibers.f0[0]);
    calcium_ghosted_.reinit(fibers.f0[0]);
    activation_ghosted_.reinit(fibers.f0[0]);
    calcium_owned_.reinit(locally_owned_, communicator_);
    to_ghosts_ =
      std::make_unique<numerics::GhostImport>(potential_, potential_ghosted_);
    extrapolated_.assign(n_owned, 0.0);
    ionic_current_.assign(n_owned, 0.0);

    if (parameters_.ionic_model == MonodomainParameters::IonicModel::ttp06)
      {
        cells_     = std::make_unique<Ttp06Kernel>(n_owned);
        potential_ = Ttp06State::initial()[Ttp06State::V];
      }
    previous_potential_ = potential_;
    activation_owned_   = -1;
    core::log_memory("  monodomain vectors and cell states", communicator_);

    assemble_matrices(1.0);
  }

  MonodomainSolver::~MonodomainSolver() = default;

  void
  MonodomainSolver::set_potential(const dealii::Function<3> &potential)
  {
    dealii::VectorTools::interpolate(*dof_handler_, potential, potential_);
    previous_potential_ = potential_;
    history_valid_      = false;
  }

  void
  MonodomainSolver::set_cell_state(const Ttp06State &state)
  {
    AssertThrow(cells_,
                dealii::ExcMessage("set_cell_state() needs ionic model ttp06"));
    cells_->set_all(state);
    potential_          = state[Ttp06State::V];
    previous_potential_ = potential_;
    history_valid_      = false;
  }

  void
  MonodomainSolver::set_deformation(const DisplacementGradient &G)
  {
    deformation_        = G;
    matrices_assembled_ = false;
  }

  void
  MonodomainSolver::assemble_matrices(const double alpha)
  {
    if (!assembler_)
      {
        dealii::DynamicSparsityPattern pattern(locally_relevant_);
        dealii::DoFTools::make_sparsity_pattern(*dof_handler_, pattern);
        dealii::SparsityTools::distribute_sparsity_pattern(pattern,
                                                           locally_owned_,
                                                           communicator_,
                                                           locally_relevant_);
        mass_matrix_.reinit(locally_owned_,
                            locally_owned_,
                            pattern,
                            communicator_);
        system_matrix_.reinit(mass_matrix_);
        // sigma / (chi C_m) in m^2/ms (see the class documentation).
        const double scale =
          diffusivity_factor /
          (parameters_.surface_to_volume * parameters_.membrane_capacitance);
        const auto scaled = [scale](const Conductivities &sigma) {
          return std::array<double, 3>{{scale * sigma.longitudinal,
                                        scale * sigma.transversal,
                                        scale * sigma.normal}};
        };
        assembler_ =
          std::make_unique<DiffusionAssembler>(*dof_handler_,
                                               fibers_,
                                               fast_layer_,
                                               scaled(parameters_.myocardium),
                                               scaled(parameters_.fast_layer),
                                               mass_matrix_);
      }
    assembler_->assemble(deformation_,
                         alpha / parameters_.time_step,
                         mass_matrix_,
                         system_matrix_);
    matrices_assembled_ = true;
    system_alpha_       = alpha;
    jacobi_stale_       = true;
  }

  void
  MonodomainSolver::update_preconditioner(const double alpha)
  {
    if (parameters_.preconditioner ==
        MonodomainParameters::Preconditioner::jacobi)
      {
        if (jacobi_stale_)
          jacobi_.initialize(system_matrix_);
        jacobi_stale_ = false;
        return;
      }
    if (alpha != preconditioner_alpha_ || rebuild_preconditioner_)
      {
        preconditioner_.initialize(system_matrix_,
                                   numerics::elliptic_amg_data(1, false));
        preconditioner_alpha_   = alpha;
        rebuild_preconditioner_ = false;
        cg_reuse_.forget();
      }
  }

  void
  MonodomainSolver::step()
  {
    const double   tau       = parameters_.time_step;
    const bool     bdf2      = history_valid_;
    const double   alpha     = bdf2 ? 1.5 : 1.0;
    const unsigned n_owned   = locally_owned_.n_elements();
    const double  *u_n       = potential_.begin();
    const double  *u_n_1     = previous_potential_.begin();
    const double   next_time = (n_steps_ + 1) * tau;

    // 1. Cells: w^{n+1} and I_ion(u*, w^{n+1}) at the nodes.
    for (unsigned i = 0; i < n_owned; ++i)
      extrapolated_[i] = bdf2 ? 2 * u_n[i] - u_n_1[i] : u_n[i];
    if (cells_)
      cells_->advance(extrapolated_.data(), tau, ionic_current_.data());

    // 2. Explicit terms at the nodes, integrated with the consistent mass.
    double *load = work_.begin();
    for (unsigned i = 0; i < n_owned; ++i)
      load[i] =
        (bdf2 ? 2 * u_n[i] - 0.5 * u_n_1[i] : u_n[i]) / tau - ionic_current_[i];
    const double to_per_capacitance =
      applied_current_factor /
      (parameters_.surface_to_volume * parameters_.membrane_capacitance);
    for (unsigned s = 0; s < stimuli_.size(); ++s)
      if (stimuli_[s].is_active(next_time, parameters_.pacing_period))
        for (const unsigned i : stimulus_nodes_[s])
          load[i] += stimuli_[s].amplitude * to_per_capacitance;
    if (!matrices_assembled_ || system_alpha_ != alpha)
      assemble_matrices(alpha);
    mass_matrix_.vmult(rhs_, work_);

    // 3. Implicit diffusion (the AMG refers to system_matrix_, rebuilt in
    // place).
    update_preconditioner(alpha);
    double *guess = work_.begin();
    for (unsigned i = 0; i < n_owned; ++i)
      guess[i] = extrapolated_[i];
    const double rhs_norm = rhs_.l2_norm();
    if (rhs_norm == 0)
      work_ = 0;
    dealii::SolverControl    control(parameters_.max_iterations,
                                  parameters_.solver_tolerance * rhs_norm);
    dealii::SolverCG<Vector> cg(control);
    if (parameters_.preconditioner ==
        MonodomainParameters::Preconditioner::jacobi)
      cg.solve(system_matrix_, work_, rhs_, jacobi_);
    else
      cg.solve(system_matrix_, work_, rhs_, preconditioner_);

    previous_potential_.swap(potential_);
    potential_.swap(work_);
    update_activation_times(previous_potential_);

    last_n_iterations_ = control.last_step();
    // The first solve after a set-up (or after one of no iterations) is the
    // fresh count.
    cg_reuse_.count(last_n_iterations_, cg_reuse_.fresh_iterations() == 0);
    if (cg_reuse_.worn_out())
      rebuild_preconditioner_ = true;
    total_n_iterations_ += last_n_iterations_;
    ++n_steps_;
    time_          = next_time;
    history_valid_ = true;
  }

  void
  MonodomainSolver::update_activation_times(const Vector &old_potential)
  {
    const double  threshold = parameters_.activation_threshold;
    const double *u_old     = old_potential.begin();
    const double *u_new     = potential_.begin();
    double       *activated = activation_owned_.begin();
    for (unsigned i = 0; i < locally_owned_.n_elements(); ++i)
      if (activated[i] < 0 && u_old[i] < threshold && u_new[i] >= threshold)
        activated[i] = time_ + parameters_.time_step * (threshold - u_old[i]) /
                                 (u_new[i] - u_old[i]);
  }

  bool
  MonodomainSolver::is_output_time() const
  {
    const double intervals = time_ / parameters_.output_interval;
    return std::abs(intervals - std::round(intervals)) *
             parameters_.output_interval <
           1e-6 * parameters_.time_step;
  }

  double
  MonodomainSolver::average_n_iterations() const
  {
    return n_steps_ == 0 ? 0.0
                         : static_cast<double>(total_n_iterations_) / n_steps_;
  }

  const MonodomainSolver::Vector &
  MonodomainSolver::potential() const
  {
    to_ghosts_->copy(potential_, potential_ghosted_);
    return potential_ghosted_;
  }

  const MonodomainSolver::Vector &
  MonodomainSolver::calcium() const
  {
    if (cells_)
      {
        const double *calcium = cells_->Ca_i();
        double       *values  = calcium_owned_.begin();
        for (unsigned i = 0; i < locally_owned_.n_elements(); ++i)
          values[i] = calcium[i];
      }
    to_ghosts_->copy(calcium_owned_, calcium_ghosted_);
    return calcium_ghosted_;
  }

  const MonodomainSolver::Vector &
  MonodomainSolver::activation_time() const
  {
    to_ghosts_->copy(activation_owned_, activation_ghosted_);
    return activation_ghosted_;
  }

  global_dof_index
  MonodomainSolver::n_inactive_nodes() const
  {
    global_dof_index n_inactive = 0;
    const double    *activated  = activation_owned_.begin();
    for (unsigned i = 0; i < locally_owned_.n_elements(); ++i)
      if (activated[i] < 0)
        ++n_inactive;
    return dealii::Utilities::MPI::sum(n_inactive, communicator_);
  }

  void
  MonodomainSolver::write_vtu(const std::string &path) const
  {
    io::write_nodal_vtu(*dof_handler_,
                        {{"transmembrane_potential", &potential()},
                         {"calcium", &calcium()},
                         {"activation_time", &activation_time()}},
                        path);
  }

  void
  MonodomainSolver::save(io::BinaryWriter &writer) const
  {
    writer.put("ep/time_ms", time_);
    writer.put("ep/n_steps", n_steps_);
    writer.put("ep/total_cg_iterations", total_n_iterations_);
    writer.put("ep/bdf2_history", static_cast<unsigned char>(history_valid_));
    io::put_owned(writer, "ep/u_n", potential_);
    io::put_owned(writer, "ep/u_n-1", previous_potential_);
    io::put_owned(writer, "ep/activation_time", activation_owned_);
    std::vector<Ttp06State> cells;
    if (cells_)
      for (std::size_t c = 0; c < cells_->n_cells(); ++c)
        cells.push_back(cells_->state(c));
    writer.put("ep/cells", cells);
  }

  void
  MonodomainSolver::load(io::BinaryReader &reader)
  {
    unsigned char bdf2 = 0;
    reader.get("ep/time_ms", time_);
    reader.get("ep/n_steps", n_steps_);
    reader.get("ep/total_cg_iterations", total_n_iterations_);
    reader.get("ep/bdf2_history", bdf2);
    history_valid_ = bdf2 != 0;
    io::get_owned(reader, "ep/u_n", potential_);
    io::get_owned(reader, "ep/u_n-1", previous_potential_);
    io::get_owned(reader, "ep/activation_time", activation_owned_);
    std::vector<Ttp06State> cells;
    reader.get("ep/cells", cells, cells_ ? cells_->n_cells() : 0);
    for (std::size_t c = 0; c < cells.size(); ++c)
      cells_->set_state(c, cells[c]);
    renew_preconditioner();
  }
} // namespace solver::ep
