// RDQ18-ANN forward Euler steps per second on 1e4..1e5 points
// (ActiveForceModel::advance), the per-step cost of the activation problem.
#include "solver/activation/active_force_model.h"

#include <benchmark/benchmark.h>

#include <vector>

using namespace solver::activation;

namespace
{
  void
  activation_advance(benchmark::State &state)
  {
    const auto     n = static_cast<unsigned>(state.range(0));
    const Rdq18Ann network =
      Rdq18Ann::load(ActivationParameters::default_weights_folder());
    ActiveForceModel model(network, ActivationParameters::defaults(), n);
    model.initialize(0.1, 2.0);
    // Spread inputs: calcium over a transient's range, SL over 1.8..2.3 um.
    std::vector<double> calcium(n), sarcomere_length(n);
    for (unsigned i = 0; i < n; ++i)
      {
        calcium[i]          = 0.1 + 1.0 * ((i * 7919) % 1000) / 1000.0;
        sarcomere_length[i] = 1.8 + 0.5 * ((i * 104729) % 1000) / 1000.0;
      }
    for (auto _ : state)
      {
        model.advance(5e-4, calcium, sarcomere_length);
        benchmark::DoNotOptimize(model.state(0).data());
        benchmark::ClobberMemory();
      }
    state.counters["points/s"] =
      benchmark::Counter(static_cast<double>(n) * state.iterations(),
                         benchmark::Counter::kIsRate);
  }
} // namespace

BENCHMARK(activation_advance)
  ->Arg(10000)
  ->Arg(100000)
  ->Unit(benchmark::kMillisecond);
