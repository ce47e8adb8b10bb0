// The tissue mechanics (paper eq. (8)): set-up, the material frames and
// quadrature data, the linear solves and Newton's method. The assembly, the
// output and the checkpoint are in mechanics_assembly.cc,
// mechanics_output.cc and mechanics_checkpoint.cc.
#include "solver/mechanics/mechanics_solver.h"

#include "solver/fibers/fiber_field.h"
#include "solver/mechanics/cell_kinematics.h"
#include "solver/numerics/amg.h"
#include "solver/numerics/load_continuation.h"
#include "solver/numerics/newton_solver.h"

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/timer.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q_cache.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_solver.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>
#include <deal.II/numerics/vector_tools.h>

#include <Epetra_BlockMap.h>
#include <Epetra_MultiVector.h>
#include <Teuchos_ParameterList.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <sstream>

namespace solver::mechanics
{
  namespace
  {
    using dealii::Point;
    using dealii::Tensor;
    using dealii::types::boundary_id;

    /// The geometry of degree k: MappingQ(1), the paper's meshes, or for
    /// k > 1 a MappingQCache of MappingQ(k) on @p triangulation, whose
    /// support points (each a query of the manifolds) are made once, not at
    /// every FEValues::reinit.
    std::unique_ptr<dealii::MappingQ<3>>
    make_mapping(const unsigned                  degree,
                 const dealii::Triangulation<3> &triangulation)
    {
      if (degree == 1)
        return std::make_unique<dealii::MappingQ<3>>(1);
      auto cache = std::make_unique<dealii::MappingQCache<3>>(degree);
      cache->initialize(dealii::MappingQ<3>(degree), triangulation);
      return cache;
    }

    bool
    contains(const std::vector<boundary_id> &ids, const boundary_id id)
    {
      return std::find(ids.begin(), ids.end(), id) != ids.end();
    }

    /// The tangent K + sum_r c_r left_r right_r^T, applied matrix-free.
    struct TangentOperator
    {
      const dealii::TrilinosWrappers::SparseMatrix             &sparse;
      const std::vector<dealii::TrilinosWrappers::MPI::Vector> &left;
      const std::vector<dealii::TrilinosWrappers::MPI::Vector> &right;
      const std::vector<double>                                &coefficients;

      void
      vmult(dealii::TrilinosWrappers::MPI::Vector       &dst,
            const dealii::TrilinosWrappers::MPI::Vector &src) const
      {
        sparse.vmult(dst, src);
        for (unsigned r = 0; r < left.size(); ++r)
          dst.add(coefficients[r] * (right[r] * src), left[r]);
      }
    };

    /// The sparse LU factors of K as GMRES's preconditioner (exact for K;
    /// GMRES then only resolves the low-rank part, in a few iterations).
    struct DirectPreconditioner
    {
      dealii::TrilinosWrappers::SolverDirect &factors;

      void
      vmult(dealii::TrilinosWrappers::MPI::Vector       &dst,
            const dealii::TrilinosWrappers::MPI::Vector &src) const
      {
        factors.solve(dst, src);
      }
    };

    MaterialFrame
    orthonormal_frame(Tensor<1, 3> f, Tensor<1, 3> s)
    {
      f /= f.norm();
      s -= (s * f) * f;
      s /= s.norm();
      return {f, s, dealii::cross_product_3d(f, s)};
    }

  } // namespace

  MechanicsBoundaries
  MechanicsBoundaries::biventricle()
  {
    return {{}, {0}, {1}, {2, 3}, {4}};
  }

  int
  MechanicsBoundaries::endocardium_of(const boundary_id id) const
  {
    return contains(lv_endocardium, id)   ? 0
           : contains(rv_endocardium, id) ? 1
                                          : -1;
  }

  bool
  MechanicsBoundaries::is_epicardium(const boundary_id id) const
  {
    return contains(epicardium, id);
  }

  bool
  MechanicsBoundaries::is_base(const boundary_id id) const
  {
    return contains(base, id);
  }

