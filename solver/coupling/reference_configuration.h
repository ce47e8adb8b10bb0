// The stress-free reference configuration Omega_0 of an imaged, loaded
// geometry (paper Sec. 2.3, after Regazzoni et al. 2020 for the LV).
#pragma once

#include "solver/fibers/fiber_parameters.h"
#include "solver/mechanics/mechanics_parameters.h"

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/distributed/tria.h>

#include <functional>
#include <vector>

namespace solver::coupling
{
  /// Scene subsection "coupling/reference configuration" (paper Table A.6).
  struct ReferenceConfigurationParameters
  {
    /// Recover Omega_0 before the end-diastolic inflation; false: the
    /// imaged geometry is taken as stress free.
    bool recover;
    /// p~_LV, p~_RV: the cavity pressures of the imaged state [Pa].
    double lv_pressure, rv_pressure;
    /// T~_a: the scale of the residual active tension [Pa]; with C_r the
    /// residual state's T_a = T~_a P_0 [xi_hat + C_r (1 - xi_hat)], P_0 the
    /// force model's resting permissivity (docs/coupling.md says why).
    double residual_tension;
    double residual_contractility_ratio; ///< C_r [-]
    /// Stop when every vertex of the inflated Omega_0 is this close to its
    /// imaged position [m] (the scene gives mm).
    double   tolerance;
    unsigned max_iterations;
    /// Depth of the Anderson acceleration of the fixed point (0: plain).
    unsigned anderson_depth;
    unsigned load_steps; ///< of each inflation to p~

    static void
    declare(dealii::ParameterHandler &prm);
    /// @throws core::InputError naming the entry.
    void
    parse(dealii::ParameterHandler &prm);
  };

  /// One fixed-point iteration: max_i |x_i + d(x_i) - X_i| [m] and the
  /// Newton iterations of its inflation.
  struct ReferenceIteration
  {
    double   mismatch;
    unsigned newton_iterations;
  };

  /**
   * Finds Omega_0 such that the static problem (paper eq. (7)) on Omega_0,
   * loaded with p~_LV, p~_RV and the residual T_a, deforms it onto the
   * imaged geometry Omega_img. Fixed point on the vertex positions x (the
   * mesh is trilinear, so the vertices are the geometry):
   *
   *   x_0 = X,   x_{k+1} = x_k - (x_k + d_k(x_k) - X),
   *
   * accelerated by Anderson mixing of the last steps
   * (numerics::AndersonAcceleration; restarted whenever the mismatch grows),
   * where X are the imaged vertices and d_k the displacement of the static
   * inflation of the mesh with vertices x_k. The fibers are generated again
   * on every x_k: at convergence they are those of Omega_0 (the paper's
   * f0), and the load of Omega_0 gives back Omega_img to the tolerance.
   *
   * The mesh must be a coarse mesh (no refinements): its vertex numbering
   * is then that of every mesh BiventricleMesh builds from the same
   * parameters, so move_vertices() can carry Omega_0 to the EP mesh before
   * that mesh is refined.
   */
  class ReferenceConfiguration
  {
  public:
    /// @p residual_tension gives T_a at a point from its xi_hat [Pa].
    ReferenceConfiguration(const ReferenceConfigurationParameters &parameters,
                           const mechanics::MechanicsParameters   &mechanics,
                           const fibers::FiberParameters          &fibers,
                           std::function<double(double)> residual_tension);

    /**
     * Moves the vertices of @p mesh from the imaged geometry to Omega_0.
     * @return the iterations; the last one met the tolerance.
     * @throws mechanics::NewtonDivergence if an inflation fails, and
     *   std::runtime_error if max_iterations do not reach the tolerance
     *   (the mesh is left at the imaged geometry in both cases).
     */
    std::vector<ReferenceIteration>
    recover(dealii::parallel::distributed::Triangulation<3> &mesh) const;

    /// Sets the level-0 vertices of @p mesh (one built like the mesh of
    /// recover(), not yet refined) to @p positions.
    static void
    move_vertices(dealii::parallel::distributed::Triangulation<3> &mesh,
                  const std::vector<dealii::Point<3>>             &positions);

  private:
    ReferenceConfigurationParameters parameters_;
    mechanics::MechanicsParameters   mechanics_;
    fibers::FiberParameters          fibers_;
    std::function<double(double)>    residual_tension_;
  };
} // namespace solver::coupling
