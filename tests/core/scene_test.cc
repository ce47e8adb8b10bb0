// Scenes: values reach the handler; every kind of bad input is refused with
// its file, line and entry; the printed scene reads back to the same values.
#include "solver/core/input_error.h"
#include "solver/core/printable.h"
#include "solver/core/scene.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

using solver::core::InputError;
using solver::core::Scene;

namespace
{
  void
  declare(dealii::ParameterHandler &prm)
  {
    using namespace dealii::Patterns;
    prm.enter_subsection("time");
    prm.declare_entry("time step", "0.0005", Double(1e-7, 0.1), "[s] step");
    prm.declare_entry("number of beats", "10", Integer(1, 1000), "[-] beats");
    prm.leave_subsection();
    prm.enter_subsection("circulation");
    prm.enter_subsection("valves");
    prm.declare_entry("law", "sharp", Selection("sharp|smooth"), "diode law");
    prm.leave_subsection();
    prm.leave_subsection();
  }

  std::string
  write(const std::string &name, const std::string &content)
  {
    const std::string path = testing::TempDir() + name;
    std::ofstream(path) << content;
    return path;
  }

  /// The InputError that reading @p content throws.
  InputError
  error_reading(const std::string &name, const std::string &content)
  {
    Scene scene(declare);
    try
      {
        scene.read(write(name, content));
      }
    catch (const InputError &e)
      {
        return e;
      }
    ADD_FAILURE() << "no error for " << name;
    return InputError("", "");
  }
} // namespace

TEST(Scene, ReadsValuesIntoTheHandler)
{
  Scene scene(declare);
  scene.read(
    write("good.prm",
          "# comment\nsubsection time\n  set time step = 0.001 # inline\n"
          "end\nsubsection circulation\n subsection valves\n"
          "  set law = \\\n   smooth\n end\nend\n"));
  auto &prm = scene.handler();
  prm.enter_subsection("time");
  EXPECT_EQ(prm.get_double("time step"), 0.001);
  EXPECT_EQ(prm.get_integer("number of beats"), 10);
  prm.leave_subsection();
  prm.enter_subsection("circulation");
  prm.enter_subsection("valves");
  EXPECT_EQ(prm.get("law"), "smooth");
}

TEST(Scene, UnknownEntryNamesFileLineAndEntry)
{
  const InputError e =
    error_reading("unknown.prm",
                  "subsection time\n\n  set time stepp = 0.001\nend\n");
  EXPECT_EQ(e.line(), 3u);
  EXPECT_EQ(e.entry(), "time/time stepp");
  EXPECT_NE(std::string(e.what()).find("unknown.prm:3"), std::string::npos);
  EXPECT_NE(std::string(e.what()).find("did you mean 'time/time step'"),
            std::string::npos);
  EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos); // one line
}

TEST(Scene, UnknownSubsection)
{
  const InputError e =
    error_reading("subsection.prm",
                  "subsection tiem\n  set time step = 1\nend\n");
  EXPECT_EQ(e.line(), 1u);
  EXPECT_EQ(e.entry(), "tiem");
}

TEST(Scene, OutOfRangeAndMalformedValues)
{
  const InputError range =
    error_reading("range.prm", "subsection time\n  set time step = 5\nend\n");
  EXPECT_EQ(range.line(), 2u);
  EXPECT_NE(range.message().find("'5' is not allowed"), std::string::npos);
  const InputError malformed =
    error_reading("malformed.prm",
                  "subsection time\n  set number of beats = ten\nend\n");
  EXPECT_EQ(malformed.entry(), "time/number of beats");
  const InputError selection = error_reading(
    "selection.prm",
    "subsection circulation\nsubsection valves\nset law = leaky\nend\nend\n");
  EXPECT_EQ(selection.line(), 3u);
}

TEST(Scene, StructuralErrors)
{
  EXPECT_EQ(error_reading("noequal.prm",
                          "subsection time\nset time step 1\nend\n")
              .line(),
            2u);
  EXPECT_EQ(error_reading("garbage.prm", "hello\n").line(), 1u);
  EXPECT_EQ(error_reading("unclosed.prm", "\nsubsection time\n").line(), 2u);
  EXPECT_EQ(error_reading("extra_end.prm", "end\n").line(), 1u);
}

// An entry set twice in one .prm is refused (one value would be lost, as
// the JSON reader refuses a key twice); a file may override what it
// includes, and the last value wins.
TEST(Scene, EntrySetTwiceInOneFileIsRefusedButIncludesMayOverride)
{
  const InputError e =
    error_reading("twice.prm",
                  "subsection time\n  set time step = 0.001\nend\n"
                  "subsection time\n  set time step = 0.002\nend\n");
  EXPECT_EQ(e.line(), 5u);
  EXPECT_EQ(e.entry(), "time/time step");
  EXPECT_NE(std::string(e.what()).find("set twice in this file (first on "
                                       "line 2)"),
            std::string::npos);

  write("included.prm", "subsection time\n  set time step = 0.001\nend\n");
  Scene scene(declare);
  scene.read(write("including.prm",
                   "include included.prm\n"
                   "subsection time\n  set time step = 0.002\nend\n"));
  auto &prm = scene.handler();
  prm.enter_subsection("time");
  EXPECT_EQ(prm.get_double("time step"), 0.002);
  prm.leave_subsection();
}

