// Geometry, fibers and output probes of the cardiac mechanics benchmark of
// Land et al. 2015 (Proc R Soc A 471:20150641), in SI units (metres).
// Needs deal.II (p4est, Trilinos) and MPI.
#pragma once

#include "solver/mechanics/material_frame.h"

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/base/types.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/trilinos_vector.h>

#include <array>
#include <vector>

/**
 * The three problems of the cardiac mechanics benchmark
 * (Land et al. 2015, Proc R Soc A 471:20150641): the beam of
 * Problem 1 and the truncated ellipsoid of Problems 2 and 3, their boundary
 * ids, the fiber field of Problem 3 and the probes that produce the
 * benchmark's outputs (deformed points and lines). The paper gives lengths
 * in mm; everything here is in metres.
 */
namespace solver::verification::land2015
{
  using mechanics::MaterialFrame;

  /// @name Boundary ids of the beam (Problem 1)
  /// @{
  constexpr dealii::types::boundary_id beam_clamped  = 0; ///< x = 0
  constexpr dealii::types::boundary_id beam_pressure = 1; ///< z = 0 (bottom)
  constexpr dealii::types::boundary_id beam_free     = 2; ///< the others
  /// @}

  /// @name Boundary ids of the truncated ellipsoid (Problems 2 and 3)
  /// @{
  constexpr dealii::types::boundary_id ellipsoid_endocardium = 0;
  constexpr dealii::types::boundary_id ellipsoid_epicardium  = 1;
  constexpr dealii::types::boundary_id ellipsoid_base        = 2; ///< z = 5 mm
  /// @}

  /// @name Dimensions [m] (Problems 1 to 3)
  /// @{
  constexpr double beam_length = 10e-3; ///< along x
  constexpr double beam_width  = 1e-3;  ///< along y
  constexpr double beam_height = 1e-3;  ///< along z
  /// Short (x, y) and long (z) radii of the endocardium and epicardium.
  constexpr double endocardial_short_radius = 7e-3;
  constexpr double endocardial_long_radius  = 17e-3;
  constexpr double epicardial_short_radius  = 10e-3;
  constexpr double epicardial_long_radius   = 20e-3;
  /// The base plane z = 5 mm truncating both ellipsoids.
  constexpr double base_height = 5e-3;
  /// @}

  /// @name Key reference points [m] (the benchmark outputs)
  /// @{
  /// The beam point whose deflection Problem 1 reports: (10, 0.5, 1) mm.
  dealii::Point<3>
  beam_tip();

  /// The endocardial apex (0, 0, -17) mm.
  dealii::Point<3>
  endocardial_apex();

  /// The epicardial apex (0, 0, -20) mm.
  dealii::Point<3>
  epicardial_apex();
  /// @}

  // ---------------------------------------------------------------------
  // Problem 1: the beam
  // ---------------------------------------------------------------------

  /**
   * The beam \f$[0, 10] \times [0, 1] \times [0, 1]\f$ mm of Problem 1 in
   * metres: a coarse mesh of 10 x 1 x 1 unit cubes (1 mm edges), refined
   * globally @p refinement times, hence
   * \f$(10 \cdot 2^r) \times 2^r \times 2^r\f$ hexahedra of edge
   * \f$2^{-r}\f$ mm. Boundary ids: beam_clamped on x = 0, beam_pressure on
   * z = 0 (the face that carries the follower pressure), beam_free on the
   * other four faces. The fibers run along x everywhere
   * (beam_material_frame()).
   *
   * @param[out] triangulation Must be empty; its communicator is kept.
   * @param[in] refinement Number of global refinements r of the coarse mesh.
   * @throws core::InputError if the triangulation is not empty.
   */
  void
  create_beam(dealii::parallel::distributed::Triangulation<3> &triangulation,
              unsigned int                                     refinement);

  /// Number of cells of create_beam() at @p refinement: \f$10 \cdot 8^r\f$.
  unsigned long
  n_beam_cells(unsigned int refinement);

  /// The beam's frame: f0 = e_x, s0 = e_y, n0 = e_z (Problem 1).
  MaterialFrame
  beam_material_frame(const dealii::Point<3> &X);

