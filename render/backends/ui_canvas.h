// An interactive Dear ImGui interface drawn off-screen: input events from a
// browser or a script go into ImGui's input, frames come back as pixels.
#pragma once

#include "render/core/image.h"

#include <memory>
#include <string>

struct ImGuiContext;
struct ImFont;

namespace render
{
  class OsmesaContext;

  /// One input event in canvas pixels (top-left origin).
  struct InputEvent
  {
    enum class Type
    {
      mouse_move,
      mouse_down,
      mouse_up,
      wheel,
      key_down,
      key_up,
      text
    };
    Type        type   = Type::mouse_move;
    float       x      = 0;
    float       y      = 0;
    int         button = 0; ///< 0 left, 1 right, 2 middle
    float       wheel  = 0; ///< notches, > 0 away from the user
    std::string key;        ///< a DOM key name: "ArrowLeft", " ", "Shift"
    std::string text;       ///< typed characters (UTF-8)
  };

  /**
   * An ImGui context of its own (the OpenGL2 backend) on an OSMesa context
   * of its own. A frame is begin_frame(), the caller's ImGui calls, then
   * end_frame() (input only: nothing drawn) or draw() (the interface over a
   * background image, read back). Time advances 1/60 s per frame, so the
   * same events give the same frames.
   */
  class UiCanvas
  {
  public:
    UiCanvas(unsigned           width,
             unsigned           height,
             float              font_size,
             const std::string &font_file);
    ~UiCanvas();

    UiCanvas(const UiCanvas &) = delete;
    UiCanvas &
    operator=(const UiCanvas &) = delete;

    unsigned
    width() const
    {
      return width_;
    }

    unsigned
    height() const
    {
      return height_;
    }

    /// Applies @p event to ImGui's input state (before begin_frame()).
    void
    feed(const InputEvent &event);

    /// Makes this canvas's ImGui context current and starts a frame.
    void
    begin_frame();

    /// Ends the frame without drawing it.
    void
    end_frame();

    /// Ends the frame and returns the interface drawn over @p background
    /// (its size must be the canvas's).
    Image
    draw(const Image &background);

  private:
    std::unique_ptr<OsmesaContext> context_;
    ImGuiContext                  *imgui_ = nullptr;
    unsigned                       width_, height_;
    unsigned                       texture_ = 0;
  };
} // namespace render
