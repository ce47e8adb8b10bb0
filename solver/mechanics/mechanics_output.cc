// The tissue mechanics' outputs: cell averages of J, T_a and the stress
// indicators S_ff, S_ss, S_nn (paper Sec. 4.3), and the VTU file.
#include "solver/fibers/fiber_field.h"
#include "solver/io/parallel_vtu.h"
#include "solver/mechanics/cell_kinematics.h"
#include "solver/mechanics/mechanics_solver.h"
#include "solver/mechanics/stress_indicators.h"

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/numerics/data_out.h>

namespace solver::mechanics
{
  using dealii::Tensor;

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
