// Cost of one quadrature point of the mechanics: Guccione stress and
// tangent, alone and with the active stress (paper eq. (3)).
#include "solver/mechanics/active_stress.h"
#include "solver/mechanics/guccione_material.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

using namespace solver::mechanics;

namespace
{
  struct Point
  {
    dealii::Tensor<2, 3> F;
    MaterialFrame        frame;
  };

  /// A handful of deformations and frames, cycled through so that the
  /// branch predictor and constant folding see varying input.
  std::vector<Point>
  points()
  {
    std::vector<Point> result;
    for (unsigned int p = 0; p < 16; ++p)
      {
        const double t = 0.1 * p;
        Point        point;
        point.F[0][0] = 1.05 + 0.01 * std::sin(t);
        point.F[1][1] = 0.97 - 0.01 * std::cos(t);
        point.F[2][2] = 0.99;
        point.F[0][1] = 0.05 * std::sin(2 * t);
        point.F[1][2] = -0.03 * std::cos(3 * t);
        point.F[2][0] = 0.02;
        // f0 in the x-y plane at angle t, n0 = z, s0 = n0 x f0.
        point.frame.f0[0] = std::cos(t);
        point.frame.f0[1] = std::sin(t);
        point.frame.n0[2] = 1;
        point.frame.s0    = cross_product_3d(point.frame.n0, point.frame.f0);
        result.push_back(point);
      }
    return result;
  }

  void
  guccione_stress_and_tangent(benchmark::State &state)
  {
    const GuccioneMaterial   material(GuccioneParameters::defaults());
    const std::vector<Point> input = points();
    dealii::Tensor<2, 3>     P;
    dealii::Tensor<4, 3>     A;
    unsigned int             p = 0;
    for (auto _ : state)
      {
        const Point &point = input[p++ % input.size()];
        material.first_piola_and_tangent(point.F, point.frame, P, A);
        benchmark::DoNotOptimize(P);
        benchmark::DoNotOptimize(A);
        benchmark::ClobberMemory();
      }
  }
  BENCHMARK(guccione_stress_and_tangent);

  void
  guccione_plus_active_stress_and_tangent(benchmark::State &state)
  {
    const GuccioneMaterial   material(GuccioneParameters::defaults());
    const ActiveStress       active(ActiveStressParameters::defaults());
    const std::vector<Point> input = points();
    dealii::Tensor<2, 3>     P;
    dealii::Tensor<4, 3>     A;
    unsigned int             p = 0;
    for (auto _ : state)
      {
        const Point &point = input[p++ % input.size()];
        material.first_piola_and_tangent(point.F, point.frame, P, A);
        active.first_piola_and_tangent(point.F, point.frame, 60e3, P, A);
        benchmark::DoNotOptimize(P);
        benchmark::DoNotOptimize(A);
        benchmark::ClobberMemory();
      }
  }
  BENCHMARK(guccione_plus_active_stress_and_tangent);

  void
  guccione_stress(benchmark::State &state)
  {
    const GuccioneMaterial   material(GuccioneParameters::defaults());
    const std::vector<Point> input = points();
    unsigned int             p     = 0;
    for (auto _ : state)
      {
        const Point &point = input[p++ % input.size()];
        benchmark::DoNotOptimize(material.first_piola(point.F, point.frame));
      }
  }
  BENCHMARK(guccione_stress);
} // namespace
