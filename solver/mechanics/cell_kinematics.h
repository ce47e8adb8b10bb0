// Values of the displacement at a quadrature point from a cell's dof values:
// the deformation gradient F = I + grad d (paper Sec. 2.2.3) and d itself.
// Shared by the assembly, the output and the fiber stretch.
#pragma once

#include <deal.II/base/tensor.h>
#include <deal.II/fe/fe.h>

#include <vector>

namespace solver::mechanics
{
  /// F = I + grad d at quadrature point @p q of @p fe_values (cell or face).
  template <class Values>
  dealii::Tensor<2, 3>
  deformation_gradient(const Values                   &fe_values,
                       const dealii::FiniteElement<3> &fe,
                       const std::vector<double>      &local_u,
                       const unsigned                  q)
  {
    dealii::Tensor<2, 3> F = dealii::unit_symmetric_tensor<3>();
    for (unsigned i = 0; i < fe.n_dofs_per_cell(); ++i)
      {
        const unsigned c = fe.system_to_component_index(i).first;
        F[c] += local_u[i] * fe_values.shape_grad_component(i, q, c);
      }
    return F;
  }

  /// d at quadrature point @p q of @p fe_values.
  template <class Values>
  dealii::Tensor<1, 3>
  vector_value(const Values                   &fe_values,
               const dealii::FiniteElement<3> &fe,
               const std::vector<double>      &local_u,
               const unsigned                  q)
  {
    dealii::Tensor<1, 3> value;
    for (unsigned i = 0; i < fe.n_dofs_per_cell(); ++i)
      {
        const unsigned c = fe.system_to_component_index(i).first;
        value[c] += local_u[i] * fe_values.shape_value_component(i, q, c);
      }
    return value;
  }
} // namespace solver::mechanics