  MechanicsSolver::MechanicsSolver(
    const MechanicsParameters                             &parameters,
    const dealii::parallel::distributed::Triangulation<3> &triangulation,
    const MechanicsBoundaries                             &boundaries)
      : parameters_(parameters)
      , triangulation_(triangulation)
      , boundaries_(boundaries)
      , material_(parameters.passive_law,
                  parameters.material,
                  parameters.holzapfel_ogden)
      , active_stress_(parameters.active_stress)
      , viscous_stress_(parameters.viscosity)
      , fe_(dealii::FE_Q<3>(parameters.degree), 3)
      , mapping_(make_mapping(parameters.mapping_degree, triangulation))
      , dof_handler_(triangulation)
  {
    setup_system();
  }

  MechanicsSolver::~MechanicsSolver() = default;

  void
  MechanicsSolver::setup_system()
  {
    const MPI_Comm comm = triangulation_.get_communicator();
    dof_handler_.distribute_dofs(fe_);
    const dealii::IndexSet &owned = dof_handler_.locally_owned_dofs();
    dealii::DoFTools::extract_locally_relevant_dofs(dof_handler_,
                                                    locally_relevant_);

    constraints_.clear();
    constraints_.reinit(locally_relevant_);
    for (const boundary_id id : boundaries_.clamped)
      dealii::VectorTools::interpolate_boundary_values(
        *mapping_,
        dof_handler_,
        id,
        dealii::Functions::ZeroFunction<3>(3),
        constraints_);
    constraints_.close();

    dealii::TrilinosWrappers::SparsityPattern pattern(owned,
                                                      owned,
                                                      locally_relevant_,
                                                      comm);
    dealii::DoFTools::make_sparsity_pattern(
      dof_handler_,
      pattern,
      constraints_,
      false,
      dealii::Utilities::MPI::this_mpi_process(comm));
    pattern.compress();
    tangent_.reinit(pattern);
    scatter_ = std::make_unique<numerics::CellScatter>(dof_handler_,
                                                       constraints_,
                                                       tangent_);

    residual_.reinit(owned, comm);
    displacement_.reinit(owned, locally_relevant_, comm);
    old_displacement_.reinit(owned, locally_relevant_, comm);
    trial_displacement_.reinit(owned, locally_relevant_, comm);
    // Copies of the displacement's layout (the maps share their data, so
    // the assembly's SameAs checks stay cheap).
    velocity_.reinit(displacement_);
    acceleration_.reinit(displacement_);
    if (generalized_alpha())
      for (Vector *v :
           {&evaluation_, &velocity_evaluation_, &acceleration_evaluation_})
        v->reinit(displacement_);

    // The centre of the mesh's bounding box, for the rotation modes.
    Point<3> lower, upper;
    for (unsigned d = 0; d < 3; ++d)
      {
        lower[d] = std::numeric_limits<double>::max();
        upper[d] = -std::numeric_limits<double>::max();
      }
    for (const auto &cell : triangulation_.active_cell_iterators())
      if (cell->is_locally_owned())
        for (const unsigned v : cell->vertex_indices())
          for (unsigned d = 0; d < 3; ++d)
            {
              lower[d] = std::min(lower[d], cell->vertex(v)[d]);
              upper[d] = std::max(upper[d], cell->vertex(v)[d]);
            }
    for (unsigned d = 0; d < 3; ++d)
      rigid_body_centre_[d] =
        0.5 * (dealii::Utilities::MPI::min(lower[d], comm) +
               dealii::Utilities::MPI::max(upper[d], comm));

    const unsigned n_q = dealii::QGauss<3>(parameters_.degree + 1).size();
    cell_offset_.assign(triangulation_.n_active_cells(),
                        dealii::numbers::invalid_unsigned_int);
    unsigned n_points = 0;
    for (const auto &cell : dof_handler_.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          cell_offset_[cell->active_cell_index()] = n_points;
          n_points += n_q;
        }
    frames_.assign(n_points,
                   {Tensor<1, 3>({1, 0, 0}),
                    Tensor<1, 3>({0, 1, 0}),
                    Tensor<1, 3>({0, 0, 1})});
    xi_hat_.assign(n_points, 1.0);
    active_tension_.assign(n_points, 0.0);
  }

