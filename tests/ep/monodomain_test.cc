// The monodomain solver: diffusion against the analytic decay of a cosine
// mode, second order of BDF2 in time, the deformation term, the coarsest
// Niederer slab with a regression band, the paper's five-site protocol on
// the biventricle, and the refusal of bad input.
#include "solver/core/input_error.h"
#include "solver/ep/monodomain_parameters.h"
#include "solver/ep/monodomain_solver.h"
#include "solver/geometry/biventricle_mesh.h"
#include "solver/geometry/boundary_ids.h"
#include "solver/verification/niederer_benchmark.h"

#include <deal.II/base/function.h>
#include <deal.II/base/numbers.h>
#include <deal.II/grid/grid_generator.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <limits>

using namespace solver::ep;
using namespace solver::verification;
using Triangulation = dealii::parallel::distributed::Triangulation<3>;

namespace
{
  constexpr double pi = dealii::numbers::PI;

  /// Box [0, L]^3 with L = 2 mm, in metres.
  constexpr double box_length = 2e-3;

  dealii::Tensor<1, 3>
  axis(const unsigned d)
  {
    dealii::Tensor<1, 3> e;
    e[d] = 1;
    return e;
  }

  void
  make_box(Triangulation &triangulation, const std::vector<unsigned> &n_cells)
  {
    dealii::GridGenerator::subdivided_hyper_rectangle(
      triangulation,
      n_cells,
      dealii::Point<3>(),
      dealii::Point<3>(box_length, box_length, box_length));
  }

  /// Diffusion only: sigma_l along x, sigma_t along y, sigma_n along z.
  MonodomainParameters
  diffusion_parameters(const double time_step)
  {
    MonodomainParameters parameters = MonodomainParameters::defaults();
    parameters.ionic_model          = MonodomainParameters::IonicModel::none;
    parameters.myocardium           = {1.3342, 0.4, 0.17606};
    parameters.fast_layer           = parameters.myocardium;
    parameters.time_step            = time_step;
    parameters.protocol             = MonodomainParameters::Protocol::spheres;
    parameters.stimuli.clear();
    parameters.solver_tolerance = 1e-12;
    return parameters;
  }

  /// cos(k_x x) cos(k_z z), a no-flux eigenmode of the box.
  class CosineMode : public dealii::Function<3>
  {
  public:
    CosineMode(const unsigned n_x, const unsigned n_z)
        : k_x(n_x * pi / box_length)
        , k_z(n_z * pi / box_length)
    {
    }

    double
    value(const dealii::Point<3> &p, const unsigned) const override
    {
      return std::cos(k_x * p[0]) * std::cos(k_z * p[2]);
    }

    const double k_x; ///< [1/m]
    const double k_z; ///< [1/m]
  };

  /// The decay rate sigma k^2 / (chi C_m) [1/ms] for sigma [mS/cm], k [1/m].
  double
  decay_rate(const MonodomainParameters &parameters,
             const double                k_x,
             const double                k_z)
  {
    // sigma [mS/cm] / (chi [1/cm] C_m [uF/cm^2]) = 1e-4 m^2/ms.
    return (parameters.myocardium.longitudinal * k_x * k_x +
            parameters.myocardium.normal * k_z * k_z) *
           1e-4 /
           (parameters.surface_to_volume * parameters.membrane_capacitance);
  }

