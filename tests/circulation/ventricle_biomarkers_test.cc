// EDV, ESV, SV, EF, peak pressure of a synthetic beat.
#include "solver/analysis/ventricle_biomarkers.h"

#include <gtest/gtest.h>

TEST(VentricleBiomarkers, SyntheticBeat)
{
  const std::vector<double> volume   = {120, 140, 140, 90, 50, 60, 120};
  const std::vector<double> pressure = {8, 10, 80, 118, 90, 5, 8};
  const auto b = solver::analysis::measure_beat(volume, pressure);
  EXPECT_EQ(b.end_diastolic_volume, 140);
  EXPECT_EQ(b.end_systolic_volume, 50);
  EXPECT_EQ(b.stroke_volume, 90);
  EXPECT_NEAR(b.ejection_fraction, 90.0 / 140, 1e-15);
  EXPECT_EQ(b.peak_pressure, 118);
  EXPECT_NEAR(solver::analysis::relative_change(100, 100.05), 5e-4, 1e-12);
}

TEST(VentricleBiomarkers, PressureAlternationIsTheSawtoothOfAPhase)
{
  using solver::analysis::pressure_alternation;
  // A smooth ejection: only the curvature, 0.2 mmHg per step^2.
  std::vector<double> smooth;
  for (int k = 0; k <= 20; ++k)
    smooth.push_back(120 - 0.1 * (k - 10.3) * (k - 10.3));
  const std::vector<bool> open(smooth.size(), true);
  EXPECT_EQ(pressure_alternation(smooth, open), 0);
  // With a +-0.4 mmHg zigzag: its peak-to-peak 0.8 mmHg (less the
  // curvature, 0.2 / 2).
  std::vector<double> sawtooth(smooth);
  for (std::size_t k = 0; k < sawtooth.size(); ++k)
    sawtooth[k] += k % 2 == 0 ? 0.4 : -0.4;
  EXPECT_NEAR(pressure_alternation(sawtooth, open), 0.8 - 0.1, 1e-12);
  // A valve that flickers with the sawtooth (closed every other sample)
  // still makes one phase.
  std::vector<bool> flicker(sawtooth.size());
  for (std::size_t k = 0; k < flicker.size(); ++k)
    flicker[k] = k % 2 == 0;
  EXPECT_NEAR(pressure_alternation(sawtooth, flicker), 0.7, 1e-12);
  // Only the longest phase counts, and nothing without one.
  std::vector<bool> two_phases(sawtooth.size(), false);
  for (std::size_t k = 0; k < 4; ++k)
    two_phases[k] = true; // zigzag here, but the shorter phase
  for (std::size_t k = 10; k < 20; ++k)
    two_phases[k] = true;
  std::vector<double> mixed(smooth);
  for (std::size_t k = 0; k < 4; ++k)
    mixed[k] = sawtooth[k];
  EXPECT_EQ(pressure_alternation(mixed, two_phases), 0);
  EXPECT_EQ(pressure_alternation(sawtooth,
                                 std::vector<bool>(sawtooth.size(), false)),
            0);
}