  void
  MechanicsSolver::set_material_frames(
    const std::function<MaterialFrame(const Point<3> &)> &frame,
    const std::function<double(const Point<3> &)>        &xi_hat)
  {
    const dealii::QGauss<3> quadrature(parameters_.degree + 1);
    const dealii::QGauss<2> face_quadrature(parameters_.degree + 1);
    dealii::FEValues<3>     fe_values(*mapping_,
                                  fe_,
                                  quadrature,
                                  dealii::update_quadrature_points);
    dealii::FEFaceValues<3> fe_face_values(*mapping_,
                                           fe_,
                                           face_quadrature,
                                           dealii::update_quadrature_points);
    base_weights_.clear();
    for (const auto &cell : dof_handler_.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fe_values.reinit(cell);
          for (unsigned q = 0; q < quadrature.size(); ++q)
            {
              const Point<3> &x = fe_values.quadrature_point(q);
              frames_[quadrature_index(cell, q)] = frame(x);
              xi_hat_[quadrature_index(cell, q)] = xi_hat ? xi_hat(x) : 1.0;
            }
          for (const unsigned f : cell->face_indices())
            if (cell->at_boundary(f) &&
                boundaries_.is_base(cell->face(f)->boundary_id()))
              {
                fe_face_values.reinit(cell, f);
                std::vector<double> &w =
                  base_weights_[cell->active_cell_index() * 6 + f];
                for (unsigned q = 0; q < face_quadrature.size(); ++q)
                  w.push_back(
                    xi_hat ? xi_hat(fe_face_values.quadrature_point(q)) : 1.0);
              }
        }
  }

  void
  MechanicsSolver::set_material_frames(const fibers::FiberField &fibers)
  {
    const dealii::QGauss<3>            quadrature(parameters_.degree + 1);
    const dealii::QGauss<2>            face_quadrature(parameters_.degree + 1);
    const dealii::DoFHandler<3>       &fiber_dofs = *fibers.dof_handler;
    dealii::FEValues<3>                values(*mapping_,
                               fiber_dofs.get_fe(),
                               quadrature,
                               dealii::update_values);
    dealii::FEFaceValues<3>            face_values(*mapping_,
                                        fiber_dofs.get_fe(),
                                        face_quadrature,
                                        dealii::update_values);
    std::array<std::vector<double>, 3> f, s;
    for (auto &v : f)
      v.resize(quadrature.size());
    for (auto &v : s)
      v.resize(quadrature.size());
    std::vector<double> xi(quadrature.size()), xi_face(face_quadrature.size());
    base_weights_.clear();
    for (const auto &cell : dof_handler_.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          const typename dealii::DoFHandler<3>::active_cell_iterator fiber_cell(
            &triangulation_, cell->level(), cell->index(), &fiber_dofs);
          values.reinit(fiber_cell);
          for (unsigned d = 0; d < 3; ++d)
            {
              values.get_function_values(fibers.f0[d], f[d]);
              values.get_function_values(fibers.s0[d], s[d]);
            }
          values.get_function_values(fibers.xi_hat, xi);
          for (unsigned q = 0; q < quadrature.size(); ++q)
            {
              frames_[quadrature_index(cell, q)] =
                orthonormal_frame(Tensor<1, 3>({f[0][q], f[1][q], f[2][q]}),
                                  Tensor<1, 3>({s[0][q], s[1][q], s[2][q]}));
              xi_hat_[quadrature_index(cell, q)] = std::clamp(xi[q], 0.0, 1.0);
            }
          for (const unsigned face : cell->face_indices())
            if (cell->at_boundary(face) &&
                boundaries_.is_base(cell->face(face)->boundary_id()))
              {
                face_values.reinit(fiber_cell, face);
                face_values.get_function_values(fibers.xi_hat, xi_face);
                std::vector<double> &w =
                  base_weights_[cell->active_cell_index() * 6 + face];
                for (const double value : xi_face)
                  w.push_back(std::clamp(value, 0.0, 1.0));
              }
        }
  }

  void
  MechanicsSolver::set_pressures(const double lv_pressure,
                                 const double rv_pressure)
  {
    lv_pressure_ = lv_pressure;
    rv_pressure_ = rv_pressure;
  }

  void
  MechanicsSolver::set_displacement(const Vector &displacement)
  {
    displacement_     = displacement;
    old_displacement_ = displacement;
    velocity_         = 0;
    acceleration_     = 0;
  }

