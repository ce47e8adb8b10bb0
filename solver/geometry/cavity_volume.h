// Ventricular cavity volume from a surface integral over its endocardium
// (paper Sec. 2.2.4, coupling conditions; Regazzoni et al. 2022, J Comput
// Phys; docs/geometry.md).
#pragma once

#include <deal.II/base/point.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/lac/trilinos_vector.h>

#include <array>
#include <optional>
#include <set>

namespace solver::geometry
{
  /// The lid of a cavity: the plane through point b with unit normal h.
  struct CavityLid
  {
    dealii::Point<3>     point;  ///< b [m]
    dealii::Tensor<1, 3> normal; ///< h, unit
  };

  /**
   * \f[ V(\mathbf d) = -\int_{\Gamma_0^{endo}} J\,
   *   \big((\mathbf h\otimes\mathbf h)(\mathbf X+\mathbf d-\mathbf b)\big)
   *   \cdot\mathbf F^{-T}\mathbf N \, d\Gamma_0 \f]
   * with N the outward normal of the myocardium (pointing into the cavity,
   * hence the minus sign). Exact for a cavity closed by the plane through b
   * orthogonal to h, since div((h x h)(x - b)) = 1 and the integrand
   * vanishes on that plane. Units: m^3.
   */
  class CavityVolume
  {
  public:
    /// @param[in] endocardium boundary ids of the cavity's endocardium.
    /// @param[in] mapping the geometry, kept by reference: the trilinear one
    /// of the paper's meshes by default, a higher-order one on curved
    /// meshes (mechanics::MechanicsSolver::mapping()).
    CavityVolume(
      std::set<dealii::types::boundary_id> endocardium,
      const CavityLid                     &lid,
      const dealii::Mapping<3> &mapping = dealii::StaticMappingQ1<3>::mapping);

    /// On the reference configuration (d = 0).
    double
    reference(const dealii::parallel::distributed::Triangulation<3>
                &triangulation) const;

    /// On the configuration displaced by @p displacement, a ghosted vector
    /// of @p dof_handler (an FESystem of 3 FE_Q components).
    double
    displaced(const dealii::DoFHandler<3>                 &dof_handler,
              const dealii::TrilinosWrappers::MPI::Vector &displacement) const;

    /**
     * The lid of the ventricle whose endocardium meets the base: h is the
     * mean unit normal of the base faces, b the centroid of the vertices the
     * endocardium shares with the base (its basal ring).
     */
    /**
     * V(d) as displaced(), and its derivative dV/dd (the row of the volume
     * constraint in the 3D-0D saddle-point problem, paper Appendix C) into
     * @p gradient, reinitialized to the owned dofs of @p dof_handler:
     * \f[ \frac{\partial V}{\partial d_i} = -\int_{\Gamma_0^{endo}}
     *   (\mathbf h\cdot\boldsymbol\phi_i)(\mathbf h\cdot\mathbf c)
     *   + (\mathbf h\cdot(\mathbf x-\mathbf b))\,
     *   \mathbf h\cdot\delta\mathbf c[\boldsymbol\phi_i], \quad
     *   \delta\mathbf c[\boldsymbol\phi] = J\big((\mathbf F^{-T}:
     *   \nabla\boldsymbol\phi)\mathbf F^{-T}\mathbf N - \mathbf F^{-T}
     *   \nabla\boldsymbol\phi^T\mathbf F^{-T}\mathbf N\big) \f]
     * with c = J F^{-T} N. Units m^3 and m^2.
     */
    double
    displaced_with_gradient(
      const dealii::DoFHandler<3>                 &dof_handler,
      const dealii::TrilinosWrappers::MPI::Vector &displacement,
      dealii::TrilinosWrappers::MPI::Vector       &gradient) const;

    const CavityLid &
    lid() const
    {
      return lid_;
    }

    static CavityLid
    lid_from_base(
      const dealii::parallel::distributed::Triangulation<3> &triangulation,
      const std::set<dealii::types::boundary_id>            &endocardium,
      dealii::types::boundary_id                             base);

    /// The lid given as {bx, by, bz [mm], hx, hy, hz} (normalized here), or
    /// lid_from_base() when @p given is empty.
    static CavityLid
    lid_or_from_base(
      const std::optional<std::array<double, 6>>            &given,
      const dealii::parallel::distributed::Triangulation<3> &triangulation,
      const std::set<dealii::types::boundary_id>            &endocardium,
      dealii::types::boundary_id                             base);

  private:
    /// V(d), and dV/dd into @p gradient unless it is null.
    double
    integrate(const dealii::DoFHandler<3>                 &dof_handler,
              const dealii::TrilinosWrappers::MPI::Vector &displacement,
              dealii::TrilinosWrappers::MPI::Vector       *gradient) const;

    std::set<dealii::types::boundary_id> endocardium_;
    CavityLid                            lid_;
    const dealii::Mapping<3>            *mapping_;
  };
} // namespace solver::geometry
