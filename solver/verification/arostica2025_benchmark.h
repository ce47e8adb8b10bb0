// The steps of the cardiac elastodynamics benchmark of Arostica et al.
// (CMAME 435 (2025) 117485) on the truncated ellipsoid: Holzapfel-Ogden
// tissue with viscosity, normal epicardial and full basal spring-dashpots,
// the prescribed Bestel active stress S = tau f0 (x) f0 and endocardial
// follower pressure, generalized-alpha in time. One step, one run.
#pragma once

#include "solver/mechanics/mechanics_parameters.h"

#include <deal.II/base/tensor.h>

#include <mpi.h>

#include <functional>
#include <string>
#include <vector>

namespace solver::verification::arostica2025
{
  /// A step of the benchmark: which inputs drive it and its material.
  struct Step
  {
    std::string                         name; ///< "0A", "0B", "1", "2A" ..
    bool                                activation; ///< tau(t), else 0
    bool                                pressure;   ///< p(t), else 0
    mechanics::HolzapfelOgdenParameters material;
    double                              sigma0; ///< contractility [Pa]
  };

  /// "0A" (activation only), "0B" (pressure only), "1" (both), "2A", "2B",
  /// "2C" (both, the blinded parameter sets).
  /// @throws core::InputError naming "--steps" for another name.
  Step
  step(const std::string &name);

  struct Options
  {
    unsigned refinement = 2; ///< of the 5-cell shell (5 * 8^r cells)
    unsigned degree     = 1; ///< Q1 or Q2
    /// Of the geometry: 2 interpolates the ellipsoid's surfaces
    /// quadratically (its manifold, create_ellipsoid()), 1 trilinearly.
    unsigned mapping_degree  = 2;
    double   time_step       = 1e-3; ///< [s] (the benchmark's)
    double   end_time        = 1.0;  ///< [s]
    double   output_interval = 1e-2; ///< [s] of the traces
  };

  /// The benchmark's parameters for @p step with @p options (everything
  /// but the mesh).
  mechanics::MechanicsParameters
  mechanics_parameters(const Step &step, const Options &options);

  struct Traces
  {
    std::vector<double>               time;   ///< [s]
    std::vector<dealii::Tensor<1, 3>> u0, u1; ///< at p0, p1 [m]
    std::vector<double>               volume; ///< cavity [m^3]
    std::vector<double>               pressure, active_stress; ///< [Pa]
    unsigned long                     n_dofs            = 0;
    unsigned long                     n_cells           = 0;
    unsigned                          newton_iterations = 0;
    double                            wall_time         = 0; ///< [s]
  };

  /**
   * Runs @p step from rest at the reference (a^0 from the equation of
   * motion) to options.end_time; the loads of each step at
   * t_{n+1} - alpha_f dt. @p progress (rank 0 may print) after each step
   * with the time reached.
   * @throws mechanics::NewtonDivergence with the time if Newton fails.
   */
  Traces
  run(const Step                        &step,
      const Options                     &options,
      MPI_Comm                           comm,
      const std::function<void(double)> &progress = {});
} // namespace solver::verification::arostica2025