  std::vector<double>
  MechanicsSolver::fiber_stretch() const
  {
    const dealii::QGauss<3> quadrature(parameters_.degree + 1);
    dealii::FEValues<3>     fe_values(*mapping_,
                                  fe_,
                                  quadrature,
                                  dealii::update_gradients);
    std::vector<double>     stretch(n_quadrature_points(), 1.0);
    std::vector<double>     local_u(fe_.n_dofs_per_cell());
    for (const auto &cell : dof_handler_.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fe_values.reinit(cell);
          cell->get_dof_values(displacement_, local_u.begin(), local_u.end());
          for (unsigned q = 0; q < quadrature.size(); ++q)
            {
              const unsigned index = quadrature_index(cell, q);
              stretch[index] =
                (deformation_gradient(fe_values, fe_, local_u, q) *
                 frames_[index].f0)
                  .norm();
            }
        }
    return stretch;
  }

  std::vector<Point<3>>
  MechanicsSolver::quadrature_points() const
  {
    const dealii::QGauss<3> quadrature(parameters_.degree + 1);
    dealii::FEValues<3>     fe_values(*mapping_,
                                  fe_,
                                  quadrature,
                                  dealii::update_quadrature_points);
    std::vector<Point<3>>   points(n_quadrature_points());
    for (const auto &cell : dof_handler_.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fe_values.reinit(cell);
          for (unsigned q = 0; q < quadrature.size(); ++q)
            points[quadrature_index(cell, q)] = fe_values.quadrature_point(q);
        }
    return points;
  }

  void
  MechanicsSolver::set_quasi_static(const bool quasi_static)
  {
    parameters_.quasi_static = quasi_static;
  }

  unsigned
  MechanicsSolver::solve_tangent(const Vector &rhs,
                                 Vector       &increment,
                                 NewtonReport &report,
                                 const bool    from_guess)
  {
    dealii::Timer timer;
    const bool    direct  = parameters_.newton.direct_solver;
    const bool    rebuild = (direct ? !direct_solver_ : !preconditioner_) ||
                         !reuse_preconditioner_ || gmres_reuse_.worn_out();
    if (rebuild && parameters_.newton.direct_solver)
      {
        direct_control_ = std::make_unique<dealii::SolverControl>(1, 0);
        direct_solver_ =
          std::make_unique<dealii::TrilinosWrappers::SolverDirect>(
            *direct_control_,
            dealii::TrilinosWrappers::SolverDirect::AdditionalData(
              false, "Amesos_Mumps"));
        try
          {
            direct_solver_->initialize(tangent_);
          }
        catch (const dealii::ExceptionBase &)
          {
            // MUMPS prints its INFO codes itself; say which step failed.
            direct_solver_.reset();
            report.preconditioner_time += timer.wall_time();
            throw numerics::LinearSolverFailure(
              "the sparse LU (MUMPS) of the tangent failed (" +
              std::to_string(dof_handler_.n_dofs()) + " dofs)");
          }
        report.preconditioner_time += timer.wall_time();
        timer.restart();
      }
    else if (rebuild)
      {
        preconditioner_ =
          std::make_unique<dealii::TrilinosWrappers::PreconditionAMG>();
        numerics::initialize_elasticity_amg(
          *preconditioner_,
          tangent_,
          numerics::elliptic_amg_data(2, parameters_.degree > 1),
          dof_handler_,
          *mapping_,
          rigid_body_centre_,
          rigid_body_modes_);
        report.preconditioner_time += timer.wall_time();
        timer.restart();
      }
    // Later solves reuse it while GMRES needs at most 1.5 times the
    // iterations it needed right after the set-up.
    reuse_preconditioner_ = true;

    if (!from_guess || increment.size() != residual_.size())
      increment.reinit(residual_);
    // A kept preconditioner gets 2x its fresh count (+10) before it is
    // renewed: without this cap a stale LU lets GMRES grind to the full
    // max_linear_iterations before the retry below.
    const unsigned max_iterations =
      rebuild ? parameters_.newton.max_linear_iterations
              : std::min<unsigned>(parameters_.newton.max_linear_iterations,
                                   2 * gmres_reuse_.fresh_iterations() + 10);
    dealii::SolverControl       control(max_iterations,
                                  parameters_.newton.linear_tolerance *
                                    rhs.l2_norm());
    dealii::SolverGMRES<Vector> gmres(
      control, dealii::SolverGMRES<Vector>::AdditionalData(200, true));
    const TangentOperator op{tangent_,
                             low_rank_left_,
                             low_rank_right_,
                             low_rank_coefficients_};
    try
      {
        if (parameters_.newton.direct_solver)
          gmres.solve(op,
                      increment,
                      rhs,
                      DirectPreconditioner{*direct_solver_});
        else
          gmres.solve(op, increment, rhs, *preconditioner_);
      }
    catch (const dealii::SolverControl::NoConvergence &)
      {
        report.linear_solve_time += timer.wall_time();
        if (rebuild)
          throw;
        // A preconditioner kept from an older tangent: once more, fresh.
        reuse_preconditioner_ = false;
        return solve_tangent(rhs, increment, report, from_guess);
      }
    catch (...)
      {
        report.linear_solve_time += timer.wall_time();
        throw;
      }
    report.linear_solve_time += timer.wall_time();
    constraints_.distribute(increment);
    gmres_reuse_.count(control.last_step(), rebuild);
    return control.last_step();
  }

