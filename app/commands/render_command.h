// heartloop render FILE.vtu [--field NAME] [--camera V] [--slice] ... --out
// IMAGE.png, and heartloop render RUN_DIR: the run's frames drawn again from
// its saved states.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace app
{
  struct RenderOptions
  {
    std::string         vtu_file; ///< or a coupled run's folder
    std::string         field;    ///< point array; empty: uniform surface
    unsigned            component = 0;
    std::string         view      = "anterior";
    std::string         colormap; ///< empty: the field's own
    std::vector<double> range;    ///< empty: the data range
    bool                slice = false;
    std::string         title;
    std::string         unit;
    unsigned            width  = 1000;
    unsigned            height = 800;
    std::string         size;   ///< "WxH"; empty: width x height (a run's)
    std::string         frames; ///< RUN_DIR: "N" or "A-B"; empty: all
    std::string         output; ///< empty: frame.png, or RUN_DIR/rendered
  };

  CLI::App *
  add_render_command(CLI::App &app, RenderOptions &options);

  /// A frame from a saved VTU (its outer surface coloured by a point field),
  /// or frames of a run's saved states (render_run_frames()).
  int
  render_frame(const RenderOptions &options);

  /// Frames FIELD_NNNN.png of a coupled run's saved states; with the run's
  /// settings the same pixels (and bytes) as the run's images/.
  int
  render_run_frames(const RenderOptions &options);
} // namespace app
