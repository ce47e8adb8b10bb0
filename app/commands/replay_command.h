// heartloop replay RUN_DIR [--port N] [--host H] [--size WxH]
// heartloop replay RUN_DIR --script EVENTS.json --out DIR
#pragma once

#include "app/replay/replay_options.h"

#include <CLI/CLI.hpp>

#include <string>

namespace app
{

  CLI::App *
  add_replay_command(CLI::App &app, ReplayOptions &options);

  /**
   * Serves the replay page on host:port until SIGINT/SIGTERM (exit 0), or
   * runs a script of input events into DIR/replay_NNNN.png.
   * @return 0; 2 for a bad run folder, script or option (nothing written);
   *   1 when the port cannot be bound or a frame cannot be drawn.
   */
  int
  replay(const ReplayOptions &options);
} // namespace app
