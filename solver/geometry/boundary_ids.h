// Boundary ids of the biventricular mesh (paper Fig. 1a: Gamma_epi,
// Gamma_endo^LV, Gamma_endo^RV, Gamma_base), used by every 3D module.
#pragma once

#include <deal.II/base/types.h>

#include <string_view>

namespace solver::geometry
{
  namespace boundary_id
  {
    constexpr dealii::types::boundary_id epicardium     = 0;
    constexpr dealii::types::boundary_id lv_endocardium = 1;
    /// RV endocardium on the free wall.
    constexpr dealii::types::boundary_id rv_endocardium_free_wall = 2;
    /// RV endocardium on the septum (the RV side of the septum).
    constexpr dealii::types::boundary_id rv_endocardium_septum = 3;
    constexpr dealii::types::boundary_id base                  = 4;
    constexpr unsigned                   n_ids                 = 5;
  } // namespace boundary_id

  /// The ventricle whose endocardium a boundary id is: 0 LV, 1 RV (free
  /// wall or septal side), -1 not an endocardium.
  constexpr int
  endocardium_ventricle(const dealii::types::boundary_id id)
  {
    return id == boundary_id::lv_endocardium ? 0
           : id == boundary_id::rv_endocardium_free_wall ||
               id == boundary_id::rv_endocardium_septum
             ? 1
             : -1;
  }

  /// Name of a boundary id, as in VTU files and messages.
  std::string_view
  boundary_name(dealii::types::boundary_id id);
} // namespace solver::geometry
