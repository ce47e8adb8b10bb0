// The 0D ventricle emulator (Regazzoni & Quarteroni 2021, Comput Biol Med)
// and the limit-cycle run: the fit recovers the curves of loops its own form
// produced and, in the circulation, reproduces their volumes; the
// beat-by-beat run of the 0D model reaches its limit cycle and conserves
// blood.
#include "solver/circulation/closed_loop_circulation.h"
#include "solver/circulation/limit_cycle.h"
#include "solver/circulation/ventricle_emulator.h"
#include "solver/core/scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

using namespace solver::circulation;
using S = CirculationState;

namespace
{
  constexpr double period = 0.8;

  CirculationParameters
  default_parameters()
  {
    solver::core::Scene   scene(CirculationParameters::declare);
    CirculationParameters p;
    scene.parse([&p](dealii::ParameterHandler &prm) { p.parse(prm); });
    return p;
  }

  /// A twitch: sin^2 from 0.08 s to 0.40 s, 1 at 0.24 s, 0 in diastole.
  std::vector<double>
  twitch()
  {
    std::vector<double> phi(1001);
    for (unsigned k = 0; k < phi.size(); ++k)
      {
        const double t = period * k / 1000.0;
        if (t > 0.08 && t < 0.40)
          phi[k] = std::pow(std::sin(M_PI * (t - 0.08) / 0.32), 2);
      }
    return phi;
  }

  struct Loops
  {
    std::vector<PressureVolumeSample> lv, rv;
    BeatVolumes                       last;
  };

  /// @p n_beats of the circulation with @p lv and @p rv, 1 ms RK4 steps;
  /// samples of all but the first beat, t = 0 at the second beat's start.
  Loops
  simulate(const VentricleModel &lv, const VentricleModel &rv, unsigned n_beats)
  {
    const auto                  parameters = default_parameters();
    const ClosedLoopCirculation circulation(parameters, period, lv, rv);
    S                           c  = parameters.initial_state;
    const double                dt = 1e-3;
    const unsigned              n  = std::lround(period / dt);
    Loops                       loops;
    loops.last = {0, 1e9, 0, 1e9};
    for (unsigned k = 0; k <= n_beats * n; ++k)
      {
        const double t = k * dt;
        if (k >= n)
          {
            const auto p = circulation.chamber_pressures(t, c);
            loops.lv.push_back({t - period, c[S::V_LV], p.p_LV});
            loops.rv.push_back({t - period, c[S::V_RV], p.p_RV});
            if (k >= (n_beats - 1) * n)
              loops.last = {std::max(loops.last.lv_edv, c[S::V_LV]),
                            std::min(loops.last.lv_esv, c[S::V_LV]),
                            std::max(loops.last.rv_edv, c[S::V_RV]),
                            std::min(loops.last.rv_esv, c[S::V_RV])};
          }
        if (k < n_beats * n)
          circulation.advance(t, dt, c);
      }
    return loops;
  }
} // namespace

TEST(VentricleEmulator, FitRecoversItsOwnLoops)
{
  const VentricleEmulator lv(50, 160, 2.5, 10, twitch(), period);
  const VentricleEmulator rv(60, 180, 0.6, 20, twitch(), period);
  const Loops             truth = simulate(lv, rv, 4);

  const VentricleEmulator fitted_lv =
    VentricleEmulator::fit(truth.lv, period, {});
  const VentricleEmulator fitted_rv =
    VentricleEmulator::fit(truth.rv, period, {});
  // The end-diastolic points (phi = 0) lie on the Klotz curve: exact.
  EXPECT_NEAR(fitted_lv.v0(), 50, 1e-6);
  EXPECT_NEAR(fitted_lv.v30(), 160, 1e-6);
  EXPECT_NEAR(fitted_rv.v0(), 60, 1e-6);
  EXPECT_NEAR(fitted_rv.v30(), 180, 1e-6);
  // The end-systolic corner points lie near (not on) the true line.
  EXPECT_NEAR(fitted_lv.end_systolic_elastance(), 2.5, 0.1);
  EXPECT_NEAR(fitted_rv.end_systolic_elastance(), 0.6, 0.05);
  std::printf("fitted LV: E_ES %.3f mmHg/mL, V0_ES %.2f mL; RV: E_ES %.3f, "
              "V0_ES %.2f\n",
              fitted_lv.end_systolic_elastance(),
              fitted_lv.end_systolic_v0(),
              fitted_rv.end_systolic_elastance(),
              fitted_rv.end_systolic_v0());
  // In diastole the fitted activation is zero.
  EXPECT_NEAR(fitted_lv.activation(0.6), 0, 1e-9);

  // The fitted emulators in the circulation give back the loops' volumes.
  const Loops again = simulate(fitted_lv, fitted_rv, 4);
  std::printf("EDV/ESV LV %.2f/%.2f -> %.2f/%.2f, RV %.2f/%.2f -> "
              "%.2f/%.2f mL\n",
              truth.last.lv_edv,
              truth.last.lv_esv,
              again.last.lv_edv,
              again.last.lv_esv,
              truth.last.rv_edv,
              truth.last.rv_esv,
              again.last.rv_edv,
              again.last.rv_esv);
  EXPECT_LT(truth.last.largest_change(again.last), 0.01);
}