  /// The owned values of u after @p n_steps from the mode.
  std::vector<double>
  diffuse(const MonodomainParameters  &parameters,
          const std::vector<unsigned> &n_cells,
          const CosineMode            &mode,
          const unsigned               n_steps,
          const double                 stretch           = 1,
          const bool                   all_in_fast_layer = false)
  {
    Triangulation triangulation(MPI_COMM_WORLD);
    make_box(triangulation, n_cells);
    auto fibers =
      make_uniform_fiber_field(triangulation, axis(0), axis(1), axis(2));
    if (all_in_fast_layer)
      fibers.phi_fast = 0; // phi_fast <= epsilon everywhere: theta_K = 1
    MonodomainSolver solver(parameters, fibers);
    // F = diag(stretch, 1, 1): G_00 = stretch - 1 at every node.
    std::array<MonodomainSolver::Vector, 9> G;
    if (stretch != 1)
      {
        DisplacementGradient pointers;
        for (unsigned c = 0; c < 9; ++c)
          {
            G[c].reinit(fibers.phi);
            G[c]        = c == 0 ? stretch - 1 : 0.0;
            pointers[c] = &G[c];
          }
        solver.set_deformation(pointers);
      }
    solver.set_potential(mode);
    for (unsigned n = 0; n < n_steps; ++n)
      solver.step();
    const MonodomainSolver::Vector &u = solver.potential();
    std::vector<double>             values;
    for (const auto dof : solver.dof_handler().locally_owned_dofs())
      values.push_back(u[dof]);
    return values;
  }

  /// The index of the entry of largest magnitude of a non-empty @p u.
  unsigned
  largest_entry(const std::vector<double> &u)
  {
    unsigned i = 0;
    for (unsigned j = 1; j < u.size(); ++j)
      if (std::abs(u[j]) > std::abs(u[i]))
        i = j;
    return i;
  }

  /// Max over all ranks of |a - s b|.
  double
  max_difference(const std::vector<double> &a,
                 const std::vector<double> &b,
                 const double               s = 1)
  {
    double difference = 0;
    for (unsigned i = 0; i < a.size(); ++i)
      difference = std::max(difference, std::abs(a[i] - s * b[i]));
    return dealii::Utilities::MPI::max(difference, MPI_COMM_WORLD);
  }
} // namespace

TEST(MonodomainDiffusion, JacobiAndAmgGiveTheSameSolutionWithinTheTolerance)
{
  // Arrange: the cosine mode with a time step 10 times the Niederer one.
  MonodomainParameters jacobi = diffusion_parameters(0.5);
  jacobi.solver_tolerance     = 1e-10;
  MonodomainParameters amg    = jacobi;
  amg.preconditioner          = MonodomainParameters::Preconditioner::amg;
  const CosineMode mode(1, 2);

  // Act.
  const std::vector<double> u_jacobi = diffuse(jacobi, {16, 2, 16}, mode, 4);
  const std::vector<double> u_amg    = diffuse(amg, {16, 2, 16}, mode, 4);

  // Assert: |u| <= 1, so a difference of about the tolerance.
  EXPECT_LT(max_difference(u_jacobi, u_amg), 1e-8);
}

TEST(MonodomainDiffusion, CosineModeDecaysAtTheAnalyticRate)
{
  // Arrange: u_0 = cos(pi x / L) cos(2 pi z / L) on a 16 x 2 x 16 mesh.
  const double               tau = 0.01, end_time = 2; // [ms]
  const MonodomainParameters parameters = diffusion_parameters(tau);
  const CosineMode           mode(1, 2);
  const auto n_steps = static_cast<unsigned>(std::lround(end_time / tau));

  // Act.
  const std::vector<double> u_initial =
    diffuse(parameters, {16, 2, 16}, mode, 0);
  const std::vector<double> u_final =
    diffuse(parameters, {16, 2, 16}, mode, n_steps);

  // Assert: u = u_0 exp(-lambda t), lambda = (sigma_l k_x^2 + sigma_n k_z^2)
  // / (chi C_m) = 0.359 1/ms; Q1 on h = L/16 overestimates lambda by about
  // (k h)^2 / 12, 0.7 % here.
  const double lambda = decay_rate(parameters, mode.k_x, mode.k_z);
  EXPECT_NEAR(lambda, 0.3592, 1e-3);
  const double decay = std::exp(-lambda * end_time);
  EXPECT_LT(max_difference(u_final, u_initial, decay), 5e-3);
  EXPECT_GT(max_difference(u_final, u_initial, decay), 1e-5); // not trivial
}

