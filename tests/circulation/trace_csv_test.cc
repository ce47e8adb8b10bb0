// traces.csv: written in the shortest exact form, read back to the same
// doubles; a damaged file is refused with its line and column.
#include "solver/circulation/circulation_simulation.h"
#include "solver/core/input_error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

using solver::circulation::CirculationState;
using solver::circulation::CirculationTrace;

namespace
{
  /// Values that need all 17 digits, and a few that need few.
  CirculationTrace
  awkward_trace()
  {
    CirculationTrace trace;
    for (unsigned k = 0; k < 5; ++k)
      {
        trace.time.push_back(0.1 * k);
        CirculationState state;
        for (unsigned i = 0; i < CirculationState::n_components; ++i)
          state[i] = std::sqrt(2.0 + i) * std::pow(10.0, int(i) - 6) / 3.0;
        trace.states.push_back(state);
        trace.pressures.push_back(
          {1.0 / 3, -2.5e-300, 86.0, std::nextafter(1.0, 2.0)});
        trace.flows.push_back({0, -0.0, 1e300, M_PI});
        trace.blood_volume.push_back(0);
      }
    return trace;
  }
} // namespace

TEST(TraceCsv, RoundTripIsExact)
{
  const CirculationTrace written = awkward_trace();
  std::stringstream      csv;
  written.write_csv(csv, 1);
  const CirculationTrace read = CirculationTrace::read_csv(csv, "traces.csv");
  ASSERT_EQ(read.size(), written.size());
  for (std::size_t k = 0; k < written.size(); ++k)
    {
      EXPECT_EQ(read.time[k], written.time[k]);
      for (unsigned i = 0; i < CirculationState::n_components; ++i)
        EXPECT_EQ(read.states[k][i], written.states[k][i]) << k << ' ' << i;
      const auto &p = read.pressures[k], &q = written.pressures[k];
      const auto &f = read.flows[k], &g = written.flows[k];
      EXPECT_EQ(p.p_LA, q.p_LA);
      EXPECT_EQ(p.p_LV, q.p_LV);
      EXPECT_EQ(p.p_RA, q.p_RA);
      EXPECT_EQ(p.p_RV, q.p_RV);
      EXPECT_EQ(f.Q_MV, g.Q_MV);
      EXPECT_EQ(f.Q_AV, g.Q_AV);
      EXPECT_TRUE(std::signbit(f.Q_AV)) << "-0 keeps its sign";
      EXPECT_EQ(f.Q_TV, g.Q_TV);
      EXPECT_EQ(f.Q_PV, g.Q_PV);
    }
}

TEST(TraceCsv, DamagedFileNamesLineAndColumn)
{
  std::stringstream csv;
  awkward_trace().write_csv(csv, 1);
  std::string text = csv.str();
  // The third data row (line 4): its second number becomes a word.
  std::size_t line_start = 0;
  for (int n = 0; n < 3; ++n)
    line_start = text.find('\n', line_start) + 1;
  const std::size_t comma = text.find(',', line_start);
  text.replace(comma + 1, text.find(',', comma + 1) - comma - 1, "oops");
  std::istringstream damaged(text);
  try
    {
      CirculationTrace::read_csv(damaged, "traces.csv");
      FAIL() << "a damaged trace was accepted";
    }
  catch (const solver::core::InputError &error)
    {
      EXPECT_EQ(error.file(), "traces.csv");
      EXPECT_EQ(error.line(), 4u);
      EXPECT_EQ(error.entry(),
                std::string(CirculationState::name(0)) + " [" +
                  std::string(CirculationState::unit(0)) + "]");
    }
  std::istringstream wrong_header("time,V_LA\n0,1\n");
  EXPECT_THROW(CirculationTrace::read_csv(wrong_header, "x.csv"),
               solver::core::InputError);
}