// Input echoed in a message cannot break its line or the terminal: control
// bytes escaped, a long value cut.
TEST(Scene, MessagesEscapeControlBytesAndCutLongValues)
{
  const std::string value = "\x1b[31m" + std::string(1 << 20, '7') + "\r";
  const InputError  e =
    error_reading("long.prm",
                  "subsection time\n  set number of beats = " + value +
                    "\nend\n");
  const std::string what = e.what();
  EXPECT_EQ(what.find('\x1b'), std::string::npos);
  EXPECT_EQ(what.find('\r'), std::string::npos);
  EXPECT_NE(what.find("value '\\x1b[31m777"), std::string::npos) << what;
  EXPECT_LT(what.size(), 400u);
  EXPECT_NE(what.find("more bytes)"), std::string::npos) << what;

  EXPECT_EQ(solver::core::printable(std::string("a\nb\0c", 5)),
            "a\\x0ab\\x00c");
  EXPECT_EQ(solver::core::printable("abcdef", 3), "abc... (3 more bytes)");
}

TEST(Scene, MissingFile)
{
  Scene scene(declare);
  try
    {
      scene.read("/nonexistent/scene.prm");
      FAIL();
    }
  catch (const InputError &e)
    {
      EXPECT_EQ(std::string(e.what()),
                "/nonexistent/scene.prm: scene file not found");
    }
}

TEST(Scene, JsonScenesAndTheirErrors)
{
  Scene scene(declare);
  scene.read(
    write("good.json",
          "{\n  \"time\": {\"time step\": 0.002, \"number of beats\": 3},\n"
          "  \"circulation\": {\"valves\": {\"law\": \"smooth\"}}\n}\n"));
  scene.handler().enter_subsection("time");
  EXPECT_EQ(scene.handler().get_double("time step"), 0.002);
  EXPECT_EQ(scene.handler().get_integer("number of beats"), 3);
  scene.handler().leave_subsection();

  const InputError unknown =
    error_reading("unknown.json",
                  "{\n  \"time\": {\n    \"beats\": 3\n  }\n}\n");
  EXPECT_EQ(unknown.line(), 3u);
  EXPECT_EQ(unknown.entry(), "time/beats");
  const InputError syntax =
    error_reading("syntax.json",
                  "{\n  \"time\": {\n    \"time step\": 0.1,,\n  }\n}\n");
  EXPECT_EQ(syntax.line(), 3u);
  // A number beyond a double: the file and the line, not the library's
  // own text.
  const InputError overflow =
    error_reading("overflow.json",
                  "{\n  \"time\": {\n    \"time step\": 1e999\n  }\n}\n");
  EXPECT_EQ(overflow.line(), 3u);
  EXPECT_NE(std::string(overflow.what())
              .find("overflow.json:3: a number out of the range of a double"),
            std::string::npos)
    << overflow.what();
}

TEST(Scene, OverridesAreCheckedToo)
{
  Scene scene(declare);
  scene.override_entry("time/number of beats = 7");
  scene.handler().enter_subsection("time");
  EXPECT_EQ(scene.handler().get_integer("number of beats"), 7);
  scene.handler().leave_subsection();
  EXPECT_THROW(scene.override_entry("time/number of beats"), InputError);
  EXPECT_THROW(scene.override_entry("time/beats=3"), InputError);
  try
    {
      scene.override_entry("time/time step=-1");
      FAIL();
    }
  catch (const InputError &e)
    {
      EXPECT_EQ(e.file(), "--set");
      EXPECT_EQ(e.entry(), "time/time step");
    }
}

TEST(Scene, ParseErrorsAreLocatedWhereTheEntryWasSet)
{
  Scene scene(declare);
  scene.read(write("located.prm",
                   "subsection time\n\n\n  set number of beats = 4\nend\n"));
  try
    {
      scene.parse([](dealii::ParameterHandler &) {
        throw InputError("time/number of beats", "must be even and larger");
      });
      FAIL();
    }
  catch (const InputError &e)
    {
      EXPECT_EQ(e.line(), 4u);
      EXPECT_NE(std::string(e.what()).find(
                  "located.prm:4: entry 'time/number of beats'"),
                std::string::npos);
    }
}

TEST(Scene, PrintedSceneReadsBackToTheSameValues)
{
  Scene scene(declare);
  scene.override_entry("time/time step=0.00025");
  scene.override_entry("circulation/valves/law=smooth");
  std::ostringstream printed;
  scene.print(printed);
  EXPECT_NE(printed.str().find("# unit: s; default: 0.0005"),
            std::string::npos);

  Scene again(declare);
  again.read(write("printed.prm", printed.str()));
  std::ostringstream reprinted;
  again.print(reprinted);
  // Identical but for the line naming the source file.
  const auto body = [](const std::string &text) {
    return text.substr(text.find("\nsubsection"));
  };
  EXPECT_EQ(body(printed.str()), body(reprinted.str()));
}
