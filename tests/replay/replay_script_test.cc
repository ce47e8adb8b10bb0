// The replay's input events from JSON (app/replay): read_script() and the
// static ReplaySession::parse_events() (no OpenGL context). Valid scripts
// give their frames, events and repeats; invalid ones throw InputError
// naming the file, the line of a syntax error and the entry at fault.
#include "app/replay/replay_script.h"
#include "app/replay/replay_session.h"

#include "solver/core/input_error.h"

#include "tests/support/temporary_folder.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace
{
  namespace fs = std::filesystem;
  using app::ReplaySession;
  using app::ScriptFrame;
  using render::InputEvent;
  using solver::core::InputError;
  using Type = InputEvent::Type;

  /// This file's temporary folders.
  struct TemporaryFolder : test_support::TemporaryFolder
  {
    TemporaryFolder()
        : test_support::TemporaryFolder("replay_test")
    {
    }

    /// @p text as the file @p name in the folder.
    fs::path
    file(const std::string &name, const std::string &text) const
    {
      std::ofstream(path() / name) << text;
      return path() / name;
    }
  };

  /// read_script() refuses @p text naming the file, @p line (0: none
  /// known) and @p entry.
  void
  expect_refused(const std::string &text,
                 const std::string &entry,
                 const unsigned     line = 0)
  {
    SCOPED_TRACE(text);
    const TemporaryFolder folder;
    const fs::path        file = folder.file("script.json", text);
    try
      {
        const std::vector<ScriptFrame> frames = app::read_script(file);
        ADD_FAILURE() << "accepted: " << frames.size() << " frame(s), the "
                      << "first with repeat "
                      << (frames.empty() ? 0 : frames[0].repeat);
      }
    catch (const InputError &error)
      {
        EXPECT_EQ(error.file(), file.string());
        EXPECT_EQ(error.line(), line);
        EXPECT_EQ(error.entry(), entry);
        EXPECT_FALSE(error.message().empty());
        // The one-line form the command prints: "file[:line]: entry 'x':
        // ...".
        const std::string where = file.string() +
                                  (line ? ":" + std::to_string(line) : "") +
                                  ": entry '" + entry + "': ";
        EXPECT_EQ(std::string(error.what()).rfind(where, 0), 0u)
          << error.what();
      }
    catch (const std::exception &error)
      {
        ADD_FAILURE() << "not an InputError: " << error.what();
      }
  }

  /// An entry of @p events refused by parse_events, named @p entry.
  void
  expect_event_refused(const std::string &events, const std::string &entry)
  {
    SCOPED_TRACE(events);
    try
      {
        ReplaySession::parse_events(nlohmann::json::parse(events), "ev");
        ADD_FAILURE() << "accepted";
      }
    catch (const std::invalid_argument &error)
      {
        const std::string what = error.what();
        EXPECT_EQ(what.rfind(entry + ": ", 0), 0u) << what;
      }
  }

  TEST(ReplayScript, TheVisualTestsScript)
  {
    const std::vector<ScriptFrame> frames =
      app::read_script("tests/visual/replay_script.json");
    ASSERT_EQ(frames.size(), 3u);
    EXPECT_TRUE(frames[0].events.empty());
    ASSERT_EQ(frames[1].events.size(), 6u);
    ASSERT_EQ(frames[2].events.size(), 12u);
    for (const ScriptFrame &frame : frames)
      EXPECT_EQ(frame.repeat, 1u);
    const InputEvent &down = frames[1].events[1];
    EXPECT_EQ(down.type, Type::mouse_down);
    EXPECT_EQ(down.x, 785);
    EXPECT_EQ(down.y, 579);
    EXPECT_EQ(down.button, 0);
    EXPECT_EQ(frames[2].events[9].type, Type::mouse_move);
    EXPECT_EQ(frames[2].events[9].x, 600);
    EXPECT_EQ(frames[2].events[10].type, Type::mouse_up);
  }

  TEST(ReplayScript, EveryEventTypeAndRepeat)
  {
    const TemporaryFolder          folder;
    const fs::path                 file   = folder.file("script.json", R"({
  "frames": [
    {"events": [
      {"type": "mouse_move", "x": 10.5, "y": -20},
      {"type": "mouse_down", "x": 1, "y": 2, "button": 2},
      {"type": "mouse_up", "x": 10000, "y": -10000, "button": 1},
      {"type": "wheel", "x": 3, "y": 4, "dy": -2.5},
      {"type": "key_down", "key": "ArrowLeft"},
      {"type": "key_up", "key": " "},
      {"type": "text", "text": "\u00e9a"}
    ], "repeat": 1000},
    {},
    {"repeat": 7},
    {"events": [], "repeat": 1}
  ]
}
)");
    const std::vector<ScriptFrame> frames = app::read_script(file);
    ASSERT_EQ(frames.size(), 4u);
    EXPECT_EQ(frames[0].repeat, 1000u);
    EXPECT_EQ(frames[1].repeat, 1u);
    EXPECT_TRUE(frames[1].events.empty());
    EXPECT_EQ(frames[2].repeat, 7u);
    EXPECT_TRUE(frames[2].events.empty());
    EXPECT_EQ(frames[3].repeat, 1u);

    const std::vector<InputEvent> &e = frames[0].events;
    ASSERT_EQ(e.size(), 7u);
    EXPECT_EQ(e[0].type, Type::mouse_move);
    EXPECT_EQ(e[0].x, 10.5f);
    EXPECT_EQ(e[0].y, -20.0f);
    EXPECT_EQ(e[1].type, Type::mouse_down);
    EXPECT_EQ(e[1].button, 2);
    EXPECT_EQ(e[1].x, 1.0f);
    EXPECT_EQ(e[1].y, 2.0f);
    EXPECT_EQ(e[2].type, Type::mouse_up);
    EXPECT_EQ(e[2].button, 1);
    EXPECT_EQ(e[2].x, 1e4f);
    EXPECT_EQ(e[2].y, -1e4f);
    EXPECT_EQ(e[3].type, Type::wheel);
    EXPECT_EQ(e[3].x, 3.0f);
    EXPECT_EQ(e[3].y, 4.0f);
    EXPECT_EQ(e[3].wheel, -2.5f);
    EXPECT_EQ(e[4].type, Type::key_down);
    EXPECT_EQ(e[4].key, "ArrowLeft");
    EXPECT_EQ(e[5].type, Type::key_up);
    EXPECT_EQ(e[5].key, " ");
    EXPECT_EQ(e[6].type, Type::text);
    EXPECT_EQ(e[6].text,
              "\xc3\xa9"
              "a");
  }

  TEST(ReplayScript, NotJsonNamesTheLine)
  {
    // A trailing comma: the ']' on line 4 is the error.
    expect_refused("{\n  \"frames\": [\n    {\"events\": []},\n  ]\n}\n",
                   "--script",
                   4);
    // A word on line 2.
    expect_refused("{\"frames\":\n oops}\n", "--script", 2);
    // Nothing at all.
    expect_refused("", "--script", 1);
    // A number beyond a double (the class fuzz_state_file found in state
    // files): located, not nlohmann's out_of_range.
    expect_refused("{\"frames\": [\n {\"repeat\": 1e400}]}\n", "--script", 2);
  }

  TEST(ReplayScript, MissingFile)
  {
    const TemporaryFolder folder;
    fs::path              file = folder.file("x.json", "{}");
    fs::remove(file);
    try
      {
        app::read_script(file);
        FAIL() << "read a missing file";
      }
    catch (const InputError &error)
      {
        EXPECT_EQ(error.file(), file.string());
        EXPECT_EQ(error.entry(), "--script");
      }
  }

  TEST(ReplayScript, FramesMissingEmptyOrNotAList)
  {
    expect_refused("{}", "frames");
    expect_refused("{\"frames\": []}", "frames");
    expect_refused("{\"frames\": {}}", "frames");
    expect_refused("[{\"events\": []}]", "frames");
  }

  TEST(ReplayScript, BadFrameEntries)
  {
    expect_refused(R"({"frames": [{}, {"colour": "red"}]})",
                   "frames[1].colour");
    expect_refused(R"({"frames": [3]})", "frames[0]");
    for (const char *repeat : {"0", "1001", "-1", "2.5", "\"3\"", "null"})
      expect_refused(std::string(R"({"frames": [{}, {"repeat": )") + repeat +
                       "}]}",
                     "frames[1].repeat");
    expect_refused(R"({"frames": [{"events": {}}]})", "frames[0].events");
  }

  TEST(ReplayScript, RepeatBeyondUnsignedRangeIsRefused)
  {
    // 2^32 + 1 is not in 1..1000: it must not wrap around to 1. (Fails:
    // read_script() checks get<unsigned>(), which truncates the JSON's
    // 64-bit integer before the range check.)
    expect_refused(R"({"frames": [{"repeat": 4294967297}]})",
                   "frames[0].repeat");
  }

  TEST(ReplayScript, BadEventsNameTheirEntry)
  {
    expect_refused(
      R"({"frames": [{}, {"events": [{"type": "key_down", "key": "a"},
                                    {"type": "jump"}]}]})",
      "frames[1].events[1].type");
    expect_refused(R"({"frames": [{"events": [{"type": "wheel", "x": 1,
                                               "y": 2}]}]})",
                   "frames[0].events[0].dy");
  }

  TEST(ReplayEvents, ValidationNamesTheEntry)
  {
    expect_event_refused("{}", "ev");
    expect_event_refused("[1]", "ev[0]");
    expect_event_refused(R"([{"x": 1, "y": 2}])", "ev[0].type");
    expect_event_refused(R"([{"type": 3}])", "ev[0].type");
    expect_event_refused(R"([{"type": "mouse_move", "x": 1, "y": 2},
                             {"type": "click"}])",
                         "ev[1].type");
    expect_event_refused(R"([{"type": "key_down", "key": "a", "x": 3}])",
                         "ev[0].x");
    expect_event_refused(R"([{"type": "mouse_move", "y": 2}])", "ev[0].x");
    expect_event_refused(R"([{"type": "mouse_move", "x": 10001, "y": 2}])",
                         "ev[0].x");
    expect_event_refused(R"([{"type": "mouse_move", "x": "1", "y": 2}])",
                         "ev[0].x");
    expect_event_refused(R"([{"type": "mouse_down", "x": 1, "y": 2}])",
                         "ev[0].button");
    expect_event_refused(
      R"([{"type": "mouse_down", "x": 1, "y": 2, "button": 3}])",
      "ev[0].button");
    expect_event_refused(
      R"([{"type": "mouse_up", "x": 1, "y": 2, "button": 0.5}])",
      "ev[0].button");
    expect_event_refused(R"([{"type": "wheel", "x": 1, "y": 2, "dy": 101}])",
                         "ev[0].dy");
    expect_event_refused(R"([{"type": "key_up"}])", "ev[0].key");
    expect_event_refused(R"([{"type": "text", "text": 5}])", "ev[0].text");
    expect_event_refused(
      R"([{"type": "text", "text": "123456789012345678901234567890123"}])",
      "ev[0].text");
    // At most 1000 events per batch.
    nlohmann::json many = nlohmann::json::array();
    for (unsigned i = 0; i < 1001; ++i)
      many.push_back({{"type", "mouse_move"}, {"x", 1}, {"y", 2}});
    EXPECT_THROW(ReplaySession::parse_events(many, "ev"),
                 std::invalid_argument);
    many.erase(many.begin());
    EXPECT_EQ(ReplaySession::parse_events(many, "ev").size(), 1000u);
  }
} // namespace
