// heartloop replay: options and dispatch to the server
// (app/replay/replay_server.*) or the scripted mode
// (app/replay/replay_script.*).
#include "app/commands/replay_command.h"

#include "app/exit_codes.h"
#include "app/outputs/run_folder.h"
#include "app/outputs/size_option.h"
#include "app/replay/replay_script.h"
#include "app/replay/replay_server.h"

#include <iostream>
#include <optional>
#include <stdexcept>

namespace app
{
  CLI::App *
  add_replay_command(CLI::App &app, ReplayOptions &options)
  {
    CLI::App *command = app.add_subcommand(
      "replay",
      "Replay a coupled run's saved states in the browser\n\n"
      "Interactive replay of a coupled run's saved states in the browser: a "
      "local web server serves one page showing frames drawn on the server "
      "(OSMesa) with a Dear ImGui interface (timeline with play/pause and "
      "step, field, colour range and colormap, camera orbit/zoom/pan by "
      "mouse, slice, the PV loop with the current state). With --script, the "
      "same interface driven by a file of input events writes its frames "
      "(for CI and reproducible figures).");
    command
      ->add_option("RUN_DIR", options.run_directory, "a coupled run's folder")
      ->required();
    command
      ->add_option("--port",
                   options.port,
                   "TCP port (default 8080; 0: any free port, printed)")
      ->check(CLI::Range(0u, 65535u));
    command->add_option(
      "--host",
      options.host,
      "address to listen on (default 127.0.0.1, this "
      "machine only; 0.0.0.0 exposes the run to the network)");
    command->add_option("--size",
                        options.size,
                        "frame WxH [px] (default 800x600)");
    command->add_option("--script",
                        options.script,
                        "EVENTS.json: {\"frames\": [{\"events\": [...], "
                        "\"repeat\": n}, ...]}; one frame per entry (and "
                        "repeat)");
    command->add_option("--out",
                        options.output,
                        "folder of the script's frames");
    return command;
  }


  int
  replay(const ReplayOptions &options)
  {
    std::optional<RunFolder>      run;
    std::pair<unsigned, unsigned> size;
    try
      {
        size = parse_size(options.size, 400, 300, 4000);
        if (options.script.empty() != options.output.empty())
          throw std::runtime_error("--script and --out go together");
        run.emplace(options.run_directory);
        run->state(0); // the first state must read
      }
    catch (const std::exception &error)
      {
        std::cerr << "heartloop: error: " << error.what() << '\n';
        return bad_input;
      }
    return options.script.empty() ? serve(options, *run, size)
                                  : run_script(options, *run, size);
  }
} // namespace app