  /**
   * Reference points of the deflection line of Problem 1, the top edge
   * line y = 0.5 mm, z = 1 mm from the clamped end x = 0 to the free end
   * x = 10 mm, which ends at beam_tip(). Evenly spaced in x.
   *
   * @param[in] n_points At least 2.
   * @throws core::InputError if @p n_points < 2.
   */
  std::vector<dealii::Point<3>>
  beam_deflection_line(unsigned int n_points);

  // ---------------------------------------------------------------------
  // Problems 2 and 3: the truncated ellipsoid
  // ---------------------------------------------------------------------

  /// Short radius \f$r_s(t) = 7 + 3t\f$ mm at transmural coordinate t [m].
  inline double
  short_radius(const double t)
  {
    return endocardial_short_radius +
           (epicardial_short_radius - endocardial_short_radius) * t;
  }

  /// Long radius \f$r_l(t) = 17 + 3t\f$ mm at transmural coordinate t [m].
  inline double
  long_radius(const double t)
  {
    return endocardial_long_radius +
           (epicardial_long_radius - endocardial_long_radius) * t;
  }

  /// The largest \f$\mu\f$ at transmural coordinate t, on the base:
  /// \f$\mu_{base}(t) = -\arccos(5\,\mathrm{mm} / r_l(t))\f$.
  double
  base_mu(double t);

  /**
   * The point of the ellipsoidal family at (t, mu, theta) (the benchmark's
   * parametrisation, Problems 2 and 3): \f[ x = r_s(t) \sin\mu \cos\theta,\quad
   *   y = r_s(t) \sin\mu \sin\theta,\quad
   *   z = r_l(t) \cos\mu,
   * \f]
   * with t in [0, 1] (0 endocardium, 1 epicardium) and
   * \f$\mu \in [-\pi, \mu_{base}(t)]\f$ for the myocardium. [m]
   */
  dealii::Point<3>
  ellipsoid_point(double t, double mu, double theta);

  /**
   * The truncated ellipsoidal shell of Problems 2 and 3 in metres, all
   * hexahedral and conforming. Boundary ids: ellipsoid_endocardium,
   * ellipsoid_epicardium, ellipsoid_base (z = 5 mm).
   *
   * Construction: a hemispherical shell \f$1 \le \rho \le 2\f$, z <= 0, of
   * 5 coarse cells (the lower half of the 6-cell cube-sphere shell: the
   * bottom cube face and four half side faces, one cell through the wall),
   * is refined @p refinement times with its spherical manifold, then every
   * vertex is moved by the smooth map from the sphere (radius
   * \f$\rho\f$, polar angle \f$\alpha \in [0, \pi/2]\f$ from the south pole,
   * azimuth \f$\phi\f$) onto the ellipsoidal shell:
   * \f$t = \rho - 1\f$,
   * \f$\beta = \alpha\,(\pi - \arccos(5/r_l(t)))/(\pi/2)\f$,
   * \f[
   *   (x, y) = r_s(t) \frac{\sin\beta}{\sin\alpha}\,\frac{(p_x, p_y)}{\rho},
   *   \quad z = -r_l(t)\cos\beta,
   * \f]
   * i.e. the parametrisation of ellipsoid_point() with \f$\mu = -\pi + \beta\f$
   * and \f$\theta = \phi + \pi\f$. The ratio \f$\sin\beta / \sin\alpha\f$ is
   * smooth at the apex, which is a regular vertex in the middle of the bottom
   * cube face (no degenerate cells there). Vertices on the inner/outer sphere
   * land on the endocardium/epicardium, those on the equator on the base plane,
   * exactly up to rounding.
   *
   * The result has no manifold: cells are trilinear, the vertices
   * interpolate the true surfaces and the geometry converges with O(h^2)
   * under @p refinement. Refinement levels are nested in the reference
   * sphere, not on the ellipsoid: refine through @p refinement, not by
   * refining the returned triangulation (new vertices would not lie on the
   * ellipsoid). The distributed triangulation holds the refined mesh as its
   * coarse mesh, 5 * 8^r cells.
   *
   * @param[out] triangulation Must be empty; its communicator is kept.
   * @param[in] refinement Number of global refinements of the 5-cell shell.
   * @throws core::InputError if the triangulation is not empty.
   */
  void
  create_ellipsoid(
    dealii::parallel::distributed::Triangulation<3> &triangulation,
    unsigned int                                     refinement);

