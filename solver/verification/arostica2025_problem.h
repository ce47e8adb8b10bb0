// Geometry, fibers and probes of the cardiac elastodynamics benchmark of
// Arostica et al. (CMAME 435 (2025) 117485): the truncated prolate
// ellipsoid with its long axis along x (apex at -x), the linear helix-angle
// fibers and the two output points. SI units (metres).
#pragma once

#include "solver/geometry/cavity_volume.h"
#include "solver/mechanics/material_frame.h"

#include <deal.II/base/point.h>
#include <deal.II/base/types.h>
#include <deal.II/distributed/tria.h>

namespace solver::verification::arostica2025
{
  /// @name Boundary ids of the ellipsoid
  /// @{
  constexpr dealii::types::boundary_id endocardium = 0;
  constexpr dealii::types::boundary_id epicardium  = 1;
  constexpr dealii::types::boundary_id base        = 2; ///< the "top"
  /// @}

  /// @name Dimensions [m]: short radii (y, z) and long radii (x)
  /// @{
  constexpr double endocardial_short_radius = 25e-3;
  constexpr double epicardial_short_radius  = 35e-3;
  constexpr double endocardial_long_radius  = 90e-3;
  constexpr double epicardial_long_radius   = 97e-3;
  /// @}

  /// The truncation: mu_base = -acos(5/17) on the endocardium and
  /// -acos(5/20) on the epicardium (the benchmark's; Land et al. 2015's
  /// values). [rad]
  double
  endocardial_base_mu();
  double
  epicardial_base_mu();

  /// r_s(t), r_l(t): linear from the endocardium (t = 0) to the epicardium
  /// (t = 1) [m].
  double
  short_radius(double t);
  double
  long_radius(double t);

  /**
   * The point at (t, mu, theta), \f$\mu\in[-\pi,\mu_{base}(t)]\f$:
   * \f[ x = r_l(t)\cos\mu,\quad y = r_s(t)\sin\mu\cos\theta,\quad
   *     z = r_s(t)\sin\mu\sin\theta. \f]
   * The base is the cone through the two rims (mu_base on the endo- and
   * epicardium), the segment joining them revolved about x: the rims lie
   * at x = 26.47 and 24.25 mm, not in one plane. [m]
   */
  dealii::Point<3>
  ellipsoid_point(double t, double mu, double theta);

  /// mu where the ellipsoid of the family at @p t meets the base [rad].
  double
  base_mu(double t);

  /**
   * The myocardium in metres, all hexahedral: the 5-cell hemispherical
   * shell (hemispherical_shell.h) refined @p refinement times and mapped
   * onto the ellipsoidal shell as in land2015::create_ellipsoid (polar
   * angle from the south pole to mu + pi, stretched per transmural
   * coordinate), 2^r cells through the wall, 5 * 8^r in all. Boundary ids
   * endocardium, epicardium, base. Manifold 0 on every cell, face and
   * edge (MappedShellManifold): a MappingQ of degree k > 1 interpolates the
   * true surfaces at degree k; the Q1 mapping sees the vertices alone.
   */
  void
  create_ellipsoid(dealii::parallel::distributed::Triangulation<3> &tria,
                   unsigned int                                     refinement);

  /// Ellipsoidal coordinates of a point (see ellipsoid_point()).
  struct Coordinates
  {
    double t;     ///< transmural, in [0, 1] (clamped)
    double mu;    ///< in [-pi, 0]
    double theta; ///< in (-pi, pi]
  };

  /// The coordinates of @p X: t the root of (y^2 + z^2)/r_s(t)^2 +
  /// x^2/r_l(t)^2 = 1 by bisection (the left side decreases in t), clamped.
  Coordinates
  coordinates(const dealii::Point<3> &X);

  /// The helix angle, linear through the wall: +60 deg on the endocardium,
  /// -60 deg on the epicardium, in the convention of material_frame(). [rad]
  double
  helix_angle(double t);

  /**
   * (f0, s0, n0) at @p X: with e_mu the unit meridian direction (apex to
   * base), e_theta the unit circumferential direction
   * \f$(0, \sin\theta, -\cos\theta)\f$ (that of land2015::
   * ellipsoid_fiber_frame, carried by the rotation taking its long axis z
   * to x: (x, y, z) = (Z, X, Y)),
   * s0 the outward normal of the family's ellipsoid through X (transmural),
   * \f$f_0=\sin\alpha\,e_\mu+\cos\alpha\,e_\theta\f$ and n0 = f0 x s0.
   */
  mechanics::MaterialFrame
  material_frame(const dealii::Point<3> &X);

  /// The output points p0 = (25, 30, 0) mm (mid-wall at the base) and
  /// p1 = (0, 30, 0) mm (mid-wall on the equator) [m].
  dealii::Point<3>
  p0();
  dealii::Point<3>
  p1();

  /// The cavity's lid: the plane x = r_l,endo cos(mu_base,endo) of the
  /// endocardial rim, normal +x.
  geometry::CavityLid
  cavity_lid();

  /// The reference cavity volume, the endocardial ellipsoid below its rim
  /// (pi r_s^2 ((h + c) - (h^3 + c^3)/(3 c^2)), h the rim's x) [m^3].
  double
  reference_cavity_volume();
} // namespace solver::verification::arostica2025