TEST(VentricleEmulator, FitNeedsAWholeBeatAndDiastolicPressures)
{
  std::vector<PressureVolumeSample> short_run{{0, 100, 5}, {0.4, 60, 100}};
  EXPECT_THROW(VentricleEmulator::fit(short_run, period, {}),
               std::invalid_argument);
  std::vector<PressureVolumeSample> flat{{0, 100, 5}, {0.8, 100, 5}};
  EXPECT_THROW(VentricleEmulator::fit(flat, period, {}), std::invalid_argument);
}

TEST(VentricleEmulator, SimulatedInflationDeterminesTheEdpvInDiastasis)
{
  // One beat whose last eighth is diastasis: volume and pressure constant
  // up to noise, so the beat alone cannot determine V_0 and V_30.
  std::vector<PressureVolumeSample> beat;
  for (unsigned k = 0; k <= 160; ++k)
    {
      const double t      = k * 0.005;
      const double wobble = 1e-6 * std::sin(37.0 * k);
      const double v =
        t < 0.4 ? 80 - 100 * t * t : 80 - 16 + 16 * (t - 0.4) / 0.3;
      const double p = t < 0.4 ? 8 + 200 * std::sin(M_PI * t / 0.4) : 8;
      beat.push_back({t, std::min(v, 80.0) + wobble, p - wobble});
    }
  EXPECT_THROW(VentricleEmulator::fit(beat, period, {}), std::invalid_argument);

  // Points on a known Klotz curve (V_0 = 60, V_30 = 110 mL), as the 3D
  // end-diastolic inflation gives them: with them the fit is determined.
  const double               v0 = 60, v30 = 110;
  VentricleEmulator::Options options;
  for (const double v : {65.0, 70.0, 75.0, 80.0})
    options.inflation.push_back(
      {0,
       v,
       VentricleEmulator::klotz_an *
         std::pow((v - v0) / (v30 - v0), VentricleEmulator::klotz_bn)});
  // The beat's diastolic points sit at 80 mL, 8 mmHg; put them on the curve.
  const double p80 = options.inflation.back().pressure;
  for (auto &s : beat)
    if (s.time >= 0.7 - 1e-12)
      s = {s.time, 80, p80};
  const VentricleEmulator fitted =
    VentricleEmulator::fit(beat, period, options);
  EXPECT_NEAR(fitted.v0(), v0, 1e-6);
  EXPECT_NEAR(fitted.v30(), v30, 1e-6);
}

TEST(VentricleEmulator, ClusteredEndSystolicPointsFallBackThroughTheOrigin)
{
  // An isovolumic twitch at 80 mL: every end-systolic point is the same, no
  // line through them; diastolic filling from 70 to 80 mL in the last third.
  std::vector<PressureVolumeSample> beat;
  for (unsigned k = 0; k <= 160; ++k)
    {
      const double t = k * 0.005;
      const double v = t < 0.5 ? 80 : 70 + 10 * (t - 0.5) / 0.3;
      const double p = t < 0.4 ? 5 + 100 * std::sin(M_PI * t / 0.4)
                               : VentricleEmulator::klotz_an *
                                   std::pow((v - 50) / (100 - 50), 2.79);
      beat.push_back({t, v, p});
    }
  const VentricleEmulator fitted = VentricleEmulator::fit(beat, period, {});
  EXPECT_EQ(fitted.end_systolic_v0(), 0);
  EXPECT_NEAR(fitted.end_systolic_elastance(), 105.0 / 80, 1e-3);
  for (const auto &s : beat)
    EXPECT_GE(fitted.end_systolic_pressure(s.volume), s.pressure - 1e-9);
}

