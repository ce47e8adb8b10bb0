// This machine's memory bandwidth, the limit of the memory-bound kernels
// (sparse products, vector updates) in docs/performance.md: McCalpin's
// STREAM copy and triad on arrays far larger than the caches, one thread
// (a rank's view; run two copies at once for both cores).
#include <benchmark/benchmark.h>

#include <cstddef>
#include <vector>

namespace
{
  constexpr std::size_t n = std::size_t(1) << 24; // 16 M doubles, 128 MB

  void
  stream_copy(benchmark::State &state)
  {
    std::vector<double> a(n, 1.0), c(n, 0.0);
    for (auto _ : state)
      {
        for (std::size_t i = 0; i < n; ++i)
          c[i] = a[i];
        benchmark::ClobberMemory();
      }
    // Read a, write c (plus the write-allocate read STREAM does not count).
    state.SetBytesProcessed(state.iterations() * 2 * n * sizeof(double));
  }
  BENCHMARK(stream_copy)->Unit(benchmark::kMillisecond)->MinTime(2);

  void
  stream_triad(benchmark::State &state)
  {
    std::vector<double> a(n, 0.0), b(n, 1.0), c(n, 2.0);
    const double        s = 3.0;
    for (auto _ : state)
      {
        for (std::size_t i = 0; i < n; ++i)
          a[i] = b[i] + s * c[i];
        benchmark::ClobberMemory();
      }
    state.SetBytesProcessed(state.iterations() * 3 * n * sizeof(double));
  }
  BENCHMARK(stream_triad)->Unit(benchmark::kMillisecond)->MinTime(2);
} // namespace
