// Draws a Figure (render/core/figure.h) onto any ImGui draw list, in a
// rectangle: axes, ticks, grid, labels, legend, title. FigureRenderer draws
// figures alone with it; the replay draws its PV-loop panel with it.
#pragma once

#include "render/core/figure.h"

#include <imgui.h>

#include <functional>

namespace render
{
  /// The fonts of a figure: tick labels, axis labels and legend in @p text
  /// at @p size [px], the title in @p title at 1.25 times the size.
  struct FigureFonts
  {
    ImFont *text;
    ImFont *title;
    float   size;
  };

  /**
   * Draws @p figure into the rectangle at @p origin of size @p extent [px]
   * of @p draw_list (figure.width and figure.height are not used), on
   * whatever background is there. The same input gives the same vertices.
   *
   * @param[in] flush Called when the draw list holds many vertices: draws
   *   them and returns the draw list to go on with (ImGui's OpenGL2 backend
   *   has 16-bit indices). Empty: never flushed.
   */
  void
  paint_figure(const Figure                        &figure,
               const FigureFonts                   &fonts,
               ImVec2                               origin,
               ImVec2                               extent,
               ImDrawList                          *draw_list,
               const std::function<ImDrawList *()> &flush = {});
} // namespace render