  /// Number of cells of create_ellipsoid() at @p refinement: \f$5 \cdot
  /// 8^r\f$.
  unsigned long
  n_ellipsoid_cells(unsigned int refinement);

  /**
   * Volume of the solid ellipsoid \f$(x^2+y^2)/a^2 + z^2/c^2 \le 1\f$ below
   * the plane \f$z = h\f$, \f$-c \le h \le c\f$:
   * \f$V = \pi a^2 \left[(h + c) - (h^3 + c^3)/(3c^2)\right]\f$. [m^3]
   */
  double
  truncated_ellipsoid_volume(double short_radius,
                             double long_radius,
                             double height);

  /// Volume of the myocardium of Problems 2 and 3: the epicardial minus the
  /// endocardial truncated ellipsoid (3.2347e-6 m^3; the cavity is 2.4921e-6
  /// m^3). [m^3]
  double
  ellipsoid_myocardial_volume();

  /// Ellipsoidal coordinates of a point (see ellipsoid_point()).
  struct EllipsoidCoordinates
  {
    double t;     ///< transmural, in [0, 1] (clamped)
    double mu;    ///< in [-pi, 0]; -pi at the apex
    double theta; ///< in (-pi, pi]; 0 on the axis x = y = 0
  };

  /**
   * The ellipsoidal coordinates of @p X: t is the unique root of
   * \f$(x^2+y^2)/r_s(t)^2 + z^2/r_l(t)^2 = 1\f$ (the left side decreases
   * monotonically in t), by safeguarded Newton, clamped to [0, 1];
   * \f$\mu = -\mathrm{atan2}(\rho / r_s, z / r_l)\f$ with
   * \f$\rho = \sqrt{x^2+y^2}\f$, \f$\theta = \mathrm{atan2}(-y, -x)\f$.
   * On the axis (\f$\rho = 0\f$), where theta is undefined, theta = 0.
   */
  EllipsoidCoordinates
  ellipsoid_coordinates(const dealii::Point<3> &X);

  /// The transmural coordinate t in [0, 1] of @p X (0 endocardium, 1
  /// epicardium, clamped), as in ellipsoid_coordinates().
  double
  ellipsoid_transmural_coordinate(const dealii::Point<3> &X);

  /// Helix angle of Problem 3 (the benchmark's Problem 3): linear through the
  /// wall, \f$\alpha(t) = 90^\circ - 180^\circ t\f$, +90 deg on the
  /// endocardium, -90 deg on the epicardium. [rad]
  double
  ellipsoid_helix_angle(double t);

  /**
   * The fiber frame (f0, s0, n0) of Problem 3 at @p X, orthonormal and
   * right-handed (\f$n_0 = f_0 \times s_0\f$). With (t, mu, theta) from
   * ellipsoid_coordinates():
   * - \f$e_\mu = \partial x/\partial\mu\f$ normalised: longitudinal,
   *   pointing from the apex to the base (its z component is >= 0);
   * - \f$e_\theta = \partial x/\partial\theta\f$ normalised: circumferential,
   *   \f$(\sin\theta, -\cos\theta, 0)\f$, counter-clockwise about +z, i.e.
   *   seen from the base looking towards the apex;
   * - \f$s_0\f$: the outward unit normal of the ellipsoid of the family
   *   through X, \f$\propto (\sin\mu\cos\theta / r_s, \sin\mu\sin\theta /
   *   r_s, \cos\mu / r_l)\f$, from endocardium to epicardium. It is
   *   orthogonal to both, and \f$e_\theta \times e_\mu = s_0\f$;
   * - \f$f_0 = \sin\alpha\, e_\mu + \cos\alpha\, e_\theta\f$ with
   *   \f$\alpha\f$ = ellipsoid_helix_angle(t): a positive helix angle is a
   *   right-handed rotation of the circumferential direction about the
   *   outward normal s0, towards the base. \f$f_0 = e_\mu\f$ on the
   *   endocardium, \f$e_\theta\f$ at midwall, \f$-e_\mu\f$ on the
   *   epicardium (the same fiber line as \f$e_\mu\f$);
   * - \f$n_0 = f_0 \times s_0\f$.
   *
   * On the axis (\f$\sin\mu = 0\f$: the apex) \f$e_\theta\f$ has no limit;
   * the frame there is the limit along the meridian theta = 0 (x <= 0,
   * y = 0): \f$e_\mu = (-1, 0, 0)\f$, \f$e_\theta = (0, -1, 0)\f$,
   * \f$s_0 = (0, 0, -1)\f$. The benchmark's definition has the same
   * singularity; it affects the cells touching the axis only.
   *
   * @return {f0, s0, n0}.
   */
  std::array<dealii::Tensor<1, 3>, 3>
  ellipsoid_fiber_frame(const dealii::Point<3> &X);

