// The Arostica 2025 ellipsoid: built in a frame with the long axis along z
// (as land2015_problems.cc) and rotated, (x, y, z) = (Z, X, Y).
#include "solver/verification/arostica2025_problem.h"

#include "solver/core/input_error.h"
#include "solver/verification/hemispherical_shell.h"
#include "solver/verification/mapped_shell_manifold.h"

#include <deal.II/base/numbers.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria.h>

#include <algorithm>
#include <cmath>

namespace solver::verification::arostica2025
{
  namespace
  {
    constexpr double pi      = dealii::numbers::PI;
    constexpr double half_pi = 0.5 * dealii::numbers::PI;

    /// A rim point in the meridian half-plane: (rho, x) = (r_s |sin mu|,
    /// r_l cos mu).
    std::array<double, 2>
    rim(const double t, const double mu)
    {
      return {{-short_radius(t) * std::sin(mu), long_radius(t) * std::cos(mu)}};
    }

    /// mu + pi per polar angle alpha of the reference shell at transmural t:
    /// [0, pi/2] onto [0, pi + mu_base(t)].
    double
    polar_stretch(const double t)
    {
      return (pi + base_mu(t)) / half_pi;
    }

    /// The reference shell (radius in [1, 2], polar angle alpha from the
    /// south pole in [0, pi/2]) onto the ellipsoid, in the frame whose long
    /// axis is z; mu = -pi + alpha (pi + mu_base(t)) / (pi/2).
    dealii::Point<3>
    sphere_to_ellipsoid(const dealii::Point<3> &p)
    {
      const double radius = p.norm();
      // Surface radii and rim heights are exact only up to rounding.
      double t = radius - 1;
      if (std::abs(t) < 1e-12)
        t = 0;
      else if (std::abs(t - 1) < 1e-12)
        t = 1;
      const double r_xy  = std::hypot(p[0], p[1]);
      double       alpha = std::atan2(r_xy, -p[2]);
      if (std::abs(alpha - half_pi) < 1e-12)
        alpha = half_pi;
      const double stretch = polar_stretch(t);
      const double beta    = stretch * alpha;
      // sin(beta) / sin(alpha) -> stretch at the apex, to O(alpha^2).
      const double ratio =
        alpha < 1e-8 ? stretch : std::sin(beta) / std::sin(alpha);
      const double in_plane = short_radius(t) * ratio / radius;
      return dealii::Point<3>(in_plane * p[0],
                              in_plane * p[1],
                              -long_radius(t) * std::cos(beta));
    }

    /// (x, y, z) = (Z, X, Y): the long axis z of the construction to x.
    dealii::Point<3>
    to_benchmark_frame(const dealii::Point<3> &local)
    {
      return dealii::Point<3>(local[2], local[0], local[1]);
    }

    /// The reference shell onto the benchmark's ellipsoid.
    dealii::Point<3>
    shell_to_ellipsoid(const dealii::Point<3> &p)
    {
      return to_benchmark_frame(sphere_to_ellipsoid(p));
    }

    /// The inverse of shell_to_ellipsoid(): radius 1 + t, polar angle
    /// alpha = (mu + pi) / polar_stretch(t), the azimuth kept.
    dealii::Point<3>
    ellipsoid_to_shell(const dealii::Point<3> &X)
    {
      const Coordinates c      = coordinates(X);
      const double      alpha  = (c.mu + pi) / polar_stretch(c.t);
      const double      radius = 1 + c.t;
      // In the construction's frame (X, Y, Z) = (y, z, x).
      const double azimuth = std::atan2(X[2], X[1]);
      return dealii::Point<3>(radius * std::sin(alpha) * std::cos(azimuth),
                              radius * std::sin(alpha) * std::sin(azimuth),
                              -radius * std::cos(alpha));
    }
  } // namespace

  double
  endocardial_base_mu()
  {
    return -std::acos(5. / 17.);
  }

  double
  epicardial_base_mu()
  {
    return -std::acos(5. / 20.);
  }

  double
  short_radius(const double t)
  {
    return endocardial_short_radius +
           (epicardial_short_radius - endocardial_short_radius) * t;
  }

  double
  long_radius(const double t)
  {
    return endocardial_long_radius +
           (epicardial_long_radius - endocardial_long_radius) * t;
  }

  dealii::Point<3>
  ellipsoid_point(const double t, const double mu, const double theta)
  {
    return dealii::Point<3>(long_radius(t) * std::cos(mu),
                            short_radius(t) * std::sin(mu) * std::cos(theta),
                            short_radius(t) * std::sin(mu) * std::sin(theta));
  }