  /// Newton's method on R(d) = 0 at the current loads (paper eq. (8)), from
  /// d^n; the iterate is trial_displacement_.
  class MechanicsSolver::NewtonStep : public numerics::NewtonProblem
  {
  public:
    NewtonStep(MechanicsSolver &solver, const bool dynamic)
        : solver_(solver)
        , dynamic_(dynamic)
        , current_(solver.dof_handler_.locally_owned_dofs(),
                   solver.triangulation_.get_communicator())
        , candidate_(current_)
        , increment_(current_)
    {
      current_                    = solver_.displacement_;
      solver_.trial_displacement_ = current_;
    }

    bool
    linearize(NewtonReport &report) override
    {
      return timed_assemble(true, report);
    }

    unsigned
    solve_for_direction(NewtonReport &report) override
    {
      Vector rhs(solver_.residual_);
      rhs *= -1;
      const unsigned n_linear = solver_.solve_tangent(rhs, increment_, report);
      slope_                  = std::abs(increment_ * solver_.residual_);
      return n_linear;
    }

    bool
    evaluate_trial(const double alpha, NewtonReport &report) override
    {
      candidate_ = current_;
      candidate_.add(alpha, increment_);
      solver_.trial_displacement_ = candidate_;
      return timed_assemble(false, report);
    }

    /// J > 0 everywhere and either the energy slope g(alpha) = delta .
    /// R(d + alpha delta) has dropped to half of g(0) = delta . R(d) (for
    /// hyperelasticity the residual norm is a poor merit function: near
    /// incompressibility a correct Newton step can raise ||R|| several times
    /// over before the quadratic phase), or ||R|| has decreased.
    bool
    sufficient_decrease(const double alpha,
                        const double iterate_norm) const override
    {
      const NewtonParameters &newton = solver_.parameters_.newton;
      const double            norm   = residual_norm();
      return !newton.line_search ||
             std::abs(increment_ * solver_.residual_) <= 0.5 * slope_ ||
             norm < (1 - 1e-4 * alpha) * iterate_norm ||
             norm <= newton.absolute_tolerance;
    }

    void
    accept_trial(double) override
    {
      current_ = candidate_;
    }

    double
    residual_norm() const override
    {
      return solver_.residual_.l2_norm();
    }

    bool
    converged(const NewtonReport &report) override
    {
      const NewtonParameters &newton = solver_.parameters_.newton;
      const double            r      = report.residual_norms.back();
      if (report.iterations == 0)
        return r <= newton.absolute_tolerance;
      const double r0    = report.residual_norms.front();
      const double alpha = report.step_lengths.back();
      // The norms are collectives: every rank computes them (a norm on the
      // printing rank alone desynchronized the ranks' MPI calls).
      const double step_norm    = alpha * increment_.l2_norm();
      const double current_norm = current_.l2_norm();
      // HEARTLOOP_NEWTON_LOG=1 prints every iteration on stderr.
      static const bool verbose =
        std::getenv("HEARTLOOP_NEWTON_LOG") != nullptr;
      if (verbose && dealii::Utilities::MPI::this_mpi_process(
                       solver_.triangulation_.get_communicator()) == 0)
        std::fprintf(stderr,
                     "  newton %u: |R| %.3e (|R|/|R0| %.1e), step %.3g, "
                     "|delta d| %.3e, |d| %.3e, %u GMRES\n",
                     report.iterations,
                     r,
                     r / r0,
                     alpha,
                     step_norm,
                     current_norm,
                     report.linear_iterations.back());
      return r <= newton.absolute_tolerance ||
             r <= newton.residual_tolerance * r0 ||
             step_norm <= newton.increment_tolerance * current_norm;
    }

