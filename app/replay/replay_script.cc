// The replay's scripted mode: input events from a file, frames to PNG.
#include "app/replay/replay_script.h"

#include "app/exit_codes.h"
#include "app/outputs/size_option.h"
#include "app/replay/replay_session.h"
#include "render/backends/png_file.h"
#include "solver/core/input_error.h"
#include "solver/core/json_errors.h"
#include "solver/io/atomic_file.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <sstream>


namespace app
{
  namespace fs = std::filesystem;

  std::vector<ScriptFrame>
  read_script(const fs::path &file)
  {
    using solver::core::InputError;
    std::ifstream in(file);
    if (!in)
      throw InputError(file.string(), 0, "--script", "cannot read the file");
    const std::string text((std::istreambuf_iterator<char>(in)),
                           std::istreambuf_iterator<char>());
    nlohmann::json    script;
    try
      {
        script = nlohmann::json::parse(text);
      }
    catch (const nlohmann::json::parse_error &error)
      {
        const std::size_t end = std::min(error.byte, text.size());
        const unsigned    line =
          1 + static_cast<unsigned>(
                std::count(text.begin(), text.begin() + end, '\n'));
        throw InputError(file.string(), line, "--script", "not valid JSON");
      }
    catch (const nlohmann::json::out_of_range &error)
      {
        throw InputError(file.string(),
                         solver::core::json_error_line(text, error),
                         "--script",
                         "a number out of the range of a double");
      }
    if (!script.is_object() || !script.contains("frames") ||
        !script["frames"].is_array() || script["frames"].empty())
      throw InputError(file.string(),
                       0,
                       "frames",
                       "expected {\"frames\": [{\"events\": [...]}, ...]}");
    std::vector<ScriptFrame> frames;
    for (std::size_t i = 0; i < script["frames"].size(); ++i)
      {
        const std::string where = "frames[" + std::to_string(i) + "]";
        const auto       &entry = script["frames"][i];
        ScriptFrame       frame;
        try
          {
            if (!entry.is_object())
              throw std::invalid_argument(where + ": not an object");
            for (const auto &[key, value] : entry.items())
              if (key != "events" && key != "repeat")
                throw std::invalid_argument(where + "." + key +
                                            ": unknown (events, repeat)");
            if (entry.contains("events"))
              frame.events =
                ReplaySession::parse_events(entry["events"], where + ".events");
            if (entry.contains("repeat"))
              {
                // Checked at full width: a narrowing get<unsigned>() would
                // wrap 2^32 + 1 to 1.
                if (!entry["repeat"].is_number_unsigned() ||
                    entry["repeat"].get<std::uint64_t>() < 1 ||
                    entry["repeat"].get<std::uint64_t>() > 1000)
                  throw std::invalid_argument(where + ".repeat: not 1 to 1000");
                frame.repeat = entry["repeat"].get<unsigned>();
              }
          }
        catch (const std::invalid_argument &error)
          {
            const std::string message = error.what();
            const std::size_t colon   = message.find(": ");
            throw InputError(file.string(),
                             0,
                             message.substr(0, colon),
                             message.substr(colon + 2));
          }
        frames.push_back(std::move(frame));
      }
    return frames;
  }

  int
  run_script(const ReplayOptions                &options,
             const RunFolder                    &run,
             const std::pair<unsigned, unsigned> size)
  {
    std::vector<ScriptFrame> frames;
    try
      {
        frames = read_script(options.script);
      }
    catch (const std::exception &error)
      {
        std::cerr << "heartloop: error: " << error.what() << '\n';
        return bad_input;
      }
    try
      {
        const fs::path out(options.output);
        fs::create_directories(out);
        ReplaySession session(run, size.first, size.second);
        unsigned      n       = 0;
        const auto    started = std::chrono::steady_clock::now();
        for (const ScriptFrame &frame : frames)
          for (unsigned k = 0; k < frame.repeat; ++k)
            {
              const render::Image image = session.next_frame(
                k == 0 ? frame.events : std::vector<render::InputEvent>());
              char name[32];
              std::snprintf(name, sizeof name, "replay_%04u.png", n++);
              render::write_png(out / name, image);
            }
        const double seconds = std::chrono::duration<double>(
                                 std::chrono::steady_clock::now() - started)
                                 .count();
        std::cerr << "replay: " << n << " frames at " << size.first << 'x'
                  << size.second << " in " << seconds << " s (" << n / seconds
                  << " frames/s, PNG files included)\n";
        solver::io::AtomicFile::write(out / "state.json",
                                      session.state(true).dump(2) + "\n");
        std::cout << out.string() << '\n';
      }
    catch (const std::exception &error)
      {
        std::cerr << "heartloop: replay failed: " << error.what() << '\n';
        return run_failure;
      }
    return success;
  }
} // namespace app
