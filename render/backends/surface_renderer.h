// Draws a SurfaceMesh (render/core/scene3d.h) with fixed-function OpenGL
// into an OSMesa context, optionally with fibre glyphs, then title, colour
// bars and tag legend with Dear ImGui; returns the pixels.
#pragma once

#include "render/core/image.h"
#include "render/core/scene3d.h"

#include <memory>
#include <string>

namespace render
{
  class OsmesaContext;
  class ImguiOverlay;

  /**
   * Off-screen 3D surface renderer: depth-buffered, smooth normals,
   * two-sided Phong lighting evaluated per vertex (Gouraud), scalars mapped
   * through a 1D texture so colours are interpolated in data space, not in
   * RGB. Clipping by one plane with a filled, outlined cut. Owns its OSMesa
   * and ImGui contexts. The same input gives the same pixels on the same
   * software stack.
   */
  class SurfaceRenderer
  {
  public:
    /// @param[in] font_size [px] of colour-bar and legend text; the title is
    ///   1.25 times larger.
    /// @param[in] font_file TrueType font; empty or missing: ImGui's built-in
    ///   bitmap font.
    explicit SurfaceRenderer(float       font_size = 16.0f,
                             std::string font_file = default_font_file());
    ~SurfaceRenderer();

    SurfaceRenderer(const SurfaceRenderer &) = delete;
    SurfaceRenderer &
    operator=(const SurfaceRenderer &) = delete;

    /**
     * Renders @p mesh as seen in @p view. Throws std::invalid_argument if
     * field sizes do not match the mesh, an index is out of range, or the
     * view asks for a field the mesh lacks.
     * @param[in] glyphs fibre glyphs drawn with the surface, not warped; not
     *   owned, may be null.
     */
    Image
    render(const SurfaceMesh &mesh,
           const View3D      &view,
           const FiberGlyphs *glyphs = nullptr);

    /// DejaVu Sans from Debian's fonts-dejavu-core (as FigureRenderer).
    static std::string
    default_font_file();

  private:
    std::unique_ptr<OsmesaContext> context_;
    std::unique_ptr<ImguiOverlay>  overlay_;
  };
} // namespace render
