#include "solver/coupling/point_transfer.h"

#include <deal.II/numerics/vector_tools_evaluate.h>

#include <stdexcept>

namespace solver::coupling
{
  PointTransfer::PointTransfer(const dealii::DoFHandler<3>         &source,
                               const std::vector<dealii::Point<3>> &points)
      : source_(source)
      , mapping_(1)
      , evaluation_(1e-8)
  {
    evaluation_.reinit(points, source.get_triangulation(), mapping_);
    if (!evaluation_.all_points_found())
      throw std::runtime_error(
        "intergrid transfer: a point of the target mesh lies outside the "
        "source mesh (the meshes must cover the same domain)");
  }

  std::vector<double>
  PointTransfer::values(const dealii::TrilinosWrappers::MPI::Vector &field)
  {
    return dealii::VectorTools::point_values<1>(evaluation_, source_, field);
  }
} // namespace solver::coupling
