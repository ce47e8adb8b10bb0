// The periodicity sentence of report.md (app/outputs/wall_outputs.h): the
// beat-to-beat change of the last two beats, or why there is none.
#include "app/outputs/wall_outputs.h"

#include <gtest/gtest.h>

namespace
{
  TEST(Report, PeriodicityFromTheLastTwoBeats)
  {
    nlohmann::ordered_json biomarkers;
    biomarkers["completed_beats"]              = 3;
    biomarkers["beat_to_beat_relative_change"] = {
      {"LV", {{"EDV", 0.0123}, {"ESV", 0.0004}}},
      {"RV", {{"EDV", 0.0005}, {"ESV", 0.0321}}}};
    biomarkers["limit_cycle_reached"] = false;
    EXPECT_EQ(app::periodicity_line(biomarkers),
              "Periodicity: beat 3 against beat 2, relative change of EDV / "
              "ESV: LV 1.23 % / 0.04 %, RV 0.05 % / 3.21 % (limit cycle, "
              "every change below 0.1 %: not reached).");
    biomarkers["limit_cycle_reached"] = true;
    EXPECT_NE(app::periodicity_line(biomarkers).find("0.1 %: reached"),
              std::string::npos);
  }

  TEST(Report, OneBeatIsNotAPeriodicState)
  {
    nlohmann::ordered_json biomarkers;
    biomarkers["completed_beats"] = 1;
    EXPECT_NE(app::periodicity_line(biomarkers).find("not yet a periodic"),
              std::string::npos);
    biomarkers["completed_beats"] = 0;
    EXPECT_EQ(app::periodicity_line(biomarkers),
              "Periodicity: no complete beat.");
  }
} // namespace