    std::string
    failure(const std::string &why, const NewtonReport &report) override
    {
      std::ostringstream message;
      message << "mechanics: Newton " << why << " at t = " << solver_.time_
              << " s after " << report.iterations << " iterations (residual "
              << (report.residual_norms.empty() ? 0
                                                : report.residual_norms.back())
              << " N)";
      return message.str();
    }

  private:
    bool
    timed_assemble(const bool with_tangent, NewtonReport &report)
    {
      dealii::Timer assembly;
      const bool    admissible =
        solver_.assemble(solver_.trial_displacement_, {with_tangent, dynamic_});
      report.assembly_time += assembly.wall_time();
      return admissible;
    }

    MechanicsSolver &solver_;
    const bool       dynamic_;
    Vector           current_, candidate_, increment_;
    double           slope_ = 0; ///< |delta . R| at the iterate
  };

  NewtonReport
  MechanicsSolver::newton(const bool dynamic)
  {
    reuse_preconditioner_ = false; // a new AMG for each solve
    NewtonStep step(*this, dynamic);
    return numerics::solve_newton(step,
                                  {parameters_.newton.max_iterations, 10});
  }

  NewtonReport
  MechanicsSolver::solve_step(const double time_step)
  {
    time_step_                 = time_step;
    const bool         dynamic = !parameters_.quasi_static;
    const NewtonReport report  = newton(dynamic);
    accept_step(trial_displacement_);
    return report;
  }

  void
  MechanicsSolver::begin_step(const double time_step)
  {
    time_step_ = time_step;
    // The sparse LU factors are kept across steps (the 1.5x rule of
    // solve_tangent() renews them); AMG, cheap to rebuild, starts fresh.
    if (!parameters_.newton.direct_solver)
      reuse_preconditioner_ = false;
  }

  bool
  MechanicsSolver::assemble_system(const Vector &u, const bool with_tangent)
  {
    trial_displacement_ = u;
    return assemble(trial_displacement_,
                    {with_tangent, /*dynamic=*/!parameters_.quasi_static});
  }

  void
  MechanicsSolver::accept_step(const Vector &u)
  {
    if (generalized_alpha() && !parameters_.quasi_static)
      {
        Vector velocity(residual_), acceleration(residual_);
        newmark_update(u, velocity, acceleration);
        velocity_     = velocity;
        acceleration_ = acceleration;
      }
    old_displacement_ = displacement_;
    displacement_     = u;
    time_ += time_step_;
  }

  void
  MechanicsSolver::initialize_acceleration()
  {
    if (!generalized_alpha() || parameters_.quasi_static)
      return;
    Vector velocity(residual_); // owned: a norm of a ghosted vector
    velocity = velocity_;       // is not defined on several ranks
    if (velocity.l2_norm() != 0)
      throw std::logic_error(
        "MechanicsSolver::initialize_acceleration: the body must be at rest");
    // rho M a = -R(d^n) at rest (no dashpot or viscous force), M the
    // consistent mass matrix, a = 0 on clamped dofs.
    assemble(displacement_, {/*tangent=*/false, /*dynamic=*/false});
    Vector rhs(residual_);
    rhs *= -1;

    dealii::TrilinosWrappers::SparseMatrix mass;
    mass.reinit(tangent_);
    mass = 0;
    const dealii::QGauss<3>    quadrature(parameters_.degree + 1);
    dealii::FEValues<3>        fe_values(*mapping_,
                                  fe_,
                                  quadrature,
                                  dealii::update_values |
                                    dealii::update_JxW_values);
    const unsigned             n = fe_.n_dofs_per_cell();
    dealii::FullMatrix<double> local(n, n);
    std::vector<dealii::types::global_dof_index> dofs(n);
    for (const auto &cell : dof_handler_.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fe_values.reinit(cell);
          local = 0;
          for (unsigned q = 0; q < quadrature.size(); ++q)
            for (unsigned i = 0; i < n; ++i)
              for (unsigned j = 0; j < n; ++j)
                if (fe_.system_to_component_index(i).first ==
                    fe_.system_to_component_index(j).first)
                  local(i, j) += parameters_.density *
                                 fe_values.shape_value(i, q) *
                                 fe_values.shape_value(j, q) * fe_values.JxW(q);
          cell->get_dof_indices(dofs);
          constraints_.distribute_local_to_global(local, dofs, mass);
        }
    mass.compress(dealii::VectorOperation::add);

    Vector                   acceleration(residual_);
    dealii::SolverControl    control(1000, 1e-12 * rhs.l2_norm());
    dealii::SolverCG<Vector> cg(control);
    dealii::TrilinosWrappers::PreconditionJacobi jacobi;
    jacobi.initialize(mass);
    cg.solve(mass, acceleration, rhs, jacobi);
    constraints_.distribute(acceleration);
    acceleration_ = acceleration;
  }

