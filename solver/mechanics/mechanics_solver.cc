// Assembly and Newton's method of the tissue mechanics (paper eq. (8)).
//
// Notation of the linearization. A vector shape function is
// phi_i = N_i e_{c_i}, so grad phi_i = e_{c_i} (x) g_i with g_i the gradient
// of its scalar part; with A = dP/dF the cell tangent is
//   K_ij = int g_i . A[c_i][.][c_j][.] g_j.
// On a face, the cofactor c = J F^{-T} N has the derivative (Nanson)
//   dc[grad phi_j] = J ( (G_{c_j} . g_j) G N - (G N)_{c_j} G g_j ),
// G = F^{-T}, G_{c_j} its row c_j.
#include "solver/mechanics/mechanics_solver.h"

#include "solver/fibers/fiber_field.h"
#include "solver/io/parallel_vtu.h"
#include "solver/io/vector_archive.h"
#include "solver/mechanics/stress_indicators.h"
#include "solver/numerics/amg.h"
#include "solver/numerics/load_continuation.h"

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/timer.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_solver.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/vector_tools.h>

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

    /// The weights (w_LV, w_RV) of the base traction at a point with
    /// normalized inter-ventricular distance @p xi_hat (Appendix B).
    std::array<double, 2>
    base_weights(const BaseConditionParameters::Distribution distribution,
                 const double                                xi_hat)
    {
      using Distribution = BaseConditionParameters::Distribution;
      switch (distribution)
        {
          case Distribution::weighted:
            return {{xi_hat, 1 - xi_hat}};
          case Distribution::per_base:
            return xi_hat >= 2.0 / 3.0 ? std::array<double, 2>{{1, 0}}
                                       : std::array<double, 2>{{0, 1}};
          default: // uniform
            return {{1, 1}};
        }
    }

    MaterialFrame
    orthonormal_frame(Tensor<1, 3> f, Tensor<1, 3> s)
    {
      f /= f.norm();
      s -= (s * f) * f;
      s /= s.norm();
      return {f, s, dealii::cross_product_3d(f, s)};
    }

    /// The deformation gradient at quadrature point q from local dof values.
    template <class Values>
    Tensor<2, 3>
    deformation_gradient(const Values                   &fe_values,
                         const dealii::FiniteElement<3> &fe,
                         const std::vector<double>      &local_u,
                         const unsigned                  q)
    {
      Tensor<2, 3> F = dealii::unit_symmetric_tensor<3>();
      for (unsigned i = 0; i < fe.n_dofs_per_cell(); ++i)
        {
          const unsigned c = fe.system_to_component_index(i).first;
          F[c] += local_u[i] * fe_values.shape_grad_component(i, q, c);
        }
      return F;
    }

    template <class Values>
    Tensor<1, 3>
    vector_value(const Values                   &fe_values,
                 const dealii::FiniteElement<3> &fe,
                 const std::vector<double>      &local_u,
                 const unsigned                  q)
    {
      Tensor<1, 3> value;
      for (unsigned i = 0; i < fe.n_dofs_per_cell(); ++i)
        {
          const unsigned c = fe.system_to_component_index(i).first;
          value[c] += local_u[i] * fe_values.shape_value_component(i, q, c);
        }
      return value;
    }
  } // namespace

  /// The global integrals of the base traction at one state (Appendix B):
  /// A_k = int_{endo_k} J F^{-T} N and D_k = int_base w_k |J F^{-T} N|.
  struct MechanicsSolver::BaseIntegrals
  {
    std::array<Tensor<1, 3>, 2> endocardium;
    std::array<double, 2>       denominator{{0, 0}};
    std::array<bool, 2>         active{{false, false}};
  };

  MechanicsBoundaries
  MechanicsBoundaries::biventricle()
  {
    return {{}, {0}, {1}, {2, 3}, {4}};
  }

  MechanicsSolver::MechanicsSolver(
    const MechanicsParameters                             &parameters,
    const dealii::parallel::distributed::Triangulation<3> &triangulation,
    const MechanicsBoundaries                             &boundaries)
      : parameters_(parameters)
      , triangulation_(triangulation)
      , boundaries_(boundaries)
      , material_(parameters.material)
      , active_stress_(parameters.active_stress)
      , fe_(dealii::FE_Q<3>(parameters.degree), 3)
      , mapping_(std::make_unique<dealii::MappingQ<3>>(1))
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

    residual_.reinit(owned, comm);
    displacement_.reinit(owned, locally_relevant_, comm);
    old_displacement_.reinit(owned, locally_relevant_, comm);
    trial_displacement_.reinit(owned, locally_relevant_, comm);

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
                contains(boundaries_.base, cell->face(f)->boundary_id()))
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
                contains(boundaries_.base, cell->face(face)->boundary_id()))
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
  }

  void
  MechanicsSolver::save(io::BinaryWriter &writer) const
  {
    writer.put("mechanics/time_s", time_);
    writer.put("mechanics/time_step_s", time_step_);
    writer.put("mechanics/pressures_Pa",
               std::array<double, 2>{{lv_pressure_, rv_pressure_}});
    io::put_owned(writer, "mechanics/d_n", displacement_);
    io::put_owned(writer, "mechanics/d_n-1", old_displacement_);
    writer.put("mechanics/T_a", active_tension_);
  }

  void
  MechanicsSolver::load(io::BinaryReader &reader)
  {
    std::array<double, 2> pressures{};
    reader.get("mechanics/time_s", time_);
    reader.get("mechanics/time_step_s", time_step_);
    reader.get("mechanics/pressures_Pa", pressures);
    lv_pressure_ = pressures[0];
    rv_pressure_ = pressures[1];
    io::get_owned(reader, "mechanics/d_n", displacement_);
    io::get_owned(reader, "mechanics/d_n-1", old_displacement_);
    reader.get("mechanics/T_a", active_tension_, active_tension_.size());
    renew_preconditioner();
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

  MechanicsSolver::BaseIntegrals
  MechanicsSolver::base_integrals(const Vector &u) const
  {
    BaseIntegrals integrals;
    if (parameters_.base.distribution ==
          BaseConditionParameters::Distribution::none ||
        boundaries_.base.empty())
      return integrals;
    using Distribution = BaseConditionParameters::Distribution;
    const dealii::QGauss<2> face_quadrature(parameters_.degree + 1);
    dealii::FEFaceValues<3> fe_face_values(*mapping_,
                                           fe_,
                                           face_quadrature,
                                           dealii::update_gradients |
                                             dealii::update_normal_vectors |
                                             dealii::update_JxW_values);
    std::vector<double>     local_u(fe_.n_dofs_per_cell());
    std::array<double, 6>   sums{};
    std::array<double, 2>   denominators{{0, 0}};
    for (const auto &cell : dof_handler_.active_cell_iterators())
      if (cell->is_locally_owned())
        for (const unsigned f : cell->face_indices())
          {
            if (!cell->at_boundary(f))
              continue;
            const boundary_id id = cell->face(f)->boundary_id();
            const int         k  = contains(boundaries_.lv_endocardium, id) ? 0
                                   : contains(boundaries_.rv_endocardium, id) ? 1
                                                                              : -1;
            const bool        on_base = contains(boundaries_.base, id);
            if (k < 0 && !on_base)
              continue;
            fe_face_values.reinit(cell, f);
            cell->get_dof_values(u, local_u.begin(), local_u.end());
            const std::vector<double> *weights =
              on_base ? &base_weights_.at(cell->active_cell_index() * 6 + f)
                      : nullptr;
            for (unsigned q = 0; q < face_quadrature.size(); ++q)
              {
                const Tensor<2, 3> F =
                  deformation_gradient(fe_face_values, fe_, local_u, q);
                const Tensor<1, 3> c = dealii::determinant(F) *
                                       dealii::transpose(dealii::invert(F)) *
                                       fe_face_values.normal_vector(q);
                const double dx = fe_face_values.JxW(q);
                if (k >= 0)
                  for (unsigned d = 0; d < 3; ++d)
                    sums[3 * k + d] += c[d] * dx;
                else
                  {
                    const std::array<double, 2> w =
                      base_weights(parameters_.base.distribution,
                                   (*weights)[q]);
                    denominators[0] += w[0] * c.norm() * dx;
                    denominators[1] += w[1] * c.norm() * dx;
                  }
              }
          }
    const MPI_Comm comm = triangulation_.get_communicator();
    dealii::Utilities::MPI::sum(dealii::ArrayView<const double>(sums),
                                comm,
                                dealii::ArrayView<double>(sums));
    dealii::Utilities::MPI::sum(dealii::ArrayView<const double>(denominators),
                                comm,
                                dealii::ArrayView<double>(denominators));
    const std::array<bool, 2> has_endocardium{
      {!boundaries_.lv_endocardium.empty(),
       !boundaries_.rv_endocardium.empty()}};
    for (unsigned k = 0; k < 2; ++k)
      {
        integrals.endocardium[k] =
          Tensor<1, 3>({sums[3 * k], sums[3 * k + 1], sums[3 * k + 2]});
        integrals.denominator[k] = denominators[k];
        integrals.active[k]      = has_endocardium[k] && denominators[k] > 0;
      }
    return integrals;
  }

  bool
  MechanicsSolver::assemble(const Vector &u,
                            const bool    assemble_matrix,
                            const bool    dynamic)
  {
    using Distribution = BaseConditionParameters::Distribution;
    const dealii::QGauss<3> quadrature(parameters_.degree + 1);
    const dealii::QGauss<2> face_quadrature(parameters_.degree + 1);
    dealii::FEValues<3>     fe_values(*mapping_,
                                  fe_,
                                  quadrature,
                                  dealii::update_values |
                                    dealii::update_gradients |
                                    dealii::update_JxW_values);
    dealii::FEFaceValues<3> fe_face_values(*mapping_,
                                           fe_,
                                           face_quadrature,
                                           dealii::update_values |
                                             dealii::update_gradients |
                                             dealii::update_normal_vectors |
                                             dealii::update_JxW_values);

    const unsigned n_dofs = fe_.n_dofs_per_cell();
    const double   mass_coefficient =
      dynamic ? parameters_.density / (time_step_ * time_step_) : 0.0;
    const double viscous_coefficient = dynamic ? 1.0 / time_step_ : 0.0;
    const PericardiumParameters &epi = parameters_.pericardium;
    const std::array<double, 2>  pressure{{lv_pressure_, rv_pressure_}};

    const BaseIntegrals base       = base_integrals(u);
    const bool          exact_base = assemble_matrix &&
                            (base.active[0] || base.active[1]) &&
                            parameters_.base.linearization ==
                              BaseConditionParameters::Linearization::exact;
    // Low-rank factors, per ventricle k: U_k^c (c = 0, 1, 2) and B_k on the
    // left, G_k^c and H_k on the right (see the header of this file).
    std::array<std::array<Vector, 4>, 2> left, right;
    if (exact_base)
      for (unsigned k = 0; k < 2; ++k)
        for (unsigned r = 0; r < 4; ++r)
          {
            left[k][r].reinit(residual_);
            right[k][r].reinit(residual_);
          }

    residual_ = 0;
    for (Vector &load : pressure_loads_)
      {
        load.reinit(residual_);
        load = 0;
      }
    if (assemble_matrix)
      tangent_ = 0;

    dealii::FullMatrix<double> cell_matrix(n_dofs, n_dofs);
    dealii::Vector<double>     cell_residual(n_dofs);
    // dR/dp_k: R is affine in the pressures (the paper's P_k vectors).
    std::array<dealii::Vector<double>, 2> cell_load;
    for (auto &v : cell_load)
      v.reinit(n_dofs);
    std::array<std::array<dealii::Vector<double>, 4>, 2> cell_left, cell_right;
    for (auto &per_k : cell_left)
      for (auto &v : per_k)
        v.reinit(n_dofs);
    for (auto &per_k : cell_right)
      for (auto &v : per_k)
        v.reinit(n_dofs);
    std::vector<double> local_u(n_dofs), local_old(n_dofs), local_older(n_dofs);
    std::vector<dealii::types::global_dof_index> dof_indices(n_dofs);
    std::vector<unsigned>                        component(n_dofs);
    for (unsigned i = 0; i < n_dofs; ++i)
      component[i] = fe_.system_to_component_index(i).first;
    std::vector<Tensor<1, 3>>                g(n_dofs);
    std::vector<Tensor<1, 3>>                dc(n_dofs);
    std::array<std::vector<Tensor<1, 3>>, 3> h;
    for (auto &v : h)
      v.resize(n_dofs);
    bool admissible = true;

    for (const auto &cell : dof_handler_.active_cell_iterators())
      {
        if (!cell->is_locally_owned())
          continue;
        fe_values.reinit(cell);
        cell->get_dof_indices(dof_indices);
        cell->get_dof_values(u, local_u.begin(), local_u.end());
        if (dynamic)
          {
            cell->get_dof_values(displacement_,
                                 local_old.begin(),
                                 local_old.end());
            cell->get_dof_values(old_displacement_,
                                 local_older.begin(),
                                 local_older.end());
          }
        cell_matrix       = 0;
        cell_residual     = 0;
        cell_load[0]      = 0;
        cell_load[1]      = 0;
        bool touched_load = false;
        for (auto &per_k : cell_left)
          for (auto &v : per_k)
            v = 0;
        for (auto &per_k : cell_right)
          for (auto &v : per_k)
            v = 0;
        bool touched_low_rank = false;

        for (unsigned q = 0; q < quadrature.size(); ++q)
          {
            const unsigned index = quadrature_index(cell, q);
            const double   dx    = fe_values.JxW(q);
            for (unsigned i = 0; i < n_dofs; ++i)
              g[i] = fe_values.shape_grad_component(i, q, component[i]);
            Tensor<2, 3> F = dealii::unit_symmetric_tensor<3>();
            for (unsigned i = 0; i < n_dofs; ++i)
              F[component[i]] += local_u[i] * g[i];
            if (!(dealii::determinant(F) > 0))
              {
                admissible = false;
                continue;
              }
            Tensor<2, 3> P;
            Tensor<4, 3> A;
            if (assemble_matrix)
              {
                // The passive law overwrites P and A, the active one adds.
                material_.first_piola_and_tangent(F, frames_[index], P, A);
                active_stress_.first_piola_and_tangent(
                  F, frames_[index], active_tension_[index], P, A);
              }
            else
              P = material_.first_piola(F, frames_[index]) +
                  active_stress_.first_piola(F,
                                             frames_[index],
                                             active_tension_[index]);

            for (unsigned i = 0; i < n_dofs; ++i)
              cell_residual(i) += (P[component[i]] * g[i]) * dx;

            if (assemble_matrix)
              {
                // A[a][.][b][.] as 3x3 blocks for the component pairs.
                Tensor<2, 3> block[3][3];
                for (unsigned a = 0; a < 3; ++a)
                  for (unsigned b = 0; b < 3; ++b)
                    for (unsigned J = 0; J < 3; ++J)
                      for (unsigned L = 0; L < 3; ++L)
                        block[a][b][J][L] = A[a][J][b][L];
                // h[a][j] = A[a][.][c_j][.] g_j, then K_ij = g_i . h[c_i][j].
                for (unsigned j = 0; j < n_dofs; ++j)
                  for (unsigned a = 0; a < 3; ++a)
                    h[a][j] = block[a][component[j]] * g[j];
                for (unsigned i = 0; i < n_dofs; ++i)
                  {
                    const Tensor<1, 3> gi = g[i] * dx;
                    const auto        &hi = h[component[i]];
                    for (unsigned j = 0; j < n_dofs; ++j)
                      cell_matrix(i, j) += gi * hi[j];
                  }
              }

            if (dynamic)
              {
                Tensor<1, 3> acceleration;
                for (unsigned i = 0; i < n_dofs; ++i)
                  acceleration[component[i]] +=
                    (local_u[i] - 2 * local_old[i] + local_older[i]) *
                    fe_values.shape_value_component(i, q, component[i]);
                for (unsigned i = 0; i < n_dofs; ++i)
                  {
                    const double Ni =
                      fe_values.shape_value_component(i, q, component[i]);
                    cell_residual(i) +=
                      mass_coefficient * acceleration[component[i]] * Ni * dx;
                    if (assemble_matrix)
                      for (unsigned j = 0; j < n_dofs; ++j)
                        if (component[j] == component[i])
                          cell_matrix(i, j) +=
                            mass_coefficient * Ni *
                            fe_values.shape_value_component(j,
                                                            q,
                                                            component[j]) *
                            dx;
                  }
              }
          }

        for (const unsigned f : cell->face_indices())
          {
            if (!cell->at_boundary(f))
              continue;
            const boundary_id id     = cell->face(f)->boundary_id();
            const bool        on_epi = contains(boundaries_.epicardium, id);
            const int         k = contains(boundaries_.lv_endocardium, id)   ? 0
                                  : contains(boundaries_.rv_endocardium, id) ? 1
                                                                             : -1;
            const bool        on_base = (base.active[0] || base.active[1]) &&
                                 contains(boundaries_.base, id);
            if (!on_epi && k < 0 && !on_base)
              continue;
            fe_face_values.reinit(cell, f);
            const std::vector<double> *weights =
              on_base ? &base_weights_.at(cell->active_cell_index() * 6 + f)
                      : nullptr;
            for (unsigned q = 0; q < face_quadrature.size(); ++q)
              {
                const Tensor<1, 3> &N  = fe_face_values.normal_vector(q);
                const double        dx = fe_face_values.JxW(q);
                if (on_epi)
                  {
                    // Restoring springs and dashpots (paper eq. (Mec2)).
                    const Tensor<1, 3> d =
                      vector_value(fe_face_values, fe_, local_u, q);
                    const Tensor<1, 3> v =
                      dynamic
                        ? (d -
                           vector_value(fe_face_values, fe_, local_old, q)) *
                            viscous_coefficient
                        : Tensor<1, 3>();
                    const Tensor<1, 3> traction =
                      epi.normal_stiffness * (d * N) * N +
                      epi.tangential_stiffness * (d - (d * N) * N) +
                      epi.normal_viscosity * (v * N) * N +
                      epi.tangential_viscosity * (v - (v * N) * N);
                    const double normal =
                      epi.normal_stiffness +
                      viscous_coefficient * epi.normal_viscosity;
                    const double tangential =
                      epi.tangential_stiffness +
                      viscous_coefficient * epi.tangential_viscosity;
                    for (unsigned i = 0; i < n_dofs; ++i)
                      {
                        const double Ni =
                          fe_face_values.shape_value_component(i,
                                                               q,
                                                               component[i]);
                        cell_residual(i) += traction[component[i]] * Ni * dx;
                        if (assemble_matrix)
                          for (unsigned j = 0; j < n_dofs; ++j)
                            {
                              const double Nj =
                                fe_face_values.shape_value_component(
                                  j, q, component[j]);
                              const double nn =
                                N[component[i]] * N[component[j]];
                              const double delta =
                                component[i] == component[j] ? 1.0 : 0.0;
                              cell_matrix(i, j) +=
                                (normal * nn + tangential * (delta - nn)) * Ni *
                                Nj * dx;
                            }
                      }
                    continue;
                  }

                // Pressure and base terms need c = J F^{-T} N and dc.
                for (unsigned i = 0; i < n_dofs; ++i)
                  g[i] =
                    fe_face_values.shape_grad_component(i, q, component[i]);
                Tensor<2, 3> F = dealii::unit_symmetric_tensor<3>();
                for (unsigned i = 0; i < n_dofs; ++i)
                  F[component[i]] += local_u[i] * g[i];
                const double J = dealii::determinant(F);
                if (!(J > 0))
                  {
                    admissible = false;
                    continue;
                  }
                const Tensor<2, 3> G  = dealii::transpose(dealii::invert(F));
                const Tensor<1, 3> GN = G * N;
                const Tensor<1, 3> c  = J * GN;
                if (assemble_matrix)
                  for (unsigned j = 0; j < n_dofs; ++j)
                    dc[j] = J * ((G[component[j]] * g[j]) * GN -
                                 GN[component[j]] * (G * g[j]));

                if (k >= 0)
                  {
                    // Follower pressure: the traction -p_k c (Mec3, Mec4).
                    touched_load = true;
                    for (unsigned i = 0; i < n_dofs; ++i)
                      {
                        const double Ni =
                          fe_face_values.shape_value_component(i,
                                                               q,
                                                               component[i]);
                        cell_load[k](i) += c[component[i]] * Ni * dx;
                        cell_residual(i) +=
                          pressure[k] * c[component[i]] * Ni * dx;
                        if (assemble_matrix)
                          for (unsigned j = 0; j < n_dofs; ++j)
                            cell_matrix(i, j) +=
                              pressure[k] * dc[j][component[i]] * Ni * dx;
                      }
                    if (exact_base && base.active[k])
                      {
                        touched_low_rank = true;
                        for (unsigned j = 0; j < n_dofs; ++j)
                          for (unsigned d = 0; d < 3; ++d)
                            cell_right[k][d](j) += dc[j][d] * dx;
                      }
                    continue;
                  }

                // Energy-consistent base traction (Mec5, eq. (B.4)).
                const std::array<double, 2> w =
                  base_weights(parameters_.base.distribution, (*weights)[q]);
                const double c_norm = c.norm();
                Tensor<1, 3> direction; // sum_k p_k w_k A_k / D_k
                for (unsigned kk = 0; kk < 2; ++kk)
                  if (base.active[kk])
                    direction += pressure[kk] * w[kk] * base.endocardium[kk] /
                                 base.denominator[kk];
                touched_load = true;
                for (unsigned i = 0; i < n_dofs; ++i)
                  {
                    const double Ni =
                      fe_face_values.shape_value_component(i, q, component[i]);
                    cell_residual(i) -=
                      c_norm * direction[component[i]] * Ni * dx;
                    for (unsigned kk = 0; kk < 2; ++kk)
                      if (base.active[kk])
                        cell_load[kk](i) -= c_norm * w[kk] *
                                            base.endocardium[kk][component[i]] /
                                            base.denominator[kk] * Ni * dx;
                    if (assemble_matrix)
                      for (unsigned j = 0; j < n_dofs; ++j)
                        cell_matrix(i, j) -= direction[component[i]] * Ni *
                                             (c * dc[j]) / c_norm * dx;
                    if (exact_base)
                      for (unsigned kk = 0; kk < 2; ++kk)
                        if (base.active[kk])
                          {
                            cell_left[kk][component[i]](i) +=
                              w[kk] * c_norm * Ni * dx;
                            cell_left[kk][3](i) +=
                              w[kk] * c_norm * Ni *
                              base.endocardium[kk][component[i]] * dx;
                          }
                  }
                if (exact_base)
                  {
                    touched_low_rank = true;
                    for (unsigned kk = 0; kk < 2; ++kk)
                      if (base.active[kk])
                        for (unsigned j = 0; j < n_dofs; ++j)
                          cell_right[kk][3](j) +=
                            w[kk] * (c * dc[j]) / c_norm * dx;
                  }
              }
          }

        if (assemble_matrix)
          constraints_.distribute_local_to_global(
            cell_matrix, cell_residual, dof_indices, tangent_, residual_);
        else
          constraints_.distribute_local_to_global(cell_residual,
                                                  dof_indices,
                                                  residual_);
        if (touched_load)
          for (unsigned kk = 0; kk < 2; ++kk)
            constraints_.distribute_local_to_global(cell_load[kk],
                                                    dof_indices,
                                                    pressure_loads_[kk]);
        if (touched_low_rank)
          for (unsigned kk = 0; kk < 2; ++kk)
            for (unsigned r = 0; r < 4; ++r)
              {
                constraints_.distribute_local_to_global(cell_left[kk][r],
                                                        dof_indices,
                                                        left[kk][r]);
                constraints_.distribute_local_to_global(cell_right[kk][r],
                                                        dof_indices,
                                                        right[kk][r]);
              }
      }

    residual_.compress(dealii::VectorOperation::add);
    for (Vector &load : pressure_loads_)
      load.compress(dealii::VectorOperation::add);
    if (assemble_matrix)
      tangent_.compress(dealii::VectorOperation::add);

    low_rank_left_.clear();
    low_rank_right_.clear();
    low_rank_coefficients_.clear();
    if (exact_base)
      for (unsigned k = 0; k < 2; ++k)
        {
          for (unsigned r = 0; r < 4; ++r)
            {
              left[k][r].compress(dealii::VectorOperation::add);
              right[k][r].compress(dealii::VectorOperation::add);
            }
          if (!base.active[k])
            continue;
          const double D = base.denominator[k];
          for (unsigned r = 0; r < 4; ++r)
            {
              low_rank_left_.push_back(left[k][r]);
              low_rank_right_.push_back(right[k][r]);
              low_rank_coefficients_.push_back(r < 3 ? -pressure[k] / D
                                                     : pressure[k] / (D * D));
            }
        }

    return dealii::Utilities::MPI::min(admissible ? 1 : 0,
                                       triangulation_.get_communicator()) == 1;
  }

  unsigned
  MechanicsSolver::solve_tangent(const Vector &rhs,
                                 Vector       &increment,
                                 NewtonReport &report)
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
        direct_solver_->initialize(tangent_);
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
        return solve_tangent(rhs, increment, report);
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

  NewtonReport
  MechanicsSolver::newton(const bool dynamic)
  {
    dealii::Timer           timer;
    const MPI_Comm          comm = triangulation_.get_communicator();
    NewtonReport            report;
    NewtonParameters       &newton = parameters_.newton;
    const dealii::IndexSet &owned  = dof_handler_.locally_owned_dofs();
    Vector                  current(owned, comm), candidate(owned, comm);
    Vector                  increment(owned, comm);
    current             = displacement_;
    trial_displacement_ = current;

    auto fail = [&](const std::string &why) {
      report.wall_time = timer.wall_time();
      std::ostringstream message;
      message << "mechanics: Newton " << why << " at t = " << time_
              << " s after " << report.iterations << " iterations (residual "
              << (report.residual_norms.empty() ? 0
                                                : report.residual_norms.back())
              << " N)";
      throw NewtonDivergence(message.str(), report);
    };

    // HEARTLOOP_NEWTON_LOG=1 prints every iteration on stderr (diagnostics).
    static const bool verbose = std::getenv("HEARTLOOP_NEWTON_LOG") != nullptr;
    reuse_preconditioner_     = false; // a new AMG for each solve
    const auto timed_assemble = [&](const bool with_matrix) {
      dealii::Timer assembly;
      const bool    admissible =
        assemble(trial_displacement_, with_matrix, dynamic);
      report.assembly_time += assembly.wall_time();
      return admissible;
    };
    if (!timed_assemble(true))
      fail("started from a state with J <= 0");
    double r0 = residual_.l2_norm();
    report.residual_norms.push_back(r0);
    if (r0 <= newton.absolute_tolerance)
      {
        report.converged = true;
        return report;
      }
    double r = r0;
    while (report.iterations < newton.max_iterations)
      {
        unsigned n_linear = 0;
        try
          {
            Vector rhs(residual_);
            rhs *= -1;
            n_linear = solve_tangent(rhs, increment, report);
          }
        catch (const dealii::SolverControl::NoConvergence &)
          {
            fail("stopped: GMRES did not converge");
          }
        ++report.iterations;
        report.linear_iterations.push_back(n_linear);

        // Backtracking: halve until J > 0 everywhere and either the energy
        // slope g(alpha) = delta . R(d + alpha delta) has dropped to half of
        // g(0) = delta . R(d) (for hyperelasticity the residual norm is a
        // poor merit function: near incompressibility a correct Newton step
        // can raise ||R| several times over before the quadratic phase),
        // or ||R|| has decreased.
        const double slope = std::abs(increment * residual_);
        double       alpha = 1, accepted_norm = 0;
        bool         accepted = false;
        for (unsigned halving = 0; halving < 10; ++halving, alpha *= 0.5)
          {
            candidate = current;
            candidate.add(alpha, increment);
            trial_displacement_ = candidate;
            if (!timed_assemble(false))
              continue;
            const double norm = residual_.l2_norm();
            if (!newton.line_search ||
                std::abs(increment * residual_) <= 0.5 * slope ||
                norm < (1 - 1e-4 * alpha) * r ||
                norm <= newton.absolute_tolerance)
              {
                accepted      = true;
                accepted_norm = norm;
                break;
              }
          }
        if (!accepted)
          fail("found no step that reduces the residual");
        report.step_lengths.push_back(alpha);
        current = candidate;
        r       = accepted_norm;
        report.residual_norms.push_back(r);
        // The norms are collectives: every rank computes them (a norm on
        // the printing rank alone desynchronized the ranks' MPI calls).
        const double step_norm    = alpha * increment.l2_norm();
        const double current_norm = current.l2_norm();
        if (verbose && dealii::Utilities::MPI::this_mpi_process(comm) == 0)
          std::fprintf(stderr,
                       "  newton %u: |R| %.3e (|R|/|R0| %.1e), step %.3g, "
                       "|delta d| %.3e, |d| %.3e, %u GMRES\n",
                       report.iterations,
                       r,
                       r / r0,
                       alpha,
                       step_norm,
                       current_norm,
                       n_linear);

        if (r <= newton.absolute_tolerance ||
            r <= newton.residual_tolerance * r0 ||
            step_norm <= newton.increment_tolerance * current_norm)
          {
            report.converged = true;
            break;
          }
        timed_assemble(true);
      }
    if (!report.converged)
      fail("did not converge");
    report.wall_time = timer.wall_time();
    return report;
  }

  NewtonReport
  MechanicsSolver::solve_step(const double time_step)
  {
    time_step_                 = time_step;
    const bool         dynamic = !parameters_.quasi_static;
    const NewtonReport report  = newton(dynamic);
    old_displacement_          = displacement_;
    displacement_              = trial_displacement_;
    time_ += time_step;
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
                    with_tangent,
                    !parameters_.quasi_static);
  }

  void
  MechanicsSolver::accept_step(const Vector &u)
  {
    old_displacement_ = displacement_;
    displacement_     = u;
    time_ += time_step_;
  }

  NewtonReport
  MechanicsSolver::solve_static()
  {
    const NewtonReport report = newton(false);
    displacement_             = trial_displacement_;
    old_displacement_         = trial_displacement_;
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

  MechanicsSolver::Resultants
  MechanicsSolver::resultant_forces() const
  {
    using Distribution               = BaseConditionParameters::Distribution;
    const BaseIntegrals         base = base_integrals(displacement_);
    const std::array<double, 2> pressure{{lv_pressure_, rv_pressure_}};
    Resultants                  forces;
    forces.lv_pressure = -pressure[0] * base.endocardium[0];
    forces.rv_pressure = -pressure[1] * base.endocardium[1];
    if (!base.active[0] && !base.active[1])
      return forces;

    // The base traction integrated as it is assembled.
    const dealii::QGauss<2> face_quadrature(parameters_.degree + 1);
    dealii::FEFaceValues<3> fe_face_values(*mapping_,
                                           fe_,
                                           face_quadrature,
                                           dealii::update_gradients |
                                             dealii::update_normal_vectors |
                                             dealii::update_JxW_values);
    std::vector<double>     local_u(fe_.n_dofs_per_cell());
    Tensor<1, 3>            total;
    for (const auto &cell : dof_handler_.active_cell_iterators())
      if (cell->is_locally_owned())
        for (const unsigned f : cell->face_indices())
          if (cell->at_boundary(f) &&
              contains(boundaries_.base, cell->face(f)->boundary_id()))
            {
              fe_face_values.reinit(cell, f);
              cell->get_dof_values(displacement_,
                                   local_u.begin(),
                                   local_u.end());
              const std::vector<double> &weights =
                base_weights_.at(cell->active_cell_index() * 6 + f);
              for (unsigned q = 0; q < face_quadrature.size(); ++q)
                {
                  const Tensor<2, 3> F =
                    deformation_gradient(fe_face_values, fe_, local_u, q);
                  const double c_norm = (dealii::determinant(F) *
                                         dealii::transpose(dealii::invert(F)) *
                                         fe_face_values.normal_vector(q))
                                          .norm();
                  const std::array<double, 2> w =
                    base_weights(parameters_.base.distribution, weights[q]);
                  for (unsigned k = 0; k < 2; ++k)
                    if (base.active[k])
                      total += c_norm * pressure[k] * w[k] *
                               base.endocardium[k] / base.denominator[k] *
                               fe_face_values.JxW(q);
                }
            }
    for (unsigned d = 0; d < 3; ++d)
      forces.base[d] =
        dealii::Utilities::MPI::sum(total[d],
                                    triangulation_.get_communicator());
    return forces;
  }

  MechanicsSolver::Vector
  MechanicsSolver::residual_at(const Vector &u, const bool dynamic)
  {
    assemble(u, false, dynamic);
    return residual_;
  }

  MechanicsSolver::Vector
  MechanicsSolver::tangent_times(const Vector &u,
                                 const Vector &direction,
                                 const bool    dynamic)
  {
    assemble(u, true, dynamic);
    Vector                result(residual_);
    const TangentOperator op{tangent_,
                             low_rank_left_,
                             low_rank_right_,
                             low_rank_coefficients_};
    op.vmult(result, direction);
    return result;
  }

  Tensor<1, 3>
  MechanicsSolver::net_residual_force()
  {
    // sum_i R_i e_{c_i} = int P : grad(sum_i N_i) - external forces, and
    // sum_i N_i = 1 per component: the internal forces drop out.
    assemble(displacement_, false, false);
    const dealii::IndexSet &owned = dof_handler_.locally_owned_dofs();
    std::vector<bool>       counted(owned.n_elements(), false);
    std::vector<dealii::types::global_dof_index> dofs(fe_.n_dofs_per_cell());
    Tensor<1, 3>                                 sum;
    for (const auto &cell : dof_handler_.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          cell->get_dof_indices(dofs);
          for (unsigned i = 0; i < dofs.size(); ++i)
            if (owned.is_element(dofs[i]) &&
                !counted[owned.index_within_set(dofs[i])])
              {
                counted[owned.index_within_set(dofs[i])] = true;
                sum[fe_.system_to_component_index(i).first] +=
                  residual_[dofs[i]];
              }
        }
    for (unsigned d = 0; d < 3; ++d)
      sum[d] =
        dealii::Utilities::MPI::sum(sum[d], triangulation_.get_communicator());
    return sum;
  }

  MechanicsSolver::CellFields
  MechanicsSolver::cell_fields() const
  {
    const dealii::QGauss<3> quadrature(parameters_.degree + 1);
    dealii::FEValues<3>     fe_values(*mapping_,
                                  fe_,
                                  quadrature,
                                  dealii::update_gradients |
                                    dealii::update_JxW_values);
    CellFields              fields;
    for (dealii::Vector<float> *v : {&fields.jacobian,
                                     &fields.active_tension,
                                     &fields.s_ff,
                                     &fields.s_ss,
                                     &fields.s_nn})
      v->reinit(triangulation_.n_active_cells());
    std::vector<double> local_u(fe_.n_dofs_per_cell());
    for (const auto &cell : dof_handler_.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fe_values.reinit(cell);
          cell->get_dof_values(displacement_, local_u.begin(), local_u.end());
          double                volume = 0, J_sum = 0, Ta_sum = 0;
          std::array<double, 3> S_sum{};
          for (unsigned q = 0; q < quadrature.size(); ++q)
            {
              const unsigned     index = quadrature_index(cell, q);
              const Tensor<2, 3> F =
                deformation_gradient(fe_values, fe_, local_u, q);
              const double dx = fe_values.JxW(q);
              volume += dx;
              J_sum += dealii::determinant(F) * dx;
              Ta_sum += active_tension_[index] * dx;
              if (dealii::determinant(F) > 0)
                {
                  const Tensor<2, 3> P =
                    material_.first_piola(F, frames_[index]) +
                    active_stress_.first_piola(F,
                                               frames_[index],
                                               active_tension_[index]);
                  const std::array<double, 3> S =
                    stress_indicators(P, F, frames_[index]);
                  for (unsigned d = 0; d < 3; ++d)
                    S_sum[d] += S[d] * dx;
                }
            }
          const unsigned c         = cell->active_cell_index();
          fields.jacobian[c]       = J_sum / volume;
          fields.active_tension[c] = Ta_sum / volume;
          fields.s_ff[c]           = S_sum[0] / volume;
          fields.s_ss[c]           = S_sum[1] / volume;
          fields.s_nn[c]           = S_sum[2] / volume;
        }
    return fields;
  }

  void
  MechanicsSolver::write_vtu(const std::string        &path,
                             const fibers::FiberField *fibers) const
  {
    const CellFields   fields = cell_fields();
    dealii::DataOut<3> data_out;
    data_out.attach_dof_handler(dof_handler_);
    const std::vector<
      dealii::DataComponentInterpretation::DataComponentInterpretation>
      vector_kind(
        3, dealii::DataComponentInterpretation::component_is_part_of_vector);
    data_out.add_data_vector(displacement_,
                             std::vector<std::string>(3, "displacement"),
                             dealii::DataOut<3>::type_dof_data,
                             vector_kind);
    data_out.add_data_vector(fields.jacobian, "J");
    data_out.add_data_vector(fields.active_tension, "T_a");
    data_out.add_data_vector(fields.s_ff, "S_ff");
    data_out.add_data_vector(fields.s_ss, "S_ss");
    data_out.add_data_vector(fields.s_nn, "S_nn");
    // The reference fiber frame (constant in time; with the displacement,
    // ParaView's glyphs show it on the warped mesh).
    dealii::DoFHandler<3> frame_dofs(triangulation_);
    std::vector<Vector>   frame; // alive until written, never reallocated
    frame.reserve(3);
    if (fibers)
      {
        frame_dofs.distribute_dofs(dealii::FESystem<3>(dealii::FE_Q<3>(1), 3));
        for (const auto &[name, direction] : {std::pair{"f0", &fibers->f0},
                                              std::pair{"s0", &fibers->s0},
                                              std::pair{"n0", &fibers->n0}})
          {
            frame.push_back(fibers->as_vector_field(*direction, frame_dofs));
            data_out.add_data_vector(frame_dofs,
                                     frame.back(),
                                     std::vector<std::string>(3, name),
                                     vector_kind);
          }
      }
    data_out.build_patches(*mapping_, parameters_.degree);
    io::write_vtu_atomically(data_out, path, triangulation_.get_communicator());
  }
} // namespace solver::mechanics
