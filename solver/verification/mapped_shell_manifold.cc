// New points of a mapped shell, made on the reference shell.
#include "solver/verification/mapped_shell_manifold.h"

#include <deal.II/grid/manifold_lib.h>

#include <utility>
#include <vector>

namespace solver::verification
{
  MappedShellManifold::MappedShellManifold(PointMap map, PointMap inverse_map)
      : map_(std::move(map))
      , inverse_map_(std::move(inverse_map))
  {
  }

  std::unique_ptr<dealii::Manifold<3>>
  MappedShellManifold::clone() const
  {
    return std::make_unique<MappedShellManifold>(map_, inverse_map_);
  }

  dealii::Point<3>
  MappedShellManifold::get_new_point(
    const dealii::ArrayView<const dealii::Point<3>> &points,
    const dealii::ArrayView<const double>           &weights) const
  {
    std::vector<dealii::Point<3>> on_shell(points.size());
    for (unsigned i = 0; i < points.size(); ++i)
      on_shell[i] = inverse_map_(points[i]);
    static const dealii::SphericalManifold<3> sphere{dealii::Point<3>()};
    return map_(
      sphere.get_new_point(dealii::make_array_view(on_shell), weights));
  }
} // namespace solver::verification
