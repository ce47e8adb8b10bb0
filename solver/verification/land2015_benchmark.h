// Driver of the cardiac mechanics benchmark of Land et al. 2015 (Proc R Soc
// A 471:20150641): material, loads, load ramp and probes of Problems 1-3 on
// top of MechanicsSolver. Needs deal.II (p4est, Trilinos) and MPI.
#pragma once

#include "solver/mechanics/mechanics_parameters.h"

#include <deal.II/base/mpi.h>
#include <deal.II/base/point.h>
#include <deal.II/base/types.h>

#include <string>
#include <vector>

namespace solver::verification::land2015
{
  using mechanics::MechanicsParameters;

  /// Runs up to this many displacement dofs precondition GMRES with a
  /// sparse LU of the tangent (newton/linear solver = direct), larger ones
  /// with AMG: near incompressibility AMG needs hundreds of iterations (and
  /// does not converge for Q2 at 67 000 dofs); MUMPS's nested-dissection
  /// LU still factors the ellipsoid's Q2 at r = 3 in memory.
  constexpr unsigned max_direct_dofs = 150000;

  /// One run of the benchmark: which problem, on which mesh, with which
  /// element and bulk modulus, in how many load steps.
  struct Land2015Case
  {
    unsigned problem      = 1; ///< 1 (beam), 2 (passive ellipsoid), 3 (active)
    unsigned refinement   = 1; ///< of create_beam() / create_ellipsoid()
    unsigned degree       = 2; ///< Q1 or Q2 displacement
    double   bulk_modulus = 2e6; ///< \f$\kappa\f$ [Pa]
    unsigned load_steps   = 5;   ///< equal load increments (before halving)
  };

  /// A benchmark output line: reference points and their deformed positions.
  struct ProbeLine
  {
    std::string                   name;
    std::vector<dealii::Point<3>> reference; ///< [m]
    std::vector<dealii::Point<3>> deformed;  ///< [m]; empty if not converged
  };

  /// What run_land2015() measured.
  struct Land2015Result
  {
    Land2015Case                    benchmark_case;
    dealii::types::global_dof_index n_dofs  = 0;
    unsigned long                   n_cells = 0;
    /// Problem 1: the tip beam_tip(); Problems 2 and 3: the endocardial and
    /// the epicardial apex. Names, reference and deformed points [m].
    ProbeLine probes;
    /// Problem 1: the deflection line; Problems 2 and 3: the endocardial and
    /// the epicardial line on the meridian theta = 0.
    std::vector<ProbeLine> lines;
    /// Load fraction in (0, 1] reached by each accepted load step.
    std::vector<double> load_fractions;
    /// Newton iterations of each accepted load step.
    std::vector<unsigned> newton_iterations;
    unsigned total_newton_iterations = 0; ///< of the accepted steps
    unsigned max_newton_iterations   = 0; ///< of one accepted step
    unsigned n_rejected_steps = 0; ///< Newton failures, each halving the step
    /// ProbeOptions::max_distance_outside of the ellipsoid probes [m].
    double      epicardial_probe_tolerance = 0;
    double      wall_time                  = 0; ///< mesh to probes [s]
    bool        converged                  = false;
    std::string failure; ///< why not converged; empty if converged
  };

  /// The benchmark's material stiffness C of @p problem [Pa]: 2 kPa
  /// (Problems 1 and 3), 10 kPa (Problem 2).
  double
  land2015_stiffness(unsigned problem);

  /// The final pressure of @p problem [Pa]: 0.004 kPa on the beam's bottom
  /// face (Problem 1), 10 kPa (Problem 2) and 15 kPa (Problem 3) on the
  /// endocardium.
  double
  land2015_pressure(unsigned problem);

  /// The final active tension T_a of @p problem [Pa]: 60 kPa in Problem 3,
  /// 0 otherwise.
  double
  land2015_active_tension(unsigned problem);

  /**
   * The solver parameters of @p problem. The benchmark's Guccione law
   * \f$W = \frac C2(e^Q-1)\f$, \f$Q = b_fE_{11}^2 + b_t(E_{22}^2 + E_{33}^2
   * + 2E_{23}^2) + 2b_{fs}(E_{12}^2 + E_{13}^2)\f$ (Land et al. 2015,
   * Sec. 2) is ours with a = C, b_ff = b_f, b_ss = b_nn = b_sn = b_t,
   * b_fs = b_fn = b_fs (docs/mechanics.md), plus the volumetric term
   * \f$\frac\kappa2(J-1)\ln J\f$ for near-incompressibility:
   * - Problems 1 and 3: C = 2 kPa, b_f = 8, b_t = 2, b_fs = 4;
   * - Problem 2: C = 10 kPa, b_f = b_t = b_fs = 1 (isotropic).
   *
   * Active stress \f$S_{act} = T_a f_0\otimes f_0\f$ (second_piola_fiber),
   * quasi-static, no base condition (distribution none); the pericardium
   * and density are left at their defaults and unused (no epicardial
   * springs, no inertia).
   *
   * @param[in] problem 1, 2 or 3.
   * @param[in] bulk_modulus \f$\kappa\f$ [Pa].
   * @param[in] degree 1 or 2.
   * @throws core::InputError for another problem or degree, or a
   *   non-positive bulk modulus.
   */
  MechanicsParameters
  land2015_parameters(unsigned problem, double bulk_modulus, unsigned degree);

  /**
   * Runs one case of the benchmark on @p communicator:
   * - Problem 1: create_beam(), x = 0 clamped, the follower pressure
   *   \f$p J F^{-T} N\f$ on z = 0 (as an LV endocardium, pushing the beam
   *   towards +z), fibers along x; outputs the deformed beam_tip() and
   *   beam_deflection_line();
   * - Problems 2 and 3: create_ellipsoid(), the base clamped in all
   *   components, the epicardium free, the endocardial pressure; Problem 3
   *   with ellipsoid_material_frame() and T_a; outputs the deformed apices
   *   and the endocardial and epicardial lines ellipsoid_line(t = 0, 1).
   *   Points of either exact surface can lie up to the chord sag outside
   *   the trilinear mesh: all ellipsoid probes use
   *   ProbeOptions::max_distance_outside = 1.5 mm 4^max(0, 2 - r) (at r = 3 the
   *   apex region of the mesh is farther from the exact surface than
   *   O(h^2) predicts).
   *
   * The pressure and T_a are ramped together, linearly, in
   * Land2015Case::load_steps quasi-static solves; a step whose Newton solve
   * fails is halved (at most 6 times over the run), and all later steps
   * keep the smaller size. A run that still fails returns converged = false
   * with the message and no deformed points.
   *
   * @param[in] benchmark_case the case to run.
   * @param[in] communicator the ranks that share the mesh. Collective.
   * @param[in] vtu_file if not empty, the final state is written there.
   * @throws core::InputError for a bad case (see land2015_parameters(),
   *   refinement 0 for the ellipsoid, no load steps).
   */
  Land2015Result
  run_land2015(const Land2015Case &benchmark_case,
               MPI_Comm            communicator,
               const std::string  &vtu_file = "");
} // namespace solver::verification::land2015
