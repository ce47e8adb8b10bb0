// Potentials, nodal gradients and the per-node frames of a rule-based method.
#include "solver/fibers/fiber_generator.h"

#include "solver/fibers/laplace_solver.h"
#include "solver/fibers/rule_based_method.h"
#include "solver/geometry/boundary_ids.h"

#include <deal.II/fe/fe_q.h>

#include <algorithm>
#include <chrono>
#include <map>

namespace solver::fibers
{
  namespace
  {
    using dealii::types::global_dof_index;
    using Vector = dealii::TrilinosWrappers::MPI::Vector;
    namespace id = geometry::boundary_id;

    dealii::Tensor<1, 3>
    value_at(const std::array<Vector, 3> &vector, const global_dof_index dof)
    {
      return FiberField::at(vector, dof);
    }
  } // namespace

  FiberGenerator::FiberGenerator(
    const dealii::parallel::distributed::Triangulation<3> &triangulation,
    const FiberParameters                                 &parameters)
      : triangulation_(&triangulation)
      , parameters_(parameters)
  {
  }

  FiberField
  FiberGenerator::generate() const
  {
    FiberField field;
    auto dof_handler = std::make_shared<dealii::DoFHandler<3>>(*triangulation_);
    dof_handler->distribute_dofs(dealii::FE_Q<3>(1));
    field.dof_handler = dof_handler;

    const LaplaceSolver laplace(*dof_handler,
                                parameters_.solver_tolerance,
                                parameters_.max_iterations);
    const auto          method = RuleBasedMethod::create(parameters_);

    const dealii::IndexSet epi = laplace.boundary_dofs({id::epicardium});
    const dealii::IndexSet lv  = laplace.boundary_dofs({id::lv_endocardium});
    const dealii::IndexSet rv  = laplace.boundary_dofs(
      {id::rv_endocardium_free_wall, id::rv_endocardium_septum});
    const dealii::IndexSet base = laplace.boundary_dofs({id::base});
    field.apex                  = laplace.lowest_vertex();
    const dealii::IndexSet apex = laplace.dofs_at(field.apex);

    std::map<Potential, Vector> solutions;
    const auto                  solve =
      [&](const Potential                              potential,
          const std::vector<LaplaceSolver::Dirichlet> &conditions) {
        const auto start    = std::chrono::steady_clock::now();
        auto       solution = laplace.solve(conditions);
        const std::chrono::duration<double> elapsed =
          std::chrono::steady_clock::now() - start;
        field.laplace_solves.push_back({std::string(potential_name(potential)),
                                        solution.n_iterations,
                                        elapsed.count()});
        solutions.emplace(potential, std::move(solution.values));
      };

    solve(Potential::phi_epi, {{lv, 0}, {rv, 0}, {epi, 1}});
    solve(Potential::xi, {{lv, 1}, {rv, -2}, {epi, 0}});
    solve(Potential::psi, {{apex, 0}, {base, 1}});
    // The normalized inter-ventricular distance of the active tension
    // T_a [xi_hat + C_r (1 - xi_hat)] (paper Sec. 2.2.3) and of the base
    // weights (Appendix B: xi_hat ~ 1 on the LV base, ~ 0 on the RV base, a
    // smooth transition in the septum): harmonic, 1 on the LV endocardium,
    // 0 on the RV endocardium and no flux through the epicardium and the
    // base, so that it is ~1 across the LV free wall, ~0 across the RV free
    // wall and changes across the septum (and the RV insertions) only.
    solve(Potential::xi_hat, {{lv, 1}, {rv, 0}});

    // Without valve rings, the base of each ventricle is where xi says
    // (DosteMethod); the owner of a dof sees all faces around it.
    const Vector  &xi          = solutions.at(Potential::xi);
    const unsigned n_face_dofs = dof_handler->get_fe().n_dofs_per_face();
    const auto     lv_base_face =
      [&](const dealii::DoFHandler<3>::face_iterator &face) {
        std::vector<global_dof_index> dofs(n_face_dofs);
        face->get_dof_indices(dofs);
        double mean = 0;
        for (const global_dof_index dof : dofs)
          mean += xi[dof] / dofs.size();
        return mean > 0;
      };
    for (const Potential potential : method->required_potentials())
      switch (potential)
        {
          case Potential::phi_lv:
            solve(potential, {{lv, 1}, {rv, 0}, {epi, 0}});
            break;
          case Potential::phi_rv:
            solve(potential, {{rv, 1}, {lv, 0}, {epi, 0}});
            break;
          case Potential::psi_lv_base:
            solve(potential,
                  {{apex, 0},
                   {laplace.boundary_dofs({id::base}, lv_base_face), 1}});
            break;
          case Potential::psi_rv_base:
            solve(potential,
                  {{apex, 0},
                   {laplace.boundary_dofs({id::base},
                                          [&](const auto &face) {
                                            return !lv_base_face(face);
                                          }),
                    1}});
            break;
          case Potential::phi_epi:
          case Potential::xi:
          case Potential::psi:
          case Potential::xi_hat:
            break;
        }

    std::map<Potential, LaplaceSolver::NodalProjection> projections;
    for (const auto &[potential, solution] : solutions)
      projections.emplace(potential, laplace.project_to_nodes(solution));
    const auto gradient = [&](const Potential        potential,
                              const global_dof_index dof) {
      const auto found = projections.find(potential);
      return found == projections.end() ? dealii::Tensor<1, 3>()
                                        : value_at(found->second.gradient, dof);
    };
    const auto value = [&](const Potential        potential,
                           const global_dof_index dof) {
      const auto found = solutions.find(potential);
      return found == solutions.end() ? 0.0 : found->second[dof];
    };

    const dealii::IndexSet &owned        = laplace.locally_owned_dofs();
    const MPI_Comm          communicator = dof_handler->get_communicator();
    std::array<Vector, 3>   f0, s0, n0, transmural;
    for (unsigned d = 0; d < 3; ++d)
      {
        transmural[d].reinit(owned, communicator);
        f0[d].reinit(owned, communicator);
        s0[d].reinit(owned, communicator);
        n0[d].reinit(owned, communicator);
      }
    Vector phi(owned, communicator);
    Vector xi_hat(owned, communicator);
    Vector phi_fast(owned, communicator);

    for (const global_dof_index dof : owned)
      {
        NodalPotentials p;
        p.phi_epi          = value(Potential::phi_epi, dof);
        p.phi_lv           = value(Potential::phi_lv, dof);
        p.phi_rv           = value(Potential::phi_rv, dof);
        p.xi               = value(Potential::xi, dof);
        p.xi_average       = projections.at(Potential::xi).average[dof];
        p.grad_phi_epi     = gradient(Potential::phi_epi, dof);
        p.grad_phi_lv      = gradient(Potential::phi_lv, dof);
        p.grad_phi_rv      = gradient(Potential::phi_rv, dof);
        p.grad_xi          = gradient(Potential::xi, dof);
        p.grad_psi         = gradient(Potential::psi, dof);
        p.grad_psi_lv_base = gradient(Potential::psi_lv_base, dof);
        p.grad_psi_rv_base = gradient(Potential::psi_rv_base, dof);

        const Frame          frame = method->frame(p);
        dealii::Tensor<1, 3> fiber, sheet;
        for (unsigned d = 0; d < 3; ++d)
          {
            fiber[d] = frame[d][0];
            sheet[d] = frame[d][2];
          }
        // Remove the round-off of the rotations so that the triple is
        // orthonormal to machine precision.
        fiber /= fiber.norm();
        sheet -= (sheet * fiber) * fiber;
        sheet /= sheet.norm();
        const dealii::Tensor<1, 3> normal =
          dealii::cross_product_3d(fiber, sheet);
        const dealii::Tensor<1, 3> outwards =
          p.grad_phi_epi / p.grad_phi_epi.norm();
        for (unsigned d = 0; d < 3; ++d)
          {
            transmural[d][dof] = outwards[d];
            f0[d][dof]         = fiber[d];
            s0[d][dof]         = sheet[d];
            n0[d][dof]         = normal[d];
          }
        phi[dof]      = method->transmural_coordinate(p);
        phi_fast[dof] = p.ventricular_transmural_distance();
        xi_hat[dof]   = std::clamp(value(Potential::xi_hat, dof), 0.0, 1.0);
      }

    const auto ghosted = [&](Vector &owned_vector) {
      owned_vector.compress(dealii::VectorOperation::insert);
      Vector result = laplace.ghosted_vector();
      result        = owned_vector;
      return result;
    };
    for (unsigned d = 0; d < 3; ++d)
      {
        field.f0[d]         = ghosted(f0[d]);
        field.s0[d]         = ghosted(s0[d]);
        field.n0[d]         = ghosted(n0[d]);
        field.transmural[d] = ghosted(transmural[d]);
      }
    field.phi      = ghosted(phi);
    field.xi_hat   = ghosted(xi_hat);
    field.psi      = solutions.at(Potential::psi);
    field.phi_fast = ghosted(phi_fast);
    return field;
  }
} // namespace solver::fibers
