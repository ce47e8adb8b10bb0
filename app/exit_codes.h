// Exit codes of every heartloop command.
#pragma once

namespace app
{
  enum ExitCode : int
  {
    success     = 0, ///< done; for compare: the images match
    run_failure = 1, ///< the run failed (diverged, I/O); compare: images differ
    bad_input   = 2, ///< bad command line, scene, state file or image file
    interrupted =
      3 ///< SIGINT/SIGTERM: stopped after a step, checkpoint written
  };
} // namespace app
