// heartloop replay RUN_DIR: the local web server (cpp-httplib) serving the
// replay page and the frames the ReplaySession draws.
#pragma once

#include "app/outputs/run_folder.h"
#include "app/replay/replay_options.h"

#include <utility>

namespace app
{
  /// Serves @p run on options.host:options.port until SIGINT/SIGTERM; every
  /// frame is drawn on one render thread. @return exit code.
  int
  serve(const ReplayOptions          &options,
        const RunFolder              &run,
        std::pair<unsigned, unsigned> size);
} // namespace app
