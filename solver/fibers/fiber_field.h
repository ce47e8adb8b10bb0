// The generated myofiber field: nodal values on one scalar Q1 DoFHandler,
// and the helix angle of a fiber, used by tests and the renderer.
#pragma once

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/trilinos_vector.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace solver::fibers
{
  /// One Laplace problem of the generation: its name and CG iterations.
  struct LaplaceStatistics
  {
    std::string name;         ///< "phi_epi", "psi", "xi", ...
    unsigned    n_iterations; ///< CG iterations to the solver tolerance
    double      wall_time;    ///< assembly, AMG set-up and solve [s]
  };

  /**
   * Myofiber directions and the rule-based potentials at the nodes of a
   * scalar Q1 DoFHandler (one value per mesh vertex). Every vector is a
   * ghosted TrilinosWrappers::MPI::Vector on the locally relevant dofs;
   * direction components are three scalar vectors (x, y, z).
   *
   * Conventions, fixed for the project (paper Sec. 2.1, eq. (1)):
   * - f0: the fiber direction, the circumferential direction rotated by the
   *   helix angle alpha about the transmural direction.
   * - s0: the sheet direction, transmural: along \f$\nabla\phi\f$ rotated by
   *   the sheetlet angle beta about f0 (s0 is along \f$\nabla\phi\f$ when
   *   beta = 0), pointing from the endocardium towards the epicardium.
   * - n0 = f0 x s0: the sheet-normal direction.
   * At every node (f0, s0, n0) is a right-handed orthonormal triple; between
   * nodes, a Q1 interpolant is not unit and must be renormalised. The signs
   * of f0 and s0 carry no meaning (f0 and -f0 are the same fiber).
   * - phi in [0, 1]: the transmural coordinate the method interpolates the
   *   angles with, 0 on the endocardium, 1 on the epicardium.
   * - psi in [0, 1]: apico-basal, 0 at the apex, 1 on the base.
   * - xi_hat in [0, 1]: normalised inter-ventricular distance, harmonic with
   *   1 on the LV endocardium, 0 on the RV endocardium and no flux through
   *   the epicardium and the base: ~1 across the LV free wall, ~0 across the
   *   RV free wall, a smooth transition across the septum (paper Sec. 2.2.3:
   *   it scales the active tension, T_a [xi_hat + C_r (1 - xi_hat)];
   *   Appendix B: it weights the base condition).
   * - phi_fast in [0, 1]: distance from the endocardium for the fast
   *   endocardial layer phi_fast <= epsilon (paper Sec. 2.2.1, Lee 2019):
   *   the transmural distance within each ventricle from xi (1 - xi in the
   *   LV, 1 + xi / 2 in the RV), 0 on both endocardia, 1 on the epicardium
   *   and on the septal surface xi = 0; the same for every method. (The
   *   Laplace solution 0 on both endocardia and 1 on the epicardium is
   *   below 1e-3 across the middle of the septum, far from any epicardium:
   *   it made the whole septum "endocardial".)
   *
   * Lifetime: the DoFHandler refers to the triangulation the field was
   * generated on, which must outlive the field.
   */
  struct FiberField
  {
    using Vector = dealii::TrilinosWrappers::MPI::Vector;

    std::shared_ptr<const dealii::DoFHandler<3>> dof_handler;

    std::array<Vector, 3> f0;
    std::array<Vector, 3> s0;
    std::array<Vector, 3> n0;
    Vector                phi;
    Vector                psi;
    Vector                xi_hat;
    Vector                phi_fast;
    /// Unit gradient of phi_fast (endocardium to epicardium), the same for
    /// every method: the transmural direction against which helix angles are
    /// measured (s0 differs from it by the sheetlet angle beta).
    std::array<Vector, 3> transmural;

    /// The apex vertex, where psi = 0 [m].
    dealii::Point<3> apex;

    /// The Laplace problems solved, in order.
    std::vector<LaplaceStatistics> laplace_solves;

    /// f0, s0 or n0 at a locally relevant dof.
    static dealii::Tensor<1, 3>
    at(const std::array<Vector, 3>    &direction,
       dealii::types::global_dof_index dof);

    /// The three component vectors of @p direction (f0, s0 or n0) as one
    /// ghosted vector of @p vector_dofs, a Q1^3 DoFHandler on the same
    /// triangulation: a vector field for VTU files (ParaView's glyphs).
    Vector
    as_vector_field(const std::array<Vector, 3> &direction,
                    const dealii::DoFHandler<3> &vector_dofs) const;
  };

  /**
   * Helix angle of a fiber: the angle, in the plane normal to the transmural
   * direction t, between the fiber's projection and the circumferential
   * direction \f$c = l\times t\f$, where l is the apico-basal direction made
   * normal to t:
   * \f[ \alpha = \arctan\frac{f\cdot l}{f\cdot c} \in (-\pi/2, \pi/2]. \f]
   * Sign convention: with t pointing outwards (endocardium to epicardium) and
   * l from the apex to the base, alpha > 0 is a right-handed helix about the
   * long axis (endocardium, paper alpha_endo = +60 deg) and alpha < 0 a
   * left-handed one (epicardium, -60 deg). f and -f give the same angle.
   *
   * @param[in] fiber f, nonzero.
   * @param[in] transmural t, outwards, nonzero.
   * @param[in] apicobasal l, towards the base, not parallel to t.
   * @return alpha [rad]
   */
  double
  helix_angle(const dealii::Tensor<1, 3> &fiber,
              const dealii::Tensor<1, 3> &transmural,
              const dealii::Tensor<1, 3> &apicobasal);
} // namespace solver::fibers
