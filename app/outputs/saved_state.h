// One output of a coupled run as heartloop render and replay read it back.
#pragma once

#include "app/outputs/field_frames.h"

#include "render/backends/surface_renderer.h"
#include "render/core/image.h"
#include "solver/geometry/boundary_surface.h"

#include <filesystem>
#include <string>

namespace app
{
  /**
   * The saved state of output @p frame of a coupled run: the outer surfaces
   * of the mechanics and EP meshes with their fields (exact doubles) and the
   * times. The run writes it as vtu/mechanics_surface_NNNN.vtu and
   * vtu/ep_surface_NNNN.vtu (they open in ParaView) and draws its frames
   * from it; heartloop render and replay read it back and draw the same
   * frames with the same functions.
   */
  struct SavedState
  {
    unsigned frame   = 0;
    double   time    = 0; ///< of the mechanics and circulation [s]
    double   ep_time = 0; ///< of the monodomain [s]
    solver::geometry::BoundarySurface mechanics;
    solver::geometry::BoundarySurface ep;

    /// "NNNN", as in the file names.
    std::string
    tag() const
    {
      return tag(frame);
    }

    static std::string
    tag(unsigned frame);

    /// The surface frames of @p field are drawn on: ep for
    /// ep_frame_fields(), mechanics otherwise.
    const solver::geometry::BoundarySurface &
    surface(const std::string &field) const;

    /// Whether the mechanics surface has F f0 (the fibers frame).
    bool
    has_fibers() const
    {
      return mechanics.point_fields.count("f_x") > 0;
    }

    /// "t = 30 ms", the end of the frames' titles.
    std::string
    when() const;

    /// Every field a frame can show: ep_frame_fields() then
    /// mechanics_frame_fields().
    static std::vector<std::string>
    fields();

    /// Writes the two surface VTUs into @p run_folder/vtu (atomically).
    void
    write(const std::filesystem::path &run_folder) const;

    /// Reads output @p frame of @p run_folder. Throws std::runtime_error
    /// naming the file if it is missing or damaged.
    static SavedState
    read(const std::filesystem::path &run_folder, unsigned frame);

    /// The frame of @p field (one of fields()).
    render::Image
    render(const std::string       &field,
           const FrameStyle        &style,
           render::SurfaceRenderer &renderer) const;

    /// Every field's frame as @p folder/FIELD_NNNN.png.
    void
    write_frames(const FrameStyle            &style,
                 render::SurfaceRenderer     &renderer,
                 const std::filesystem::path &folder) const;
  };
} // namespace app