TEST(MonodomainDiffusion, FastLayerCarriesTheFastConductivities)
{
  // Arrange: the x mode with sigma_fast = 4 sigma_myo, once outside the
  // layer (theta_K = 0) and once inside it everywhere (theta_K = 1).
  const double         tau = 0.01, end_time = 1; // [ms]
  MonodomainParameters parameters = diffusion_parameters(tau);
  parameters.fast_layer           = {4 * parameters.myocardium.longitudinal,
                                     4 * parameters.myocardium.transversal,
                                     4 * parameters.myocardium.normal};
  const CosineMode mode(1, 0);
  const auto       n_steps = static_cast<unsigned>(std::lround(end_time / tau));

  // Act.
  const std::vector<double> u_initial =
    diffuse(parameters, {16, 1, 1}, mode, 0);
  const std::vector<double> u_myocardium =
    diffuse(parameters, {16, 1, 1}, mode, n_steps);
  const std::vector<double> u_layer =
    diffuse(parameters, {16, 1, 1}, mode, n_steps, 1, true);

  // Assert: sigma_k = sigma_myo + theta (sigma_fast - sigma_myo), so the
  // mode decays 4 times faster in the layer.
  if (!u_initial.empty())
    {
      const unsigned i = largest_entry(u_initial);
      const double   rate_myocardium =
        -std::log(u_myocardium[i] / u_initial[i]) / end_time;
      const double rate_layer = -std::log(u_layer[i] / u_initial[i]) / end_time;
      EXPECT_NEAR(rate_layer / rate_myocardium, 4, 1e-2);
    }
}

TEST(MonodomainDiffusion, BdfTwoIsSecondOrderInTime)
{
  // Arrange: the same mode on one mesh, three time steps.
  const CosineMode                 mode(1, 2);
  const double                     end_time = 2; // [ms]
  std::vector<std::vector<double>> solutions;

  // Act.
  for (const double tau : {0.2, 0.1, 0.05})
    solutions.push_back(
      diffuse(diffusion_parameters(tau),
              {8, 1, 8},
              mode,
              static_cast<unsigned>(std::lround(end_time / tau))));

  // Assert: successive differences shrink by 2^2.
  const double coarse = max_difference(solutions[0], solutions[1]);
  const double fine   = max_difference(solutions[1], solutions[2]);
  EXPECT_GT(coarse / fine, 3.5);
  EXPECT_LT(coarse / fine, 4.5);
}

TEST(MonodomainDiffusion, StretchSlowsDiffusionAsTheSquareOfTheStretch)
{
  // Arrange: F = diag(a, 1, 1). Pulled back, J F^-1 D F^-T = sigma_l / a
  // e_x e_x + ... and the mass J M = a M: the x mode decays a^2 slower.
  const double               tau = 0.01, end_time = 2, a = 1.5;
  const CosineMode           mode(1, 0);
  const auto                 n_steps    = static_cast<unsigned>(end_time / tau);
  const MonodomainParameters parameters = diffusion_parameters(tau);

  // Act.
  const std::vector<double> u_initial =
    diffuse(parameters, {16, 1, 1}, mode, 0);
  const std::vector<double> u_rest =
    diffuse(parameters, {16, 1, 1}, mode, n_steps);
  const std::vector<double> u_stretched =
    diffuse(parameters, {16, 1, 1}, mode, n_steps, a);

  // Assert: compare the decays at this rank's node of largest |u_0|.
  const double lambda = decay_rate(parameters, mode.k_x, 0);
  if (!u_initial.empty())
    {
      const unsigned i         = largest_entry(u_initial);
      const double   rate_rest = -std::log(u_rest[i] / u_initial[i]) / end_time;
      const double   rate_stretched =
        -std::log(u_stretched[i] / u_initial[i]) / end_time;
      EXPECT_NEAR(rate_rest / lambda, 1, 0.01);
      EXPECT_NEAR(rate_stretched * a * a / rate_rest, 1, 1e-3);
    }
}

