// Conduction velocity of the discrete monodomain, and the calibration of
// the conductivities to the element size actually used (the remedy of
// openCARP's tuneCV for fronts that under-resolved meshes slow down; paper
// Sec. 2.2.1 gives the conductivities, Table A.1).
#pragma once

#include "solver/ep/monodomain_parameters.h"

#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>

#include <array>
#include <filesystem>
#include <string>

namespace solver::ep
{
  /**
   * The plane-wave velocity [m/s] along a strand discretized as a 3D run
   * is: Q1 hexahedra of edge @p element_size [mm] (a row of cubes, one
   * element across), the 2-point Gauss rule, the consistent mass and the
   * IMEX BDF2 step of @p parameters (tau, chi, C_m, the ionic model and its
   * standard initial state, the activation threshold, CG), conductivity
   * @p sigma [mS/cm] along the strand. Paced at one end (a box of 1.5 mm or
   * one element, 5e4 uA/cm^3 for 2 ms); the velocity is the distance over
   * the difference of the activation times at 1/4 and 3/4 of the strand,
   * which is max(16 mm, 16 elements) long. 0 when the front does not reach
   * 3/4 (conduction block). With @p elements_across > 1 the strand is a
   * slab that many elements wide and thick (a check of the calibration on
   * another discretization). Collective.
   */
  double
  strand_conduction_velocity(const MonodomainParameters &parameters,
                             double                      element_size,
                             double                      sigma,
                             MPI_Comm                    comm,
                             unsigned                    elements_across = 1);

  /// Velocities along f0, s0, n0 [m/s], in the layout of Conductivities.
  using Velocities = std::array<double, 3>;

  /// The element size and time step of the converged strand on which the
  /// default targets are measured [mm, ms].
  constexpr double converged_element_size = 0.05;
  constexpr double converged_time_step    = 0.005;

  /// What calibrate_conductivities() found.
  struct ConductivityCalibration
  {
    double         element_size;                                 ///< [mm]
    Velocities     myocardium_targets, fast_layer_targets;       ///< [m/s]
    Conductivities myocardium, fast_layer;                       ///< [mS/cm]
    Velocities     myocardium_velocities, fast_layer_velocities; ///< achieved
    unsigned       strand_runs       = 0;
    bool           loaded_from_cache = false;
    std::filesystem::path cache_file;
    double                wall_time = 0; ///< [s], 0 from the cache
  };

  /**
   * Conductivities that give the targets on the strand of @p element_size
   * [mm] with the scene's time step and cells (strand_conduction_velocity):
   * per direction and region, sigma <- sigma (v* / v)^2 from the scene's
   * sigma (v grows like sqrt(sigma) in the continuum), until |v - v*| <=
   * 0.5 % v*. Targets of 0 in @p parameters.conduction_velocity mean the
   * velocities of the scene's conductivities on the converged strand
   * (converged_element_size, converged_time_step). Read from (or written
   * to) @p cache_folder, keyed by every input. Collective.
   *
   * @throws core::InputError naming the target entry when a target cannot
   *   be met within 5 % at this element size (the front blocks or needs
   *   more than 100 times the scene's sigma), or is not positive.
   */
  ConductivityCalibration
  calibrate_conductivities(const MonodomainParameters  &parameters,
                           double                       element_size,
                           const std::filesystem::path &cache_folder,
                           MPI_Comm                     comm);

  /// The mean edge length of the active cells of @p triangulation [mm].
  /// Collective.
  double
  mean_edge_length(
    const dealii::parallel::distributed::Triangulation<3> &triangulation);
} // namespace solver::ep
