// The replay's interface: ImGui widgets over the saved states' 3D frames.
#include "app/replay/replay_session.h"

#include "app/outputs/surface_figures.h"
#include "render/backends/figure_painter.h"
#include "solver/core/units.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <stdexcept>

namespace app
{
  using solver::core::millisecond_per_second;

  namespace
  {
    constexpr float degree = static_cast<float>(M_PI / 180);

    /// Camera presets as orbit angles (azimuth, elevation) [deg]: the
    /// anterior view is (0, 0), as in the run's frames.
    const std::vector<std::pair<std::string, std::array<float, 2>>> &
    presets()
    {
      static const std::vector<std::pair<std::string, std::array<float, 2>>>
        presets = {{"anterior", {{0, 0}}},
                   {"posterior", {{180, 0}}},
                   {"basal", {{180, 90}}},
                   {"apical", {{0, -90}}}};
      return presets;
    }
  } // namespace

  const std::vector<std::string> &
  ReplaySession::fields()
  {
    static const std::vector<std::string> fields = SavedState::fields();
    return fields;
  }

  ReplaySession::ReplaySession(const RunFolder &run,
                               const unsigned   width,
                               const unsigned   height)
      : run_(run)
      , width_(width)
      , height_(height)
      , panel_width_(std::min(260u, width / 3))
      , timeline_height_(std::min(64u, height / 6))
      , canvas_(width,
                height,
                15.0f,
                render::SurfaceRenderer::default_font_file())
      , renderer_(15.0f)
  {
    // The camera orbits the centre of the first state's bounding box.
    const auto          &points = saved(0).mechanics.points;
    std::array<float, 3> low{{std::numeric_limits<float>::max(),
                              std::numeric_limits<float>::max(),
                              std::numeric_limits<float>::max()}};
    std::array<float, 3> high{{-low[0], -low[1], -low[2]}};
    for (const auto &p : points)
      for (unsigned c = 0; c < 3; ++c)
        {
          low[c]  = std::min(low[c], static_cast<float>(picture_scale * p[c]));
          high[c] = std::max(high[c], static_cast<float>(picture_scale * p[c]));
        }
    radius_ = 0;
    for (unsigned c = 0; c < 3; ++c)
      {
        centre_[c] = 0.5f * (low[c] + high[c]);
        radius_ += 0.25f * (high[c] - low[c]) * (high[c] - low[c]);
      }
    radius_ = std::max(std::sqrt(radius_), 1e-3f);
  }

  const SavedState &
  ReplaySession::saved(const unsigned frame)
  {
    auto found = states_.find(frame);
    if (found == states_.end())
      {
        if (states_.size() >= kept_states)
          {
            states_.erase(recent_.back());
            recent_.pop_back();
          }
        found = states_.emplace(frame, run_.state(frame)).first;
      }
    recent_.remove(frame);
    recent_.push_front(frame);
    return found->second;
  }

  const SavedState *
  ReplaySession::cached(const unsigned frame) const
  {
    const auto found = states_.find(frame);
    return found == states_.end() ? nullptr : &found->second;
  }

  void
  ReplaySession::note(const std::string &widget)
  {
    const ImVec2 low  = ImGui::GetItemRectMin();
    const ImVec2 size = ImGui::GetItemRectSize();
    widgets_[widget]  = {{low.x, low.y, size.x, size.y}};
  }

