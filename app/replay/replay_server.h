// heartloop replay RUN_DIR: the local web server (app/replay/http_server.*)
// serving the replay page and the frames the ReplaySession draws.
#pragma once

#include "app/outputs/run_folder.h"
#include "app/replay/replay_options.h"

#include <utility>

namespace app
{
  /// Serves @p run on options.host:options.port until SIGINT/SIGTERM, on one
  /// thread that also draws every frame. @return exit code.
  int
  serve(const ReplayOptions          &options,
        const RunFolder              &run,
        std::pair<unsigned, unsigned> size);
} // namespace app
