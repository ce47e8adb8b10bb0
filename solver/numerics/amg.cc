#include "solver/numerics/amg.h"

#include <deal.II/base/quadrature.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>

#include <Epetra_MultiVector.h>
#include <Teuchos_ParameterList.hpp>

#include <vector>

namespace solver::numerics
{
  dealii::TrilinosWrappers::PreconditionAMG::AdditionalData
  elliptic_amg_data(const unsigned smoother_sweeps,
                    const bool     higher_order_elements)
  {
    dealii::TrilinosWrappers::PreconditionAMG::AdditionalData data;
    data.elliptic              = true;
    data.higher_order_elements = higher_order_elements;
    data.smoother_sweeps       = smoother_sweeps;
    data.aggregation_threshold = 0.02;
    return data;
  }

  void
  initialize_elasticity_amg(
    dealii::TrilinosWrappers::PreconditionAMG                &amg,
    const dealii::TrilinosWrappers::SparseMatrix             &matrix,
    dealii::TrilinosWrappers::PreconditionAMG::AdditionalData data,
    const dealii::DoFHandler<3>                              &dof_handler,
    const dealii::Mapping<3>                                 &mapping,
    const dealii::Point<3>                                   &centre,
    std::unique_ptr<Epetra_MultiVector>                      &modes)
  {
    const dealii::FiniteElement<3> &fe = dof_handler.get_fe();
    std::vector<std::vector<bool>>  constant_modes;
    dealii::DoFTools::extract_constant_modes(dof_handler,
                                             dealii::ComponentMask(),
                                             constant_modes);
    data.constant_modes = constant_modes;
    // The near-null space of elasticity: the three translations deal.II
    // sets up, plus the three infinitesimal rotations about the centre.
    Teuchos::ParameterList              list;
    std::unique_ptr<Epetra_MultiVector> translations;
    data.set_parameters(list, translations, matrix.trilinos_matrix());
    modes =
      std::make_unique<Epetra_MultiVector>(matrix.trilinos_matrix().RowMap(),
                                           6);
    const dealii::IndexSet &owned = dof_handler.locally_owned_dofs();
    std::vector<dealii::types::global_dof_index> dofs(fe.n_dofs_per_cell());
    dealii::FEValues<3>                          points(mapping,
                               fe,
                               dealii::Quadrature<3>(
                                 fe.get_unit_support_points()),
                               dealii::update_quadrature_points);
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          points.reinit(cell);
          cell->get_dof_indices(dofs);
          for (unsigned i = 0; i < dofs.size(); ++i)
            if (owned.is_element(dofs[i]))
              {
                const unsigned row = owned.index_within_set(dofs[i]);
                const unsigned c   = fe.system_to_component_index(i).first;
                const dealii::Tensor<1, 3> x =
                  points.quadrature_point(i) - centre;
                for (unsigned m = 0; m < 3; ++m)
                  (*modes)[m][row] = m == c ? 1.0 : 0.0;
                // Rotations about z, x, y: (-y, x, 0), (0, -z, y), (z, 0, -x).
                const double rz[3] = {-x[1], x[0], 0};
                const double rx[3] = {0, -x[2], x[1]};
                const double ry[3] = {x[2], 0, -x[0]};
                (*modes)[3][row]   = rz[c];
                (*modes)[4][row]   = rx[c];
                (*modes)[5][row]   = ry[c];
              }
        }
    list.set("null space: type", "pre-computed");
    list.set("null space: dimension", 6);
    list.set("null space: vectors", modes->Values());
    amg.initialize(matrix, list);
  }
} // namespace solver::numerics
