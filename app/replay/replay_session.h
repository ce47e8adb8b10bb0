// The interactive replay of a coupled run's saved states: a Dear ImGui
// interface (timeline, field, colour range, camera, slice, PV loop) over the
// 3D frame, driven by input events, drawn off-screen.
#pragma once

#include "app/outputs/run_folder.h"

#include "render/backends/surface_renderer.h"
#include "render/backends/ui_canvas.h"

#include <nlohmann/json.hpp>

#include <array>
#include <list>
#include <map>
#include <string>
#include <vector>

namespace app
{
  /// What the replay shows (the page and the tests read it as JSON).
  struct ReplayView
  {
    unsigned    frame   = 0; ///< the saved state
    std::string field   = "calcium";
    bool        playing = false; ///< one saved state further per frame
    bool        slice   = false;
    /// The field's own colour range, or range.
    bool                 auto_range = true;
    std::array<float, 2> range{{0, 1}};
    std::string          colormap  = "own"; ///< own, sequential, diverging
    float                azimuth   = 0;     ///< [deg] about the long axis
    float                elevation = 0;     ///< [deg] towards the base
    float                zoom      = 1;
    std::array<float, 2> pan{{0, 0}}; ///< [mm] right and up on the screen
  };

  /**
   * One replay: a RunFolder, its saved states read on demand (the last
   * kept_states kept), the interface on a UiCanvas. next_frame() runs one ImGui
   * frame per input event, so a press and a release in one batch still click,
   * then draws. The same events give the same frames (the canvas's clock is
   * frames, not wall time).
   */
  class ReplaySession
  {
  public:
    ReplaySession(const RunFolder &run, unsigned width, unsigned height);

    /// Applies @p events, moves a playing timeline on by one state, and
    /// returns the next frame.
    render::Image
    next_frame(const std::vector<render::InputEvent> &events);

    /// The view (frame, n_frames, time_ms, field, playing, slice, colour
    /// range and camera); with @p widgets also the rectangles [x, y, w, h]
    /// of the last frame's widgets, by name ("timeline", "play",
    /// "field:calcium", "slice", ...).
    nlohmann::json
    state(bool widgets = false) const;

    /// Events from JSON (an array of objects: type mouse_move, mouse_down,
    /// mouse_up, wheel, key_down, key_up or text, with x, y, button, dy, key,
    /// text as the type needs). Throws std::invalid_argument naming
    /// @p where[i] and the entry.
    static std::vector<render::InputEvent>
    parse_events(const nlohmann::json &events, const std::string &where);

    /// The fields the replay can show.
    static const std::vector<std::string> &
    fields();

  private:
    /// The ImGui calls of one frame; they change view_. Input-only frames
    /// (@p drawn false) read no saved state.
    void
    interface(bool drawn);

    /// One ImGui frame of interface(); ended even when it throws.
    void
    ui_frame(bool drawn);

    void
    pv_loop_panel(float width, float height, const SavedState *shown);

    /// Mouse and keys over the 3D view: orbit, pan, zoom, step.
    void
    viewport_input();

    /// Saved state @p frame, read unless cached (least recently used out).
    const SavedState &
    saved(unsigned frame);

    /// The cached state, or null.
    const SavedState *
    cached(unsigned frame) const;

    /// The 3D frame of the view at the viewport's size (cached).
    const render::Image &
    viewport_image();

    void
    note(const std::string &widget);

    const RunFolder                            &run_;
    unsigned                                    width_, height_;
    unsigned                                    panel_width_;
    unsigned                                    timeline_height_;
    render::UiCanvas                            canvas_;
    render::SurfaceRenderer                     renderer_;
    ReplayView                                  view_;
    static constexpr std::size_t                kept_states = 16;
    std::map<unsigned, SavedState>              states_;
    std::list<unsigned>                         recent_; ///< used last first
    std::string                                 error_;  ///< of the last draw
    std::map<std::string, std::array<float, 4>> widgets_;
    std::string                                 cached_key_;
    render::Image                               cached_image_;
    std::array<float, 3>                        centre_{};
    float                                       radius_        = 1;
    bool                                        dragging_view_ = false;
  };
} // namespace app
