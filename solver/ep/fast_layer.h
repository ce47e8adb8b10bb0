// The fast endocardial layer phi_fast <= epsilon (paper Sec. 2.2.1, the
// surrogate of the Purkinje network after Lee et al. 2019) as the monodomain
// sees it: the epsilon-layer itself, homogenized into the elements that hold
// it, so that its conductance does not depend on the mesh.
#pragma once

#include "solver/fibers/fiber_field.h"

#include <array>
#include <vector>

namespace solver::ep
{
  /**
   * The layer as a volume fraction theta_K per cell: the part of cell K
   * where the Q1 interpolant of phi_fast is <= epsilon. The conductivities
   * of the cell are the volume (parallel-conductor) average
   * sigma_k = sigma_k,myo + theta_K (sigma_k,fast - sigma_k,myo) (paper
   * eq. for sigma_k(phi_fast), Sec. 2.2.1).
   *
   * Why: phi_fast is the transmural distance (0 on both endocardia, 1 on
   * the epicardium), so phi_fast <= 0.01 is a layer of about 1 % of the
   * wall (epsilon / |grad phi_fast|, 0.05 mm in the default LV), far thinner
   * than any affordable element. Tested at the Gauss points it vanishes
   * (the first point of a Q1 cell of size h lies 0.21 h inside); tested at
   * the nodes it becomes one element thick and its conductance grows with
   * h. Averaged over the cells it keeps on every mesh the paper's thickness
   * and the current it carries along the endocardium (its sheet conductance,
   * (sigma_fast - sigma_myo) times that thickness): the parallel average is
   * exact for conduction along the layer, which is its role; across it the
   * series (harmonic) average would apply, in a direction the front crosses
   * in a fraction of a millisecond.
   */
  class FastLayer
  {
  public:
    /// @param[in] fibers phi_fast on a scalar Q1 DoFHandler (not owned).
    /// @param[in] threshold epsilon [-].
    FastLayer(const fibers::FiberField &fibers, double threshold);

    /// theta_K of a locally owned or ghost cell, indexed by its
    /// active_cell_index().
    double
    fraction(const unsigned int active_cell_index) const
    {
      return fraction_[active_cell_index];
    }

    /// The layer's extent, per ventricle (0 LV, 1 RV).
    struct Extent
    {
      std::array<double, 2> volume{{0, 0}};           ///< sum theta_K |K| [m^3]
      std::array<double, 2> endocardial_area{{0, 0}}; ///< [m^2]
      /// volume / endocardial area, the mean thickness [m].
      std::array<double, 2> thickness{{0, 0}};
      /// Endocardial faces (of the mesh) and of them those whose cell holds
      /// part of the layer.
      unsigned long endocardial_faces = 0, covered_faces = 0;
      /// Cells holding part of the layer.
      unsigned long cells = 0;
    };

    /// Sums theta_K |K|: a cell counts to the LV where the mean xi_hat of
    /// its nodes is >= 1/2, else to the RV. Collective.
    Extent
    extent() const;

  private:
    const fibers::FiberField &fibers_;
    std::vector<double>       fraction_;
  };

  /**
   * The part of the unit cube [0,1]^3 where the trilinear function with the
   * given vertex values (deal.II's lexicographic vertex order) is <=
   * threshold. Exact along the reference direction in which the function
   * changes most (a trilinear function is linear along each), integrated
   * across it by an 8 x 8 Gauss rule.
   */
  double
  sublevel_fraction(const std::array<double, 8> &vertex_values,
                    double                       threshold);
} // namespace solver::ep