  void
  ReplaySession::viewport_input()
  {
    const ImGuiIO &io     = ImGui::GetIO();
    const bool     inside = io.MousePos.x >= float(panel_width_) &&
                        io.MousePos.y < float(height_ - timeline_height_);
    if (ImGui::IsMouseClicked(0) || ImGui::IsMouseClicked(1))
      dragging_view_ = inside && !io.WantCaptureMouse;
    if (!ImGui::IsMouseDown(0) && !ImGui::IsMouseDown(1))
      dragging_view_ = false;
    if (dragging_view_)
      {
        const bool pan =
          ImGui::IsMouseDown(1) || (ImGui::IsMouseDown(0) && io.KeyShift);
        if (pan)
          {
            // Screen pixels to mm at the current zoom: the view spans about
            // 2.1 radii over the viewport's height.
            const float mm_per_px =
              2.12f * radius_ /
              (view_.zoom * float(height_ - timeline_height_));
            view_.pan[0] -= mm_per_px * io.MouseDelta.x;
            view_.pan[1] += mm_per_px * io.MouseDelta.y;
          }
        else
          {
            view_.azimuth -= 0.5f * io.MouseDelta.x;
            view_.elevation =
              std::clamp(view_.elevation + 0.5f * io.MouseDelta.y,
                         -90.0f,
                         90.0f);
          }
      }
    if (inside && !io.WantCaptureMouse && io.MouseWheel != 0)
      view_.zoom =
        std::clamp(view_.zoom * std::pow(1.15f, io.MouseWheel), 0.2f, 20.0f);
    if (!io.WantCaptureKeyboard)
      {
        const unsigned last = run_.n_states() - 1;
        if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_RightArrow)))
          view_.frame = std::min(view_.frame + 1, last);
        if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_LeftArrow)) &&
            view_.frame > 0)
          --view_.frame;
        if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Home)))
          view_.frame = 0;
        if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_End)))
          view_.frame = last;
        if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Space), false))
          view_.playing = !view_.playing;
      }
  }

  void
  ReplaySession::pv_loop_panel(const float       width,
                               const float       height,
                               const SavedState *shown)
  {
    ImGui::Text("PV loops");
    if (!run_.has_trace() || run_.trace().size() == 0)
      {
        ImGui::TextWrapped("traces.csv is written at the end of the run.");
        return;
      }
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    ImGui::Dummy(ImVec2(width, height));
    note("pv_loop");
    // The run's PV-loop frame of the shown state (the loops so far, the
    // state marked), drawn as the run drew it; the whole trace when the
    // trace has no sample at the state's time (e.g. another run's).
    render::Figure figure = shown && run_.find_sample(shown->time)
                              ? run_.pv_loop_frame(*shown)
                              : run_.pv_loop();
    figure.title.clear(); // the panel's heading; the timeline tells the time
    ImDrawList *draw = ImGui::GetWindowDrawList();
    draw->AddRectFilled(origin,
                        ImVec2(origin.x + width, origin.y + height),
                        IM_COL32(255, 255, 255, 255));
    render::paint_figure(figure,
                         {ImGui::GetFont(),
                          ImGui::GetFont(),
                          ImGui::GetFontSize()},
                         origin,
                         ImVec2(width, height),
                         draw);
  }

  void
  ReplaySession::ui_frame(const bool drawn)
  {
    canvas_.begin_frame();
    try
      {
        interface(drawn);
      }
    catch (...)
      {
        canvas_.end_frame();
        throw;
      }
  }

  void
  ReplaySession::interface(const bool drawn)
  {
    widgets_.clear();
    // Input-only frames read no state: a drag along the timeline does not
    // read every state it passes.
    const SavedState *shown = drawn ? &saved(view_.frame) : cached(view_.frame);
    const unsigned    last  = run_.n_states() - 1;
    const ImGuiWindowFlags fixed =
      ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
      ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus;

    // The controls, left.
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(float(panel_width_), float(height_)));
    ImGui::Begin("controls", nullptr, fixed);
    ImGui::Text("heartloop replay");
    ImGui::TextDisabled("%s", run_.folder().filename().string().c_str());
    ImGui::Separator();
    ImGui::Text("Field");
    int column = 0;
    for (const std::string &field : fields())
      {
        if (column++ % 2 == 1)
          ImGui::SameLine(0.5f * float(panel_width_));
        if (ImGui::RadioButton(field.c_str(), view_.field == field) &&
            view_.field != field)
          {
            view_.field      = field;
            view_.auto_range = true;
          }
        note("field:" + field);
      }
    ImGui::Separator();
    if (view_.field != "fibers")
      {
        if (ImGui::Checkbox("field's own colour range", &view_.auto_range) &&
            !view_.auto_range)
          {
            const SavedState &state = saved(view_.frame);
            view_.range =
              own_colour_range(state.surface(view_.field), view_.field);
          }
        // A range the renderer accepts: max above min.
        view_.range[1] =
          std::max(view_.range[1],
                   view_.range[0] +
                     std::max(1e-6f, 1e-3f * std::abs(view_.range[0])));
        note("auto_range");
        if (!view_.auto_range)
          {
            const float speed =
              0.005f * std::max(1e-6f, view_.range[1] - view_.range[0]);
            ImGui::SetNextItemWidth(-1);
            ImGui::DragFloatRange2("##range",
                                   &view_.range[0],
                                   &view_.range[1],
                                   speed,
                                   0.0f,
                                   0.0f,
                                   "min %.3g",
                                   "max %.3g");
            note("range");
          }
      }
    ImGui::Text("Colormap");
    for (const char *name : {"own", "sequential", "diverging"})
      {
        if (std::string(name) != "own")
          ImGui::SameLine();
        if (ImGui::RadioButton(name, view_.colormap == name))
          view_.colormap = name;
        note(std::string("colormap:") + name);
      }
    ImGui::Separator();
    ImGui::Text("Camera");
    for (const auto &[name, angles] : presets())
      {
        if (name != presets().front().first)
          ImGui::SameLine();
        if (ImGui::SmallButton(name.c_str()))
          {
            view_.azimuth   = angles[0];
            view_.elevation = angles[1];
            view_.zoom      = 1;
            view_.pan       = {{0, 0}};
          }
        note("camera:" + name);
      }
    ImGui::PushStyleColor(ImGuiCol_Text,
                          ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("drag: orbit; shift or right drag: pan; wheel: zoom");
    ImGui::PopStyleColor();
    ImGui::Checkbox("mid-ventricular slice", &view_.slice);
    note("slice");
    ImGui::Separator();
    const float pv_height =
      std::max(80.0f,
               float(height_) - ImGui::GetCursorPosY() -
                 2.5f * ImGui::GetTextLineHeightWithSpacing());
    pv_loop_panel(float(panel_width_) - 2 * ImGui::GetStyle().WindowPadding.x,
                  pv_height,
                  shown);
    ImGui::End();

    // The timeline, under the 3D view.
    ImGui::SetNextWindowPos(
      ImVec2(float(panel_width_), float(height_ - timeline_height_)));
    ImGui::SetNextWindowSize(
      ImVec2(float(width_ - panel_width_), float(timeline_height_)));
    ImGui::Begin("timeline", nullptr, fixed);
    if (ImGui::Button(view_.playing ? "pause" : "play", ImVec2(60, 0)))
      view_.playing = !view_.playing;
    note("play");
    ImGui::SameLine();
    if (ImGui::ArrowButton("step_back", ImGuiDir_Left) && view_.frame > 0)
      --view_.frame;
    note("step_back");
    ImGui::SameLine();
    if (ImGui::ArrowButton("step_forward", ImGuiDir_Right))
      view_.frame = std::min(view_.frame + 1, last);
    note("step_forward");
    ImGui::SameLine();
    if (shown)
      ImGui::Text("t = %.0f ms   state %u of %u",
                  millisecond_per_second * shown->time,
                  view_.frame,
                  last);
    else
      ImGui::Text("state %u of %u", view_.frame, last);
    int frame = static_cast<int>(view_.frame);
    ImGui::SetNextItemWidth(-1);
    if (ImGui::SliderInt("##timeline",
                         &frame,
                         0,
                         static_cast<int>(last),
                         "",
                         ImGuiSliderFlags_AlwaysClamp))
      view_.frame = static_cast<unsigned>(frame);
    note("timeline");
    ImGui::End();

    if (!error_.empty())
      {
        // What went wrong drawing the 3D view, where the view would be; of
        // a fixed size, as ImGui hides a window that fits itself in its
        // first frame (the only one a request may draw).
        ImGui::SetNextWindowPos(ImVec2(float(panel_width_) + 20, 40));
        ImGui::SetNextWindowSize(
          ImVec2(float(width_ - panel_width_) - 40,
                 6 * ImGui::GetTextLineHeightWithSpacing()));
        ImGui::Begin("error", nullptr, fixed | ImGuiWindowFlags_NoInputs);
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.75f, 0.1f, 0.1f, 1));
        ImGui::TextWrapped("cannot draw this view: %s", error_.c_str());
        ImGui::PopStyleColor();
        ImGui::End();
      }
    viewport_input();
  }

  const render::Image &
  ReplaySession::viewport_image()
  {
    char key[256];
    std::snprintf(key,
                  sizeof key,
                  "%u %s %d %d %g %g %s %g %g %g %g %g %d",
                  view_.frame,
                  view_.field.c_str(),
                  int(view_.slice),
                  int(view_.auto_range),
                  view_.range[0],
                  view_.range[1],
                  view_.colormap.c_str(),
                  view_.azimuth,
                  view_.elevation,
                  view_.zoom,
                  view_.pan[0],
                  view_.pan[1],
                  int(dragging_view_));
    if (key == cached_key_)
      return cached_image_;

    FrameStyle style;
    style.width  = width_ - panel_width_;
    style.height = height_ - timeline_height_;
    style.slice  = view_.slice;
    // While the mouse orbits or pans, frames are drawn without
    // supersampling (twice as fast); at rest, as the run draws them.
    style.supersampling = dragging_view_ ? 1 : 2;
    if (view_.colormap != "own")
      style.colormap = view_.colormap == "diverging"
                         ? render::ColormapKind::diverging
                         : render::ColormapKind::sequential;
    if (!view_.auto_range && view_.field != "fibers")
      style.range = view_.range;
    // The orbit: the view direction d and up u from azimuth and elevation,
    // right = u x d; (0, 0) is the anterior preset (d = +y, u = +z).
    const float a = view_.azimuth * degree, e = view_.elevation * degree;
    const std::array<float, 3> d{
      {-std::sin(a) * std::cos(e), std::cos(a) * std::cos(e), std::sin(e)}};
    const std::array<float, 3> u{
      {std::sin(a) * std::sin(e), -std::cos(a) * std::sin(e), std::cos(e)}};
    const std::array<float, 3> r{{u[1] * d[2] - u[2] * d[1],
                                  u[2] * d[0] - u[0] * d[2],
                                  u[0] * d[1] - u[1] * d[0]}};
    render::Camera            &camera = style.custom_camera;
    camera.preset                     = render::CameraPreset::custom;
    for (unsigned c = 0; c < 3; ++c)
      {
        camera.target[c] =
          centre_[c] + view_.pan[0] * r[c] + view_.pan[1] * u[c];
        camera.eye[c] = camera.target[c] + 2 * radius_ * d[c];
        camera.up[c]  = u[c];
      }
    camera.zoom  = view_.zoom;
    style.camera = render::CameraPreset::custom;

    try
      {
        cached_image_ =
          saved(view_.frame).render(view_.field, style, renderer_);
        error_.clear();
      }
    catch (const std::exception &error)
      {
        // A state that cannot be read or drawn: say so in the interface,
        // which stays usable (another state, field or range).
        cached_image_ = render::Image(style.width, style.height);
        error_        = error.what();
      }
    cached_key_ = key;
    return cached_image_;
  }

  render::Image
  ReplaySession::next_frame(const std::vector<render::InputEvent> &events)
  {
    for (const render::InputEvent &event : events)
      {
        canvas_.feed(event);
        ui_frame(false);
        canvas_.end_frame();
      }
    if (view_.playing)
      view_.frame = (view_.frame + 1) % run_.n_states();

    const render::Image &viewport = viewport_image();
    render::Image        background(width_, height_);
    for (unsigned y = 0; y < viewport.height; ++y)
      std::copy(viewport.pixel(0, y),
                viewport.pixel(0, y) + 4 * viewport.width,
                background.pixel(panel_width_, y));
    try
      {
        ui_frame(true);
      }
    catch (const std::exception &error)
      {
        // The state cannot be read: the frame says so.
        error_ = error.what();
        ui_frame(false);
      }
    return canvas_.draw(background);
  }

  nlohmann::json
  ReplaySession::state(const bool widgets) const
  {
    nlohmann::json state;
    state["frame"]    = view_.frame;
    state["n_frames"] = run_.n_states();
    const auto found  = states_.find(view_.frame);
    state["time_ms"] =
      found == states_.end()
        ? nlohmann::json(nullptr)
        : nlohmann::json(millisecond_per_second * found->second.time);
    state["field"]    = view_.field;
    state["playing"]  = view_.playing;
    state["slice"]    = view_.slice;
    state["colormap"] = view_.colormap;
    state["range"] =
      view_.auto_range ? nlohmann::json("own") : nlohmann::json(view_.range);
    state["camera"] = {{"azimuth", view_.azimuth},
                       {"elevation", view_.elevation},
                       {"zoom", view_.zoom},
                       {"pan", view_.pan}};
    if (!error_.empty())
      state["error"] = "cannot draw this view: " + error_;
    if (widgets)
      state["widgets"] = widgets_;
    return state;
  }
} // namespace app
