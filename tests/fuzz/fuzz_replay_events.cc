// Feeds JSON to ReplaySession::parse_events as the replay server does with
// the body of POST /frame (and read_script with each frame's "events"):
// parsed by nlohmann, then checked event by event. The parse alone: no
// session, no OpenGL. Seeds: tests/cli/data/replay_*.json, the visual
// test's script and every event type written here.
#include "app/replay/replay_session.h"
#include "tests/fuzz/fuzz_support.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <fstream>
#include <stdexcept>

namespace fs = std::filesystem;

extern "C" int
LLVMFuzzerInitialize(int *, char ***)
{
  if (const fs::path seeds = fuzz_support::seed_folder(); !seeds.empty())
    {
      std::ofstream(seeds / "every_type.json")
        << R"({"events": [{"type": "mouse_move", "x": 10, "y": 20.5},
 {"type": "mouse_down", "x": 1, "y": 2, "button": 0},
 {"type": "mouse_up", "x": 1, "y": 2, "button": 2},
 {"type": "wheel", "x": 5, "y": 5, "dy": -1.5},
 {"type": "key_down", "key": "ArrowLeft"}, {"type": "key_up", "key": "a"},
 {"type": "text", "text": "0.25"}]})";
      std::exit(0);
    }
  return 0;
}

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
  nlohmann::json body;
  try
    {
      body = nlohmann::json::parse(data, data + size);
    }
  catch (const nlohmann::json::exception &)
    {
      return 0; // nlohmann's, not the code under test (the server answers 400)
    }
  // The server's shape {"events": [...]}, and a script's frames.
  const auto parse = [](const nlohmann::json &events) {
    try
      {
        app::ReplaySession::parse_events(events, "events");
      }
    catch (const std::invalid_argument &)
      {
        // the documented refusal
      }
  };
  if (body.is_object() && body.contains("events"))
    parse(body["events"]);
  else if (body.is_object() && body.contains("frames") &&
           body["frames"].is_array())
    for (const auto &frame : body["frames"])
      if (frame.is_object() && frame.contains("events"))
        parse(frame["events"]);
  parse(body);
  return 0;
}
