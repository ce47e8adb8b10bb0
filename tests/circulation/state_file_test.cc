// State files: round trip, and bad files refused with file, line, entry.
#include "solver/circulation/state_file.h"
#include "solver/core/input_error.h"

#include <gtest/gtest.h>

#include <fstream>

using solver::circulation::CirculationState;

namespace
{
  std::string
  write_temporary(const std::string &name, const std::string &content)
  {
    const std::string path = testing::TempDir() + name;
    std::ofstream(path) << content;
    return path;
  }
} // namespace

TEST(StateFile, RoundTrip)
{
  CirculationState state;
  for (unsigned i = 0; i < CirculationState::n_components; ++i)
    state[i] = 1.5 * i + 0.125;
  const std::string path = testing::TempDir() + "state_round_trip.json";
  solver::circulation::write_state_file(path, state, 2.4);
  const CirculationState read = solver::circulation::read_state_file(path);
  for (unsigned i = 0; i < CirculationState::n_components; ++i)
    EXPECT_EQ(read[i], state[i]);
}

TEST(StateFile, MissingComponentIsNamed)
{
  const auto path = write_temporary("state_missing.json", "{\"V_LA\": 65}\n");
  try
    {
      solver::circulation::read_state_file(path);
      FAIL();
    }
  catch (const solver::core::InputError &e)
    {
      EXPECT_EQ(e.entry(), "V_LV");
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
    }
}

TEST(StateFile, MalformedJsonGivesItsLine)
{
  const auto path =
    write_temporary("state_malformed.json", "{\n  \"V_LA\": 65,\n  oops\n}\n");
  try
    {
      solver::circulation::read_state_file(path);
      FAIL();
    }
  catch (const solver::core::InputError &e)
    {
      EXPECT_EQ(e.line(), 3u);
    }
}

// Found by tests/fuzz/fuzz_state_file.cc: nlohmann's out_of_range for a
// number beyond a double escaped as an unlocated library error.
TEST(StateFile, NumberBeyondADoubleIsLocated)
{
  const auto path =
    write_temporary("state_overflow.json",
                    "{\n  \"V_LA\": 65,\n  \"V_LV\": 1E999\n}\n");
  try
    {
      solver::circulation::read_state_file(path);
      FAIL();
    }
  catch (const solver::core::InputError &e)
    {
      EXPECT_EQ(e.line(), 3u);
      EXPECT_NE(std::string(e.what()).find("out of the range of a double"),
                std::string::npos);
    }
}

TEST(StateFile, NegativeVolumeAndUnknownKeyAreRefused)
{
  std::string body = "{";
  for (unsigned i = 0; i < CirculationState::n_components; ++i)
    body += "\n\"" + std::string(CirculationState::name(i)) +
            "\": " + (i == 1 ? "-3" : "1") + ",";
  const auto negative =
    write_temporary("state_negative.json", body + "\n\"time\": 0}\n");
  EXPECT_THROW(solver::circulation::read_state_file(negative),
               solver::core::InputError);
  const auto unknown =
    write_temporary("state_unknown.json",
                    std::string(body).replace(body.find("-3"), 2, "3") +
                      "\n\"V_XX\": 1}\n");
  try
    {
      solver::circulation::read_state_file(unknown);
      FAIL();
    }
  catch (const solver::core::InputError &e)
    {
      EXPECT_EQ(e.entry(), "V_XX");
      EXPECT_EQ(e.line(), 14u);
    }
}