TEST(Niederer, CoarsestCaseWithinItsRegressionBand)
{
  // Arrange, act: dx = 0.5 mm, dt = 0.05 ms (Niederer et al. 2011).
  const NiedererResult result = run_niederer(0.5, 0.05, 200, MPI_COMM_WORLD);

  // Assert: every point activates; P1 first, P8 last.
  const auto &t = result.point_activation_times;
  for (unsigned p = 0; p < 9; ++p)
    {
      EXPECT_TRUE(std::isfinite(t[p])) << "P" << p + 1;
      EXPECT_GE(t[p], t[0]) << "P" << p + 1;
      EXPECT_LE(t[p], t[7]) << "P" << p + 1;
    }
  // Along the diagonal, increasing once out of the stimulated cube (it
  // leaves the cube at x = 1.5 mm, 7.5 % of the way); inside, the cube
  // activates within half a millisecond.
  const auto &diagonal = result.diagonal_activation_times;
  for (unsigned k = 1; k < diagonal.size(); ++k)
    {
      if (result.diagonal_distance[k] > 0.075 * result.diagonal_distance.back())
        EXPECT_GT(diagonal[k], diagonal[k - 1]) << "sample " << k;
      else
        EXPECT_LT(diagonal[k], t[0] + 0.5) << "sample " << k;
    }
  // Physiological: 20 mm at 0.3 to 1 m/s takes 20 to 70 ms.
  EXPECT_GT(t[7], 20);
  EXPECT_LT(t[7], 150);
  // Regression: measured here (1 and 2 ranks alike), P8 = 60.81 ms
  // (P1 1.19, P2 47.88, P3 31.87, P4 59.83, P5 11.67, P6 49.93, P7 33.43,
  // P9 26.37 ms; 1217 steps, 7.4 CG iterations per step).
  constexpr double measured_p8 = 60.81;
  EXPECT_NEAR(t[7], measured_p8, 0.02 * measured_p8);
  EXPECT_EQ(result.n_nodes, 41u * 15u * 7u);
  EXPECT_GT(result.average_cg_iterations, 0);

  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    {
      std::cout << "Niederer dx 0.5 mm, dt 0.05 ms:";
      for (unsigned p = 0; p < 9; ++p)
        std::cout << " P" << p + 1 << " " << t[p];
      std::cout << " ms; " << result.n_steps << " steps, "
                << result.average_cg_iterations << " CG iterations per step, "
                << result.wall_time << " s (set-up " << result.setup_time
                << " s)\n";
    }
}

TEST(MonodomainSolver, OutputTimesAndVtu)
{
  MonodomainParameters parameters = diffusion_parameters(0.05);
  parameters.output_interval      = 0.2;
  Triangulation triangulation(MPI_COMM_WORLD);
  make_box(triangulation, {2, 2, 2});
  const auto fibers =
    make_uniform_fiber_field(triangulation, axis(0), axis(1), axis(2));
  MonodomainSolver      solver(parameters, fibers);
  std::vector<unsigned> output_steps;
  for (unsigned n = 0; n <= 12; ++n)
    {
      if (solver.is_output_time())
        output_steps.push_back(solver.n_steps());
      solver.step();
    }
  EXPECT_EQ(output_steps, (std::vector<unsigned>{0, 4, 8, 12}));
  EXPECT_NEAR(solver.time(), 13 * 0.05, 1e-12);

  // One .vtu with the three fields, written by all ranks.
  const std::string path =
    (std::filesystem::temp_directory_path() / "heartloop_monodomain_test.vtu")
      .string();
  solver.write_vtu(path);
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    {
      std::ifstream     file(path);
      const std::string text((std::istreambuf_iterator<char>(file)),
                             std::istreambuf_iterator<char>());
      for (const char *field :
           {"transmembrane_potential", "calcium", "activation_time"})
        EXPECT_NE(text.find(field), std::string::npos) << field;
      std::filesystem::remove(path);
    }
}

TEST(MonodomainInput, NegativeConductivityIsRefusedNamingTheEntry)
{
  dealii::ParameterHandler prm;
  MonodomainParameters::declare(prm);
  prm.enter_subsection("electrophysiology");
  prm.enter_subsection("myocardium conductivity");
  prm.set("transversal", "-0.1");
  prm.leave_subsection();
  prm.leave_subsection();
  MonodomainParameters parameters;
  try
    {
      parameters.parse(prm);
      FAIL() << "a negative conductivity was accepted";
    }
  catch (const solver::core::InputError &error)
    {
      EXPECT_EQ(error.entry(),
                "electrophysiology/myocardium conductivity/transversal");
      EXPECT_NE(error.message().find("non-negative"), std::string::npos);
    }
}

