// The Niederer et al. 2011 monodomain benchmark (Phil Trans R Soc A
// 369:4331): a 20 x 7 x 3 mm slab, fibers along x, TTP06 epicardial cells,
// a corner stimulus; activation times at P1..P9 and along the diagonal.
#pragma once

#include "solver/ep/monodomain_parameters.h"

#include <deal.II/base/mpi.h>
#include <deal.II/base/point.h>
#include <deal.II/base/types.h>

#include <array>
#include <optional>
#include <vector>

namespace solver::verification
{
  /// What run_niederer() measured.
  struct NiedererResult
  {
    double dx; ///< node spacing [mm]
    double dt; ///< time step [ms]
    /// The conductivities used [mS/cm]; calibrated unless the benchmark's.
    ep::Conductivities conductivities;
    bool               calibrated = false;
    /// Activation times at P1..P9 [ms] (first crossing of 0 mV, linear in
    /// time); NaN where not reached by the end.
    std::array<double, 9> point_activation_times;
    /// Distance from P1 of each diagonal sample, P1 to P8 [mm].
    std::vector<double> diagonal_distance;
    /// Activation time at each diagonal sample [ms] (Q1 interpolation of
    /// the nodal times; NaN where a surrounding node is not activated).
    std::vector<double>             diagonal_activation_times;
    dealii::types::global_dof_index n_nodes;
    unsigned                        n_steps;
    double simulated_time; ///< [ms], until every node activated or the end
    double average_cg_iterations; ///< per time step
    double setup_time;            ///< mesh, dofs, matrices, AMG, cells [s]
    double wall_time;             ///< the whole run, set-up included [s]
  };

  /// P1..P9 of Niederer et al. 2011, Fig. 1 [mm].
  const std::array<dealii::Point<3>, 9> &
  niederer_points();

  /// Samples taken along the P1-P8 diagonal, the end points included.
  constexpr unsigned n_niederer_diagonal_samples = 101;

  /**
   * The benchmark's electrophysiology: sigma_l = 0.13342 S/m, sigma_t =
   * sigma_n = 0.017606 S/m (the harmonic means of sigma_il = 0.17, sigma_el
   * = 0.62, sigma_it = 0.019, sigma_et = 0.24 S/m), chi = 1400 1/cm, C_m = 1
   * uF/cm^2, threshold 0 mV, and the stimulus: the box [0, 1.5]^3 mm,
   * 50 000 uA/cm^3 for 2 ms from t = 0.
   * @param[in] dt_ms the time step [ms].
   */
  ep::MonodomainParameters
  niederer_parameters(double dt_ms);

  /**
   * Runs the benchmark: the slab [0,20] x [0,7] x [0,3] mm meshed with Q1
   * hexahedra of spacing @p dx_mm on a parallel::distributed::Triangulation
   * (the coarsest cells dividing all three edges, then refined), f0 = e_x,
   * s0 = e_y, n0 = e_z, TTP06 epicardial cells from the standard initial
   * state, no-flux boundaries. Steps until every node has activated or
   * @p end_time_ms is reached. Nodes lie on P1..P9 when @p dx_mm divides
   * 20, 7, 3 and 1.5 mm (0.5, 0.2 and 0.1 do). Collective.
   *
   * @param[in] dx_mm node spacing [mm]; 20, 7 and 3 mm are divided into
   *   round(L / dx_mm) cells each.
   * @param[in] dt_ms time step [ms].
   * @param[in] end_time_ms the latest time simulated [ms].
   * @param[in] communicator the ranks that share the mesh.
   * @param[in] conductivities instead of the benchmark's (a calibrated
   *   row, solver/ep/conduction_velocity.h); unset: the benchmark's.
   */
  NiedererResult
  run_niederer(double                                   dx_mm,
               double                                   dt_ms,
               double                                   end_time_ms,
               MPI_Comm                                 communicator,
               const std::optional<ep::Conductivities> &conductivities = {});
} // namespace solver::verification