  double
  base_mu(const double t)
  {
    if (t <= 0)
      return endocardial_base_mu();
    if (t >= 1)
      return epicardial_base_mu();
    // The base segment (rho, x)(s) = (1 - s) endo rim + s epi rim meets
    // rho^2 / a^2 + x^2 / c^2 = 1 where A s^2 + B s + C = 0.
    const auto   endo = rim(0, endocardial_base_mu());
    const auto   epi  = rim(1, epicardial_base_mu());
    const double a = short_radius(t), c = long_radius(t);
    const double d_rho = epi[0] - endo[0], d_x = epi[1] - endo[1];
    const double A = d_rho * d_rho / (a * a) + d_x * d_x / (c * c);
    const double B = 2 * (endo[0] * d_rho / (a * a) + endo[1] * d_x / (c * c));
    const double C =
      endo[0] * endo[0] / (a * a) + endo[1] * endo[1] / (c * c) - 1;
    // C < 0 (the endo rim is inside the ellipsoid at t > 0): one root > 0.
    const double s   = (-B + std::sqrt(B * B - 4 * A * C)) / (2 * A);
    const double rho = endo[0] + s * d_rho, x = endo[1] + s * d_x;
    return -std::atan2(rho / a, x / c);
  }

  void
  create_ellipsoid(dealii::parallel::distributed::Triangulation<3> &tria,
                   const unsigned int                               refinement)
  {
    if (tria.n_cells() != 0)
      throw core::InputError("arostica2025/ellipsoid",
                             "the triangulation must be empty");
    create_mapped_shell(
      tria, refinement, endocardium, epicardium, base, shell_to_ellipsoid);
    // The exact geometry, for a MappingQ of degree > 1 (a Q1 mapping uses
    // the vertices alone).
    tria.set_all_manifold_ids(0);
    tria.set_manifold(0,
                      MappedShellManifold(shell_to_ellipsoid,
                                          ellipsoid_to_shell));
  }

  Coordinates
  coordinates(const dealii::Point<3> &X)
  {
    const double rho2  = X[1] * X[1] + X[2] * X[2];
    const double x2    = X[0] * X[0];
    const auto   level = [&](const double t) {
      return rho2 / (short_radius(t) * short_radius(t)) +
             x2 / (long_radius(t) * long_radius(t)) - 1;
    };
    Coordinates result;
    if (level(0) <= 0)
      result.t = 0;
    else if (level(1) >= 0)
      result.t = 1;
    else
      {
        double lower = 0, upper = 1;
        for (unsigned i = 0; i < 60; ++i)
          (level(0.5 * (lower + upper)) > 0 ? lower : upper) =
            0.5 * (lower + upper);
        result.t = 0.5 * (lower + upper);
      }
    const double rho = std::sqrt(rho2);
    result.mu =
      -std::atan2(rho / short_radius(result.t), X[0] / long_radius(result.t));
    result.theta = rho > 0 ? std::atan2(-X[2], -X[1]) : 0.;
    return result;
  }

  double
  helix_angle(const double t)
  {
    return (60. - 120. * t) * pi / 180.;
  }

  mechanics::MaterialFrame
  material_frame(const dealii::Point<3> &X)
  {
    const Coordinates c     = coordinates(X);
    const double      r_s   = short_radius(c.t);
    const double      r_l   = long_radius(c.t);
    const double      sin_m = std::sin(c.mu), cos_m = std::cos(c.mu);
    const double      sin_t = std::sin(c.theta), cos_t = std::cos(c.theta);
    // Land's local frame (X, Y, Z) with long axis Z, rotated to (Z, X, Y).
    const auto rotated = [](const double X_, const double Y_, const double Z_) {
      return dealii::Tensor<1, 3>({Z_, X_, Y_});
    };
    dealii::Tensor<1, 3> e_mu =
      rotated(r_s * cos_m * cos_t, r_s * cos_m * sin_t, -r_l * sin_m);
    e_mu /= e_mu.norm();
    const dealii::Tensor<1, 3> e_theta = rotated(sin_t, -cos_t, 0);
    dealii::Tensor<1, 3>       normal =
      rotated(sin_m * cos_t / r_s, sin_m * sin_t / r_s, cos_m / r_l);
    normal /= normal.norm();
    const double         helix = helix_angle(c.t);
    dealii::Tensor<1, 3> f0 =
      std::sin(helix) * e_mu + std::cos(helix) * e_theta;
    f0 /= f0.norm();
    mechanics::MaterialFrame frame;
    frame.f0 = f0;
    frame.s0 = normal;
    frame.n0 = dealii::cross_product_3d(f0, normal);
    return frame;
  }

  dealii::Point<3>
  p0()
  {
    return dealii::Point<3>(25e-3, 30e-3, 0);
  }

  dealii::Point<3>
  p1()
  {
    return dealii::Point<3>(0, 30e-3, 0);
  }

  geometry::CavityLid
  cavity_lid()
  {
    return {dealii::Point<3>(rim(0, endocardial_base_mu())[1], 0, 0),
            dealii::Tensor<1, 3>({1, 0, 0})};
  }

  double
  reference_cavity_volume()
  {
    const double a = endocardial_short_radius, c = endocardial_long_radius;
    const double h = rim(0, endocardial_base_mu())[1];
    return pi * a * a * ((h + c) - (h * h * h + c * c * c) / (3 * c * c));
  }
} // namespace solver::verification::arostica2025
