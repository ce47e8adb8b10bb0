// ImGui with input on OSMesa: events -> ImGui IO, frames -> pixels.
#include "render/backends/ui_canvas.h"

#include "render/backends/osmesa_context.h"

#include <GL/gl.h>
#include <backends/imgui_impl_opengl2.h>
#include <imgui.h>

#include <filesystem>
#include <map>
#include <stdexcept>

namespace render
{
  namespace
  {
    /// DOM key names -> ImGui's named keys (1.86: io.KeyMap indexes
    /// io.KeysDown; we use the ImGuiKey values themselves as indices).
    const std::map<std::string, ImGuiKey_> &
    named_keys()
    {
      static const std::map<std::string, ImGuiKey_> keys = {
        {"Tab", ImGuiKey_Tab},
        {"ArrowLeft", ImGuiKey_LeftArrow},
        {"ArrowRight", ImGuiKey_RightArrow},
        {"ArrowUp", ImGuiKey_UpArrow},
        {"ArrowDown", ImGuiKey_DownArrow},
        {"PageUp", ImGuiKey_PageUp},
        {"PageDown", ImGuiKey_PageDown},
        {"Home", ImGuiKey_Home},
        {"End", ImGuiKey_End},
        {"Delete", ImGuiKey_Delete},
        {"Backspace", ImGuiKey_Backspace},
        {" ", ImGuiKey_Space},
        {"Enter", ImGuiKey_Enter},
        {"Escape", ImGuiKey_Escape}};
      return keys;
    }
  } // namespace

  UiCanvas::UiCanvas(const unsigned     width,
                     const unsigned     height,
                     const float        font_size,
                     const std::string &font_file)
      : context_(std::make_unique<OsmesaContext>(width, height))
      , width_(width)
      , height_(height)
  {
    IMGUI_CHECKVERSION();
    imgui_ = ImGui::CreateContext();
    ImGui::SetCurrentContext(imgui_);
    ImGuiIO &io    = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.LogFilename = nullptr;
    for (const auto &[name, key] : named_keys())
      io.KeyMap[key] = key;
    ImFontConfig config;
    config.SizePixels = font_size;
    if (font_file.empty() || !std::filesystem::is_regular_file(font_file) ||
        io.Fonts->AddFontFromFileTTF(font_file.c_str(), font_size) == nullptr)
      io.Fonts->AddFontDefault(&config);
    io.Fonts->Build();
    ImGui::StyleColorsLight();
    ImGui::GetStyle().WindowRounding = 4.0f;
    ImGui_ImplOpenGL2_Init();
  }

  UiCanvas::~UiCanvas()
  {
    context_->resize(width_, height_);
    ImGui::SetCurrentContext(imgui_);
    if (texture_ != 0)
      glDeleteTextures(1, &texture_);
    ImGui_ImplOpenGL2_Shutdown();
    ImGui::DestroyContext(imgui_);
  }

  void
  UiCanvas::feed(const InputEvent &event)
  {
    ImGui::SetCurrentContext(imgui_);
    ImGuiIO &io = ImGui::GetIO();
    using Type  = InputEvent::Type;
    if (event.type == Type::mouse_move || event.type == Type::mouse_down ||
        event.type == Type::mouse_up || event.type == Type::wheel)
      io.MousePos = ImVec2(event.x, event.y);
    const bool in_range = event.button >= 0 && event.button < 3;
    switch (event.type)
      {
        case Type::mouse_down:
          if (in_range)
            io.MouseDown[event.button] = true;
          break;
        case Type::mouse_up:
          if (in_range)
            io.MouseDown[event.button] = false;
          break;
        case Type::wheel:
          io.MouseWheel += event.wheel;
          break;
        case Type::key_down:
        case Type::key_up:
          {
            const bool down = event.type == Type::key_down;
            if (event.key == "Shift")
              io.KeyShift = down;
            else if (event.key == "Control")
              io.KeyCtrl = down;
            else if (event.key == "Alt")
              io.KeyAlt = down;
            else if (const auto key = named_keys().find(event.key);
                     key != named_keys().end())
              io.KeysDown[key->second] = down;
            break;
          }
        case Type::text:
          io.AddInputCharactersUTF8(event.text.c_str());
          break;
        case Type::mouse_move:
          break;
      }
  }

  void
  UiCanvas::begin_frame()
  {
    context_->resize(width_, height_);
    ImGui::SetCurrentContext(imgui_);
    ImGuiIO &io    = ImGui::GetIO();
    io.DisplaySize = ImVec2(float(width_), float(height_));
    io.DeltaTime   = 1.0f / 60.0f;
    ImGui_ImplOpenGL2_NewFrame();
    ImGui::NewFrame();
  }

  void
  UiCanvas::end_frame()
  {
    ImGui::SetCurrentContext(imgui_);
    ImGui::EndFrame();
    ImGui::GetIO().MouseWheel = 0;
  }

  Image
  UiCanvas::draw(const Image &background)
  {
    if (background.width != width_ || background.height != height_)
      throw std::invalid_argument("UiCanvas: background of another size");
    // The 3D renderer may have made its own context current meanwhile.
    context_->resize(width_, height_);
    ImGui::SetCurrentContext(imgui_);
    if (texture_ == 0)
      glGenTextures(1, &texture_);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D,
                 0,
                 GL_RGBA,
                 static_cast<GLsizei>(width_),
                 static_cast<GLsizei>(height_),
                 0,
                 GL_RGBA,
                 GL_UNSIGNED_BYTE,
                 background.rgba.data());
    ImGui::GetBackgroundDrawList()->AddImage(
      reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(texture_)),
      ImVec2(0, 0),
      ImVec2(float(width_), float(height_)));
    ImGui::Render();
    glViewport(0,
               0,
               static_cast<GLsizei>(width_),
               static_cast<GLsizei>(height_));
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL2_RenderDrawData(ImGui::GetDrawData());
    ImGui::GetIO().MouseWheel = 0;
    return context_->read_pixels();
  }
} // namespace render
