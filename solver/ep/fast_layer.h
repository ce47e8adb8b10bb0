// The fast endocardial layer phi_fast <= epsilon (paper Sec. 2.2.1, the
// surrogate of the Purkinje network after Lee et al. 2019) as the monodomain
// sees it, evaluated at the nodes so that it keeps at least one element layer
// on any mesh.
#pragma once

#include "solver/fibers/fiber_field.h"

#include <array>

namespace solver::ep
{
  /**
   * The layer as a nodal indicator chi_i = 1 where phi_fast <= epsilon at
   * node i, else 0, interpolated by the Q1 basis: the conductivities are
   * sigma_k = sigma_k,myo + chi_h (sigma_k,fast - sigma_k,myo) (paper eq.
   * for sigma_k(phi_fast), Sec. 2.2.1).
   *
   * Why at the nodes: phi_fast is the transmural distance (0 on both
   * endocardia, 1 on the epicardium), so phi_fast <= 0.01 is a layer of 1 %
   * of the wall, 0.1 mm in a 10 mm LV wall. Tested at the Gauss points of
   * a Q1 hexahedron of size h, the first point lies 0.21 h from the
   * endocardium: 0.16 mm on the paper's 0.75 mm EP mesh, already outside the
   * layer, and the layer vanishes (the more so on coarser meshes). At the
   * nodes, every endocardial node is in it (phi_fast = 0 there), so the
   * layer is the larger of the epsilon-layer and one element, with chi_h
   * falling linearly to 0 across that element: an effective thickness of
   * about max(epsilon * wall, h / 2) that tends to the paper's layer as h
   * decreases.
   */
  class FastLayer
  {
  public:
    using Vector = fibers::FiberField::Vector;

    /// @param[in] fibers phi_fast on a scalar Q1 DoFHandler (not owned).
    /// @param[in] threshold epsilon [-].
    FastLayer(const fibers::FiberField &fibers, double threshold);

    /// chi at the nodes (ghosted, on the fibers' DoFHandler).
    const Vector &
    indicator() const
    {
      return indicator_;
    }

    /// The layer's extent, per ventricle (0 LV, 1 RV).
    struct Extent
    {
      std::array<double, 2> volume{{0, 0}};           ///< int chi_h [m^3]
      std::array<double, 2> endocardial_area{{0, 0}}; ///< [m^2]
      /// volume / endocardial area, the mean thickness [m].
      std::array<double, 2> thickness{{0, 0}};
      /// Endocardial faces (of the mesh) and of them those whose every
      /// node is in the layer.
      unsigned long endocardial_faces = 0, covered_faces = 0;
    };

    /// Integrates chi_h: a cell counts to the LV where the mean xi_hat of
    /// its nodes is >= 1/2, else to the RV. Collective.
    Extent
    extent() const;

  private:
    const fibers::FiberField &fibers_;
    Vector                    indicator_;
  };
} // namespace solver::ep
