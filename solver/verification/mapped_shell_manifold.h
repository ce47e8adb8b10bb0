// The curved geometry of a mesh mapped from the reference hemispherical
// shell (hemispherical_shell.h): a new point is made on the shell, where the
// mesh was refined on its spheres, and carried over by the same map.
#pragma once

#include <deal.II/base/point.h>
#include <deal.II/grid/manifold.h>

#include <functional>
#include <memory>

namespace solver::verification
{
  /**
   * The manifold of the image of the reference shell 1 <= |p| <= 2 under a
   * smooth one-to-one map: get_new_point() pulls the points back with
   * @p inverse_map, takes the spherical manifold's new point (centre 0,
   * the one the reference shell is refined with) and pushes it forward
   * with @p map. On every cell, face and edge of a create_mapped_shell()
   * mesh, a MappingQ of degree k then puts its support points where a
   * refinement would put vertices: on the true surfaces, the geometry
   * interpolated at degree k instead of trilinearly.
   */
  class MappedShellManifold : public dealii::Manifold<3>
  {
  public:
    using PointMap = std::function<dealii::Point<3>(const dealii::Point<3> &)>;

    MappedShellManifold(PointMap map, PointMap inverse_map);

    std::unique_ptr<dealii::Manifold<3>>
    clone() const override;

    dealii::Point<3>
    get_new_point(
      const dealii::ArrayView<const dealii::Point<3>> &points,
      const dealii::ArrayView<const double>           &weights) const override;

  private:
    PointMap map_;
    PointMap inverse_map_;
  };
} // namespace solver::verification
