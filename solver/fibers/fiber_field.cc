// Nodal access and the helix angle of a fiber.
#include "solver/fibers/fiber_field.h"

#include <deal.II/base/numbers.h>
#include <deal.II/dofs/dof_tools.h>

#include <cmath>

namespace solver::fibers
{
  dealii::Tensor<1, 3>
  FiberField::at(const std::array<Vector, 3>          &direction,
                 const dealii::types::global_dof_index dof)
  {
    dealii::Tensor<1, 3> value;
    for (unsigned d = 0; d < 3; ++d)
      value[d] = direction[d][dof];
    return value;
  }

  double
  helix_angle(const dealii::Tensor<1, 3> &fiber,
              const dealii::Tensor<1, 3> &transmural,
              const dealii::Tensor<1, 3> &apicobasal)
  {
    Assert(fiber.norm() > 0 && transmural.norm() > 0,
           dealii::ExcMessage("zero fiber or transmural direction"));
    const dealii::Tensor<1, 3> t = transmural / transmural.norm();
    dealii::Tensor<1, 3>       l = apicobasal - (apicobasal * t) * t;
    Assert(l.norm() > 0,
           dealii::ExcMessage("apico-basal direction parallel to transmural"));
    l /= l.norm();
    const dealii::Tensor<1, 3> c = dealii::cross_product_3d(l, t);

    double alpha = std::atan2(fiber * l, fiber * c);
    if (alpha > dealii::numbers::PI / 2)
      alpha -= dealii::numbers::PI;
    else if (alpha <= -dealii::numbers::PI / 2)
      alpha += dealii::numbers::PI;
    return alpha;
  }
  FiberField::Vector
  FiberField::as_vector_field(const std::array<Vector, 3> &direction,
                              const dealii::DoFHandler<3> &vector_dofs) const
  {
    Vector owned(vector_dofs.locally_owned_dofs(),
                 vector_dofs.get_communicator());
    auto   scalar_cell = dof_handler->begin_active();
    for (const auto &cell : vector_dofs.active_cell_iterators())
      {
        if (cell->is_locally_owned())
          for (unsigned v = 0; v < cell->n_vertices(); ++v)
            for (unsigned c = 0; c < 3; ++c)
              {
                const auto dof = cell->vertex_dof_index(v, c);
                if (owned.in_local_range(dof))
                  owned(dof) =
                    direction[c](scalar_cell->vertex_dof_index(v, 0));
              }
        ++scalar_cell;
      }
    owned.compress(dealii::VectorOperation::insert);
    dealii::IndexSet relevant;
    dealii::DoFTools::extract_locally_relevant_dofs(vector_dofs, relevant);
    Vector ghosted(vector_dofs.locally_owned_dofs(),
                   relevant,
                   vector_dofs.get_communicator());
    ghosted = owned;
    return ghosted;
  }
} // namespace solver::fibers
