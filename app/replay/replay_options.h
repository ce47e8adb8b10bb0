// The options of heartloop replay (app/commands/replay_command.*).
#pragma once

#include <string>

namespace app
{
  struct ReplayOptions
  {
    std::string run_directory;
    std::string host = "127.0.0.1";
    unsigned    port = 8080; ///< 0: any free port (printed)
    std::string size = "800x600";
    std::string script; ///< EVENTS.json: frames without a server
    std::string output; ///< the script's frames
  };
} // namespace app
