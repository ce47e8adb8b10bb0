// One IMEX BDF2 monodomain step (TTP06 at the nodes, CG with AMG) on the
// Niederer slab at dx = 0.2 mm, dt = 0.05 ms: DoFs x steps per second.
// The MEF reassembly of its matrices. Also whole Niederer runs at dt = 0.05 ms
// (dx 0.5 and 0.2 mm). Runs on the ranks it is started on (its own main
// initializes MPI).
#include "solver/ep/diffusion_assembler.h"
#include "solver/ep/fast_layer.h"
#include "solver/ep/monodomain_solver.h"
#include "solver/verification/niederer_benchmark.h"

#include <deal.II/base/mpi.h>
#include <deal.II/grid/grid_generator.h>

#include <benchmark/benchmark.h>

using namespace solver::ep;
using namespace solver::verification;

namespace
{
  /// 20 x 7 x 3 mm in 100 x 35 x 15 cells (58 176 nodes), fibers along x.
  struct Slab
  {
    Slab()
        : triangulation(MPI_COMM_WORLD)
    {
      dealii::GridGenerator::subdivided_hyper_rectangle(triangulation,
                                                        {100, 35, 15},
                                                        dealii::Point<3>(),
                                                        dealii::Point<3>(20e-3,
                                                                         7e-3,
                                                                         3e-3));
      dealii::Tensor<1, 3> e_x, e_y, e_z;
      e_x[0] = e_y[1] = e_z[2] = 1;
      fibers = make_uniform_fiber_field(triangulation, e_x, e_y, e_z);
    }

    dealii::parallel::distributed::Triangulation<3> triangulation;
    solver::fibers::FiberField                      fibers;
  };

  void
  monodomain_step(benchmark::State &state)
  {
    const Slab       slab;
    const auto      &fibers = slab.fibers;
    MonodomainSolver solver(niederer_parameters(0.05), fibers);
    // Into BDF2 and the wave under way (the stimulus lasts 2 ms).
    while (solver.time() < 5)
      solver.step();

    for (auto _ : state)
      solver.step();
    state.SetItemsProcessed(state.iterations() * solver.dof_handler().n_dofs());
    state.counters["cg_iterations"] = solver.average_n_iterations();
    state.counters["dofs"]          = solver.dof_handler().n_dofs();
  }
  BENCHMARK(monodomain_step)->Unit(benchmark::kMillisecond)->MinTime(2);

  /// The MEF reassembly of M_J and K + (alpha/tau) M_J (DiffusionAssembler)
  /// on the same slab, with F = I + G, G a small constant shear: cells per
  /// second.
  void
  diffusion_assembly(benchmark::State &state)
  {
    const Slab       slab;
    const auto      &fibers        = slab.fibers;
    const auto      &triangulation = slab.triangulation;
    MonodomainSolver solver(niederer_parameters(0.05), fibers);
    std::array<MonodomainSolver::Vector, 9> G;
    DisplacementGradient                    pointers;
    for (unsigned c = 0; c < 9; ++c)
      {
        G[c].reinit(fibers.phi);
        G[c]        = c == 1 ? 0.1 : 0.0;
        pointers[c] = &G[c];
      }
    const FastLayer                        layer(fibers, 0.01);
    const DiffusionAssembler               assembler(solver.dof_handler(),
                                       fibers,
                                       layer,
                                       {{1e-7, 0.5e-7, 0.2e-7}},
                                       {{3e-7, 1.5e-7, 0.6e-7}},
                                       solver.system_matrix());
    dealii::TrilinosWrappers::SparseMatrix mass, system;
    mass.reinit(solver.system_matrix());
    system.reinit(solver.system_matrix());
    for (auto _ : state)
      assembler.assemble(pointers, 30.0, mass, system);
    state.SetItemsProcessed(state.iterations() *
                            triangulation.n_locally_owned_active_cells());
    state.counters["cells"] = triangulation.n_global_active_cells();
  }
  BENCHMARK(diffusion_assembly)->Unit(benchmark::kMillisecond)->MinTime(2);

  /// A whole Niederer run (until every node has activated); the argument is
  /// dx in um, dt = 0.05 ms. Counters: P1, P8 [ms], CG iterations per step.
  void
  niederer_run(benchmark::State &state)
  {
    const double   dx = state.range(0) * 1e-3;
    NiedererResult result{};
    for (auto _ : state)
      result = run_niederer(dx, 0.05, 200, MPI_COMM_WORLD);
    state.counters["P1_ms"]         = result.point_activation_times[0];
    state.counters["P8_ms"]         = result.point_activation_times[7];
    state.counters["cg_iterations"] = result.average_cg_iterations;
    state.counters["steps"]         = result.n_steps;
    state.counters["nodes"]         = result.n_nodes;
  }
  BENCHMARK(niederer_run)
    ->Arg(500)
    ->Arg(200)
    ->Iterations(1)
    ->Unit(benchmark::kSecond);
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv))
    return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