  /// ellipsoid_fiber_frame() as the MaterialFrame of the mechanics solver.
  MaterialFrame
  ellipsoid_material_frame(const dealii::Point<3> &X);

  /**
   * Reference points on the meridian theta = 0 (the half plane y = 0,
   * x <= 0) at transmural coordinate @p t, from the apex
   * \f$\mu = -\pi\f$ to the base \f$\mu = \mu_{base}(t)\f$, evenly spaced in
   * mu. t = 0 gives the endocardial line, 1 the epicardial, 0.5 the midwall.
   * The first point is exactly (0, 0, -r_l(t)), the last has z = 5 mm.
   *
   * These points lie on the true ellipsoid; on the epicardium they are
   * O(h^2) outside the trilinear mesh, so probe them with
   * ProbeOptions::max_distance_outside > 0.
   *
   * @throws core::InputError if t is not in [0, 1] or @p n_points < 2.
   */
  std::vector<dealii::Point<3>>
  ellipsoid_line(double t, unsigned int n_points);

  // ---------------------------------------------------------------------
  // Probes
  // ---------------------------------------------------------------------

  /// How deformed_position() treats reference points outside the mesh.
  struct ProbeOptions
  {
    /// A point outside every cell, but within this distance of the mesh,
    /// takes the displacement of the nearest point of the mesh; farther
    /// points are an error. 0: the point must lie in a cell (up to 1e-10 in
    /// reference coordinates). [m]
    double max_distance_outside = 0;
  };

  /**
   * The deformed position \f$x = X + u(X)\f$ of the reference point @p X.
   * The rank owning a cell that contains X evaluates u there (the lowest
   * such rank if X lies on a partition boundary); the result is shared, so
   * every rank returns the same point. Collective over the communicator of
   * @p dof_handler.
   *
   * @param[in] dof_handler A vector-valued FE whose first three components
   *   are the displacement (further components, e.g. a pressure, are
   *   ignored), on a parallel::distributed::Triangulation.
   * @param[in] displacement Ghosted on the locally relevant dofs [m].
   * @param[in] X Reference point [m].
   * @param[in] mapping The mapping of the reference geometry.
   * @param[in] options See ProbeOptions.
   * @throws core::InputError if no rank finds X (within the options).
   */
  dealii::Point<3>
  deformed_position(const dealii::DoFHandler<3>                 &dof_handler,
                    const dealii::TrilinosWrappers::MPI::Vector &displacement,
                    const dealii::Point<3>                      &X,
                    const dealii::Mapping<3>                    &mapping,
                    const ProbeOptions                          &options = {});

  /**
   * deformed_position() of every reference point, with two collective
   * reductions in all (not one per point). Collective.
   *
   * @return The deformed points, in the order of @p reference_points, the
   *   same on every rank [m].
   * @throws core::InputError if some point is found by no rank.
   */
  std::vector<dealii::Point<3>>
  deformed_line(const dealii::DoFHandler<3>                 &dof_handler,
                const dealii::TrilinosWrappers::MPI::Vector &displacement,
                const dealii::Mapping<3>                    &mapping,
                const std::vector<dealii::Point<3>>         &reference_points,
                const ProbeOptions                          &options = {});
} // namespace solver::verification::land2015
