// The mechanics step with the cavity volumes imposed and the cavity
// pressures as Lagrange multipliers (paper Sec. 3.2, eq. (Msi), Appendix C).
#pragma once

#include "solver/geometry/cavity_volume.h"
#include "solver/mechanics/mechanics_solver.h"

#include <array>
#include <functional>
#include <optional>

namespace solver::coupling
{
  /// Newton settings of the saddle-point problem (subsection "coupling").
  struct SaddlePointParameters
  {
    /// ||delta d|| <= tol ||d|| and |delta p_k| <= tol max(|p_k|, 1 mmHg)
    /// (the paper's increment criterion) [-].
    double increment_tolerance = 1e-8;
    /// |V3D_k(d) - V_k| <= tol V_k at convergence [-].
    double   volume_tolerance = 1e-8;
    unsigned max_iterations   = 25;
  };

  /// One volume-constrained solve.
  struct ConstrainedStepReport
  {
    mechanics::NewtonReport newton;        ///< residual norms are ||r_d|| [N]
    std::vector<double>     volume_errors; ///< max_k |V3D_k - V_k| / V_k
    std::array<double, 2>   pressures{{0, 0}}; ///< p_LV, p_RV [Pa]
    std::array<double, 2>   volumes{{0, 0}};   ///< V3D at the solution [m^3]
  };

  /**
   * Solves, for one time step (or a static state),
   * \f[ \mathbf r_d(\mathbf d, p_{LV}, p_{RV}) = \mathbf 0, \qquad
   *     V^{3D}_k(\mathbf d) = V_k \quad (k = LV, RV), \f]
   * with Newton's method on (d, p_LV, p_RV). Each iteration solves the
   * bordered system
   * \f[ \begin{pmatrix} K & L_{LV} & L_{RV}\\ g_{LV}^T & 0 & 0\\
   *     g_{RV}^T & 0 & 0\end{pmatrix}
   *     \begin{pmatrix}\delta\mathbf d\\ \delta p_{LV}\\ \delta p_{RV}
   *     \end{pmatrix} = -\begin{pmatrix}\mathbf r_d\\ V^{3D}_{LV}-V_{LV}\\
   *     V^{3D}_{RV}-V_{RV}\end{pmatrix} \f]
   * (K the mechanics tangent, L_k = dr_d/dp_k, g_k = dV^{3D}_k/dd) by the
   * Schur complement: v = -K^{-1} r_d, w_k = K^{-1} L_k (three solves with
   * one preconditioner), then the 2x2 system
   * \f$ \sum_k (g_j\cdot w_k)\,\delta p_k = g_j\cdot v + V^{3D}_j - V_j \f$,
   * and \f$ \delta\mathbf d = v - \sum_k w_k\,\delta p_k \f$. (The closed
   * form printed in the paper's Appendix C has sign slips in the numerators;
   * we solve the 2x2 system directly.) Valve states need no special case:
   * the targets come from the circulation, whatever its phase.
   *
   * A ventricle without a cavity (std::nullopt) keeps its pressure fixed:
   * the 1x1 reduction (LV-only problems, tests).
   *
   * The targets may also depend on the pressures, V_k = V^0D_k(p) (the
   * circulation advanced over the step with the step's own pressures: the
   * monolithic 3D-0D coupling, docs/coupling.md). The constraint rows then
   * read g_j^T delta d - sum_k D_jk delta p_k = -(V3D_j - V^0D_j(p)) with
   * D = dV^0D/dp, so the 2x2 system gains +D_jk; Newton stays quadratic
   * in (d, p) and needs no extra 3D solve.
   */
  class VolumeConstrainedMechanics
  {
  public:
    using Vector = mechanics::MechanicsSolver::Vector;

    /// @param[in] mechanics Not owned; its pressures are the multipliers.
    VolumeConstrainedMechanics(
      mechanics::MechanicsSolver                          &mechanics,
      std::array<std::optional<geometry::CavityVolume>, 2> cavities,
      const SaddlePointParameters                         &parameters = {});

    /// The volumes V3D_k of the current displacement [m^3] (0 without a
    /// cavity).
    std::array<double, 2>
    volumes() const;

    /// dV_j/dp_k [m^3/Pa].
    using VolumeDerivative = std::array<std::array<double, 2>, 2>;
    /// The target volumes [m^3] at the pressures [Pa], and their derivative.
    using VolumeLaw = std::function<
      std::array<double, 2>(const std::array<double, 2> &pressures,
                            VolumeDerivative            &derivative)>;

    /**
     * One step of size @p time_step [s] to the target volumes [m^3], from
     * d^n and the mechanics solver's current pressures (the initial
     * multipliers); on success the mechanics history moves on and its
     * pressures are the new multipliers.
     * @throws mechanics::NewtonDivergence naming the time, with the last
     *   accepted state left in place.
     */
    ConstrainedStepReport
    solve_step(double time_step, const std::array<double, 2> &target_volumes);

    /// As above, with the targets V_k = @p law(p) evaluated at every
    /// iterate's pressures (the monolithic coupling).
    ConstrainedStepReport
    solve_step(double time_step, const VolumeLaw &law);

    /// The linearized solve of one Newton iteration at displacement @p u
    /// (ghosted): (delta d, delta p_LV, delta p_RV) by the Schur complement.
    /// Public for the test against a direct solve of the bordered system.
    std::pair<Vector, std::array<double, 2>>
    linearized_increment(const Vector                &u,
                         const std::array<double, 2> &target_volumes,
                         mechanics::NewtonReport     &report);

  private:
    class NewtonStep;

    mechanics::MechanicsSolver                          &mechanics_;
    std::array<std::optional<geometry::CavityVolume>, 2> cavities_;
    SaddlePointParameters                                parameters_;
    std::array<double, 2> pressures_{{0, 0}}; ///< current multipliers [Pa]
  };
} // namespace solver::coupling