  void
  MechanicsSolver::newmark_update(const Vector &u,
                                  Vector       &velocity,
                                  Vector       &acceleration) const
  {
    // a = (d - d_n - dt v_n - dt^2 (1/2 - beta) a_n) / (beta dt^2),
    // v = v_n + dt ((1 - gamma) a_n + gamma a).
    const numerics::GeneralizedAlpha &scheme = parameters_.generalized_alpha;
    const double                      dt     = time_step_;
    Vector                            previous(residual_);
    acceleration = u;
    previous     = displacement_;
    acceleration -= previous;
    previous = velocity_;
    acceleration.add(-dt, previous);
    velocity = previous; // v_n
    previous = acceleration_;
    acceleration.add(-dt * dt * (0.5 - scheme.beta), previous);
    acceleration /= scheme.beta * dt * dt;
    velocity.add(dt * (1 - scheme.gamma), previous);
    velocity.add(dt * scheme.gamma, acceleration);
  }

  void
  MechanicsSolver::set_generalized_alpha_state(const Vector &u)
  {
    const numerics::GeneralizedAlpha &scheme = parameters_.generalized_alpha;
    Vector velocity(residual_), acceleration(residual_), previous(residual_);
    newmark_update(u, velocity, acceleration);
    // x_{n+1-alpha} = (1 - alpha) x_{n+1} + alpha x_n.
    previous = velocity_;
    velocity.sadd(1 - scheme.alpha_f, scheme.alpha_f, previous);
    velocity_evaluation_ = velocity;
    previous             = acceleration_;
    acceleration.sadd(1 - scheme.alpha_m, scheme.alpha_m, previous);
    acceleration_evaluation_ = acceleration;
    Vector displacement(residual_);
    displacement = u;
    previous     = displacement_;
    displacement.sadd(1 - scheme.alpha_f, scheme.alpha_f, previous);
    evaluation_ = displacement;
  }

  NewtonReport
  MechanicsSolver::solve_static()
  {
    const NewtonReport report = newton(false);
    displacement_             = trial_displacement_;
    old_displacement_         = trial_displacement_;
    velocity_                 = 0;
    acceleration_             = 0;
    return report;
  }

  std::vector<NewtonReport>
  MechanicsSolver::ramp_pressures(
    const double                               lv_pressure,
    const double                               rv_pressure,
    const unsigned                             n_steps,
    const std::function<void(double, double)> &after_step)
  {
    std::vector<NewtonReport> reports;
    const double              lv_start = lv_pressure_, rv_start = rv_pressure_;
    const auto                load = [&](const double fraction) {
      set_pressures(lv_start + fraction * (lv_pressure - lv_start),
                    rv_start + fraction * (rv_pressure - rv_start));
    };
    numerics::LoadContinuation(n_steps).run(
      [&](const double next) {
        load(next);
        reports.push_back(solve_static());
        if (after_step)
          after_step(lv_pressure_, rv_pressure_);
      },
      load);
    return reports;
  }

  MechanicsSolver::Vector
  MechanicsSolver::tangent_times(const Vector &u,
                                 const Vector &direction,
                                 const bool    dynamic)
  {
    assemble(u, {/*tangent=*/true, dynamic});
    Vector                result(residual_);
    const TangentOperator op{tangent_,
                             low_rank_left_,
                             low_rank_right_,
                             low_rank_coefficients_};
    op.vmult(result, direction);
    return result;
  }

} // namespace solver::mechanics