TEST(LimitCycle, ZeroDimensionalModelReachesItsLimitCycle)
{
  const auto               parameters = default_parameters();
  const ElastanceVentricle lv(parameters.left_ventricle, period);
  const ElastanceVentricle rv(parameters.right_ventricle, period);
  const LimitCycleRun      run = run_to_limit_cycle(
    parameters, period, lv, rv, parameters.initial_state, 1e-3, 1e-4, 300);
  ASSERT_TRUE(run.converged);
  ASSERT_GE(run.beats.size(), 3u);
  // Beat-to-beat changes shrink towards the end.
  const auto n = run.beats.size();
  EXPECT_LT(run.beats[n - 2].largest_change(run.beats[n - 1]), 1e-4);
  EXPECT_LT(run.beats[n - 2].largest_change(run.beats[n - 1]),
            run.beats[0].largest_change(run.beats[1]));
  EXPECT_LT(std::abs(run.blood_volume_drift), 1e-12);
  std::printf("0D limit cycle in %zu beats: LV EDV %.2f ESV %.2f mL\n",
              n,
              run.beats.back().lv_edv,
              run.beats.back().lv_esv);
}

TEST(LimitCycle, SettledCirculationIsPeriodicAndIndependentOfTheGuess)
{
  const auto                  parameters = default_parameters();
  const ElastanceVentricle    lv(parameters.left_ventricle, period);
  const ElastanceVentricle    rv(parameters.right_ventricle, period);
  const ClosedLoopCirculation circulation(parameters, period, lv, rv);
  const LimitCycleRun         settled =
    settle_circulation(parameters, period, parameters.initial_state);
  EXPECT_NEAR(circulation.total_blood_volume(settled.state),
              circulation.total_blood_volume(parameters.initial_state),
              1e-9);

  // One more beat from the settled state repeats it.
  const LimitCycleRun next = run_to_limit_cycle(parameters,
                                                period,
                                                lv,
                                                rv,
                                                settled.state,
                                                settling_time_step,
                                                settling_tolerance,
                                                1);
  ASSERT_EQ(next.beats.size(), 1u);
  EXPECT_LT(settled.beats.back().largest_change(next.beats[0]), 1e-4);
  for (unsigned i = 0; i < S::n_components; ++i)
    EXPECT_NEAR(next.state[i],
                settled.state[i],
                2e-3 * (1 + std::abs(settled.state[i])))
      << S::name(i);

  // The defaults' guess holds blood in the lungs that the cycle moves to the
  // systemic veins; another guess with the same blood volume (100 mL of the
  // pulmonary veins moved to the systemic veins) settles to the same cycle.
  CirculationState guess = parameters.initial_state;
  guess[S::p_VEN_PUL] -= 100 / parameters.pulmonary_venous.capacitance;
  guess[S::p_VEN_SYS] += 100 / parameters.systemic_venous.capacitance;
  const LimitCycleRun other = settle_circulation(parameters, period, guess);
  for (const unsigned i : {S::V_LA,
                           S::V_LV,
                           S::V_RA,
                           S::V_RV,
                           S::p_AR_SYS,
                           S::p_VEN_SYS,
                           S::p_AR_PUL,
                           S::p_VEN_PUL})
    EXPECT_NEAR(other.state[i], settled.state[i], 1e-2 * settled.state[i])
      << S::name(i);
  EXPECT_LT(settled.state[S::p_VEN_PUL],
            parameters.initial_state[S::p_VEN_PUL]);
  std::printf("settled in %zu beats: p_VEN_PUL %.2f mmHg (guess %.2f), "
              "V_LV %.2f mL\n",
              settled.beats.size(),
              settled.state[S::p_VEN_PUL],
              parameters.initial_state[S::p_VEN_PUL],
              settled.state[S::V_LV]);

  CirculationState broken = parameters.initial_state;
  broken[S::p_AR_SYS]     = std::nan("");
  EXPECT_THROW(settle_circulation(parameters, period, broken),
               std::runtime_error);
}
