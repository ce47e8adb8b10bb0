// heartloop movie RUN_DIR [--field F | --layout baseline] [--fps N]
//                 [--out FILE.mp4] [--frames-only] [--images rendered]
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace app
{
  struct MovieOptions
  {
    std::string run_directory;
    std::string field;  ///< a frame series of RUN_DIR/images, e.g. calcium
    std::string layout; ///< "baseline": calcium | displacement | PV loop
    double      fps = 10;
    std::string output; ///< default RUN_DIR/movies/<field or layout>.mp4
    bool        frames_only = false;
    std::string images      = "images"; ///< or "rendered" (heartloop render)
  };

  CLI::App *
  add_movie_command(CLI::App &app, MovieOptions &options);

  /**
   * An MP4 (H.264, yuv420p) of a coupled run's frames: one series
   * (images/F_NNNN.png) or the multi-panel layout of the paper's baseline
   * figure, composed into movies/baseline_frames/panel_NNNN.png first.
   * @return 0; 2 for a missing folder, an unknown series or a gap in the
   *   numbering; 1 when ffmpeg is missing or fails (its log is named).
   */
  int
  make_movie(const MovieOptions &options);
} // namespace app
