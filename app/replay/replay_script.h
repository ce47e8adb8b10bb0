// heartloop replay --script EVENTS.json --out DIR: the replay's interface
// driven by a file of input events, one PNG per frame.
#pragma once

#include "app/outputs/run_folder.h"
#include "app/replay/replay_options.h"
#include "render/backends/ui_canvas.h"

#include <filesystem>
#include <utility>
#include <vector>

namespace app
{
  /// One entry of the script: its input events, then @p repeat - 1 frames
  /// without events.
  struct ScriptFrame
  {
    std::vector<render::InputEvent> events;
    unsigned                        repeat = 1;
  };

  /// The script's frames; throws InputError naming the file, the line
  /// (syntax errors) and the entry.
  std::vector<ScriptFrame>
  read_script(const std::filesystem::path &file);

  /// Draws the frames of options.script into options.output
  /// (replay_NNNN.png, state.json). @return exit code.
  int
  run_script(const ReplayOptions          &options,
             const RunFolder              &run,
             std::pair<unsigned, unsigned> size);
} // namespace app
