// The mechanics hot loops on a 1 cm box of n^3 cells with tilted fibers, the
// follower pressure on one face, the base condition on another and the
// springs on a third: residual assembly, residual + tangent assembly (with
// the low-rank base part), and one static Newton solve (AMG + GMRES).
// Argument: cells per side; Q1 and Q2. The coupled_* cases assemble as a
// coupled step does: a smoothly distorted box (every cell a different shape,
// so no mapping data is reused between cells) and the BDF1 inertia and
// dashpots. Runs on the ranks it is started on.
#include "solver/mechanics/cell_tangent.h"
#include "solver/mechanics/mechanics_solver.h"

#include <deal.II/base/function.h>
#include <deal.II/base/mpi.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <numeric>

using namespace solver::mechanics;

namespace
{
  struct Box
  {
    std::unique_ptr<dealii::parallel::distributed::Triangulation<3>> tria;
    std::unique_ptr<MechanicsSolver>                                 solver;
  };

  /// @p clamped: x = 0 clamped, pressure on z = L, springs on y = 0 (a
  /// well-posed static problem); else no clamp, base condition on x = 0.
  /// @p coupled: distorted cells, inertia and dashpots (Delta t = 0.5 ms).
  Box
  make_box(const unsigned n,
           const unsigned degree,
           const bool     clamped = false,
           const bool     coupled = false)
  {
    Box box;
    box.tria =
      std::make_unique<dealii::parallel::distributed::Triangulation<3>>(
        MPI_COMM_WORLD);
    dealii::GridGenerator::subdivided_hyper_cube(*box.tria, n, 0.0, 0.01, true);
    if (coupled)
      dealii::GridTools::transform(
        [](const dealii::Point<3> &x) {
          dealii::Point<3> y = x;
          for (unsigned d = 0; d < 3; ++d)
            y[d] += 2e-4 * std::sin(700 * x[(d + 1) % 3] + 300 * x[d]);
          return y;
        },
        *box.tria);
    MechanicsParameters p = MechanicsParameters::defaults();
    p.degree              = degree;
    p.quasi_static        = !coupled;
    box.solver            = std::make_unique<MechanicsSolver>(
      p,
      *box.tria,
      clamped ? MechanicsBoundaries{{0}, {2}, {5}, {}, {}}
                         : MechanicsBoundaries{{}, {2}, {4}, {5}, {0}});
    box.solver->set_material_frames([](const dealii::Point<3> &x) {
      const double         a = 0.3 + 40 * x[2];
      dealii::Tensor<1, 3> f({std::cos(a), std::sin(a), 0});
      dealii::Tensor<1, 3> s({-std::sin(a), std::cos(a), 0});
      return MaterialFrame{f, s, dealii::cross_product_3d(f, s)};
    });
    if (coupled)
      box.solver->begin_step(5e-4);
    box.solver->set_pressures(1e3, 4e2);
    for (double &T : box.solver->active_tension())
      T = 2e4;
    return box;
  }

  /// A whole cell's stress tangent, Q1 or Q2: every quadrature point's
  /// A added, the node blocks summed and copied into the cell matrix.
  void
  cell_tangent_stress(benchmark::State &state)
  {
    const unsigned            degree = state.range(0);
    const dealii::FESystem<3> fe(dealii::FE_Q<3>(degree), 3);
    CellTangent               tangent(fe);
    const unsigned            n_points = std::pow(degree + 1, 3);
    std::vector<double>       gradients(3 * tangent.n_nodes());
    for (unsigned i = 0; i < gradients.size(); ++i)
      gradients[i] = std::sin(1.0 + i);
    dealii::Tensor<4, 3> A;
    for (unsigned i = 0; i < 81; ++i) // symmetric in (ij) <-> (kl)
      A.begin_raw()[i] = std::cos(0.3 * (i / 9) * (i % 9));
    dealii::FullMatrix<double> matrix(fe.n_dofs_per_cell(),
                                      fe.n_dofs_per_cell());
    for (auto _ : state)
      {
        tangent.reset();
        for (unsigned q = 0; q < n_points; ++q)
          tangent.add_stress(A, gradients.data(), 0.125);
        tangent.add_to(matrix);
        benchmark::ClobberMemory();
      }
    state.SetItemsProcessed(state.iterations());
  }
  BENCHMARK(cell_tangent_stress)->Arg(1)->Arg(2);

  void
  residual_assembly(benchmark::State &state)
  {
    Box box = make_box(state.range(0), state.range(1));
    for (auto _ : state)
      benchmark::DoNotOptimize(
        box.solver->residual_at(box.solver->displacement()));
    state.SetItemsProcessed(state.iterations() *
                            box.tria->n_global_active_cells());
    state.counters["dofs"] = box.solver->dof_handler().n_dofs();
  }
  BENCHMARK(residual_assembly)
    ->Args({16, 1})
    ->Args({8, 2})
    ->Unit(benchmark::kMillisecond);

  void
  tangent_assembly(benchmark::State &state)
  {
    Box                     box = make_box(state.range(0), state.range(1));
    MechanicsSolver::Vector direction(
      box.solver->residual_at(box.solver->displacement()));
    for (auto _ : state)
      benchmark::DoNotOptimize(
        box.solver->tangent_times(box.solver->displacement(), direction));
    state.SetItemsProcessed(state.iterations() *
                            box.tria->n_global_active_cells());
    state.counters["dofs"] = box.solver->dof_handler().n_dofs();
  }
  BENCHMARK(tangent_assembly)
    ->Args({16, 1})
    ->Args({8, 2})
    ->Unit(benchmark::kMillisecond);

  void
  coupled_residual_assembly(benchmark::State &state)
  {
    Box box = make_box(state.range(0), state.range(1), false, true);
    for (auto _ : state)
      benchmark::DoNotOptimize(
        box.solver->assemble_system(box.solver->displacement(), false));
    state.SetItemsProcessed(state.iterations() *
                            box.tria->n_global_active_cells());
  }
  BENCHMARK(coupled_residual_assembly)
    ->Args({16, 1})
    ->Unit(benchmark::kMillisecond);

  void
  coupled_tangent_assembly(benchmark::State &state)
  {
    Box box = make_box(state.range(0), state.range(1), false, true);
    for (auto _ : state)
      benchmark::DoNotOptimize(
        box.solver->assemble_system(box.solver->displacement(), true));
    state.SetItemsProcessed(state.iterations() *
                            box.tria->n_global_active_cells());
  }
  BENCHMARK(coupled_tangent_assembly)
    ->Args({16, 1})
    ->Args({8, 2})
    ->Unit(benchmark::kMillisecond);

  void
  newton_solve(benchmark::State &state)
  {
    NewtonReport report;
    double       per_iteration = 0;
    for (auto _ : state)
      {
        state.PauseTiming();
        Box box = make_box(state.range(0), state.range(1), true);
        state.ResumeTiming();
        report                 = box.solver->solve_static();
        per_iteration          = report.wall_time / report.iterations;
        state.counters["dofs"] = box.solver->dof_handler().n_dofs();
      }
    state.counters["newton_iterations"] = report.iterations;
    state.counters["s_per_iteration"]   = per_iteration;
    state.counters["gmres_per_newton"] =
      report.linear_iterations.empty()
        ? 0
        : double(std::accumulate(report.linear_iterations.begin(),
                                 report.linear_iterations.end(),
                                 0u)) /
            report.linear_iterations.size();
  }
  BENCHMARK(newton_solve)
    ->Args({16, 1})
    ->Args({8, 2})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
}