TEST(MonodomainInput, UnreachableThresholdIsRefused)
{
  dealii::ParameterHandler prm;
  MonodomainParameters::declare(prm);
  prm.enter_subsection("electrophysiology");
  prm.set("activation threshold", "60");
  prm.leave_subsection();
  MonodomainParameters parameters;
  try
    {
      parameters.parse(prm);
      FAIL() << "a threshold above the action-potential peak was accepted";
    }
  catch (const solver::core::InputError &error)
    {
      EXPECT_EQ(error.entry(), "electrophysiology/activation threshold");
      EXPECT_NE(error.message().find("never"), std::string::npos);
    }
}

TEST(MonodomainInput, StimulusOutsideTheDomainIsRefusedNamingTheEntry)
{
  // A sphere 10 mm away from a 2 mm box, set through the scene entries.
  dealii::ParameterHandler prm;
  MonodomainParameters::declare(prm);
  prm.enter_subsection("electrophysiology");
  prm.set("protocol", "spheres");
  prm.enter_subsection("stimulus 3");
  prm.set("enabled", "true");
  prm.set("centre", "12, 1, 1");
  prm.set("radius", "1");
  prm.leave_subsection();
  prm.leave_subsection();
  MonodomainParameters parameters;
  parameters.parse(prm);
  ASSERT_EQ(parameters.stimuli.size(), 1u);

  Triangulation triangulation(MPI_COMM_WORLD);
  make_box(triangulation, {4, 4, 4});
  const auto fibers =
    make_uniform_fiber_field(triangulation, axis(0), axis(1), axis(2));
  try
    {
      MonodomainSolver solver(parameters, fibers);
      FAIL() << "a stimulus outside the domain was accepted";
    }
  catch (const solver::core::InputError &error)
    {
      EXPECT_EQ(error.entry(), "electrophysiology/stimulus 3/centre");
      EXPECT_NE(error.message().find("outside the domain"), std::string::npos);
    }
}

TEST(MonodomainInput, PaperProtocolNeedsTheBiventricle)
{
  Triangulation triangulation(MPI_COMM_WORLD);
  make_box(triangulation, {2, 2, 2});
  const auto fibers =
    make_uniform_fiber_field(triangulation, axis(0), axis(1), axis(2));
  MonodomainParameters parameters = MonodomainParameters::defaults();
  try
    {
      MonodomainSolver solver(parameters, fibers);
      FAIL() << "the five-site protocol was placed on a box";
    }
  catch (const solver::core::InputError &error)
    {
      EXPECT_EQ(error.entry(), "electrophysiology/protocol");
    }
}

