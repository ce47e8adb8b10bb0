// A figure drawn alone into an OSMesa image.
#include "render/backends/figure_renderer.h"

#include "render/backends/figure_painter.h"
#include "render/backends/imgui_overlay.h"
#include "render/backends/osmesa_context.h"

#include <GL/gl.h>
#include <imgui.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <limits>

namespace render
{
  std::string
  FigureRenderer::default_font_file()
  {
    return "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
  }

  FigureRenderer::FigureRenderer(const float font_size, std::string font_file)
      : context_(std::make_unique<OsmesaContext>(16, 16))
      , overlay_(std::make_unique<ImguiOverlay>(font_size, font_file))
      , font_(overlay_->font())
      , title_font_(overlay_->title_font())
      , font_size_(font_size)
  {
  }

  FigureRenderer::~FigureRenderer() = default;

  void
  FigureRenderer::begin_frame()
  {
    draw_list_ = overlay_->begin_frame(width_, height_);
  }

  void
  FigureRenderer::end_frame()
  {
    overlay_->end_frame();
  }

  Image
  FigureRenderer::render(const Figure &figure)
  {
    context_->resize(figure.width, figure.height);
    width_  = figure.width;
    height_ = figure.height;

    glViewport(0, 0, GLsizei(figure.width), GLsizei(figure.height));
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    begin_frame();

    paint_figure(figure,
                 {font_, title_font_, font_size_},
                 ImVec2(0, 0),
                 ImVec2(float(figure.width), float(figure.height)),
                 draw_list_,
                 [this]() {
                   // Draw what is queued and go on in a fresh frame.
                   end_frame();
                   begin_frame();
                   return draw_list_;
                 });
    end_frame();
    return context_->read_pixels();
  }
} // namespace render