TEST(FiveSiteProtocol, PlacedOnTheEndocardiaWithThePaperOnsets)
{
  // Arrange: the default idealized biventricle (mesh size 5 mm).
  dealii::ParameterHandler prm;
  solver::geometry::BiventricleParameters::declare(prm);
  solver::geometry::BiventricleParameters geometry;
  geometry.parse(prm);
  Triangulation triangulation(MPI_COMM_WORLD);
  solver::geometry::BiventricleMesh(geometry).create(triangulation);
  const auto fibers =
    make_uniform_fiber_field(triangulation, axis(0), axis(1), axis(2));
  MonodomainParameters parameters = MonodomainParameters::defaults();
  parameters.time_step            = 0.1;

  // Act.
  MonodomainSolver             solver(parameters, fibers);
  const std::vector<Stimulus> &stimuli = solver.stimuli();

  // Assert: the rules of place_five_site_protocol() on the default
  // ellipsoids (docs/geometry.md), centres in mm.
  ASSERT_EQ(stimuli.size(), 5u);
  const auto on_ellipsoid = [](const dealii::Point<3>            &p,
                               const solver::geometry::Ellipsoid &e) {
    return std::sqrt(std::pow((p[0] - e.centre_x) / e.radius_x, 2) +
                     std::pow(p[1] / e.radius_y, 2) +
                     std::pow(p[2] / e.radius_z, 2));
  };
  for (unsigned s = 0; s < 3; ++s)
    {
      EXPECT_NEAR(on_ellipsoid(stimuli[s].centre, geometry.lv_endocardium),
                  1,
                  0.08);
      EXPECT_DOUBLE_EQ(stimuli[s].onset, 0);
    }
  EXPECT_GT(stimuli[0].centre[0], 5); // anterior para-septal: +x, +y
  EXPECT_GT(stimuli[0].centre[1], 5);
  EXPECT_GT(stimuli[1].centre[0], 20);                   // septal: +x
  EXPECT_LT(stimuli[2].centre[1], -20);                  // posterior: -y
  EXPECT_GT(stimuli[2].centre[2], stimuli[1].centre[2]); // basal
  EXPECT_NEAR(on_ellipsoid(stimuli[3].centre, geometry.lv_epicardium), 1, 0.08);
  EXPECT_NEAR(on_ellipsoid(stimuli[4].centre, geometry.rv_endocardium),
              1,
              0.08);
  EXPECT_GT(stimuli[4].centre[0], 60); // RV free wall, lateral
  for (unsigned s = 3; s < 5; ++s)
    EXPECT_DOUBLE_EQ(stimuli[s].onset, 5);
  for (const Stimulus &stimulus : stimuli)
    {
      EXPECT_DOUBLE_EQ(stimulus.radius, 2.5);
      EXPECT_DOUBLE_EQ(stimulus.duration, 3);
      EXPECT_DOUBLE_EQ(stimulus.amplitude, 5e4);
    }

  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    for (const Stimulus &stimulus : stimuli)
      std::cout << "five-site centre [mm]: " << stimulus.centre << '\n';

  // Act: 5 ms, the LV sites paced from 0 ms, the RV ones from 5 ms.
  while (solver.time() < 5 - 1e-9)
    solver.step();

  // Assert: nodes activated at the LV sites only.
  const auto           &activation = solver.activation_time();
  std::array<double, 5> earliest;
  earliest.fill(std::numeric_limits<double>::max());
  for (const auto &cell : solver.dof_handler().active_cell_iterators())
    if (cell->is_locally_owned())
      for (const unsigned v : cell->vertex_indices())
        for (unsigned s = 0; s < 5; ++s)
          if (stimuli[s].contains(cell->vertex(v) * 1e3))
            {
              const double t = activation[cell->vertex_dof_index(v, 0)];
              earliest[s]    = std::min(earliest[s], t < 0 ? 1e9 : t);
            }
  for (unsigned s = 0; s < 5; ++s)
    earliest[s] = dealii::Utilities::MPI::min(earliest[s], MPI_COMM_WORLD);
  for (unsigned s = 0; s < 3; ++s)
    EXPECT_LT(earliest[s], 5) << "LV site " << s;
  for (unsigned s = 3; s < 5; ++s)
    EXPECT_EQ(earliest[s], 1e9) << "RV site " << s;
}

// The stimuli of a multi-beat run: on in (t_0, t_0 + duration] of every
// period with a pacing period, once without; never before t_0.
TEST(Stimulus, RepeatsWithThePacingPeriod)
{
  Stimulus stimulus{};
  stimulus.onset      = 2;
  stimulus.duration   = 3;
  const double period = 800;
  for (const double t : {2.0, 1.0, -797.0, 5.5, 801.9, 802.0, 1605.1})
    EXPECT_FALSE(stimulus.is_active(t, period)) << "t = " << t;
  for (const double t : {2.1, 5.0, 802.1, 805.0, 1602.5, 8002.1})
    EXPECT_TRUE(stimulus.is_active(t, period)) << "t = " << t;
  EXPECT_TRUE(stimulus.is_active(3.0));
  EXPECT_FALSE(stimulus.is_active(803.0));
}
